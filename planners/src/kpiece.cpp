// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/planners/kpiece.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace physplan {

namespace {
// A goal-biased motion goes back among the close samples this much farther than the average of
// the nearest and the farthest, so that the others get their turn (OMPL's value).
constexpr Real kCloseSampleInflation = 1.1;
}  // namespace

void KpieceSettings::validate() const {
  const auto in_unit = [](Real v, bool zero_ok) {
    return (zero_ok ? v >= 0.0 : v > 0.0) && v <= 1.0;
  };
  check(in_unit(goal_bias, true),
        "KpieceSettings.goal_bias = " + std::to_string(goal_bias) + ": expected a value in [0, 1]");
  check(in_unit(border_fraction, false),
        "KpieceSettings.border_fraction = " + std::to_string(border_fraction) +
            ": expected a value in (0, 1]");
  check(in_unit(good_score_factor, false),
        "KpieceSettings.good_score_factor = " + std::to_string(good_score_factor) +
            ": expected a value in (0, 1]");
  check(in_unit(bad_score_factor, false),
        "KpieceSettings.bad_score_factor = " + std::to_string(bad_score_factor) +
            ": expected a value in (0, 1]");
  check(in_unit(covered_keep_probability, true),
        "KpieceSettings.covered_keep_probability = " + std::to_string(covered_keep_probability) +
            ": expected a value in [0, 1]");
  check(max_close_samples >= 1, "KpieceSettings.max_close_samples = " +
                                    std::to_string(max_close_samples) + ": expected >= 1");
  check(cells_per_axis >= 1 && cells_per_axis <= 100000,
        "KpieceSettings.cells_per_axis = " + std::to_string(cells_per_axis) +
            ": expected a value in [1, 100000]");
}

namespace {
const KpieceSettings& validated(const KpieceSettings& s) {
  s.validate();
  return s;
}

// Cells of 1/cells_per_axis of the coverage projection's extent on every axis.
std::vector<Real> kpiece_cell_sizes(const Problem& problem, int cells_per_axis) {
  const Projection& projection = problem.coverage_projection();
  std::vector<Real> sizes;
  for (int axis = 0; axis < projection.dimension(); ++axis) {
    const Real extent = projection.high(axis) - projection.low(axis);
    check(extent > 0.0, "Kpiece: the coverage projection's axis " + std::to_string(axis) +
                            " has an empty extent [low, high]; expected high > low");
    sizes.push_back(extent / cells_per_axis);
  }
  return sizes;
}
}  // namespace

Kpiece::Kpiece(const Problem& problem, const KpieceSettings& settings)
    : Planner(problem, validated(settings).seed),
      settings_(settings),
      tree_(problem.state_space->dimension(), problem.control_space->dimension()),
      cells_(kpiece_cell_sizes(problem, settings.cells_per_axis)),
      log_good_factor_(std::log(settings.good_score_factor)),
      log_bad_factor_(std::log(settings.bad_score_factor)) {
  const auto n = static_cast<std::size_t>(problem.state_space->dimension());
  const auto m = static_cast<std::size_t>(problem.control_space->dimension());
  const auto max_steps = static_cast<std::size_t>(problem.max_control_steps);
  projected_.resize(static_cast<std::size_t>(cells_.grid().dimension()));
  x_end_.resize(n);
  u_.resize(m);
  trajectory_.resize(max_steps * n);
  coords_.resize(max_steps);
  close_nodes_.reserve(static_cast<std::size_t>(settings.max_close_samples));
  close_distances_.reserve(static_cast<std::size_t>(settings.max_close_samples));
}

void Kpiece::setup() {
  iteration_ = 1;
  add_motion(kNoIndex, problem_.start, 0, 0);
}

StepOutcome Kpiece::iterate() {
  ++iteration_;

  // Steps 1 and 2: a cell and a motion in it; with probability goal_bias a motion near the goal.
  Index cell = kNoIndex, motion = kNoIndex;
  if (!close_nodes_.empty() && rng_.uniform01() < settings_.goal_bias) {
    motion = take_close_sample();
    cell = cell_of_[motion];
    ++stats_.close_selections;
  } else {
    cell = select_cell();
    motion = cells_.select_motion(cell, rng_);
  }
  last_cell_ = cell;

  // Step 3: a random control for a random duration from the motion's end, keeping the trajectory.
  problem_.control_space->sample_uniform(rng_, u_);
  const int steps = propagate(tree_.state(motion), u_, sample_steps(), x_end_, trajectory_);

  // Step 4: cut the valid prefix at the cell boundaries and add the pieces.
  // Step 5: score the cell by how the expansion went.
  // Scores are kept as logarithms, so a factor is an addition.
  bool solved = false;
  if (steps >= problem_.min_control_steps) {
    solved = add_motions(motion, steps);
    cells_.rescore(cell, log_good_factor_);
  } else {
    cells_.rescore(cell, log_bad_factor_);
    ++stats_.failed_expansions;
  }
  return solved ? StepOutcome::kSolved : StepOutcome::kContinue;
}

// Step 1 (KpieceCells::select_cell): the top of the exterior heap with probability
// max(border_fraction, share of exterior cells), else the top of the interior heap.
Index Kpiece::select_cell() {
  const KpieceCells::Choice choice = cells_.select_cell(rng_, settings_.border_fraction);
  if (choice.both_heaps) {
    ++stats_.border_choices;
    if (choice.side == KpieceCells::kExterior) ++stats_.exterior_choices;
  }
  ++(choice.side == KpieceCells::kExterior ? stats_.exterior_selections
                                           : stats_.interior_selections);
  return choice.cell;
}

// The close sample nearest the goal; it goes back in a little farther away.
Index Kpiece::take_close_sample() {
  const Index node = close_nodes_.front();
  const Real distance =
      (close_distances_.front() + close_distances_.back()) * (kCloseSampleInflation / 2.0);
  close_nodes_.erase(close_nodes_.begin());
  close_distances_.erase(close_distances_.begin());
  consider_close_sample(node, distance);
  return node;
}

// Splits trajectory_[0, steps) at every change of cell and adds one motion per piece, each the
// child of the previous. Returns whether a piece ends in the goal.
bool Kpiece::add_motions(Index from, int steps) {
  const Projection& projection = problem_.coverage_projection();
  const std::size_t dim = x_end_.size();
  const auto state = [&](int i) {
    return StateView(trajectory_.data() + static_cast<std::size_t>(i) * dim, dim);
  };
  for (int i = 0; i < steps; ++i) {
    projection.project(state(i), projected_);
    coords_[static_cast<std::size_t>(i)] = cells_.grid().locate(projected_);
  }
  // OMPL's filter (off by default): a motion that enters no new cell and no cell with at most two
  // thirds of the average number of motions is kept only with probability covered_keep_probability.
  if (settings_.covered_keep_probability < 1.0 && only_enters_covered_cells(steps) &&
      rng_.uniform01() >= settings_.covered_keep_probability) {
    ++stats_.discarded_motions;
    return false;
  }

  Index parent = from;
  for (int first = 0, done = 0; first < steps; first = done) {
    done = first + 1;
    while (done < steps &&
           coords_[static_cast<std::size_t>(done)] == coords_[static_cast<std::size_t>(first)])
      ++done;
    parent = add_motion(parent, state(done - 1), done - first, done);
    if (done >= problem_.min_control_steps && problem_.goal->is_satisfied(state(done - 1))) {
      best_node_ = parent;
      best_distance_ = problem_.goal->distance(state(done - 1));
      return true;
    }
  }
  return false;
}

bool Kpiece::only_enters_covered_cells(int steps) const {
  const Index well_covered = (2 * tree_.size()) / (3 * cells_.size());
  for (int i = 0; i < steps; ++i) {
    const Index c = cells_.grid().find(coords_[static_cast<std::size_t>(i)]);
    if (c == kNoIndex || cells_.motion_count(c) <= well_covered) return false;
  }
  return true;
}

// Adds one motion ending at x (the root when parent is kNoIndex) to the tree and to its cell.
// control_steps counts the steps of its control so far: below min_control_steps the motion only
// adds coverage, since a control may not be cut shorter than that.
Index Kpiece::add_motion(Index parent, StateView x, int steps, int control_steps) {
  const Index id = parent == kNoIndex ? tree_.add_root(x) : tree_.add(parent, x, u_, steps);
  counters_.tree_size = tree_.size();
  control_steps_.push_back(control_steps);

  const Real d = problem_.goal->distance(x);
  problem_.coverage_projection().project(x, projected_);
  const Index cell = cells_.find_or_add(cells_.grid().locate(projected_), iteration_, d);
  cell_of_.push_back(cell);
  const bool expandable = parent == kNoIndex || control_steps >= problem_.min_control_steps;
  cells_.add_motion(cell, id, steps, expandable);  // the root covers one step, so that C > 0

  if (expandable) {
    consider_close_sample(id, d);
    if (best_node_ == kNoIndex || d < best_distance_) {
      best_node_ = id;
      best_distance_ = d;
    }
  }
  return id;
}

// Keeps the max_close_samples motions nearest the goal, sorted nearest first.
void Kpiece::consider_close_sample(Index node, Real distance) {
  const auto capacity = static_cast<std::size_t>(settings_.max_close_samples);
  if (close_nodes_.size() >= capacity) {
    if (distance >= close_distances_.back()) return;
    close_nodes_.pop_back();
    close_distances_.pop_back();
  }
  const auto at = std::upper_bound(close_distances_.begin(), close_distances_.end(), distance);
  const auto offset = at - close_distances_.begin();
  close_distances_.insert(at, distance);
  close_nodes_.insert(close_nodes_.begin() + offset, node);
}

void Kpiece::reset() {
  tree_.clear();
  cells_.clear();
  stats_ = KpieceStats{};
  iteration_ = 0;
  last_cell_ = kNoIndex;
  cell_of_.clear();
  control_steps_.clear();
  close_nodes_.clear();
  close_distances_.clear();
  best_node_ = kNoIndex;
  best_distance_ = 0.0;
}

ControlPath Kpiece::best_path(Real& goal_distance) const {
  goal_distance = best_distance_;
  if (best_node_ == kNoIndex) return {};
  return path_to(best_node_);
}

// The path from the root to `node`, one segment per control: the pieces a control was cut into
// at cell boundaries are merged back (a piece continues its parent's control when its control has
// run longer than the piece itself).
ControlPath Kpiece::path_to(Index node) const {
  std::vector<Index> ends;  // the last piece of each control, from `node` back to the root
  for (Index i = node; tree_.parent(i) != kNoIndex;) {
    ends.push_back(i);
    Index first = i;
    while (control_steps_[first] > tree_.steps(first)) first = tree_.parent(first);
    i = tree_.parent(first);
  }
  ControlPath path;
  path.state_dimension = tree_.state_dimension();
  path.control_dimension = tree_.control_dimension();
  path.step_size = problem_.step_size();
  const StateView root = tree_.state(0);
  path.states.assign(root.begin(), root.end());
  for (auto it = ends.rbegin(); it != ends.rend(); ++it) {
    const StateView x = tree_.state(*it);
    const ControlView u = tree_.control(*it);
    path.states.insert(path.states.end(), x.begin(), x.end());
    path.controls.insert(path.controls.end(), u.begin(), u.end());
    path.steps.push_back(control_steps_[*it]);
  }
  return path;
}

}  // namespace physplan
