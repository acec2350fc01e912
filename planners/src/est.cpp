// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/planners/est.hpp"

#include "physplan/settings.hpp"

namespace physplan {

void EstSettings::validate() const {
  check_range("EstSettings.goal_bias", goal_bias, 0.0, 1.0);
  check_at_least("EstSettings.goal_control_samples", goal_control_samples, 1);
  check_range("EstSettings.cells_per_axis", cells_per_axis, 1, 100000);
}

Est::Est(const Problem& problem, const EstSettings& settings)
    : Planner(problem, validated(settings).seed),
      settings_(settings),
      tree_(problem.state_space->dimension(), problem.control_space->dimension()),
      density_(grid_cell_sizes(problem.coverage_projection(), settings.cells_per_axis, "Est")),
      projected_(static_cast<std::size_t>(density_.grid().dimension())),
      trials_(problem) {}

void Est::setup() { add_milestone(kNoIndex, problem_.start, trials_.u, 0); }

StepOutcome Est::iterate() {
  // Step 1: select a milestone m: with probability goal_bias the goal candidate nearest the goal,
  // else with probability inversely proportional to the number of milestones around it.
  const bool goal_biased = !goal_candidates_.empty() && rng_.uniform01() < settings_.goal_bias;
  Index m = kNoIndex;
  if (goal_biased) {
    m = goal_candidates_.nearest();
    ++est_counters_.goal_selections;
  } else {
    m = density_.select(rng_);
    ++est_counters_.density_selections;
  }

  // Step 2: a random control for a random duration from m (goal-biased: the best of a few, the
  // end nearest the goal).
  const int steps = best_of_controls(
      tree_.state(m), goal_biased ? settings_.goal_control_samples : 1,
      [&](StateView x) { return problem_.goal->distance(x); }, trials_);

  // Step 3: keep the valid prefix as a milestone, if it lasts at least min_control_steps. A goal
  // candidate none of whose controls lasted is a dead end for the goal bias and is dropped; one
  // that moved goes back among the candidates a little farther away, so the others get a turn.
  const bool lasted = steps >= problem_.min_control_steps;
  if (goal_biased && lasted) {
    goal_candidates_.take_in_turn();
  } else if (goal_biased) {
    goal_candidates_.drop_nearest();
    ++est_counters_.goal_dead_ends;
  }
  if (!lasted) {
    ++est_counters_.short_expansions;
    return StepOutcome::kContinue;
  }
  add_milestone(m, trials_.x_new, trials_.u, steps);

  // Step 4: endgame. Any milestone in the goal region ends the search.
  return problem_.goal->is_satisfied(trials_.x_new) ? StepOutcome::kSolved : StepOutcome::kContinue;
}

// Adds a milestone to the tree, to the density estimate (its cell gains a member, the cells
// around it a neighbour) and, if it is among the nearest the goal, to the goal candidates.
void Est::add_milestone(Index parent, StateView x, ControlView u, int steps) {
  const Index id = parent == kNoIndex ? tree_.add_root(x) : tree_.add(parent, x, u, steps);
  counters_.tree_size = tree_.size();

  problem_.coverage_projection().project(x, projected_);
  density_.add(id, projected_);

  const Real d = problem_.goal->distance(x);
  if (best_node_ == kNoIndex || d < best_distance_) {
    best_node_ = id;
    best_distance_ = d;
  }
  goal_candidates_.consider(id, d);
}

void Est::reset() {
  tree_.clear();
  density_.clear();
  est_counters_ = EstCounters{};
  goal_candidates_.clear();
  best_node_ = kNoIndex;
  best_distance_ = 0.0;
}

ControlPath Est::best_path(Real& goal_distance) const {
  goal_distance = best_distance_;
  if (best_node_ == kNoIndex) return {};
  return tree_.path_to(best_node_, problem_.step_size());
}

}  // namespace physplan
