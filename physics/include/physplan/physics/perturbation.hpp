// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// A slightly different world: a scene whose masses, friction and start poses are drawn around
/// the nominal ones, and a scale of the robot's force. A plan for pushing is open-loop; whether
/// it still works when the cube is 10 % heavier or the floor a little rougher is what decides if
/// it is any use outside simulation. knowledge/robustness.hpp replays a plan in such worlds.
///
/// The model, every draw uniform from one seeded generator (lib's Rng: the same seed gives the
/// same world on every machine):
///   ```text
///   mass      each movable body's mass (not the robot's) x U[1 - mass, 1 + mass]
///   friction  each coefficient of the friction table (the default and every named pair)
///             x U[1 - friction, 1 + friction]; a coefficient of 0 stays 0
///   pose      the robot's and each movable body's start (x, y) moved by a point uniform in
///             the disc of radius `pose` [m], converted to the scene's length unit (mm, cm, m)
///   angle     each movable body's start yaw + U[-angle, angle] degrees
///   force     one factor for the whole plan: every control (fx, fy) x U[1 - force, 1 + force]
///   ```
/// Every number is drawn whatever its amplitude (in the order above: the robot, then body by
/// body, the friction table, the force), so changing one amplitude leaves the others' draws as
/// they were (unless a start pose must be drawn again, below); an amplitude of 0 leaves its
/// values untouched, bit for bit, so a perturbation of all zeros is the nominal scene itself.
///
/// A jittered start never puts a body into another (deeper than kTouchTolerance) or out of the
/// state bounds, nor the robot into a body: such a draw is drawn again, up to kPoseDraws times,
/// and the body (or robot) stays at its nominal pose if none fits (a body wedged between two
/// walls cannot move, and its uncertainty is not what the test is about).
#pragma once

#include <cstdint>
#include <string>

#include "physplan/physics/scene.hpp"

namespace physplan::physics {

/// How far a perturbed world may differ from the nominal scene (the model above).
struct Perturbation {
  double mass = 0.1;       ///< relative half-width of the mass factor, in [0, 0.9]
  double friction = 0.2;   ///< relative half-width of each friction factor, in [0, 1]
  double pose_m = 0.001;   ///< radius of the start position's disc [m], in [0, 1]
  double angle_deg = 1.0;  ///< half-width of the start yaw's offset [deg], in [0, 180]
  double force = 0.0;      ///< relative half-width of the force factor, in [0, 1] (0: off)

  /// Throws std::invalid_argument naming the field and its range
  /// ("Perturbation.mass = 1.5: expected a fraction in [0, 0.9]").
  void validate() const;
  /// Whether every amplitude is 0 (each perturbed world is the nominal scene).
  bool none() const;
  /// One line: "mass x U[0.9, 1.1], friction x U[0.8, 1.2], start within 1 mm and 1 deg, no
  /// force error" ("as is" for an amplitude of 0).
  std::string describe() const;
};

/// The most draws of one jittered start pose before the body keeps its nominal one.
inline constexpr int kPoseDraws = 8;

/// A perturbed world: its scene, and the factor every control force is multiplied by.
struct PerturbedScene {
  Scene scene;               ///< the nominal scene with the draws applied
  double force_scale = 1.0;  ///< the actuator's error: apply controls x force_scale
  int poses_kept = 0;        ///< starts left nominal because no jittered draw fitted
};

/// Metres per length unit of a scene ("mm": 0.001, "cm": 0.01, "m": 1), or 0 if the unit is
/// none of these.
double metres_per_length_unit(const std::string& unit);

/// The scene perturbed by `model` with draws from `seed`. Throws std::invalid_argument for a bad
/// model, or when `pose_m` > 0 and the scene's length unit is not mm, cm or m (naming the scene).
PerturbedScene perturb(const Scene& nominal, const Perturbation& model, std::uint64_t seed);

}  // namespace physplan::physics
