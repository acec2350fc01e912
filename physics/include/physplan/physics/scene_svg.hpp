// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Drawing a scene from above with lib's Svg writer: bodies coloured by category, the robot at its
/// start, the goal disc. Programs add their own layers (trajectories, trees) on the same canvas.
/// Every picture of a scene uses these colours (the tutorials, physplan-scene, the benchmark's
/// tree pictures and animations).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "physplan/physics/free_path.hpp"
#include "physplan/physics/scene.hpp"
#include "physplan/svg.hpp"

namespace physplan::physics {

// The palette: fill and edge of each kind of thing in a scene.
namespace scene_colour {
inline constexpr const char* kFixed = "#888";               ///< walls, prisms: grey
inline constexpr const char* kFixedEdge = "#444";           ///< its edge
inline constexpr const char* kFree = "#6a9fd8";             ///< free cubes: blue
inline constexpr const char* kFreeEdge = "#1d4f8a";         ///< its edge
inline constexpr const char* kConstrained = "#f0a040";      ///< constrained cubes: orange
inline constexpr const char* kConstrainedEdge = "#a05a00";  ///< its edge
inline constexpr const char* kGoal = "#8fd18f";             ///< the goal disc: green
inline constexpr const char* kGoalEdge = "#2a7a2a";         ///< its edge
inline constexpr const char* kRobot = "#e05050";            ///< the robot: red
inline constexpr const char* kRobotEdge = "#801010";        ///< its edge
}  // namespace scene_colour

/// A canvas over the scene's state bounds (x, y), a margin of 10 units around them, and
/// `above` / `below` more units for a title or a caption.
Svg scene_canvas(const Scene& scene, int width_px = 600, Real above = 0.0, Real below = 0.0);

/// What draw_scene draws besides the floor, the fixed bodies and the goal.
struct SceneLayers {
  bool movable_bodies = true;               ///< false: an animation moves them itself
  bool robot = true;                        ///< the robot at its start
  const FreePathResult* reached = nullptr;  ///< the free-path fill's reached points, faint
};
/// Fixed bodies grey, free cubes blue, constrained orange (with their allowed axis), the goal
/// green, the robot's start red.
void draw_scene(Svg& svg, const Scene& scene, const FreePathResult* reached = nullptr);
/// The same, with the layers chosen.
void draw_scene(Svg& svg, const Scene& scene, const SceneLayers& layers);

/// A body's style attributes in the scene's colours, `extra` appended (e.g. a dashed outline).
std::string body_style(Category category, const std::string& extra = "");
/// The robot's style attributes in the scene's colours.
std::string robot_style();
/// One body's outline at a given pose (x, y, yaw in radians), in the scene's colours (or `style`).
void draw_body(Svg& svg, const BodySpec& body, double x, double y, double yaw_rad);
/// The same in the given style attributes instead.
void draw_body(Svg& svg, const BodySpec& body, double x, double y, double yaw_rad,
               const std::string& style);
/// A body's outline as SVG markup in canvas pixels, centred on (0, 0) and unrotated, for a
/// `<g transform="...">` that places it (animations).
std::string body_markup_at_origin(const Svg& svg, const BodySpec& body, const std::string& style);

}  // namespace physplan::physics
