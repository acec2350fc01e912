// SPDX-License-Identifier: BSD-3-Clause
// PushRrt, all but iterate() (iterate.cpp): settings, the tree, the registry entry. It is the
// library's RRT written out (planners/src/rrt.cpp); tests/planners/test_coursework_rrt.cpp keeps
// the two growing the same tree.
#include "push_rrt.hpp"

#include <memory>
#include <stdexcept>
#include <string>

#include <physplan/planners/registry.hpp>

namespace coursework {

using physplan::check;
using physplan::kNoIndex;

void PushRrtSettings::validate() const {
  check(
      goal_bias >= 0.0 && goal_bias <= 1.0,
      "PushRrtSettings.goal_bias = " + std::to_string(goal_bias) + ": expected a value in [0, 1]");
  check(control_samples >= 1 && control_samples <= 100,
        "PushRrtSettings.control_samples = " + std::to_string(control_samples) +
            ": expected a value in [1, 100]");
}

namespace {
const PushRrtSettings& validated(const PushRrtSettings& s) {
  s.validate();
  return s;
}
}  // namespace

PushRrt::PushRrt(const physplan::Problem& problem, const PushRrtSettings& settings)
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

void PushRrt::setup() {
  nearest_ = physplan::make_nearest(physplan::NearestKind::kKdTree,
                                    problem_.state_space->metric_dimension());
  add_node(kNoIndex, problem_.start, u_, 0);
}

void PushRrt::add_node(Index parent, physplan::StateView x, physplan::ControlView u, int steps) {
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

void PushRrt::reset() {
  tree_.clear();
  if (nearest_) nearest_->clear();
  best_node_ = kNoIndex;
  best_distance_ = 0.0;
}

physplan::ControlPath PushRrt::best_path(Real& goal_distance) const {
  goal_distance = best_distance_;
  if (best_node_ == kNoIndex) return {};
  return tree_.path_to(best_node_, problem_.step_size());
}

namespace {
std::unique_ptr<physplan::Planner> make_push_rrt(const physplan::Problem& problem,
                                                 physplan::Parameters& p) {
  PushRrtSettings s;
  s.goal_bias = p.get_real("goal_bias", s.goal_bias);
  const std::int64_t samples = p.get_int("control_samples", s.control_samples);
  // Out of int's range is out of [1, 100] too: clamp, so that validate() names the field.
  s.control_samples = static_cast<int>(samples < 0 ? 0 : samples > 1000 ? 1000 : samples);
  s.seed = p.get_seed("seed", s.seed);
  p.reject_unknown();
  return std::make_unique<PushRrt>(problem, s);
}
}  // namespace

void register_push_rrt() {
  const std::string name(kPlannerName);
  if (!physplan::has_planner(name))
    physplan::register_planner({name, "assignment 04: an RRT for the push world", make_push_rrt});
}

}  // namespace coursework
