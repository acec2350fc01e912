// SPDX-License-Identifier: BSD-3-Clause
#include "my_planner.hpp"

#include <memory>
#include <stdexcept>
#include <string>

#include <physplan/planners/registry.hpp>

namespace coursework {

using physplan::check;
using physplan::kNoIndex;

void MyPlannerSettings::validate() const {
  check(goal_bias >= 0.0 && goal_bias <= 1.0,
        "MyPlannerSettings.goal_bias = " + std::to_string(goal_bias) +
            ": expected a value in [0, 1]");
}

namespace {
const MyPlannerSettings& validated(const MyPlannerSettings& s) {
  s.validate();
  return s;
}
}  // namespace

MyPlanner::MyPlanner(const physplan::Problem& problem, const MyPlannerSettings& settings)
    : Planner(problem, validated(settings).seed),
      settings_(settings),
      tree_(problem.state_space->dimension(), problem.control_space->dimension()),
      x_new_(static_cast<std::size_t>(problem.state_space->dimension())),
      u_(static_cast<std::size_t>(problem.control_space->dimension())) {}

void MyPlanner::setup() { add_node(kNoIndex, problem_.start, u_, 0); }

// One iteration. What you have: rng_ (the planner's generator: use nothing else, so that the
// same seed gives the same result), problem_ (spaces, goal, control durations), propagate(from,
// u, steps, to) (returns the valid steps; always go through it, it keeps the counters true),
// sample_steps(), and the tree. Return kSolved as soon as a new node satisfies the goal.
physplan::StepOutcome MyPlanner::iterate() {
  // TODO(03): your planner's iteration, step by step as in its paper, e.g. for SST:
  //   1. sample x_rand; 2. select the best-cost node near it; 3. propagate a random control;
  //   4. keep x_new if it is the best node of its witness region, prune dominated leaves;
  //   5. stop if x_new satisfies the goal. Add each kept node with add_node().
  throw std::logic_error("TODO(03): MyPlanner::iterate() in my_planner.cpp is not written yet");
}

void MyPlanner::add_node(Index parent, physplan::StateView x, physplan::ControlView u, int steps) {
  const Index id = parent == kNoIndex ? tree_.add_root(x) : tree_.add(parent, x, u, steps);
  counters_.tree_size = tree_.size();
  const Real d = problem_.goal->distance(x);
  if (best_node_ == kNoIndex || d < best_distance_) {
    best_node_ = id;
    best_distance_ = d;
  }
}

void MyPlanner::reset() {
  tree_.clear();  // TODO(03): and whatever else your planner keeps
  best_node_ = kNoIndex;
  best_distance_ = 0.0;
}

physplan::ControlPath MyPlanner::best_path(Real& goal_distance) const {
  goal_distance = best_distance_;
  if (best_node_ == kNoIndex) return {};
  return tree_.path_to(best_node_, problem_.step_size());
}

namespace {
std::unique_ptr<physplan::Planner> make_my_planner(const physplan::Problem& problem,
                                                   physplan::Parameters& p) {
  MyPlannerSettings s;
  s.goal_bias = p.get_real("goal_bias", s.goal_bias);
  s.seed = p.get_seed("seed", s.seed);
  // TODO(03): read your own settings here (p.get_real, p.get_int, p.get_string).
  p.reject_unknown();
  return std::make_unique<MyPlanner>(problem, s);
}
}  // namespace

void register_my_planner() {
  const std::string name(kPlannerName);
  if (!physplan::has_planner(name))
    physplan::register_planner({name, "assignment 03: my planner", make_my_planner});
}

}  // namespace coursework
