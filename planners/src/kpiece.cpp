// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/planners/kpiece.hpp"

#include <cmath>

#include "physplan/settings.hpp"

namespace physplan {

void KpieceSettings::validate() const {
  check_range("KpieceSettings.goal_bias", goal_bias, 0.0, 1.0);
  check_range("KpieceSettings.border_fraction", border_fraction, 0.0, 1.0, true);
  check_range("KpieceSettings.good_score_factor", good_score_factor, 0.0, 1.0, true);
  check_range("KpieceSettings.bad_score_factor", bad_score_factor, 0.0, 1.0, true);
  check_range("KpieceSettings.covered_keep_probability", covered_keep_probability, 0.0, 1.0);
  check_at_least("KpieceSettings.max_close_samples", max_close_samples, 1);
  check_range("KpieceSettings.cells_per_axis", cells_per_axis, 1, 100000);
}

Kpiece::Kpiece(const Problem& problem, const KpieceSettings& settings)
    : Planner(problem, validated(settings).seed),
      settings_(settings),
      tree_(problem.state_space->dimension(), problem.control_space->dimension()),
      cells_(grid_cell_sizes(problem.coverage_projection(), settings.cells_per_axis, "Kpiece")),
      log_good_factor_(std::log(settings.good_score_factor)),
      log_bad_factor_(std::log(settings.bad_score_factor)),
      close_samples_(static_cast<std::size_t>(settings.max_close_samples)) {
  const auto n = static_cast<std::size_t>(problem.state_space->dimension());
  const auto max_steps = static_cast<std::size_t>(problem.max_control_steps);
  projected_.resize(static_cast<std::size_t>(cells_.grid().dimension()));
  x_end_.resize(n);
  u_.resize(static_cast<std::size_t>(problem.control_space->dimension()));
  trajectory_.resize(max_steps * n);
  coords_.resize(max_steps);
}

void Kpiece::setup() {
  iteration_ = 1;
  add_motion(kNoIndex, problem_.start, 0, 0);
}

StepOutcome Kpiece::iterate() {
  ++iteration_;

  // Step 1: with probability goal_bias, the next motion nearest the goal, and its cell.
  Index cell = kNoIndex, motion = kNoIndex;
  if (!close_samples_.empty() && rng_.uniform01() < settings_.goal_bias) {
    motion = close_samples_.take_in_turn();
    cell = cell_of_[motion];
    ++kpiece_counters_.close_selections;
  } else {
    // Step 2: the most important cell, exterior or interior. Step 3: a motion in it.
    cell = select_cell();
    motion = cells_.select_motion(cell, rng_);
  }
  last_cell_ = cell;

  // Step 4: a random control for a random duration from the motion's end, keeping the trajectory.
  problem_.control_space->sample_uniform(rng_, u_);
  const int steps = propagate(tree_.state(motion), u_, sample_steps(), x_end_, trajectory_);
  const bool lasted = steps >= problem_.min_control_steps;

  // Step 5: cut the valid prefix at the cell boundaries and add the pieces.
  const bool solved = lasted && add_motions(motion, steps);

  // Step 6: score the cell by how the expansion went (scores are logarithms: a factor adds).
  cells_.rescore(cell, lasted ? log_good_factor_ : log_bad_factor_);
  if (!lasted) ++kpiece_counters_.failed_expansions;
  return solved ? StepOutcome::kSolved : StepOutcome::kContinue;
}

// Step 2 (KpieceCells::select_cell): the top of the exterior heap with probability
// max(border_fraction, share of exterior cells), else the top of the interior heap.
Index Kpiece::select_cell() {
  const KpieceCells::Choice choice = cells_.select_cell(rng_, settings_.border_fraction);
  if (choice.both_heaps) {
    ++kpiece_counters_.border_choices;
    if (choice.side == KpieceCells::kExterior) ++kpiece_counters_.exterior_choices;
  }
  ++(choice.side == KpieceCells::kExterior ? kpiece_counters_.exterior_selections
                                           : kpiece_counters_.interior_selections);
  return choice.cell;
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
  // OMPL's filter (off by default): a motion that enters no new cell and no cell that is not well
  // covered is kept only with probability covered_keep_probability.
  if (settings_.covered_keep_probability < 1.0 && only_enters_covered_cells(steps) &&
      rng_.uniform01() >= settings_.covered_keep_probability) {
    ++kpiece_counters_.discarded_motions;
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

// OMPL's threshold: a cell is well covered when it holds more than two thirds of the mean number
// of motions a cell, i.e. motions * kCoveredDenominator > mean * kCoveredNumerator.
constexpr Index kCoveredNumerator = 2, kCoveredDenominator = 3;

bool Kpiece::only_enters_covered_cells(int steps) const {
  const Index well_covered =
      (kCoveredNumerator * tree_.size()) / (kCoveredDenominator * cells_.size());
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
    close_samples_.consider(id, d);
    if (best_node_ == kNoIndex || d < best_distance_) {
      best_node_ = id;
      best_distance_ = d;
    }
  }
  return id;
}

void Kpiece::reset() {
  tree_.clear();
  cells_.clear();
  kpiece_counters_ = KpieceCounters{};
  iteration_ = 0;
  last_cell_ = kNoIndex;
  cell_of_.clear();
  control_steps_.clear();
  close_samples_.clear();
  best_node_ = kNoIndex;
  best_distance_ = 0.0;
}

ControlPath Kpiece::best_path(Real& goal_distance) const {
  goal_distance = best_distance_;
  if (best_node_ == kNoIndex) return {};
  return path_to(best_node_);
}

// Path: from the root to `node`, one segment per control. Step 5 cut each control into pieces at
// cell boundaries; joined back, every segment lasts min..max steps, as every control did. (A
// piece continues its parent's control when its control has run longer than the piece itself.)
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
