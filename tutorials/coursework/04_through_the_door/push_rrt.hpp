// SPDX-License-Identifier: BSD-3-Clause
// Assignment 04: a kinodynamic RRT that takes the robot through the door of paper scene (b).
//
// S. M. LaValle and J. J. Kuffner, "Randomized kinodynamic planning", International Journal of
// Robotics Research 20(5), 2001 (tutorials 02 and 03 build it on the point mass). Everything is
// given but one function, PushRrt::iterate() in iterate.cpp, the only file you hand in. What is
// new is the world: a state holds 13 numbers per movable body, the metric is the robot's (x, y),
// and a propagation stops at the first step that physics or a rule refuses, keeping the valid
// prefix (tutorials 04 and 09).
//
// One iteration:
//   1. Sample x_rand in the metric: from the goal disc with probability goal_bias, else uniformly.
//   2. Find x_near, the tree node whose metric key is nearest x_rand.
//   3. Try control_samples random controls, each for a random duration, from x_near; keep the
//      one whose valid prefix ends nearest x_rand, among those that last min_control_steps.
//   4. Add that prefix's end as x_new, a child of x_near (nothing, if no control lasted).
//   5. Stop once x_new satisfies the goal.
#pragma once

#include <cstdint>
#include <memory>
#include <string_view>
#include <vector>

#include <physplan/nearest.hpp>
#include <physplan/planner.hpp>
#include <physplan/tree.hpp>

namespace coursework {

using physplan::Index;
using physplan::Real;

// The name the planner is registered and graded under.
inline constexpr std::string_view kPlannerName = "push-rrt";

struct PushRrtSettings {
  Real goal_bias = 0.05;    // probability of sampling the goal disc, in [0, 1]
  int control_samples = 1;  // controls tried per iteration, in [1, 100]
  std::uint64_t seed = 1;   // the planner's random generator

  void validate() const;  // throws std::invalid_argument naming the field and its range
};

class PushRrt final : public physplan::Planner {
 public:
  PushRrt(const physplan::Problem& problem, const PushRrtSettings& settings = {});
  std::string_view name() const override { return kPlannerName; }
  const physplan::Tree* exploration_tree() const override { return &tree_; }

 protected:
  void setup() override;                     // the tree holds the start
  physplan::StepOutcome iterate() override;  // TODO(04): iterate.cpp
  void reset() override;                     // forget everything grown
  physplan::ControlPath best_path(Real& goal_distance) const override;

 private:
  // Adds x (reached from `parent` by u for `steps` steps; the root if parent is kNoIndex) to the
  // tree and to the nearest-neighbour structure, and keeps best_node_ up to date.
  void add_node(Index parent, physplan::StateView x, physplan::ControlView u, int steps);

  PushRrtSettings settings_;
  physplan::Tree tree_;
  std::unique_ptr<physplan::NearestNeighbours> nearest_;  // metric keys of the tree's nodes
  Index best_node_ = physplan::kNoIndex;                  // the node nearest the goal so far
  Real best_distance_ = 0.0;
  // Scratch, sized once: metric points (x_rand_, key_), states (x_new_, x_try_), controls.
  std::vector<Real> x_rand_, key_, x_new_, x_try_, u_, u_try_;
};

// Adds kPlannerName to physplan's registry (settings goal_bias, control_samples, seed).
void register_push_rrt();

}  // namespace coursework
