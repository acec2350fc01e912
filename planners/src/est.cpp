// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/planners/est.hpp"

#include <algorithm>
#include <limits>
#include <string>

namespace physplan {

void EstSettings::validate() const {
  check(goal_bias >= 0.0 && goal_bias <= 1.0,
        "EstSettings.goal_bias = " + std::to_string(goal_bias) + ": expected a value in [0, 1]");
  check(goal_control_samples >= 1, "EstSettings.goal_control_samples = " +
                                       std::to_string(goal_control_samples) + ": expected >= 1");
  check(cells_per_axis >= 1 && cells_per_axis <= 100000,
        "EstSettings.cells_per_axis = " + std::to_string(cells_per_axis) +
            ": expected a value in [1, 100000]");
}

namespace {

const EstSettings& validated(const EstSettings& s) {
  s.validate();
  return s;
}

// Cells of 1/cells_per_axis of the coverage projection's extent on every axis.
std::vector<Real> density_cell_sizes(const Problem& problem, int cells_per_axis) {
  const Projection& projection = problem.coverage_projection();
  std::vector<Real> sizes;
  for (int axis = 0; axis < projection.dimension(); ++axis) {
    const Real extent = projection.high(axis) - projection.low(axis);
    check(extent > 0.0, "Est: the coverage projection's axis " + std::to_string(axis) +
                            " has an empty extent [low, high]; expected high > low");
    sizes.push_back(extent / cells_per_axis);
  }
  return sizes;
}
}  // namespace

Est::Est(const Problem& problem, const EstSettings& settings)
    : Planner(problem, validated(settings).seed),
      settings_(settings),
      tree_(problem.state_space->dimension(), problem.control_space->dimension()),
      density_(density_cell_sizes(problem, settings.cells_per_axis)) {
  const auto n = static_cast<std::size_t>(problem.state_space->dimension());
  const auto m = static_cast<std::size_t>(problem.control_space->dimension());
  projected_.resize(static_cast<std::size_t>(density_.grid().dimension()));
  x_new_.resize(n);
  x_try_.resize(n);
  u_.resize(m);
  u_try_.resize(m);
  goal_candidates_.reserve(kGoalCandidates);
  goal_candidate_distances_.reserve(kGoalCandidates);
}

void Est::setup() { add_milestone(kNoIndex, problem_.start, u_, 0); }

StepOutcome Est::iterate() {
  // Step 1: select a milestone m: with probability goal_bias the goal candidate nearest the goal,
  // else with probability inversely proportional to the number of milestones around it.
  const bool goal_biased = !goal_candidates_.empty() && rng_.uniform01() < settings_.goal_bias;
  Index m = kNoIndex;
  int tries = 1;
  if (goal_biased) {
    m = goal_candidates_.front();
    tries = settings_.goal_control_samples;
    ++stats_.goal_selections;
  } else {
    m = density_.select(rng_);
    ++stats_.density_selections;
  }

  // Step 2: a random control for a random duration from m (a goal-biased one: the best of tries).
  const int steps = expand(m, tries);

  // Step 3: keep the valid prefix as a milestone, if it lasts at least min_control_steps. A goal
  // candidate none of whose controls lasted is a dead end for the goal bias and is dropped; one
  // that moved goes back among the candidates a little farther away, so the others get a turn.
  if (goal_biased) requeue_goal_candidate(steps >= problem_.min_control_steps);
  if (steps < problem_.min_control_steps) {
    ++stats_.short_expansions;
    return StepOutcome::kContinue;
  }
  add_milestone(m, x_new_, u_, steps);

  // Step 4: endgame. Any milestone in the goal region ends the search.
  return problem_.goal->is_satisfied(x_new_) ? StepOutcome::kSolved : StepOutcome::kContinue;
}

// Applies `tries` random controls from milestone m; the end nearest the goal (any, if tries is 1)
// is left in x_new_ with its control in u_. Returns its valid steps (0 if none lasted min steps).
int Est::expand(Index m, int tries) {
  int best_steps = 0;
  Real best_d = std::numeric_limits<Real>::infinity();
  for (int attempt = 0; attempt < tries; ++attempt) {
    problem_.control_space->sample_uniform(rng_, u_try_);
    const int steps = propagate(tree_.state(m), u_try_, sample_steps(), x_try_);
    if (steps < problem_.min_control_steps) continue;
    const Real d = tries == 1 ? 0.0 : problem_.goal->distance(x_try_);
    if (d < best_d) {
      best_d = d;
      best_steps = steps;
      std::swap(x_new_, x_try_);
      std::swap(u_, u_try_);
    }
  }
  return best_steps;
}

// Adds a milestone to the tree and to the density estimate: its cell gains a member, and the
// neighbourhood count of its cell and of the cells around it grows by one.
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
  consider_goal_candidate(id, d);
}

// Keeps the kGoalCandidates milestones nearest the goal (bar dropped ones), nearest first.
void Est::consider_goal_candidate(Index node, Real distance) {
  if (goal_candidates_.size() >= kGoalCandidates) {
    if (distance >= goal_candidate_distances_.back()) return;
    goal_candidates_.pop_back();
    goal_candidate_distances_.pop_back();
  }
  const auto at = std::upper_bound(goal_candidate_distances_.begin(),
                                   goal_candidate_distances_.end(), distance);
  goal_candidates_.insert(goal_candidates_.begin() + (at - goal_candidate_distances_.begin()),
                          node);
  goal_candidate_distances_.insert(at, distance);
}

void Est::requeue_goal_candidate(bool moved) {
  const Index node = goal_candidates_.front();
  const Real distance = (goal_candidate_distances_.front() + goal_candidate_distances_.back()) *
                        (kGoalCandidateInflation / 2.0);
  goal_candidates_.erase(goal_candidates_.begin());
  goal_candidate_distances_.erase(goal_candidate_distances_.begin());
  if (moved)
    consider_goal_candidate(node, distance);
  else
    ++stats_.goal_dead_ends;
}

void Est::reset() {
  tree_.clear();
  density_.clear();
  stats_ = EstStats{};
  goal_candidates_.clear();
  goal_candidate_distances_.clear();
  best_node_ = kNoIndex;
  best_distance_ = 0.0;
}

ControlPath Est::best_path(Real& goal_distance) const {
  goal_distance = best_distance_;
  if (best_node_ == kNoIndex) return {};
  return tree_.path_to(best_node_, problem_.step_size());
}

}  // namespace physplan
