// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The goal bias of EST and KPIECE (not in either paper; OMPL's KPIECE1 calls them its "close
/// samples"): the few tree nodes nearest the goal, nearest first, taken in turn. A node taken
/// goes back among the others as if it were a little farther away than the mean of the nearest
/// and the farthest (kInflation), so that the others get their turn; one that leads nowhere can
/// be dropped, so that the bias backs out of a dead end.
#pragma once

#include <cstddef>
#include <vector>

#include "physplan/types.hpp"

namespace physplan {

/// The `capacity` tree nodes nearest the goal, nearest first, taken in turn by a goal bias.
class CloseSamples {
 public:
  /// OMPL's value: how much farther than the mean a node taken goes back.
  static constexpr Real kInflation = 1.1;

  /// Keeps at most `capacity` nodes.
  explicit CloseSamples(std::size_t capacity);

  /// Keeps `node` if it is among the `capacity` nearest the goal so far (ties: the earlier first).
  void consider(Index node, Real distance);
  /// Whether none is kept, how many are, and the nearest (not empty).
  ///@{
  bool empty() const { return nodes_.empty(); }
  std::size_t size() const { return nodes_.size(); }
  Index nearest() const { return nodes_.front(); }
  ///@}
  /// Takes the nearest node and puts it back a little farther away; returns it.
  Index take_in_turn();
  /// Forgets the nearest node (a dead end for the goal bias).
  void drop_nearest();
  /// Forgets every node.
  void clear();

 private:
  std::size_t capacity_;
  std::vector<Index> nodes_;     ///< nearest first
  std::vector<Real> distances_;  ///< the distance each was kept at
};

}  // namespace physplan
