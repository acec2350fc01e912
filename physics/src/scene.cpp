// SPDX-License-Identifier: BSD-3-Clause
// The scene loader: YAML -> Scene, with an error naming file, line and field for every mistake a
// student can make in a hand-written scene file. Structure: a small Reader that knows the file's
// name and turns "this node is not what I wanted" into a SceneError; one parse_* function per
// section, in file order; then the cross-field checks (names, bounds, overlaps).
#include "physplan/physics/scene.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <set>
#include <sstream>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

namespace physplan::physics {

namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
// A step ratio within this of an integer counts as that integer (0.07 / 0.07 is 1 exactly, but
// 0.07 / 0.035 need not be).
constexpr double kStepRatioTolerance = 1e-9;

std::string describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a map";
  return "'" + node.Scalar() + "'";
}

std::string format_number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

// Reads typed values out of YAML nodes; every failure names the file, the line and the field.
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(int line, const std::string& field, const std::string& what) const {
    std::ostringstream out;
    out << source_ << ':' << line << ": " << (field.empty() ? "(document)" : field) << ": " << what;
    throw SceneError(out.str());
  }
  [[noreturn]] void fail(const YAML::Node& at, const std::string& field,
                         const std::string& what) const {
    fail(line(at), field, what);
  }

  // 1-based line of a node; nodes without a position (an empty value) report the last line seen.
  int line(const YAML::Node& node) const {
    if (node.IsDefined()) {
      const YAML::Mark mark = node.Mark();
      if (mark.line >= 0) last_line_ = mark.line + 1;
    }
    return last_line_;
  }

  void expect_map(const YAML::Node& node, const std::string& field) const {
    if (!node.IsMap()) fail(node, field, "expected a map of fields, got " + describe(node));
  }

  // Rejects keys outside `allowed` and keys given twice.
  void expect_keys(const YAML::Node& node, const std::string& field,
                   std::initializer_list<const char*> allowed) const {
    expect_map(node, field);
    std::set<std::string> seen;
    for (auto it = node.begin(); it != node.end(); ++it) {
      const YAML::Node key = it->first;
      if (!key.IsScalar()) fail(key, field, "expected a field name, got " + describe(key));
      const std::string& name = key.Scalar();
      const std::string where = field.empty() ? name : field + "." + name;
      if (!seen.insert(name).second) fail(key, where, "field given twice");
      const bool known =
          std::any_of(allowed.begin(), allowed.end(), [&](const char* a) { return name == a; });
      if (!known) {
        std::string list;
        for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
        fail(key, where, "unknown field; expected one of: " + list);
      }
    }
  }

  YAML::Node required(const YAML::Node& map, const char* key, const std::string& field) const {
    YAML::Node child = map[key];
    if (!child.IsDefined()) fail(map, join(field, key), "missing field");
    line(child);
    return child;
  }

  static std::string join(const std::string& field, const std::string& key) {
    return field.empty() ? key : field + "." + key;
  }

  double number(const YAML::Node& node, const std::string& field) const {
    double value = 0.0;
    if (!node.IsScalar() || !YAML::convert<double>::decode(node, value))
      fail(node, field, "expected a number, got " + describe(node));
    if (!std::isfinite(value)) fail(node, field, "expected a finite number, got " + describe(node));
    return value;
  }
  double positive(const YAML::Node& node, const std::string& field) const {
    const double value = number(node, field);
    if (!(value > 0.0)) fail(node, field, "expected a number > 0, got " + format_number(value));
    return value;
  }
  double non_negative(const YAML::Node& node, const std::string& field) const {
    const double value = number(node, field);
    if (value < 0.0) fail(node, field, "expected a number >= 0, got " + format_number(value));
    return value;
  }
  int integer(const YAML::Node& node, const std::string& field) const {
    int value = 0;
    if (!node.IsScalar() || !YAML::convert<int>::decode(node, value))
      fail(node, field, "expected a whole number, got " + describe(node));
    return value;
  }
  bool boolean(const YAML::Node& node, const std::string& field) const {
    bool value = false;
    if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value))
      fail(node, field, "expected true or false, got " + describe(node));
    return value;
  }
  std::string text(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar() || node.Scalar().empty())
      fail(node, field, "expected a word, got " + describe(node));
    return node.Scalar();
  }
  // A list of exactly `n` numbers.
  std::vector<double> numbers(const YAML::Node& node, const std::string& field,
                              std::size_t n) const {
    if (!node.IsSequence() || node.size() != n)
      fail(node, field,
           "expected a list of " + std::to_string(n) + " numbers, got " +
               (node.IsSequence() ? "a list of " + std::to_string(node.size()) : describe(node)));
    std::vector<double> out;
    for (std::size_t i = 0; i < n; ++i)
      out.push_back(number(node[i], field + "[" + std::to_string(i) + "]"));
    return out;
  }
  // [low, high] with low < high.
  std::array<double, 2> interval(const YAML::Node& node, const std::string& field) const {
    const std::vector<double> v = numbers(node, field, 2);
    if (!(v[0] < v[1]))
      fail(node, field,
           "expected [low, high] with low < high, got [" + format_number(v[0]) + ", " +
               format_number(v[1]) + "]");
    return {v[0], v[1]};
  }

  const std::string& source() const { return source_; }

 private:
  std::string source_;
  mutable int last_line_ = 1;
};

// --- One function per section, in file order -----------------------------------------------

void parse_world(const Reader& r, const YAML::Node& node, WorldSpec& world) {
  const std::string f = "world";
  r.expect_keys(node, f,
                {"gravity", "ode_step", "solver", "solver_iterations", "erp", "cfm",
                 "sleep_resting_bodies", "contact", "friction"});
  if (node["gravity"]) {
    const auto g = r.numbers(node["gravity"], f + ".gravity", 3);
    world.gravity = {g[0], g[1], g[2]};
  }
  if (node["ode_step"]) world.ode_step = r.positive(node["ode_step"], f + ".ode_step");
  if (node["solver"]) {
    const std::string s = r.text(node["solver"], f + ".solver");
    if (s == "step")
      world.solver = Solver::kStep;
    else if (s == "quick_step")
      world.solver = Solver::kQuickStep;
    else
      r.fail(node["solver"], f + ".solver", "expected step or quick_step, got '" + s + "'");
  }
  if (node["solver_iterations"]) {
    world.solver_iterations = r.integer(node["solver_iterations"], f + ".solver_iterations");
    if (world.solver_iterations <= 0)
      r.fail(node["solver_iterations"], f + ".solver_iterations", "expected a whole number > 0");
  }
  if (node["erp"]) world.erp = r.positive(node["erp"], f + ".erp");
  if (node["sleep_resting_bodies"])
    world.sleep_resting_bodies =
        r.boolean(node["sleep_resting_bodies"], f + ".sleep_resting_bodies");
  if (node["cfm"]) world.cfm = r.non_negative(node["cfm"], f + ".cfm");
  if (YAML::Node c = node["contact"]) {
    const std::string fc = f + ".contact";
    r.expect_keys(c, fc, {"soft_erp", "soft_cfm", "max_contacts_per_pair"});
    if (c["soft_erp"]) world.contact_erp = r.positive(c["soft_erp"], fc + ".soft_erp");
    if (c["soft_cfm"]) world.contact_cfm = r.non_negative(c["soft_cfm"], fc + ".soft_cfm");
    if (c["max_contacts_per_pair"]) {
      world.max_contacts_per_pair =
          r.integer(c["max_contacts_per_pair"], fc + ".max_contacts_per_pair");
      if (world.max_contacts_per_pair < 1 || world.max_contacts_per_pair > 8)
        r.fail(c["max_contacts_per_pair"], fc + ".max_contacts_per_pair",
               "expected a whole number in [1, 8]");
    }
  }
  if (YAML::Node fr = node["friction"]) {
    const std::string ff = f + ".friction";
    r.expect_keys(fr, ff, {"default", "pairs"});
    if (fr["default"]) world.default_mu = r.non_negative(fr["default"], ff + ".default");
    if (YAML::Node pairs = fr["pairs"]) {
      if (!pairs.IsSequence())
        r.fail(pairs, ff + ".pairs", "expected a list of {between: [a, b], mu: m}");
      for (std::size_t i = 0; i < pairs.size(); ++i) {
        const std::string fp = ff + ".pairs[" + std::to_string(i) + "]";
        const YAML::Node p = pairs[i];
        r.expect_keys(p, fp, {"between", "mu"});
        const YAML::Node between = r.required(p, "between", fp);
        if (!between.IsSequence() || between.size() != 2)
          r.fail(between, fp + ".between", "expected two material names, got " + describe(between));
        FrictionPair pair;
        pair.a = r.text(between[0], fp + ".between[0]");
        pair.b = r.text(between[1], fp + ".between[1]");
        pair.mu = r.non_negative(r.required(p, "mu", fp), fp + ".mu");
        pair.line = r.line(p);
        world.friction.push_back(pair);
      }
    }
  }
}

void parse_robot(const Reader& r, const YAML::Node& node, RobotSpec& robot) {
  const std::string f = "robot";
  r.expect_keys(node, f, {"shape", "radius", "mass", "start", "material"});
  if (node["shape"]) {
    const std::string s = r.text(node["shape"], f + ".shape");
    if (s != "sphere") r.fail(node["shape"], f + ".shape", "expected sphere, got '" + s + "'");
  }
  robot.radius = r.positive(r.required(node, "radius", f), f + ".radius");
  robot.mass = r.positive(r.required(node, "mass", f), f + ".mass");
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

void set_box_outline(BodySpec& body) {
  const double hx = 0.5 * body.size.x(), hy = 0.5 * body.size.y();
  body.polygon = {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};
  body.height = body.size.z();
}

BodySpec parse_body(const Reader& r, const YAML::Node& node, std::size_t index) {
  BodySpec body;
  std::string f = "bodies[" + std::to_string(index) + "]";
  body.line = r.line(node);
  r.expect_map(node, f);
  if (node["name"] && node["name"].IsScalar()) f = "bodies[" + node["name"].Scalar() + "]";
  r.expect_keys(node, f,
                {"name", "shape", "size", "radius", "circumradius", "height", "vertices", "pose",
                 "mass", "category", "axis", "axis_frame", "material"});
  body.name = r.text(r.required(node, "name", f), f + ".name");

  // Category first: it decides which of the other fields are required.
  const YAML::Node cat = r.required(node, "category", f);
  const std::string c = r.text(cat, f + ".category");
  if (c == "fixed")
    body.category = Category::kFixed;
  else if (c == "free")
    body.category = Category::kFree;
  else if (c == "constrained")
    body.category = Category::kConstrained;
  else
    r.fail(cat, f + ".category", "expected fixed, free or constrained, got '" + c + "'");

  // Shape and its size fields: exactly the ones the shape uses.
  const YAML::Node shape_node = r.required(node, "shape", f);
  const std::string s = r.text(shape_node, f + ".shape");
  auto forbid = [&](std::initializer_list<const char*> keys) {
    for (const char* k : keys)
      if (node[k]) r.fail(node[k], f + "." + k, "not a field of a " + s + " (remove it)");
  };
  if (s == "box") {
    body.shape = Shape::kBox;
    forbid({"radius", "circumradius", "height", "vertices"});
    const YAML::Node size = r.required(node, "size", f);
    const auto v = r.numbers(size, f + ".size", 3);
    for (int i = 0; i < 3; ++i)
      if (!(v[i] > 0.0))
        r.fail(size, f + ".size[" + std::to_string(i) + "]",
               "expected a number > 0, got " + format_number(v[i]));
    body.size = {v[0], v[1], v[2]};
    set_box_outline(body);
  } else if (s == "triangular_prism") {
    body.shape = Shape::kTriangularPrism;
    forbid({"size", "radius", "vertices"});
    body.radius = r.positive(r.required(node, "circumradius", f), f + ".circumradius");
    body.height = r.positive(r.required(node, "height", f), f + ".height");
    // An equilateral triangle; at yaw 0 its first corner points along the body's +x.
    for (int k = 0; k < 3; ++k) {
      const double a = 2.0 * 3.14159265358979323846 * k / 3.0;
      body.polygon.emplace_back(body.radius * std::cos(a), body.radius * std::sin(a));
    }
  } else if (s == "convex_polygon") {
    body.shape = Shape::kConvexPolygon;
    forbid({"size", "radius", "circumradius"});
    body.height = r.positive(r.required(node, "height", f), f + ".height");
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
  } else if (s == "sphere") {
    body.shape = Shape::kSphere;
    forbid({"size", "circumradius", "height", "vertices"});
    body.radius = r.positive(r.required(node, "radius", f), f + ".radius");
    body.height = 2.0 * body.radius;
  } else {
    r.fail(shape_node, f + ".shape",
           "expected box, triangular_prism, convex_polygon or sphere, got '" + s + "'");
  }

  const auto pose = r.numbers(r.required(node, "pose", f), f + ".pose", 3);
  body.x = pose[0];
  body.y = pose[1];
  body.yaw_deg = pose[2];

  // Outlines are counter-clockwise and centred on their centroid, so that the body's position is
  // its centre of mass (ODE wants the centre of mass at the body's origin).
  if (!body.polygon.empty()) {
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
  } else {
    body.size = Eigen::Vector3d::Constant(2.0 * body.radius);
  }

  if (body.movable()) {
    body.mass = r.positive(r.required(node, "mass", f), f + ".mass");
  } else if (node["mass"]) {
    r.fail(node["mass"], f + ".mass",
           "a fixed body has no mass (remove it, or make the body "
           "free or constrained)");
  }

  if (body.category == Category::kConstrained) {
    const YAML::Node axis = r.required(node, "axis", f);
    const std::string a = r.text(axis, f + ".axis");
    if (a == "x")
      body.axis = Axis::kX;
    else if (a == "y")
      body.axis = Axis::kY;
    else
      r.fail(axis, f + ".axis", "expected x or y, got '" + a + "'");
    const YAML::Node frame = r.required(node, "axis_frame", f);
    const std::string fr = r.text(frame, f + ".axis_frame");
    if (fr == "world")
      body.axis_frame = AxisFrame::kWorld;
    else if (fr == "body")
      body.axis_frame = AxisFrame::kBody;
    else
      r.fail(frame, f + ".axis_frame", "expected world or body, got '" + fr + "'");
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
  if (YAML::Node steps = node["control_steps"]) {
    if (!steps.IsSequence() || steps.size() != 2)
      r.fail(steps, f + ".control_steps",
             "expected [min, max] whole numbers, got " + describe(steps));
    p.min_control_steps = r.integer(steps[0], f + ".control_steps[0]");
    p.max_control_steps = r.integer(steps[1], f + ".control_steps[1]");
    if (p.min_control_steps < 1 || p.max_control_steps < p.min_control_steps)
      r.fail(steps, f + ".control_steps", "expected 1 <= min <= max");
  }
  if (node["goal_bias"]) {
    p.goal_bias = r.number(node["goal_bias"], f + ".goal_bias");
    if (p.goal_bias < 0.0 || p.goal_bias > 1.0)
      r.fail(node["goal_bias"], f + ".goal_bias", "expected a number in [0, 1]");
  }
}

bool inside(const std::array<double, 2>& range, double v) { return v >= range[0] && v <= range[1]; }

// Where the fields that check_scene reports sit in the file (1 for a scene built in code).
struct CheckLines {
  int start = 1;  // robot.start
  int goal = 1;   // goal.position
  int step = 1;   // planning.propagation_step, or world.ode_step when only that one is given
};

// The checks that need more than one field. `r` reports body and friction-pair lines through
// their `line` fields, the rest through `at`.
void check_scene(const Reader& r, const Scene& scene, const CheckLines& at) {
  const int start_line = at.start, goal_line = at.goal;
  const WorldSpec& w = scene.world;
  // The propagation step is a whole number of ODE steps.
  const double ratio = scene.planning.propagation_step / w.ode_step;
  if (!(ratio <= std::numeric_limits<int>::max()))  // also infinity (1e300 / 1e-300)
    r.fail(at.step, "planning.propagation_step",
           "expected at most " + std::to_string(std::numeric_limits<int>::max()) +
               " steps of world.ode_step (" + format_number(w.ode_step) + ")");
  if (ratio < 1.0 - kStepRatioTolerance ||
      std::fabs(ratio - std::round(ratio)) > kStepRatioTolerance * ratio)
    r.fail(at.step, "planning.propagation_step",
           "expected a whole multiple of world.ode_step (" + format_number(w.ode_step) + ")");

  std::set<std::string> names;
  std::set<std::string> materials = {"robot", "floor",       "fixed",
                                     "free",  "constrained", scene.robot.material};
  const StateBounds& b = scene.bounds;
  for (const BodySpec& body : scene.bodies) {
    const std::string f = "bodies[" + body.name + "]";
    if (!names.insert(body.name).second)
      r.fail(body.line, f + ".name", "duplicate name '" + body.name + "'");
    materials.insert(body.material);
    if (!inside(b.x, body.x) || !inside(b.y, body.y))
      r.fail(body.line, f + ".pose",
             "the centre (" + format_number(body.x) + ", " + format_number(body.y) +
                 ") is outside state_bounds x [" + format_number(b.x[0]) + ", " +
                 format_number(b.x[1]) + "], y [" + format_number(b.y[0]) + ", " +
                 format_number(b.y[1]) + "]");
    if (body.movable() && !inside(b.z, body.rest_z()))
      r.fail(body.line, f + ".height",
             "resting on the floor its centre is at z = " + format_number(body.rest_z()) +
                 ", outside state_bounds z");
  }
  for (std::size_t i = 0; i < w.friction.size(); ++i)
    for (const std::string* m : {&w.friction[i].a, &w.friction[i].b})
      if (materials.count(*m) == 0)
        r.fail(std::max(1, w.friction[i].line), "world.friction.pairs[" + std::to_string(i) + "]",
               "unknown material '" + *m +
                   "' (materials: robot, floor, the categories, and "
                   "every body's material)");

  const Eigen::Vector2d start = scene.robot.start;
  if (!inside(b.x, start.x()) || !inside(b.y, start.y()))
    r.fail(start_line, "robot.start", "outside the state bounds");
  if (!inside(b.z, scene.robot.radius))
    r.fail(start_line, "robot.radius",
           "resting on the floor the robot's centre is outside "
           "state_bounds z");
  for (const BodySpec& body : scene.bodies)
    if (robot_overlaps(body, scene.robot.radius, start))
      r.fail(start_line, "robot.start",
             "the robot (radius " + format_number(scene.robot.radius) + ") at (" +
                 format_number(start.x()) + ", " + format_number(start.y()) + ") overlaps body '" +
                 body.name + "' (line " + std::to_string(body.line) + ")");

  const Eigen::Vector2d goal = scene.goal.position;
  if (!inside(b.x, goal.x()) || !inside(b.y, goal.y()))
    r.fail(goal_line, "goal.position", "outside the state bounds");
  // Only fixed bodies make a goal impossible: a movable one may be pushed off it (scene c).
  for (const BodySpec& body : scene.bodies)
    if (!body.movable() && footprint_distance(body, goal) < 0.0)
      r.fail(goal_line, "goal.position",
             "the goal point lies inside fixed body '" + body.name + "' (line " +
                 std::to_string(body.line) + ")");
}

// The line where the text's second YAML document has its first node, or 0 when there is none
// (a trailing `---` alone is harmless). yaml-cpp 0.7's YAML::LoadAll can loop forever on a stray
// top-level ',' (physics/fuzz/README.md), so this walks the event parser one document at a time.
class FirstNodeLine : public YAML::EventHandler {
 public:
  int line = 0;
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { see(m); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                const std::string&) override {
    see(m);
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    see(m);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    see(m);
  }
  void OnMapEnd() override {}

 private:
  void see(const YAML::Mark& m) {
    if (line == 0) line = m.line + 1;
  }
};

int second_document_line(const std::string& text) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  FirstNodeLine first, second;
  if (!parser.HandleNextDocument(first)) return 0;
  parser.HandleNextDocument(second);
  return second.line;
}

Scene parse_document(const Reader& r, const YAML::Node& root) {
  Scene scene;
  scene.source = r.source();
  r.expect_keys(root, "",
                {"length_unit", "description", "world", "robot", "goal", "bodies", "state_bounds",
                 "planning"});
  scene.length_unit = r.text(r.required(root, "length_unit", ""), "length_unit");
  if (root["description"]) scene.description = r.text(root["description"], "description");
  if (root["world"]) parse_world(r, root["world"], scene.world);
  const YAML::Node robot = r.required(root, "robot", "");
  parse_robot(r, robot, scene.robot);
  const YAML::Node goal = r.required(root, "goal", "");
  parse_goal(r, goal, scene.goal);
  const YAML::Node bodies = r.required(root, "bodies", "");
  if (!bodies.IsSequence())
    r.fail(bodies, "bodies", "expected a list of bodies, got " + describe(bodies));
  for (std::size_t i = 0; i < bodies.size(); ++i)
    scene.bodies.push_back(parse_body(r, bodies[i], i));
  if (root["state_bounds"]) parse_bounds(r, root["state_bounds"], scene.bounds);
  if (root["planning"]) parse_planning(r, root["planning"], scene.planning);
  CheckLines at;
  at.start = r.line(robot["start"]);
  at.goal = r.line(goal["position"]);
  if (root["planning"] && root["planning"]["propagation_step"])
    at.step = r.line(root["planning"]["propagation_step"]);
  else if (root["world"] && root["world"]["ode_step"])
    at.step = r.line(root["world"]["ode_step"]);
  check_scene(r, scene, at);
  return scene;
}

}  // namespace

// --- Public functions -------------------------------------------------------------------------

const char* to_string(Shape shape) {
  switch (shape) {
    case Shape::kBox: return "box";
    case Shape::kTriangularPrism: return "triangular_prism";
    case Shape::kConvexPolygon: return "convex_polygon";
    case Shape::kSphere: return "sphere";
  }
  return "?";
}
const char* to_string(Category category) {
  switch (category) {
    case Category::kFixed: return "fixed";
    case Category::kFree: return "free";
    case Category::kConstrained: return "constrained";
  }
  return "?";
}
const char* to_string(Axis axis) { return axis == Axis::kX ? "x" : "y"; }
const char* to_string(AxisFrame frame) { return frame == AxisFrame::kWorld ? "world" : "body"; }

Eigen::Vector2d BodySpec::allowed_axis_world() const {
  Eigen::Vector2d a = axis == Axis::kX ? Eigen::Vector2d(1.0, 0.0) : Eigen::Vector2d(0.0, 1.0);
  if (axis_frame == AxisFrame::kBody) {
    const double yaw = yaw_deg * kDegToRad;
    a = Eigen::Vector2d(std::cos(yaw) * a.x() - std::sin(yaw) * a.y(),
                        std::sin(yaw) * a.x() + std::cos(yaw) * a.y());
  }
  return a;
}

int PlanningDefaults::ode_steps_per_propagation_step(const WorldSpec& world) const {
  return static_cast<int>(std::lround(propagation_step / world.ode_step));
}

int Scene::find_body(const std::string& name) const {
  for (std::size_t i = 0; i < bodies.size(); ++i)
    if (bodies[i].name == name) return static_cast<int>(i);
  return -1;
}

double Scene::friction(const std::string& a, const std::string& b) const {
  for (const FrictionPair& p : world.friction)
    if ((p.a == a && p.b == b) || (p.a == b && p.b == a)) return p.mu;
  return world.default_mu;
}

int Scene::count(Category category) const {
  return static_cast<int>(std::count_if(bodies.begin(), bodies.end(),
                                        [&](const BodySpec& b) { return b.category == category; }));
}

Scene parse_scene(const std::string& text, const std::string& source) {
  const Reader r(source);
  YAML::Node root;
  try {
    root = YAML::Load(text);
    // One scene per file: a second document after `---` is an error, not silently ignored.
    if (root.IsMap())
      if (const int line = second_document_line(text); line > 0)
        r.fail(line, "(document)",
               "expected one scene per file, but a second YAML document starts here (after "
               "'---')");
  } catch (const YAML::ParserException& e) {
    r.fail(e.mark.line + 1, "(syntax)", e.msg);
  }
  try {
    return parse_document(r, root);
  } catch (const YAML::Exception& e) {  // anything yaml-cpp throws that the Reader did not catch
    r.fail(e.mark.line + 1, "(yaml)", e.msg);
  }
}

Scene load_scene(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw SceneError(path + ":0: (file): cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_scene(text.str(), path);
}

void validate_scene(const Scene& scene) {
  const Reader r(scene.source);
  check_scene(r, scene, CheckLines{});
}

// --- Geometry seen from above -----------------------------------------------------------------

std::vector<Eigen::Vector2d> world_footprint(const BodySpec& body) {
  const double yaw = body.yaw_deg * kDegToRad;
  const double c = std::cos(yaw), s = std::sin(yaw);
  std::vector<Eigen::Vector2d> out;
  out.reserve(body.polygon.size());
  for (const auto& p : body.polygon)
    out.emplace_back(body.x + c * p.x() - s * p.y(), body.y + s * p.x() + c * p.y());
  return out;
}

double footprint_distance(const BodySpec& body, const Eigen::Vector2d& p) {
  if (body.shape == Shape::kSphere)
    return (p - Eigen::Vector2d(body.x, body.y)).norm() - body.radius;
  // Convex polygon: outside distance to the nearest edge, or minus the distance to the nearest
  // edge line when inside (all edge lines then have p on their inner side).
  const std::vector<Eigen::Vector2d> poly = world_footprint(body);
  bool is_inside = true;
  double best = std::numeric_limits<double>::infinity();
  double inner = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[(i + 1) % poly.size()];
    const Eigen::Vector2d e = b - a;
    const double len2 = e.squaredNorm();
    const double t = std::clamp((p - a).dot(e) / len2, 0.0, 1.0);
    best = std::min(best, (a + t * e - p).norm());
    const double side = e.x() * (p.y() - a.y()) - e.y() * (p.x() - a.x());  // > 0: left = inner
    if (side < 0.0) is_inside = false;
    inner = std::min(inner, side / std::sqrt(len2));
  }
  return is_inside ? -inner : best;
}

double robot_clearance(const BodySpec& body, double robot_radius) {
  if (body.shape == Shape::kSphere)  // centres at heights r and R, touching at distance r + R
    return 2.0 * std::sqrt(robot_radius * body.radius) - body.radius;
  if (body.height >= robot_radius) return robot_radius;
  // A low body: the sphere meets its top edge at height h.
  return std::sqrt(body.height * (2.0 * robot_radius - body.height));
}

bool robot_overlaps(const BodySpec& body, double robot_radius, const Eigen::Vector2d& p) {
  return footprint_distance(body, p) < robot_clearance(body, robot_radius);
}

}  // namespace physplan::physics
