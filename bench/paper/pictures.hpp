// SPDX-License-Identifier: BSD-3-Clause
// Pictures of one benchmark run, seen from above, in the paper's colours (fixed bodies grey, free
// cubes blue, constrained bodies purple, the robot green, the goal yellow):
//   draw_solution    the paper's Fig. 3: the scene, the planner's tree and the solution path;
//   write_animation  the paper's Fig. 2: the solution executed, the bodies being pushed, as an
//                    animated SVG (SMIL) that loops at real-time speed.
// Both re-simulate the controls with a PushSystem built from the scene, so what is drawn is what
// the physics does at every propagation step, not straight lines between the tree's nodes.
// Every figure of the report gives a planner the same colour (planner_colour).
#pragma once

#include <string>
#include <vector>

#include "physplan/control_path.hpp"
#include "physplan/physics/scene.hpp"
#include "physplan/svg.hpp"
#include "physplan/tree.hpp"
#include "physplan/types.hpp"

namespace physplan::bench {

// --- Colours and names ----------------------------------------------------------------------

namespace colour {
inline constexpr const char* kFixed = "#9a9a9a";  // walls, prisms: grey
inline constexpr const char* kFixedEdge = "#5a5a5a";
inline constexpr const char* kFree = "#4c7fd1";  // free cubes: blue
inline constexpr const char* kFreeEdge = "#1f4f99";
inline constexpr const char* kConstrained = "#8e5bb5";  // constrained cubes: purple
inline constexpr const char* kConstrainedEdge = "#5a2d82";
inline constexpr const char* kRobot = "#2ca02c";  // the robot: green
inline constexpr const char* kRobotEdge = "#1a661a";
inline constexpr const char* kGoal = "#f2d22e";  // the goal disc: yellow
inline constexpr const char* kGoalEdge = "#b39a00";
}  // namespace colour

// The paper's five planners have fixed colours (rrt blue, est brown, kpiece red, syclop-rrt
// orange, syclop-est violet); any other name gets one from a palette, chosen by a hash of the
// name, so it is the same in every figure and every report.
std::string planner_colour(const std::string& planner);
// How the paper writes a planner's name: "rrt" -> "RRT", "syclop-rrt" -> "SyCLoP-RRT"; other
// names are returned unchanged.
std::string planner_label(const std::string& planner);
// Text made safe inside SVG/XML: & < > " escaped.
std::string xml_escape(const std::string& text);
// A <text> at world (x, y) (escaped here), `size_px` high, with further SVG attributes, e.g.
// R"(text-anchor="end" fill="#666")". (Svg::text fixes the font size, so figures use this.)
void svg_text(Svg& svg, Real x, Real y, const std::string& text, int size_px,
              const std::string& attributes = "");

// --- Re-simulation --------------------------------------------------------------------------

// A solution replayed from a start state, every propagation step recorded (the full state: 13
// numbers per movable body, the robot first; see physics/world.hpp).
struct Replay {
  Real dt = 0.0;  // one propagation step [s]
  int state_dimension = 0;
  std::vector<Real> states;      // (steps() + 1) * state_dimension, the start first
  std::vector<int> segment_end;  // the step index at which each replayed segment ends
  int steps_requested = 0;       // the sum of the segments' steps
  bool complete = true;          // every step was valid (physics' own checks; no rules)

  int steps() const {
    return state_dimension == 0 ? 0 : static_cast<int>(states.size()) / state_dimension - 1;
  }
  StateView state(int k) const {
    return {states.data() + static_cast<std::size_t>(k) * state_dimension,
            static_cast<std::size_t>(state_dimension)};
  }
};

// Replays `controls` (fx, fy per segment) for `steps` propagation steps each, chained, from
// `start` (empty: the scene's start). Stops at the first invalid step (then complete = false).
// Throws std::invalid_argument if controls.size() != 2 * steps.size() or the start has the wrong
// dimension.
Replay replay(const physics::Scene& scene, const std::vector<Real>& controls,
              const std::vector<int>& steps, const std::vector<Real>& start = {});

// --- The pictures ---------------------------------------------------------------------------

struct PictureStyle {
  std::string title;   // drawn above the scene; empty: none
  std::string colour;  // the tree's and path's colour; empty: a neutral blue-grey
};

// The paper's Fig. 3: the scene from above (bodies at their start), the planner's tree (each
// node's robot (x, y), a thin edge to its parent; null or empty: no tree), the solution path
// re-simulated (thick, segment ends dotted), the bodies the solution moved at their final pose
// (dashed), the start and the goal. Trees of more than 60 000 nodes are thinned evenly (said in
// the caption). Throws std::invalid_argument if the tree's or path's state dimension is not the
// scene's, std::runtime_error naming the file if it cannot be written.
void draw_solution(const physics::Scene& scene, const physplan::Tree* tree,
                   const physplan::ControlPath& path, const std::string& file,
                   const PictureStyle& style = {});

struct AnimationInfo {
  int steps = 0;         // propagation steps shown
  Real duration = 0.0;   // seconds of motion (the animation then holds the last frame 1 s)
  bool complete = true;  // the replay ran every step (false: it stopped at an invalid one)
};

// The paper's Fig. 2 as an animated SVG: fixed bodies static, the robot and every movable body
// moving along the re-simulated trajectory (cubes turning with their yaw), the robot's trace
// faint, a time bar along the bottom; real-time speed, looping. At most about 1500 keyframes
// (longer trajectories are sampled evenly; the motion stays real-time). Throws like
// draw_solution.
AnimationInfo write_animation(const physics::Scene& scene, const std::vector<Real>& controls,
                              const std::vector<int>& steps, const std::string& file,
                              const PictureStyle& style = {});

}  // namespace physplan::bench
