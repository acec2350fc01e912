// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/knowledge/abstract_knowledge.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

namespace physplan::knowledge {

namespace {

Eigen::Vector2d rotate(const Eigen::Vector2d& v, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

// The faces of the body's outline (body frame, counter-clockwise) whose outward normal lies
// within `tolerance` of +axis or -axis.
std::vector<ManipulationRegion> faces_along(const physics::BodySpec& body,
                                            const Eigen::Vector2d& axis_body, double tolerance) {
  std::vector<ManipulationRegion> regions;
  const auto& outline = body.polygon;
  const double min_cos = std::cos(tolerance);
  for (std::size_t i = 0; i < outline.size(); ++i) {
    const Eigen::Vector2d a = outline[i], b = outline[(i + 1) % outline.size()];
    const Eigen::Vector2d edge = b - a;
    const Eigen::Vector2d outward = Eigen::Vector2d(edge.y(), -edge.x()).normalized();
    if (std::fabs(outward.dot(axis_body)) >= min_cos) regions.push_back({a, b, outward});
  }
  return regions;
}

}  // namespace

AbstractKnowledge derive_abstract_knowledge(const physics::PushSystem& system,
                                            double angle_tolerance_deg) {
  check(angle_tolerance_deg >= 0.0 && angle_tolerance_deg < 90.0,
        "derive_abstract_knowledge: angle_tolerance_deg = " + std::to_string(angle_tolerance_deg) +
            ": expected a value in [0, 90)");
  const physics::Scene& scene = system.scene();
  AbstractKnowledge k;
  k.goal_position = scene.goal.position;
  k.goal_radius = scene.goal.radius;
  k.bounds = scene.bounds;
  k.robot_state_offset = 0;
  const double tolerance = angle_tolerance_deg * std::numbers::pi / 180.0;
  for (int i = 0; i < static_cast<int>(scene.bodies.size()); ++i) {
    const physics::BodySpec& spec = scene.bodies[static_cast<std::size_t>(i)];
    BodyKnowledge b;
    b.body = i;
    b.name = spec.name;
    b.category = spec.category;
    b.state_offset = system.state_offset(i);
    b.initial_position = {spec.x, spec.y};
    b.initial_yaw = spec.yaw_deg * std::numbers::pi / 180.0;
    if (spec.category == physics::Category::kConstrained) {
      b.axis_frame = spec.axis_frame;
      b.axis_world = spec.allowed_axis_world();
      b.axis_body = rotate(b.axis_world, -b.initial_yaw);
      b.regions = faces_along(spec, b.axis_body, tolerance);
    }
    // The goal is occupied by a body whose footprint reaches into the goal disc.
    if (k.goal_occupied_by < 0 &&
        physics::footprint_distance(spec, k.goal_position) < k.goal_radius)
      k.goal_occupied_by = i;
    k.bodies.push_back(std::move(b));
  }
  return k;
}

std::string AbstractKnowledge::describe() const {
  std::string out;
  char line[256];
  for (const BodyKnowledge& b : bodies) {
    if (b.category == physics::Category::kFixed) continue;
    if (b.category == physics::Category::kConstrained) {
      std::snprintf(line, sizeof line,
                    "%s: constrained, pushable along (%.2f, %.2f) in the world, from %zu faces\n",
                    b.name.c_str(), b.axis_world.x(), b.axis_world.y(), b.regions.size());
    } else {
      std::snprintf(line, sizeof line, "%s: free, pushable from anywhere\n", b.name.c_str());
    }
    out += line;
  }
  int fixed = 0;
  for (const BodyKnowledge& b : bodies) fixed += b.category == physics::Category::kFixed;
  std::snprintf(
      line, sizeof line, "%d fixed bodies; goal (%.1f, %.1f) r %.1f is %s%s\n", fixed,
      goal_position.x(), goal_position.y(), goal_radius,
      goal_occupied_by < 0 ? "free" : "occupied by ",
      goal_occupied_by < 0 ? "" : bodies[static_cast<std::size_t>(goal_occupied_by)].name.c_str());
  out += line;
  return out;
}

}  // namespace physplan::knowledge
