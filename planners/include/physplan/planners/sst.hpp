// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Stable Sparse RRT (SST): an RRT that grows from the cheapest node near each random sample and
/// keeps, in each small ball of the state space (a witness's), only the node that reached it most
/// cheaply. It keeps improving its solution after the first one, towards the optimal cost.
///
/// Y. Li, Z. Littlefield and K. E. Bekris, "Asymptotically optimal sampling-based kinodynamic
/// planning", International Journal of Robotics Research 35(5), 2016: the planner SST.
///
/// One iteration (step()):
///   1. Sample x_rand: with probability goal_bias from the goal region, else uniformly.
///   2. Best-first selection: x_selected is the cheapest active node within delta_BN of x_rand,
///      or, if there is none, the active node nearest to it.
///   3. Apply a random control u for a random duration (min..max steps) from x_selected; if
///      every step is valid (not only a prefix, as in physplan's RRT), the end is x_new, and its
///      cost x_selected's plus the segment's, under the objective (physplan/cost.hpp). An
///      active node whose last dead_end_failures extensions all failed is retired: its witness
///      loses its representative.
///   4. If x_new satisfies the goal, it is the best solution (it is cheaper than the last, by
///      step 3): its cost and time are recorded, and it replaces the last best. Stop if it costs
///      at most cost_threshold; else go on improving until the budget ends.
///   5. Else, is x_new locally the best? Its witness is the witness nearest to it, or x_new
///      itself if none lies within delta_s. x_new is kept only if it is cheaper than the
///      witness's representative (if the witness has one).
///   6. Prune dominated nodes: x_new becomes an active node and the witness's representative; the
///      old representative turns inactive, and it and its ancestors are deleted while each is an
///      inactive leaf.
///
/// Deviations from the paper:
///   - delta_BN and delta_s are given as fractions of the diagonal of the metric embedding's box,
///     so that one default fits the point mass and the push scenes.
///   - A node that costs no less than the best solution is not kept: with non-negative costs it
///     cannot lead to a cheaper one (the authors' own implementation does the same).
///   - A node in the goal takes no part in the witnesses and is never extended (what follows it
///     only costs more). In the paper it competes like any node, so a cheaper node just outside
///     the goal, within delta_s of it, would discard a solution.
///   - The node the result returns (the best solution; before one, the node nearest the goal) is
///     never deleted, so that pruning cannot lose the best path.
///   - Dead ends are retired (step 3). In a push world under the paper's rules a valid state can
///     have no valid successor at all (a door sliding off its axis fails the next step whatever
///     the robot does); as the one active node of its ball, and the nearest to much of the
///     unexplored space, such a node would take the selection for ever.
///   - Witnesses compare states in the metric and, where the problem has them, in its
///     surroundings (Problem::surroundings; a push world: every movable body's position): a
///     state with a cube pushed aside is no rival of one with the cube still in the way, so
///     pruning keeps the progress of a push. The selection (step 2) measures the metric alone.
///   - The active nodes are found through the witnesses: every active node is the representative
///     of a witness within delta_s of it, so a nearest-neighbour structure over the witnesses'
///     metric keys answers the selection's queries exactly (and step 5's, unless there are
///     surroundings: then a second one over the whole keys does).
///   - SST*, which also shrinks the two radii over time, is not implemented.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "physplan/cost.hpp"
#include "physplan/nearest.hpp"
#include "physplan/planner.hpp"
#include "physplan/tree.hpp"

namespace physplan {

/// SST's settings; the constructor validates them.
struct SstSettings {
  Real goal_bias = 0.05;         ///< probability of sampling the goal, in [0, 1]
  Real selection_radius = 0.04;  ///< delta_BN, a fraction of the metric box's diagonal, in (0, 1]
  Real pruning_radius = 0.02;  ///< delta_s, a fraction of that diagonal, in [0, 1] (0: no pruning)
  Objective objective = Objective::kDuration;  ///< the cost minimised (physplan/cost.hpp)
  Real cost_threshold = 0.0;   ///< stop once a solution costs at most this; 0: use the whole budget
  int dead_end_failures = 20;  ///< retire an active node after this many failed extensions in a
                               ///< row, >= 0 (0: never)
  RobotLayout layout = {};     ///< where the cost finds the robot's position and force
  NearestKind nearest = NearestKind::kKdTree;  ///< over the witnesses: kd-tree or linear scan
  std::uint64_t seed = 1;                      ///< the planner's random generator

  /// Throws std::invalid_argument naming the field.
  void validate() const;
};

/// SST over a Problem: the steps of the file comment, in iterate(). Its accessors expose the
/// witnesses and the nodes' costs, for tests and pictures.
class Sst final : public Planner {
 public:
  /// Validates `settings` (std::invalid_argument naming the field) and the problem.
  Sst(const Problem& problem, const SstSettings& settings = {});
  std::string_view name() const override { return "sst"; }

  /// The settings, the tree of nodes (removed slots included), and the cost it sums.
  ///@{
  const SstSettings& settings() const { return settings_; }
  const Tree& tree() const { return tree_; }
  ///@}
  const Tree* exploration_tree() const override { return &tree_; }
  /// The cost of segments under settings().objective, as the planner sums it.
  const PathCost& path_cost() const { return path_cost_; }

  /// The radii in the metric embedding's units: delta_BN and delta_s.
  ///@{
  Real selection_radius() const { return delta_bn_; }
  Real pruning_radius() const { return delta_s_; }
  ///@}

  /// Nodes (ids of tree(); a removed slot has no node: tree().removed(i)): the cost of the path
  /// from the start to the node, and the node's witness (kNoIndex for a solution).
  ///@{
  Real cost(Index node) const { return cost_[static_cast<std::size_t>(node)]; }
  Index witness_of(Index node) const { return witness_of_[static_cast<std::size_t>(node)]; }
  ///@}
  /// Active: the representative of its witness. A solution has no witness and is not active.
  bool is_active(Index node) const {
    const Index w = witness_of(node);
    return w != kNoIndex && representative(w) == node;
  }
  /// Live children, plus one while the node is best_node() (which keeps it from being pruned).
  Index child_count(Index node) const { return children_[static_cast<std::size_t>(node)]; }
  /// The node the result's path ends at (kNoIndex before setup), and the best solution's cost
  /// (infinity until one is found).
  ///@{
  Index best_node() const { return best_node_; }
  Real best_cost() const { return best_cost_; }
  ///@}
  /// Nodes deleted by pruning so far (their slots are reused by later nodes), and active nodes
  /// retired as dead ends.
  ///@{
  std::int64_t nodes_pruned() const { return nodes_pruned_; }
  std::int64_t dead_ends() const { return dead_ends_; }
  ///@}

  /// Witnesses, and the keys they compare states by: the metric embedding, then the
  /// surroundings' projection (if the problem has one): how many witnesses, witness w's key,
  /// and the length of a key.
  ///@{
  Index witness_count() const { return static_cast<Index>(representative_.size()); }
  StateView witness_key(Index w) const {
    return {witness_keys_.data() + static_cast<std::size_t>(w) * full_dim_, full_dim_};
  }
  std::size_t witness_key_dimension() const { return full_dim_; }
  ///@}
  /// Writes state x's key (witness_key_dimension() values) to `key`.
  void witness_key_of(StateView x, MutableStateView key) const;
  /// Witness w's representative: its active node, or kNoIndex once that node was retired.
  Index representative(Index w) const { return representative_[static_cast<std::size_t>(w)]; }

 protected:
  void setup() override;
  StepOutcome iterate() override;
  void reset() override;
  ControlPath best_path(Real& goal_distance) const override;

 private:
  Index select(StateView x_rand);
  Index add_node(Index parent, StateView x, ControlView u, int steps, Real cost,
                 const PathTail& tail, Index witness);
  Index add_witness(StateView key);
  void prune_from(Index node);
  void retire(Index node);
  void set_best(Index node, Real goal_distance);
  Real key_distance2(Index node, StateView key) const;

  SstSettings settings_;
  PathCost path_cost_;
  Real delta_bn_ = 0.0, delta_s_ = 0.0;
  std::size_t key_dim_ = 0;   ///< the metric embedding's
  std::size_t full_dim_ = 0;  ///< the witnesses' keys: metric, then surroundings'

  Tree tree_;
  /// Per node, beside the tree's arrays (same ids).
  std::vector<Real> cost_;
  std::vector<PathTail> tail_;
  std::vector<int> failures_;  ///< failed extensions in a row
  std::vector<Real> keys_;     ///< witness keys, full_dim_ a node
  std::vector<Index> children_;
  std::vector<Index> witness_of_;
  /// Witnesses: their keys, their metric parts in witnesses_ (for the selection; for step 5 as
  /// well when there are no surroundings), their whole keys in rivals_ (for step 5), and their
  /// representatives.
  std::unique_ptr<NearestNeighbours> witnesses_, rivals_;
  std::vector<Real> witness_keys_;
  std::vector<Index> representative_;
  Index best_node_ = kNoIndex;
  Real best_distance_ = 0.0;
  Real best_cost_ = std::numeric_limits<Real>::infinity();
  std::int64_t nodes_pruned_ = 0, dead_ends_ = 0;
  /// Scratch space, sized once: no allocation inside step().
  std::vector<Real> x_rand_, key_, x_new_, u_, trajectory_;
  std::vector<Index> near_;
};

}  // namespace physplan
