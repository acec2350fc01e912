// SPDX-License-Identifier: BSD-3-Clause
// A perturbed world: see perturbation.hpp (the model, the order of the draws).
#include "physplan/physics/perturbation.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "physplan/rng.hpp"

namespace physplan::physics {

namespace {

// printf into a std::string (physics has no formatting library).
template <typename... Args>
std::string text(const char* format, Args... args) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer, format, args...);
  return buffer;
}

void check_range(const char* field, double value, double low, double high, const char* what) {
  if (!(value >= low && value <= high))  // also refuses NaN
    throw std::invalid_argument(
        text("Perturbation.%s = %f: expected %s in [%g, %g]", field, value, what, low, high));
}

// A factor uniform in [1 - a, 1 + a]; the draw is taken whatever a is (see the header).
double factor(Rng& rng, double a) {
  const double u = rng.uniform(-1.0, 1.0);
  return a > 0.0 ? 1.0 + a * u : 1.0;
}

// A point uniform in the disc of radius r (the square root makes the area uniform).
Eigen::Vector2d disc_point(Rng& rng, double r) {
  const double radius = r * std::sqrt(rng.uniform01());
  const double angle = 2.0 * std::numbers::pi * rng.uniform01();
  return {radius * std::cos(angle), radius * std::sin(angle)};
}

bool inside(const std::array<double, 2>& range, double v) { return v >= range[0] && v <= range[1]; }

// Whether `body` at its pose fits: its centre inside the bounds, into no other body of the
// scene (index `self` is itself; -1 for the robot) and not under the robot.
bool fits(const Scene& scene, const BodySpec& body, int self) {
  if (!inside(scene.bounds.x, body.x) || !inside(scene.bounds.y, body.y)) return false;
  const BodySpec robot = robot_body(scene.robot);
  if (self >= 0 && penetration_depth(body, robot) > kTouchTolerance) return false;
  for (int j = 0; j < static_cast<int>(scene.bodies.size()); ++j) {
    if (j == self) continue;
    const BodySpec& other = scene.bodies[static_cast<std::size_t>(j)];
    const auto a = footprint_box(body), b = footprint_box(other);  // cheap test first
    if (a[2] < b[0] || b[2] < a[0] || a[3] < b[1] || b[3] < a[1]) continue;
    if (penetration_depth(body, other) > kTouchTolerance) return false;
  }
  return true;
}

}  // namespace

void Perturbation::validate() const {
  check_range("mass", mass, 0.0, 0.9, "a fraction");
  check_range("friction", friction, 0.0, 1.0, "a fraction");
  check_range("pose_m", pose_m, 0.0, 1.0, "metres");
  check_range("angle_deg", angle_deg, 0.0, 180.0, "degrees");
  check_range("force", force, 0.0, 1.0, "a fraction");
}

bool Perturbation::none() const {
  return mass == 0.0 && friction == 0.0 && pose_m == 0.0 && angle_deg == 0.0 && force == 0.0;
}

std::string Perturbation::describe() const {
  const auto scaled = [](const char* what, double a) {
    return a > 0.0 ? text("%s x U[%g, %g]", what, 1.0 - a, 1.0 + a) : text("%s as is", what);
  };
  const std::string start = pose_m > 0.0 || angle_deg > 0.0
                                ? text("start within %g mm and %g deg", 1000.0 * pose_m, angle_deg)
                                : std::string("start as is");
  return scaled("mass", mass) + ", " + scaled("friction", friction) + ", " + start + ", " +
         (force > 0.0 ? scaled("force", force) : std::string("no force error"));
}

double metres_per_length_unit(const std::string& unit) {
  if (unit == "mm") return 1e-3;
  if (unit == "cm") return 1e-2;
  if (unit == "m") return 1.0;
  return 0.0;
}

PerturbedScene perturb(const Scene& nominal, const Perturbation& model, std::uint64_t seed) {
  model.validate();
  double pose = 0.0;  // the disc's radius in the scene's length units
  if (model.pose_m > 0.0) {
    const double metres = metres_per_length_unit(nominal.length_unit);
    if (metres == 0.0)
      throw std::invalid_argument(nominal.source + ": length_unit '" + nominal.length_unit +
                                  "': expected mm, cm or m to jitter start poses by " +
                                  text("%g m", model.pose_m) + " (or a pose jitter of 0)");
    pose = model.pose_m / metres;
  }
  PerturbedScene out{nominal, 1.0, 0};
  Scene& scene = out.scene;
  Rng rng(seed);

  // The robot's start: position only (a sphere's yaw changes nothing).
  bool placed = false;
  for (int draw = 0; draw < kPoseDraws && !placed; ++draw) {
    const Eigen::Vector2d offset = disc_point(rng, pose);
    if (pose == 0.0) break;
    const Eigen::Vector2d start = nominal.robot.start + offset;
    scene.robot.start = start;
    placed = inside(scene.bounds.x, start.x()) && inside(scene.bounds.y, start.y());
    for (const BodySpec& b : scene.bodies)
      placed = placed && !robot_overlaps(b, scene.robot.radius, start);
  }
  if (pose > 0.0 && !placed) {
    scene.robot.start = nominal.robot.start;
    ++out.poses_kept;
  }

  // Each movable body: its mass, then its start pose.
  for (int i = 0; i < static_cast<int>(scene.bodies.size()); ++i) {
    BodySpec& body = scene.bodies[static_cast<std::size_t>(i)];
    if (!body.movable()) continue;
    body.mass *= factor(rng, model.mass);
    const BodySpec before = body;
    placed = false;
    for (int draw = 0; draw < kPoseDraws && !placed; ++draw) {
      const Eigen::Vector2d offset = disc_point(rng, pose);
      const double yaw = rng.uniform(-1.0, 1.0) * model.angle_deg;
      if (pose == 0.0 && model.angle_deg == 0.0) break;
      if (pose > 0.0) {
        body.x = before.x + offset.x();
        body.y = before.y + offset.y();
      }
      if (model.angle_deg > 0.0) body.yaw_deg = before.yaw_deg + yaw;
      placed = fits(scene, body, i);
    }
    if ((pose > 0.0 || model.angle_deg > 0.0) && !placed) {
      body = before;
      ++out.poses_kept;
    }
  }

  // The friction table: the default, then every pair.
  const double default_factor = factor(rng, model.friction);
  scene.world.default_mu *= default_factor;
  for (FrictionPair& pair : scene.world.friction) pair.mu *= factor(rng, model.friction);

  // The actuator.
  out.force_scale = factor(rng, model.force);
  return out;
}

}  // namespace physplan::physics
