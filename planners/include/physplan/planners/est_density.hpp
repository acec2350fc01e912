// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// EST's density estimate (est.hpp, step 1): which milestones lie near which, and the weighted
/// draw of the milestone to expand.
///
/// A grid over the coverage projection; the neighbours of a milestone m are the milestones in m's
/// cell and in its 2k axis-neighbour cells, and m weighs w(m) = 1 / neighbours. All milestones of
/// a cell c share that weight, so a draw takes c with weight W(c) = count(c) / neighbours(c) and
/// then a milestone uniformly inside c. The W(c) live in a Fenwick tree over the cells: a draw and
/// the change of one weight are O(log cells) each, and adding a milestone changes W for its cell
/// and the 2k cells around it.
#pragma once

#include <cstdint>
#include <vector>

#include "physplan/grid.hpp"
#include "physplan/rng.hpp"
#include "physplan/types.hpp"

namespace physplan {

/// Non-negative weights with O(log n) update, prefix sum and weighted draw; weights are appended.
class FenwickTree {
 public:
  /// Removes every weight.
  void clear() { tree_.clear(), values_.clear(), total_ = 0.0; }
  /// Appends a weight (the next index), and adds `delta` to weight i.
  ///@{
  void append(Real value);
  void add(Index i, Real delta);
  ///@}
  /// The index i whose cumulative range [prefix(i), prefix(i) + value(i)) holds `target`.
  Index find(Real target) const;
  /// The sum of all weights.
  Real total() const { return total_; }

 private:
  std::vector<Real> tree_;  ///< tree_[p - 1] holds the sum of values (p - lowbit(p), p]
  std::vector<Real> values_;
  Real total_ = 0.0;
};

/// The milestones of each density cell and the weighted draw of step 1 of EST.
class EstDensity {
 public:
  /// One cell size per projected axis (see Grid).
  explicit EstDensity(std::vector<Real> cell_sizes);

  /// Adds the next milestone (ids 0, 1, 2, ... in the order added) at the projected point: its
  /// cell gains a member, and the neighbourhood of its cell and of the cells around it grows by
  /// one. Returns the milestone's cell.
  Index add(Index milestone, StateView projected);
  /// Draws a milestone with probability proportional to 1 / neighbourhood(its cell): a cell by
  /// W(c), then a milestone uniformly in it (two draws from rng). At least one milestone needed.
  Index select(Rng& rng);
  /// Forgets every milestone and cell.
  void clear();

  /// The grid, a milestone's cell, and the milestones in a cell.
  ///@{
  const Grid& grid() const { return grid_; }
  Index cell_of(Index milestone) const { return cell_of_[milestone]; }
  Index milestones_in(Index cell) const { return static_cast<Index>(members_[cell].size()); }
  ///@}
  /// Milestones in the cell and in its axis-neighbours.
  Index neighbourhood_count(Index cell) const { return neighbourhood_[cell]; }
  /// The probability that one select() draws `cell` (the sum over its milestones).
  Real cell_probability(Index cell) const { return weight_[cell] / weights_.total(); }
  /// How many select() calls drew `cell` since the last clear().
  std::int64_t cell_selections(Index cell) const { return cell_selections_[cell]; }

 private:
  void reweigh(Index cell);

  Grid grid_;
  std::vector<Index> cell_of_;               ///< per milestone
  std::vector<std::vector<Index>> members_;  ///< per cell: its milestones
  std::vector<Index> neighbourhood_;         ///< per cell: milestones in it and its axis-neighbours
  std::vector<Real> weight_;                 ///< per cell: W(c) = members / neighbourhood
  std::vector<std::int64_t> cell_selections_;
  FenwickTree weights_;        ///< the W(c), for the draw
  std::vector<Index> around_;  ///< scratch, sized once
};

}  // namespace physplan
