// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/planners/kpiece.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace physplan {

namespace {
// Added to goal distances before dividing by them (OMPL's value): a cell in the goal stays finite.
constexpr Real kGoalDistanceOffset = 1e-3;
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
      grid_(kpiece_cell_sizes(problem, settings.cells_per_axis)),
      log_good_factor_(std::log(settings.good_score_factor)),
      log_bad_factor_(std::log(settings.bad_score_factor)) {
  const auto n = static_cast<std::size_t>(problem.state_space->dimension());
  const auto m = static_cast<std::size_t>(problem.control_space->dimension());
  const auto max_steps = static_cast<std::size_t>(problem.max_control_steps);
  projected_.resize(static_cast<std::size_t>(grid_.dimension()));
  x_end_.resize(n);
  u_.resize(m);
  trajectory_.resize(max_steps * n);
  coords_.resize(max_steps);
  around_.reserve(2 * kMaxGridDimension);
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
    motion = select_motion(cell);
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
    log_score_[cell] += log_good_factor_;
  } else {
    log_score_[cell] += log_bad_factor_;
    ++stats_.failed_expansions;
  }
  update_cell(cell);
  return solved ? StepOutcome::kSolved : StepOutcome::kContinue;
}

// The top of the exterior heap with probability max(border_fraction, share of exterior cells),
// else the top of the interior heap (whichever is non-empty if one is empty).
Index Kpiece::select_cell() {
  const std::size_t n_interior = heaps_[kInterior].size(), n_exterior = heaps_[kExterior].size();
  const Real exterior_share =
      static_cast<Real>(n_exterior) / static_cast<Real>(n_interior + n_exterior);
  const bool want_exterior = rng_.uniform01() < std::max(settings_.border_fraction, exterior_share);
  const bool both = n_interior > 0 && n_exterior > 0;
  const Side side =
      both ? (want_exterior ? kExterior : kInterior) : (n_exterior > 0 ? kExterior : kInterior);
  if (both) {
    ++stats_.border_choices;
    if (side == kExterior) ++stats_.exterior_choices;
  }
  ++(side == kExterior ? stats_.exterior_selections : stats_.interior_selections);

  const Index cell = heaps_[side].front();
  ++selections_[cell];
  return cell;
}

// Half-normal over the cell's motions, peaked at the most recently added one.
Index Kpiece::select_motion(Index cell) {
  const std::vector<Index>& in_cell = motions_[cell];
  const auto n = static_cast<std::int64_t>(in_cell.size());
  const auto back =
      std::min(n - 1, static_cast<std::int64_t>(rng_.half_normal(static_cast<Real>(n))));
  return in_cell[static_cast<std::size_t>(n - 1 - back)];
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
    coords_[static_cast<std::size_t>(i)] = grid_.locate(projected_);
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
  const Index well_covered = (2 * tree_.size()) / (3 * grid_.size());
  for (int i = 0; i < steps; ++i) {
    const Index c = grid_.find(coords_[static_cast<std::size_t>(i)]);
    if (c == kNoIndex || motion_count_[c] <= well_covered) return false;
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
  const CellCoord coord = grid_.locate(projected_);
  Index cell = grid_.find(coord);
  if (cell == kNoIndex) cell = new_cell(coord, d);
  cell_of_.push_back(cell);
  coverage_[cell] += std::max(steps, 1);  // the root covers one step, so that C > 0
  ++motion_count_[cell];

  const bool expandable = parent == kNoIndex || control_steps >= problem_.min_control_steps;
  if (expandable) {
    motions_[cell].push_back(id);
    consider_close_sample(id, d);
    if (best_node_ == kNoIndex || d < best_distance_) {
      best_node_ = id;
      best_distance_ = d;
    }
  }
  update_cell(cell);
  return id;
}

// A cell enters the grid: its neighbours gain a neighbour (and may become interior).
Index Kpiece::new_cell(const CellCoord& coord, Real goal_distance) {
  const Index cell = grid_.add(coord);
  motions_.emplace_back();
  motion_count_.push_back(0);
  coverage_.push_back(0.0);
  log_score_.push_back(-std::log(kGoalDistanceOffset + goal_distance));
  log_importance_.push_back(0.0);
  selections_.push_back(1);
  created_.push_back(iteration_);
  heap_side_.push_back(kNoHeap);
  heap_pos_.push_back(0);
  around_.clear();
  grid_.neighbours(cell, around_);
  for (Index n : around_) update_cell(n);
  return cell;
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

// Recomputes the importance of a cell and puts it in the heap it belongs to: none while it has no
// expandable motion, else interior or exterior by its neighbours. The importance is kept as its
// logarithm: (1 + log I) * score / (C * S * (N + 1)) becomes a sum that never underflows.
void Kpiece::update_cell(Index cell) {
  const Real recency = 1.0 + std::log(static_cast<Real>(created_[cell]));
  log_importance_[cell] = std::log(recency) + log_score_[cell] -
                          std::log(coverage_[cell] * static_cast<Real>(selections_[cell]) *
                                   static_cast<Real>(grid_.neighbour_count(cell) + 1));
  const Side side = motions_[cell].empty()    ? kNoHeap
                    : grid_.is_interior(cell) ? kInterior
                                              : kExterior;
  if (side != heap_side_[cell]) {
    if (heap_side_[cell] != kNoHeap) heap_remove(cell);
    if (side != kNoHeap) heap_push(side, cell);
  } else if (side != kNoHeap) {
    heap_sift_up(side, heap_pos_[cell]);
    heap_sift_down(side, heap_pos_[cell]);
  }
}

// ---------------------------------------------------------------------------------------------
// The two binary max-heaps of cells, keyed on log_importance_. heap_pos_[c] is c's place in its
// heap.

void Kpiece::heap_push(Side side, Index cell) {
  std::vector<Index>& heap = heaps_[side];
  heap_side_[cell] = side;
  heap.push_back(cell);
  heap_pos_[cell] = heap.size() - 1;
  heap_sift_up(side, heap.size() - 1);
}

void Kpiece::heap_remove(Index cell) {
  const Side side = heap_side_[cell];
  std::vector<Index>& heap = heaps_[side];
  const std::size_t pos = heap_pos_[cell];
  const Index last = heap.back();
  heap.pop_back();
  heap_side_[cell] = kNoHeap;
  if (last == cell) return;
  heap_place(side, pos, last);
  heap_sift_up(side, pos);
  heap_sift_down(side, heap_pos_[last]);
}

void Kpiece::heap_sift_up(Side side, std::size_t pos) {
  std::vector<Index>& heap = heaps_[side];
  const Index cell = heap[pos];
  while (pos > 0) {
    const std::size_t parent = (pos - 1) / 2;
    if (log_importance_[heap[parent]] >= log_importance_[cell]) break;
    heap_place(side, pos, heap[parent]);
    pos = parent;
  }
  heap_place(side, pos, cell);
}

void Kpiece::heap_sift_down(Side side, std::size_t pos) {
  std::vector<Index>& heap = heaps_[side];
  const Index cell = heap[pos];
  for (;;) {
    std::size_t child = 2 * pos + 1;
    if (child >= heap.size()) break;
    if (child + 1 < heap.size() && log_importance_[heap[child + 1]] > log_importance_[heap[child]])
      ++child;
    if (log_importance_[heap[child]] <= log_importance_[cell]) break;
    heap_place(side, pos, heap[child]);
    pos = child;
  }
  heap_place(side, pos, cell);
}

void Kpiece::heap_place(Side side, std::size_t pos, Index cell) {
  heaps_[side][pos] = cell;
  heap_pos_[cell] = pos;
}

// ---------------------------------------------------------------------------------------------

void Kpiece::reset() {
  tree_.clear();
  grid_.clear();
  stats_ = KpieceStats{};
  iteration_ = 0;
  last_cell_ = kNoIndex;
  cell_of_.clear();
  control_steps_.clear();
  motions_.clear();
  motion_count_.clear();
  coverage_.clear();
  log_score_.clear();
  log_importance_.clear();
  selections_.clear();
  created_.clear();
  heap_side_.clear();
  heap_pos_.clear();
  for (std::vector<Index>& heap : heaps_) heap.clear();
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
