// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Pictures of one benchmark run, seen from above, in the scene's colours (physics' scene_svg):
///   ```text
///   draw_solution    the paper's Fig. 3: the scene, the planner's tree and the solution path;
///   write_animation  the paper's Fig. 2: the solution executed, the bodies being pushed, as an
///                    animated SVG (SMIL) that loops at real-time speed.
///   ```
/// Both draw a solution already re-simulated (resimulation.hpp): what is drawn is what the
/// physics does at every propagation step, and nothing here simulates again. The tree and the
/// path take the planner's colour (palette.hpp).
#pragma once

#include <string>

#include "physplan/bench/resimulation.hpp"
#include "physplan/physics/scene.hpp"
#include "physplan/tree.hpp"

namespace physplan::bench {

/// Where the report keeps them, relative to its folder (names made safe for a file name).
///@{
std::string tree_picture_file(const std::string& scene, const std::string& planner);
std::string animation_file(const std::string& scene, const std::string& planner);
///@}

/// What a picture shows besides the scene.
struct PictureStyle {
  std::string title;   ///< drawn above the scene (escaped); empty: none
  std::string colour;  ///< the tree's and path's colour; empty: a neutral blue-grey
};

/// The paper's Fig. 3: the scene from above (bodies at their start), the planner's tree (each
/// node's robot (x, y), a thin edge to its parent; null or empty: no tree), the solution (null or
/// empty: none) thick with its segment ends dotted, the bodies it moved at their final pose
/// (dashed), the start and the goal. Trees of more than 60 000 nodes are thinned evenly (said in
/// the caption). Throws std::invalid_argument if the tree's or solution's state dimension is not
/// the scene's, std::runtime_error naming the file if it cannot be written.
void draw_solution(const physics::Scene& scene, const physplan::Tree* tree, const Replay* solution,
                   const std::string& file, const PictureStyle& style = {});

/// What write_animation() showed.
struct AnimationInfo {
  int steps = 0;         ///< propagation steps shown
  Real duration = 0.0;   ///< seconds of motion (the animation then holds the last frame 1 s)
  bool complete = true;  ///< the replay ran every step (false: it stopped at an invalid one)
};

/// The paper's Fig. 2 as an animated SVG: fixed bodies static, the robot and every movable body
/// moving along the solution (cubes turning with their yaw), the robot's trace faint, a time bar
/// along the bottom; real-time speed, looping. At most about 1500 keyframes (longer trajectories
/// are sampled evenly; the motion stays real-time). Throws like draw_solution.
AnimationInfo write_animation(const physics::Scene& scene, const Replay& solution,
                              const std::string& file, const PictureStyle& style = {});

}  // namespace physplan::bench
