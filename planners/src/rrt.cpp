// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/planners/rrt.hpp"

#include <limits>
#include <string>

namespace physplan {

void RrtSettings::validate() const {
  check(goal_bias >= 0.0 && goal_bias <= 1.0,
        "RrtSettings.goal_bias = " + std::to_string(goal_bias) + ": expected a value in [0, 1]");
  check(control_samples >= 1,
        "RrtSettings.control_samples = " + std::to_string(control_samples) + ": expected >= 1");
}

namespace {
const RrtSettings& validated(const RrtSettings& s) {
  s.validate();
  return s;
}
}  // namespace

Rrt::Rrt(const Problem& problem, const RrtSettings& settings)
    : Planner(problem, validated(settings).seed),
      settings_(settings),
      tree_(problem.state_space->dimension(), problem.control_space->dimension()) {
  const auto n = static_cast<std::size_t>(problem.state_space->dimension());
  const auto m = static_cast<std::size_t>(problem.control_space->dimension());
  const auto k = static_cast<std::size_t>(problem.state_space->metric_dimension());
  x_rand_.resize(k);
  key_.resize(k);
  x_new_.resize(n);
  x_try_.resize(n);
  u_.resize(m);
  u_try_.resize(m);
}

void Rrt::setup() {
  nearest_ = make_nearest(settings_.nearest, problem_.state_space->metric_dimension());
  add_node(kNoIndex, problem_.start, u_, 0);
}

StepOutcome Rrt::iterate() {
  const StateSpace& space = *problem_.state_space;

  // Step 1: sample x_rand, from the goal region with probability goal_bias.
  if (problem_.goal->can_sample() && rng_.uniform01() < settings_.goal_bias)
    problem_.goal->sample_metric(rng_, x_rand_);
  else
    space.sample_metric(rng_, x_rand_);

  // Step 2: x_near, the tree node nearest to x_rand.
  const Index x_near = nearest_->nearest(x_rand_);

  // Step 3: a random control for a random duration from x_near (the best of k tries).
  int best_steps = 0;
  Real best_d2 = std::numeric_limits<Real>::infinity();
  for (int attempt = 0; attempt < settings_.control_samples; ++attempt) {
    problem_.control_space->sample_uniform(rng_, u_try_);
    const int steps = propagate(tree_.state(x_near), u_try_, sample_steps(), x_try_);
    if (steps < problem_.min_control_steps) continue;
    space.to_metric(x_try_, key_);
    const Real d2 = squared_distance(key_, x_rand_);
    if (d2 < best_d2) {
      best_d2 = d2;
      best_steps = steps;
      std::swap(x_new_, x_try_);
      std::swap(u_, u_try_);
    }
  }

  // Step 4: keep the valid prefix as x_new, if it lasts at least min_control_steps.
  if (best_steps == 0) return StepOutcome::kContinue;
  add_node(x_near, x_new_, u_, best_steps);

  // Step 5: stop once x_new satisfies the goal.
  return problem_.goal->is_satisfied(x_new_) ? StepOutcome::kSolved : StepOutcome::kContinue;
}

void Rrt::add_node(Index parent, StateView x, ControlView u, int steps) {
  const Index id = parent == kNoIndex ? tree_.add_root(x) : tree_.add(parent, x, u, steps);
  problem_.state_space->to_metric(x, key_);
  nearest_->add(key_, id);
  counters_.tree_size = tree_.size();
  const Real d = problem_.goal->distance(x);
  if (best_node_ == kNoIndex || d < best_distance_) {
    best_node_ = id;
    best_distance_ = d;
  }
}

void Rrt::reset() {
  tree_.clear();
  if (nearest_) nearest_->clear();
  best_node_ = kNoIndex;
  best_distance_ = 0.0;
}

ControlPath Rrt::best_path(Real& goal_distance) const {
  goal_distance = best_distance_;
  if (best_node_ == kNoIndex) return {};
  return tree_.path_to(best_node_, problem_.step_size());
}

}  // namespace physplan
