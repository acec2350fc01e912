// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// KPIECE's cells (kpiece.hpp, steps 2, 3 and 6): the grid over the coverage projection, what
/// KPIECE knows of each cell, and the two indexed max-heaps, interior and exterior, from which
/// step 2 takes the most important cell.
///
/// Per cell: its expandable motions (oldest first), all its motions, its coverage C (propagation
/// steps of its motions), its score, its selections S and the iteration I it was created. Its
/// importance is Sucan and Kavraki's  (1 + log I) * score / (C * S * (N + 1)),  N its occupied
/// axis-neighbours, kept as a logarithm, as the score is, so that penalties never underflow. A
/// cell with an expandable motion sits in the interior heap when all its axis-neighbours are
/// occupied, else in the exterior heap (none without one); every change to a cell re-ranks it
/// and, for a new cell, its neighbours: O(log cells). Looking at the top of a heap is O(1).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "physplan/grid.hpp"
#include "physplan/indexed_heap.hpp"
#include "physplan/rng.hpp"
#include "physplan/types.hpp"

namespace physplan {

/// KPIECE's grid of cells, what it knows of each, and the interior and exterior heaps.
class KpieceCells {
 public:
  /// The heap a cell sits in (kNoHeap: none, it has no expandable motion).
  enum Side : int { kInterior = 0, kExterior = 1, kNoHeap = 2 };
  /// Step 2's choice: the cell, its heap, and whether both heaps had cells to choose from.
  struct Choice {
    /// The cell chosen (kNoIndex: none), the heap it came from, and whether both heaps had cells.
    ///@{
    Index cell = kNoIndex;
    Side side = kNoHeap;
    bool both_heaps = false;
    ///@}
  };

  /// One cell size per projected axis (see Grid).
  explicit KpieceCells(std::vector<Real> cell_sizes);

  /// The cell at `coord`; a new one is created at `iteration` with score 1 / (goal distance +
  /// 1e-3) (OMPL's start), and its neighbours gain a neighbour (and may become interior).
  Index find_or_add(const CellCoord& coord, std::int64_t iteration, Real goal_distance);
  /// A motion ending in `cell` covers `steps` more steps (at least 1, so that C > 0); an
  /// expandable one can be chosen by select_motion().
  void add_motion(Index cell, Index motion, int steps, bool expandable);
  /// Step 2: the top of the exterior heap with probability max(border_fraction, share of exterior
  /// cells), else the top of the interior heap (whichever is non-empty if one is empty; one draw
  /// from rng either way). The cell's selections grow by one. Needs an expandable motion somewhere.
  Choice select_cell(Rng& rng, Real border_fraction);
  /// Step 3: a half-normal draw over the cell's expandable motions, peaked at the newest.
  Index select_motion(Index cell, Rng& rng) const;
  /// Step 6: the cell's score times exp(log_factor).
  void rescore(Index cell, Real log_factor);
  /// Forgets every cell and motion.
  void clear();

  /// The grid, and the number of cells.
  ///@{
  const Grid& grid() const { return grid_; }
  Index size() const { return grid_.size(); }
  ///@}
  /// A cell's importance, score, coverage C, selections S and creation iteration I.
  ///@{
  Real importance(Index cell) const { return std::exp(log_importance_[cell]); }
  Real score(Index cell) const { return std::exp(log_score_[cell]); }
  Real coverage(Index cell) const { return coverage_[cell]; }
  std::int64_t selections(Index cell) const { return selections_[cell]; }
  std::int64_t created(Index cell) const { return created_[cell]; }
  ///@}
  /// A cell's expandable motions, and all its motions.
  ///@{
  Index expandable_motions(Index cell) const { return static_cast<Index>(motions_[cell].size()); }
  Index motion_count(Index cell) const { return motion_count_[cell]; }
  ///@}

 private:
  void update(Index cell);

  Grid grid_;
  std::vector<std::vector<Index>> motions_;  ///< expandable motions, oldest first
  std::vector<Index> motion_count_;          ///< all motions, expandable or not
  std::vector<Real> coverage_;
  std::vector<Real> log_score_, log_importance_;
  std::vector<std::int64_t> selections_, created_;
  std::vector<Side> heap_side_;
  std::array<IndexedHeap, 2> heaps_;  ///< interior, exterior; the most important cell on top
  std::vector<Index> around_;         ///< scratch, sized once
};

}  // namespace physplan
