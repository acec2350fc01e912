// SPDX-License-Identifier: BSD-3-Clause
// Scene geometry seen from above: every body stands on the floor (z = 0) and turns about z only,
// so a box, prism or polygon is its footprint extruded to its height, and a sphere rests at
// z = r. The loader's checks, the free-path proof, the scene generator and the drawings all use
// these few functions.
#include <algorithm>
#include <cmath>
#include <limits>

#include "physplan/angles.hpp"
#include "physplan/physics/scene.hpp"

namespace physplan::physics {

namespace {

// Separating axes (Ericson, "Real-Time Collision Detection", 2005, section 5.2.1): two convex
// polygons overlap if and only if their projections overlap on the normal of every edge of
// both. On each axis, the shorter way to push one projection off the other is how deep they
// overlap there; the smallest over all axes is their penetration depth. When some axis
// separates them this is negative: minus the widest gap on any axis, a lower bound of their
// distance. Symmetric in a and b.
double polygon_overlap(const std::vector<Eigen::Vector2d>& a,
                       const std::vector<Eigen::Vector2d>& b) {
  double depth = std::numeric_limits<double>::infinity();
  for (const auto* poly : {&a, &b}) {
    for (std::size_t i = 0; i < poly->size(); ++i) {
      const Eigen::Vector2d edge = (*poly)[(i + 1) % poly->size()] - (*poly)[i];
      const Eigen::Vector2d axis = Eigen::Vector2d(-edge.y(), edge.x()).normalized();
      double a_lo = std::numeric_limits<double>::infinity(), a_hi = -a_lo;
      double b_lo = a_lo, b_hi = -a_lo;
      for (const auto& p : a) {
        a_lo = std::min(a_lo, p.dot(axis));
        a_hi = std::max(a_hi, p.dot(axis));
      }
      for (const auto& p : b) {
        b_lo = std::min(b_lo, p.dot(axis));
        b_hi = std::max(b_hi, p.dot(axis));
      }
      depth = std::min(depth, std::min(a_hi - b_lo, b_hi - a_lo));
    }
  }
  return depth;
}

// A sphere of radius r resting on the floor with its centre above `p`, and an upright prism.
double sphere_prism_depth(const BodySpec& prism, double r, const Eigen::Vector2d& p) {
  const double d = footprint_distance(prism, p);  // negative: the centre is above the footprint
  const double above_top = std::max(0.0, r - prism.height);
  if (d < 0.0 && above_top == 0.0) return r - d;  // the centre is inside the prism
  return r - std::hypot(std::max(d, 0.0), above_top);
}

}  // namespace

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
  return outline_distance(world_footprint(body), p);
}

double outline_distance(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p) {
  // Outside: the distance to the nearest edge. Inside: minus the distance to the nearest edge
  // line (all edge lines then have p on their inner side).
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

BodySpec robot_body(const RobotSpec& robot) {
  BodySpec body;
  body.name = "robot";
  body.shape = Shape::kSphere;
  body.radius = robot.radius;
  body.height = 2.0 * robot.radius;
  body.size = Eigen::Vector3d::Constant(2.0 * robot.radius);
  body.x = robot.start.x();
  body.y = robot.start.y();
  body.mass = robot.mass;
  body.category = Category::kFree;
  body.material = robot.material;
  return body;
}

double penetration_depth(const BodySpec& a, const BodySpec& b) {
  const bool a_sphere = a.shape == Shape::kSphere, b_sphere = b.shape == Shape::kSphere;
  if (a_sphere && b_sphere) {  // centres at heights ra and rb
    const double dx = a.x - b.x, dy = a.y - b.y, dz = a.radius - b.radius;
    return a.radius + b.radius - std::sqrt(dx * dx + dy * dy + dz * dz);
  }
  if (a_sphere) return sphere_prism_depth(b, a.radius, {a.x, a.y});
  if (b_sphere) return sphere_prism_depth(a, b.radius, {b.x, b.y});
  // Two upright prisms standing on the floor share the heights [0, min(ha, hb)]: they overlap
  // exactly where their footprints do.
  return polygon_overlap(world_footprint(a), world_footprint(b));
}

std::array<double, 4> footprint_box(const BodySpec& body) {
  if (body.shape == Shape::kSphere)
    return {body.x - body.radius, body.y - body.radius, body.x + body.radius, body.y + body.radius};
  std::array<double, 4> box{
      std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
      -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (const Eigen::Vector2d& p : world_footprint(body)) {
    box[0] = std::min(box[0], p.x());
    box[1] = std::min(box[1], p.y());
    box[2] = std::max(box[2], p.x());
    box[3] = std::max(box[3], p.y());
  }
  return box;
}

}  // namespace physplan::physics
