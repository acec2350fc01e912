// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Angles in radians: from degrees, wrapped into [-pi, pi], and the yaw of a unit quaternion.
#pragma once

#include <cmath>
#include <numbers>

namespace physplan {

/// Degrees times this are radians.
inline constexpr double kDegToRad = std::numbers::pi / 180.0;

/// The same angle in [-pi, pi] (for comparing two yaws, or measuring how far a body turned).
inline double wrap_angle(double a) {
  while (a > std::numbers::pi) a -= 2 * std::numbers::pi;
  while (a < -std::numbers::pi) a += 2 * std::numbers::pi;
  return a;
}

/// The yaw (rotation about z) of a unit quaternion (w, x, y, z), in radians.
inline double yaw_of(double w, double x, double y, double z) {
  return std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
}

}  // namespace physplan
