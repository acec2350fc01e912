// SPDX-License-Identifier: BSD-3-Clause
// The scene loader's field parsing: one parse_* function per section, in file order, each
// reading its fields with the Reader (scene_reader.hpp): types, required and forbidden fields,
// the words of each choice. Ranges and everything that involves more than one field are checked
// afterwards, on the finished Scene (scene_checks.cpp), so that a scene built in code gets the
// same checks.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "physplan/angles.hpp"
#include "scene_reader.hpp"

namespace physplan::physics::detail {

namespace {

void parse_friction(const Reader& r, const YAML::Node& node, WorldSpec& world) {
  const std::string f = "world.friction";
  r.expect_keys(node, f, {"default", "pairs"});
  if (node["default"]) world.default_mu = r.number(node["default"], f + ".default");
  const YAML::Node pairs = node["pairs"];
  if (!pairs) return;
  if (!pairs.IsSequence())
    r.fail(pairs, f + ".pairs", "expected a list of {between: [a, b], mu: m}");
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const std::string fp = f + ".pairs[" + std::to_string(i) + "]";
    const YAML::Node p = pairs[i];
    r.expect_keys(p, fp, {"between", "mu"});
    const YAML::Node between = r.required(p, "between", fp);
    if (!between.IsSequence() || between.size() != 2)
      r.fail(between, fp + ".between", "expected two material names, got " + describe(between));
    FrictionPair pair;
    pair.a = r.text(between[0], fp + ".between[0]");
    pair.b = r.text(between[1], fp + ".between[1]");
    pair.mu = r.number(r.required(p, "mu", fp), fp + ".mu");
    pair.line = r.line(p);
    world.friction.push_back(pair);
  }
}

void parse_world(const Reader& r, const YAML::Node& node, WorldSpec& world) {
  const std::string f = "world";
  r.expect_keys(node, f,
                {"gravity", "ode_step", "solver", "solver_iterations", "erp", "cfm",
                 "sleep_resting_bodies", "contact", "friction"});
  if (node["gravity"]) {
    const auto g = r.numbers(node["gravity"], f + ".gravity", 3);
    world.gravity = {g[0], g[1], g[2]};
  }
  if (node["ode_step"]) world.ode_step = r.number(node["ode_step"], f + ".ode_step");
  if (node["solver"])
    world.solver = r.choice<Solver>(node["solver"], f + ".solver",
                                    {{"step", Solver::kStep}, {"quick_step", Solver::kQuickStep}});
  if (node["solver_iterations"])
    world.solver_iterations = r.integer(node["solver_iterations"], f + ".solver_iterations");
  if (node["erp"]) world.erp = r.number(node["erp"], f + ".erp");
  if (node["cfm"]) world.cfm = r.number(node["cfm"], f + ".cfm");
  if (node["sleep_resting_bodies"])
    world.sleep_resting_bodies =
        r.boolean(node["sleep_resting_bodies"], f + ".sleep_resting_bodies");
  if (const YAML::Node c = node["contact"]) {
    const std::string fc = f + ".contact";
    r.expect_keys(c, fc, {"soft_erp", "soft_cfm", "max_contacts_per_pair"});
    if (c["soft_erp"]) world.contact_erp = r.number(c["soft_erp"], fc + ".soft_erp");
    if (c["soft_cfm"]) world.contact_cfm = r.number(c["soft_cfm"], fc + ".soft_cfm");
    if (c["max_contacts_per_pair"])
      world.max_contacts_per_pair =
          r.integer(c["max_contacts_per_pair"], fc + ".max_contacts_per_pair");
  }
  if (const YAML::Node fr = node["friction"]) parse_friction(r, fr, world);
}

void parse_robot(const Reader& r, const YAML::Node& node, RobotSpec& robot) {
  const std::string f = "robot";
  r.expect_keys(node, f, {"shape", "radius", "mass", "start", "material"});
  if (node["shape"]) r.choice<Shape>(node["shape"], f + ".shape", {{"sphere", Shape::kSphere}});
  robot.radius = r.number(r.required(node, "radius", f), f + ".radius");
  robot.mass = r.number(r.required(node, "mass", f), f + ".mass");
  const auto s = r.numbers(r.required(node, "start", f), f + ".start", 2);
  robot.start = {s[0], s[1]};
  if (node["material"]) robot.material = r.text(node["material"], f + ".material");
}

void parse_goal(const Reader& r, const YAML::Node& node, GoalSpec& goal) {
  const std::string f = "goal";
  r.expect_keys(node, f, {"position", "radius"});
  const auto p = r.numbers(r.required(node, "position", f), f + ".position", 2);
  goal.position = {p[0], p[1]};
  goal.radius = r.positive(r.required(node, "radius", f), f + ".radius");
}

// The outline's centroid and signed area (positive when counter-clockwise).
void polygon_centroid(const std::vector<Eigen::Vector2d>& poly, Eigen::Vector2d& centroid,
                      double& area) {
  area = 0.0;
  centroid = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[(i + 1) % poly.size()];
    const double cross = a.x() * b.y() - b.x() * a.y();
    area += 0.5 * cross;
    centroid += (a + b) * cross;
  }
  if (area != 0.0) centroid /= (6.0 * area);
}

// Convex and not degenerate (no three consecutive points on a line), in either orientation.
bool is_strictly_convex(const std::vector<Eigen::Vector2d>& poly) {
  int sign = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d a = poly[(i + 1) % poly.size()] - poly[i];
    const Eigen::Vector2d b = poly[(i + 2) % poly.size()] - poly[(i + 1) % poly.size()];
    const double cross = a.x() * b.y() - a.y() * b.x();
    if (cross == 0.0) return false;
    const int s = cross > 0.0 ? 1 : -1;
    if (sign == 0)
      sign = s;
    else if (s != sign)
      return false;
  }
  return true;
}

// The shape and exactly the size fields it uses; fills size, radius, height and the outline.
void parse_shape(const Reader& r, const YAML::Node& node, const std::string& f, BodySpec& body) {
  const YAML::Node shape_node = r.required(node, "shape", f);
  body.shape = r.choice<Shape>(shape_node, f + ".shape",
                               {{"box", Shape::kBox},
                                {"triangular_prism", Shape::kTriangularPrism},
                                {"convex_polygon", Shape::kConvexPolygon},
                                {"sphere", Shape::kSphere}});
  auto forbid = [&](std::initializer_list<const char*> keys) {
    for (const char* k : keys)
      if (node[k])
        r.fail(node[k], f + "." + k,
               std::string("not a field of a ") + to_string(body.shape) + " (remove it)");
  };
  switch (body.shape) {
    case Shape::kBox: {
      forbid({"radius", "circumradius", "height", "vertices"});
      const auto v = r.numbers(r.required(node, "size", f), f + ".size", 3);
      body.size = {v[0], v[1], v[2]};
      const double hx = 0.5 * body.size.x(), hy = 0.5 * body.size.y();
      body.polygon = {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};
      body.height = body.size.z();
      break;
    }
    case Shape::kTriangularPrism:
      forbid({"size", "radius", "vertices"});
      body.radius = r.number(r.required(node, "circumradius", f), f + ".circumradius");
      body.height = r.number(r.required(node, "height", f), f + ".height");
      // An equilateral triangle; at yaw 0 its first corner points along the body's +x.
      for (int k = 0; k < 3; ++k) {
        const double a = 2.0 * std::numbers::pi * k / 3.0;
        body.polygon.emplace_back(body.radius * std::cos(a), body.radius * std::sin(a));
      }
      break;
    case Shape::kConvexPolygon: {
      forbid({"size", "radius", "circumradius"});
      body.height = r.number(r.required(node, "height", f), f + ".height");
      const YAML::Node verts = r.required(node, "vertices", f);
      if (!verts.IsSequence() || verts.size() < 3)
        r.fail(verts, f + ".vertices",
               "expected a list of at least 3 [x, y] points, got " + describe(verts));
      for (std::size_t i = 0; i < verts.size(); ++i) {
        const auto p = r.numbers(verts[i], f + ".vertices[" + std::to_string(i) + "]", 2);
        body.polygon.emplace_back(p[0], p[1]);
      }
      if (!is_strictly_convex(body.polygon))
        r.fail(verts, f + ".vertices",
               "expected the corners of a convex polygon, in order, "
               "without repeated or collinear points");
      break;
    }
    case Shape::kSphere:
      forbid({"size", "circumradius", "height", "vertices"});
      body.radius = r.number(r.required(node, "radius", f), f + ".radius");
      body.height = 2.0 * body.radius;
      body.size = Eigen::Vector3d::Constant(2.0 * body.radius);
      break;
  }
}

// Outlines are counter-clockwise and centred on their centroid, so that the body's position is
// its centre of mass (ODE wants the centre of mass at the body's origin); prisms and polygons
// get the outline's bounding box as their size.
void centre_outline(BodySpec& body) {
  if (body.polygon.empty()) return;
  Eigen::Vector2d centroid;
  double area = 0.0;
  polygon_centroid(body.polygon, centroid, area);
  if (area < 0.0) std::reverse(body.polygon.begin(), body.polygon.end());
  if (body.shape == Shape::kConvexPolygon) {
    for (auto& p : body.polygon) p -= centroid;
    const double yaw = body.yaw_deg * kDegToRad;
    body.x += std::cos(yaw) * centroid.x() - std::sin(yaw) * centroid.y();
    body.y += std::sin(yaw) * centroid.x() + std::cos(yaw) * centroid.y();
  }
  if (body.shape != Shape::kBox) {
    Eigen::Vector2d lo = body.polygon[0], hi = body.polygon[0];
    for (const auto& p : body.polygon) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    body.size = {hi.x() - lo.x(), hi.y() - lo.y(), body.height};
  }
}

BodySpec parse_body(const Reader& r, const YAML::Node& node, std::size_t index) {
  BodySpec body;
  std::string f = "bodies[" + std::to_string(index) + "]";
  body.line = r.line(node);
  r.expect_map(node, f);
  if (const YAML::Node name = node["name"];
      name.IsScalar() && name.Scalar().size() <= kMaxWordLength)
    f = body_field(name.Scalar());
  r.expect_keys(node, f,
                {"name", "shape", "size", "radius", "circumradius", "height", "vertices", "pose",
                 "mass", "category", "axis", "axis_frame", "material"});
  body.name = r.text(r.required(node, "name", f), f + ".name");

  // Category first: it decides which of the other fields are required.
  body.category = r.choice<Category>(r.required(node, "category", f), f + ".category",
                                     {{"fixed", Category::kFixed},
                                      {"free", Category::kFree},
                                      {"constrained", Category::kConstrained}});
  parse_shape(r, node, f, body);

  const auto pose = r.numbers(r.required(node, "pose", f), f + ".pose", 3);
  body.x = pose[0];
  body.y = pose[1];
  body.yaw_deg = pose[2];
  centre_outline(body);

  if (body.movable()) {
    body.mass = r.number(r.required(node, "mass", f), f + ".mass");
  } else if (node["mass"]) {
    r.fail(node["mass"], f + ".mass",
           "a fixed body has no mass (remove it, or make the body "
           "free or constrained)");
  }

  if (body.category == Category::kConstrained) {
    body.axis = r.choice<Axis>(r.required(node, "axis", f), f + ".axis",
                               {{"x", Axis::kX}, {"y", Axis::kY}});
    body.axis_frame =
        r.choice<AxisFrame>(r.required(node, "axis_frame", f), f + ".axis_frame",
                            {{"world", AxisFrame::kWorld}, {"body", AxisFrame::kBody}});
  } else {
    for (const char* k : {"axis", "axis_frame"})
      if (node[k]) r.fail(node[k], f + "." + k, "only a constrained body has an allowed axis");
  }

  body.material = node["material"] ? r.text(node["material"], f + ".material")
                                   : std::string(to_string(body.category));
  return body;
}

void parse_bounds(const Reader& r, const YAML::Node& node, StateBounds& b) {
  const std::string f = "state_bounds";
  r.expect_keys(node, f, {"x", "y", "z", "linear_velocity", "angular_velocity"});
  if (node["x"]) b.x = r.interval(node["x"], f + ".x");
  if (node["y"]) b.y = r.interval(node["y"], f + ".y");
  if (node["z"]) b.z = r.interval(node["z"], f + ".z");
  if (node["linear_velocity"])
    b.linear_velocity = r.interval(node["linear_velocity"], f + ".linear_velocity");
  if (node["angular_velocity"])
    b.angular_velocity = r.interval(node["angular_velocity"], f + ".angular_velocity");
}

void parse_planning(const Reader& r, const YAML::Node& node, PlanningDefaults& p) {
  const std::string f = "planning";
  r.expect_keys(node, f, {"control_bounds", "propagation_step", "control_steps", "goal_bias"});
  if (node["control_bounds"])
    p.control_bounds = r.interval(node["control_bounds"], f + ".control_bounds");
  if (node["propagation_step"])
    p.propagation_step = r.positive(node["propagation_step"], f + ".propagation_step");
  if (const YAML::Node steps = node["control_steps"]) {
    if (!steps.IsSequence() || steps.size() != 2)
      r.fail(steps, f + ".control_steps",
             "expected [min, max] whole numbers, got " + describe(steps));
    r.note(steps, f + ".control_steps");
    p.min_control_steps = r.integer(steps[0], f + ".control_steps[0]");
    p.max_control_steps = r.integer(steps[1], f + ".control_steps[1]");
  }
  if (node["goal_bias"]) p.goal_bias = r.number(node["goal_bias"], f + ".goal_bias");
}

}  // namespace

Scene parse_document(const Reader& r, const YAML::Node& root) {
  Scene scene;
  scene.source = r.source();
  r.expect_keys(root, "",
                {"length_unit", "description", "world", "robot", "goal", "bodies", "state_bounds",
                 "planning"});
  scene.length_unit = r.text(r.required(root, "length_unit", ""), "length_unit");
  if (root["description"])
    scene.description = r.text(root["description"], "description", kMaxDescriptionLength);
  if (root["world"]) parse_world(r, root["world"], scene.world);
  parse_robot(r, r.required(root, "robot", ""), scene.robot);
  parse_goal(r, r.required(root, "goal", ""), scene.goal);
  const YAML::Node bodies = r.required(root, "bodies", "");
  if (!bodies.IsSequence())
    r.fail(bodies, "bodies", "expected a list of bodies, got " + describe(bodies));
  if (bodies.size() > kMaxBodies)
    r.fail(bodies, "bodies",
           "a list of " + std::to_string(bodies.size()) + " bodies: expected at most " +
               std::to_string(kMaxBodies));
  scene.bodies.reserve(bodies.size());
  for (std::size_t i = 0; i < bodies.size(); ++i)
    scene.bodies.push_back(parse_body(r, bodies[i], i));
  if (root["state_bounds"]) parse_bounds(r, root["state_bounds"], scene.bounds);
  if (root["planning"]) parse_planning(r, root["planning"], scene.planning);
  return scene;
}

}  // namespace physplan::physics::detail
