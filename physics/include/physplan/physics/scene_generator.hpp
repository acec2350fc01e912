// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Clutter scenes: a walled room with N cubes (free, constrained to an axis, or fixed, in the
/// shares asked for), a few fixed inner walls, a start and a goal, written as an ordinary scene
/// file. `physplan-scene generate` is its command line; each field below is the flag of the same
/// name (--cube-size for cube_size), and the file's first comment is the full command that makes
/// it again, byte for byte.
///
/// How a scene is made, from one seeded generator (std::mt19937_64, whose sequence the C++
/// standard fixes; every draw maps its bits to numbers here, not through the library's
/// implementation-defined distributions):
///   1. the four room walls, as in the paper's scenes;
///   2. the inner walls, then the cubes, each drawn at random (size, mass, yaw, position) and
///      redrawn until it keeps `gap` units from everything placed, from the room's walls, from
///      the robot standing at the start or at the goal, and (with a lane) from the lane;
///   3. the categories, shuffled over the cubes in the exact counts the shares give;
///   4. the text, loaded back by the scene loader (every check it makes, overlaps included) and
///      proven by the free-path flood fill, whose answer the file states.
/// Numbers are rounded before the checks (positions to 0.01, sizes to 0.1, masses to 0.01, yaws
/// to whole degrees), so the file holds exactly what was checked.
#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace physplan::physics {

/// What a clutter scene is made of; every field is the flag of the same name (defaults shown).
struct ClutterSettings {
  std::string name = "clutter";          ///< the scene's description starts with it
  std::array<double, 2> room{300, 300};  ///< inner size of the walled room (x, y), units: 50..10000
  int cubes = 20;                        ///< 0..kMaxBodies
  std::array<double, 2> cube_size{8, 14};     ///< edge length range, units (a cube: all three)
  std::array<double, 2> cube_mass{0.2, 1.0};  ///< kg, within kAcceptedMass and kMaxMassRatio
  double fixed_share = 0.1;                   ///< of the cubes, rounded to a whole count; 0..1
  double constrained_share = 0.2;  ///< of the cubes (each with a random world axis); 0..1, and
                                   ///< fixed_share + constrained_share <= 1; the rest are free
  int walls = 2;             ///< fixed inner walls, 6 thick, 20 high, 20..40% of the room long
  double robot_radius = 10;  ///< the robot sphere, 1 kg
  std::array<double, 2> start{-120, 120};  ///< the robot's start, inside the room
  std::array<double, 2> goal{120, -120};   ///< the goal disc's centre (radius robot_radius)
  double gap = 1.0;                        ///< units kept free around every placed body; > 0
  /// The width of a lane kept clear: no inner wall or cube comes within lane / 2 of the segment
  /// from the start to the goal (a band with round ends, kept `gap` from like a placed body),
  /// so that the robot can drive straight to the goal with nothing moved, however many cubes
  /// stand around it. 0 (the default) is no lane; otherwise 2 x robot_radius up to the room's
  /// shorter side. Only a lane is written into the command line (--lane W), so scenes without
  /// one read exactly as before the flag existed.
  double lane = 0;
  /// The scene generator's seed: the same settings give the same file, byte for byte.
  std::uint64_t seed = 1;

  /// Throws std::invalid_argument naming the flag (--cube-size) and the accepted range.
  void validate() const;
};

/// The command line that makes exactly this scene: "physplan-scene generate --name ... --seed 1".
std::string clutter_command(const ClutterSettings& settings);

/// The scene file's text. Throws std::invalid_argument for bad settings, or when a body cannot
/// be placed (the room is too full for what was asked).
std::string generate_clutter(const ClutterSettings& settings);

}  // namespace physplan::physics
