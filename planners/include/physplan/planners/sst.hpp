// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Stable Sparse RRT (SST): an RRT that grows from the cheapest node near each random sample and
/// keeps, in each small ball of the state space (a witness's), only the node that reached it most
/// cheaply, so that its solution keeps improving towards the optimal cost.
///
/// Y. Li, Z. Littlefield and K. E. Bekris, "Asymptotically optimal sampling-based kinodynamic
/// planning", International Journal of Robotics Research 35(5), 2016: the planner SST.
///
/// One iteration (step()):
///   1. Sample x_rand: with probability goal_bias from the goal region, else uniformly.
///   2. x_selected: the cheapest active node within delta_BN of x_rand, else the nearest one.
///   3. A random control for a random duration from x_selected; if every step is valid, the end
///      is x_new, at x_selected's cost plus the segment's (the objective; physplan/cost.hpp).
///   4. If x_new satisfies the goal, it is the new best solution; stop at cost_threshold.
///   5. Else x_new is kept only if it is cheaper than the representative of its witness (the
///      witness nearest it within delta_s, or x_new itself as a new witness).
///   6. Prune: x_new represents the witness; the old representative turns inactive and is
///      deleted, with its ancestors, while each is an inactive leaf.
///
/// Deviations (sst.cpp says why at each): delta_BN and delta_s are fractions of the metric box's
/// diagonal; a node no cheaper than the best solution is dropped; a node in the goal is neither a
/// witness nor extended; the result's node is never pruned; a node whose last dead_end_failures
/// extensions failed is retired (step 3); witnesses also compare Problem::surroundings; the active
/// nodes are found through the witnesses; SST* (shrinking radii) is not implemented.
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
