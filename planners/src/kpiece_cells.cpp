// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/planners/kpiece_cells.hpp"

#include <algorithm>
#include <utility>

namespace physplan {

namespace {
// Added to goal distances before dividing by them (OMPL's value): a cell in the goal stays finite.
constexpr Real kGoalDistanceOffset = 1e-3;
}  // namespace

KpieceCells::KpieceCells(std::vector<Real> cell_sizes) : grid_(std::move(cell_sizes)) {
  around_.reserve(2 * static_cast<std::size_t>(kMaxGridDimension));
}

Index KpieceCells::find_or_add(const CellCoord& coord, std::int64_t iteration, Real goal_distance) {
  const Index found = grid_.find(coord);
  if (found != kNoIndex) return found;
  const Index cell = grid_.add(coord);
  motions_.emplace_back();
  motion_count_.push_back(0);
  coverage_.push_back(0.0);
  log_score_.push_back(-std::log(kGoalDistanceOffset + goal_distance));
  log_importance_.push_back(0.0);
  selections_.push_back(1);
  created_.push_back(iteration);
  heap_side_.push_back(kNoHeap);
  heap_pos_.push_back(0);
  around_.clear();
  grid_.neighbours(cell, around_);
  for (Index n : around_) update(n);
  return cell;
}

void KpieceCells::add_motion(Index cell, Index motion, int steps, bool expandable) {
  coverage_[cell] += std::max(steps, 1);
  ++motion_count_[cell];
  if (expandable) motions_[cell].push_back(motion);
  update(cell);
}

KpieceCells::Choice KpieceCells::select_cell(Rng& rng, Real border_fraction) {
  const std::size_t n_interior = heaps_[kInterior].size(), n_exterior = heaps_[kExterior].size();
  const Real exterior_share =
      static_cast<Real>(n_exterior) / static_cast<Real>(n_interior + n_exterior);
  const bool want_exterior = rng.uniform01() < std::max(border_fraction, exterior_share);
  const bool both = n_interior > 0 && n_exterior > 0;
  const Side side =
      both ? (want_exterior ? kExterior : kInterior) : (n_exterior > 0 ? kExterior : kInterior);
  const Index cell = heaps_[side].front();
  ++selections_[cell];
  return {cell, side, both};
}

Index KpieceCells::select_motion(Index cell, Rng& rng) const {
  const std::vector<Index>& in_cell = motions_[cell];
  const auto n = static_cast<std::int64_t>(in_cell.size());
  const auto back =
      std::min(n - 1, static_cast<std::int64_t>(rng.half_normal(static_cast<Real>(n))));
  return in_cell[static_cast<std::size_t>(n - 1 - back)];
}

void KpieceCells::rescore(Index cell, Real log_factor) {
  log_score_[cell] += log_factor;
  update(cell);
}

void KpieceCells::clear() {
  grid_.clear();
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
}

// Recomputes the importance of a cell and puts it in the heap it belongs to: none while it has no
// expandable motion, else interior or exterior by its neighbours. The importance is kept as its
// logarithm: (1 + log I) * score / (C * S * (N + 1)) becomes a sum that never underflows.
void KpieceCells::update(Index cell) {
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

void KpieceCells::heap_push(Side side, Index cell) {
  std::vector<Index>& heap = heaps_[side];
  heap_side_[cell] = side;
  heap.push_back(cell);
  heap_pos_[cell] = heap.size() - 1;
  heap_sift_up(side, heap.size() - 1);
}

void KpieceCells::heap_remove(Index cell) {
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

void KpieceCells::heap_sift_up(Side side, std::size_t pos) {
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

void KpieceCells::heap_sift_down(Side side, std::size_t pos) {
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

void KpieceCells::heap_place(Side side, std::size_t pos, Index cell) {
  heaps_[side][pos] = cell;
  heap_pos_[cell] = pos;
}

}  // namespace physplan
