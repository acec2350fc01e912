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
      grid_(density_cell_sizes(problem, settings.cells_per_axis)) {
  const auto n = static_cast<std::size_t>(problem.state_space->dimension());
  const auto m = static_cast<std::size_t>(problem.control_space->dimension());
  projected_.resize(static_cast<std::size_t>(grid_.dimension()));
  x_new_.resize(n);
  x_try_.resize(n);
  u_.resize(m);
  u_try_.resize(m);
  around_.reserve(2 * kMaxGridDimension);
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
    m = select_by_density();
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

// A cell drawn with weight W(c) = count(c) / neighbourhood(c), then a milestone uniformly in it:
// milestone m is drawn with probability proportional to 1 / neighbourhood(cell of m).
Index Est::select_by_density() {
  const Index cell = weights_.find(rng_.uniform01() * weights_.total());
  ++cell_selections_[cell];
  const std::vector<Index>& in_cell = members_[cell];
  const auto pick = rng_.uniform_int(0, static_cast<std::int64_t>(in_cell.size()) - 1);
  return in_cell[static_cast<std::size_t>(pick)];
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
  const CellCoord coord = grid_.locate(projected_);
  Index cell = grid_.find(coord);
  around_.clear();
  if (cell == kNoIndex) {
    cell = grid_.add(coord);
    members_.emplace_back();
    weight_.push_back(0.0);
    cell_selections_.push_back(0);
    weights_.append(0.0);
    grid_.neighbours(cell, around_);
    Index already_around = 0;  // milestones in the new cell's neighbours
    for (Index n : around_) already_around += static_cast<Index>(members_[n].size());
    neighbourhood_.push_back(already_around);
  } else {
    grid_.neighbours(cell, around_);
  }
  members_[cell].push_back(id);
  cell_of_.push_back(cell);
  ++neighbourhood_[cell];
  reweigh(cell);
  for (Index n : around_) {
    ++neighbourhood_[n];
    reweigh(n);
  }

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

void Est::reweigh(Index cell) {
  const Real w = static_cast<Real>(members_[cell].size()) / static_cast<Real>(neighbourhood_[cell]);
  weights_.add(cell, w - weight_[cell]);
  weight_[cell] = w;
}

void Est::reset() {
  tree_.clear();
  grid_.clear();
  cell_of_.clear();
  members_.clear();
  neighbourhood_.clear();
  weight_.clear();
  cell_selections_.clear();
  weights_.clear();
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

// ---------------------------------------------------------------------------------------------
// The Fenwick (binary indexed) tree over cell weights. Positions are 1-based inside: position p
// holds the sum of the values at positions (p - lowbit(p), p].

namespace {
constexpr std::size_t lowbit(std::size_t p) { return p & (~p + 1); }
}  // namespace

void Est::FenwickTree::append(Real value) {
  values_.push_back(value);
  const std::size_t p = values_.size();
  // The new position covers (p - lowbit(p), p]: itself plus the earlier positions it spans,
  // which are the disjoint ranges p - 1, p - 1 - lowbit(p - 1), ... down to p - lowbit(p).
  Real sum = value;
  for (std::size_t q = p - 1; q > p - lowbit(p); q -= lowbit(q)) sum += tree_[q - 1];
  tree_.push_back(sum);
  total_ += value;
}

void Est::FenwickTree::add(Index i, Real delta) {
  values_[static_cast<std::size_t>(i)] += delta;
  for (std::size_t p = static_cast<std::size_t>(i) + 1; p <= tree_.size(); p += lowbit(p))
    tree_[p - 1] += delta;
  total_ += delta;
}

Index Est::FenwickTree::find(Real target) const {
  const std::size_t n = tree_.size();
  std::size_t step = 1;
  while (step * 2 <= n) step *= 2;
  std::size_t p = 0;  // the largest position whose prefix sum is <= target
  for (; step > 0; step /= 2) {
    if (p + step <= n && tree_[p + step - 1] <= target) {
      p += step;
      target -= tree_[p - 1];
    }
  }
  // p values lie wholly below target, so the answer is position p + 1 (0-based index p); rounding
  // can push p to n when target is the total itself.
  return static_cast<Index>(p < n ? p : n - 1);
}

}  // namespace physplan
