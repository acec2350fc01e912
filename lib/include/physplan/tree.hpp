// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The planner's tree as flat arrays: node i has a state, the control and number of steps that
/// reached it from its parent, and the parent's index (kNoIndex for the root). No node objects,
/// no pointers: a tree of 100k states of 70 numbers is one vector of 7M doubles.
///
/// A planner that prunes (SST) removes leaves with remove(); a removed node's slot keeps no
/// parent (kNoIndex, like the root at slot 0) until add() reuses it, so ids stay below size().
#pragma once

#include <vector>

#include "physplan/control_path.hpp"
#include "physplan/types.hpp"

namespace physplan {

/// A planner's tree: nodes appended in order, each with its state, the control and steps that
/// reached it, and its parent.
class Tree {
 public:
  /// Room for this many nodes is reserved at construction. It is only address space (pages are
  /// touched as the tree grows), and it spares a growing tree the copies, and the page faults of
  /// each copy, of vector doubling below this size.
  static constexpr Index kInitialCapacity = 1 << 15;

  /// Nodes of states and controls of these dimensions; reserves kInitialCapacity nodes.
  Tree(int state_dimension, int control_dimension);

  /// Adds the root (node 0, no control); the tree must be empty. Returns its index.
  Index add_root(StateView x);
  /// Adds a node reached from `parent` by control `u` over `steps` steps. Returns the new node's
  /// id: a removed node's slot if there is one (the last removed), else size().
  Index add(Index parent, StateView x, ControlView u, int steps);
  /// Removes node i, which must be a leaf (the Tree keeps no child lists: the caller knows) and
  /// not the root. Throws std::invalid_argument for the root or a node already removed.
  void remove(Index i);
  /// Removes every node, keeping the memory.
  void clear();
  /// Makes room for `nodes` nodes.
  void reserve(Index nodes);

  /// Slots: every node id is below size(); node_count() of them hold nodes, the others were
  /// removed (removed(i)).
  ///@{
  Index size() const { return static_cast<Index>(parents_.size()); }
  Index node_count() const { return size() - static_cast<Index>(free_.size()); }
  bool removed(Index i) const { return i != 0 && parents_[i] == kNoIndex; }
  ///@}
  /// The dimensions of a state and of a control.
  ///@{
  int state_dimension() const { return state_dim_; }
  int control_dimension() const { return control_dim_; }
  ///@}
  /// Node i's state, the control and steps that reached it from its parent (zero for the root),
  /// and its parent (kNoIndex for the root).
  ///@{
  StateView state(Index i) const {
    return {states_.data() + static_cast<std::size_t>(i) * state_dim_,
            static_cast<std::size_t>(state_dim_)};
  }
  ControlView control(Index i) const {
    return {controls_.data() + static_cast<std::size_t>(i) * control_dim_,
            static_cast<std::size_t>(control_dim_)};
  }
  int steps(Index i) const { return steps_[i]; }
  Index parent(Index i) const { return parents_[i]; }
  ///@}
  /// Edges from the root to node i.
  Index depth(Index i) const;

  /// The control path from the root to node `i`.
  ControlPath path_to(Index i, Real step_size) const;

  /// Bytes held per node (states, controls, steps, parent), for the memory figures.
  std::size_t bytes_per_node() const {
    return sizeof(Real) * static_cast<std::size_t>(state_dim_ + control_dim_) + sizeof(int) +
           sizeof(Index);
  }

 private:
  int state_dim_;
  int control_dim_;
  std::vector<Real> states_;
  std::vector<Real> controls_;
  std::vector<int> steps_;
  std::vector<Index> parents_;
  std::vector<Index> free_;  ///< removed slots, reused last removed first
};

}  // namespace physplan
