// SPDX-License-Identifier: BSD-3-Clause
// Drawing a scene from above with lib's Svg writer: bodies coloured by category, the robot at its
// start, the goal disc. Programs add their own layers (trajectories, trees) on the same canvas.
#pragma once

#include <utility>
#include <vector>

#include "physplan/physics/free_path.hpp"
#include "physplan/physics/scene.hpp"
#include "physplan/svg.hpp"

namespace physplan::physics {

// A canvas over the scene's state bounds (x, y), a little margin around them.
Svg scene_canvas(const Scene& scene, int width_px = 600);
// Fixed bodies grey, free cubes blue, constrained orange (with their allowed axis), the goal
// green, the robot's start red. Optionally the free-path fill's reached points, faint.
void draw_scene(Svg& svg, const Scene& scene, const FreePathResult* reached = nullptr);
// One body's outline at a given pose (x, y, yaw in radians), in the scene's colours.
void draw_body(Svg& svg, const BodySpec& body, double x, double y, double yaw_rad);

}  // namespace physplan::physics
