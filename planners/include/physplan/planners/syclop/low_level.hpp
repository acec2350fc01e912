// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// SyCLoP's continuous layer, the tree planner underneath (RRT or EST), as far as the two differ:
/// which node to expand from the region the high level chose (step 4a of syclop.hpp; the rest of
/// the expansion is the same for both, and the high level's).
#pragma once

#include <memory>
#include <vector>

#include "physplan/nearest.hpp"
#include "physplan/planners/syclop/decomposition.hpp"
#include "physplan/problem.hpp"
#include "physplan/rng.hpp"
#include "physplan/tree.hpp"

namespace physplan::syclop {

/// The tree both layers see: its nodes, and each node's region, coverage cell and goal distance.
struct RegionTree {
  /// An empty tree of nodes of these dimensions over `regions` regions.
  RegionTree(int state_dimension, int control_dimension, Index regions)
      : tree(state_dimension, control_dimension), region_nodes(static_cast<std::size_t>(regions)) {}
  /// Adds a node (the root when parent is kNoIndex) lying at `where`, `distance` from the goal.
  Index add(Index parent, StateView x, ControlView u, int steps, Location where, Real distance);
  /// Removes every node.
  void clear();
  /// Nodes in a region.
  Index region_size(Index region) const { return static_cast<Index>(region_nodes[region].size()); }

  /// The nodes.
  Tree tree;
  std::vector<Location> location;                ///< per node
  std::vector<Real> goal_distance;               ///< per node
  std::vector<std::vector<Index>> region_nodes;  ///< per region: the nodes in it
};

/// What a low level works with; all of it outlives the low level.
struct LowLevelContext {  // what a low level works with; it all outlives the low level
  /// The problem, the decomposition and the tree the low level selects from.
  ///@{
  const Problem& problem;
  const Decomposition& decomposition;
  const RegionTree& tree;
  ///@}
  Rng& rng;               ///< the planner's: one seed fixes both layers
  Real goal_bias = 0.05;  ///< see each low level for what it biases
  /// SyCLoP-RRT's nearest-neighbour structure.
  NearestKind nearest = NearestKind::kKdTree;
};

/// SyCLoP's continuous layer: the choice of the node to expand from a region (step 4a).
class LowLevel {
 public:
  virtual ~LowLevel() = default;
  virtual Index select_node(Index region) = 0;  ///< step 4a, from a region holding a node
  virtual void node_added(Index node) = 0;      ///< indexes a new node (the root included)
  virtual void clear() = 0;                     ///< forgets the index; the owner clears the tree
};

/// SyCLoP-RRT (LaValle and Kuffner 2001; OMPL's SyclopRRT): the node nearest, in the metric, to
/// x_rand, a random key with its (x, y) in the region (with probability goal_bias a goal sample).
class LowLevelRrt final : public LowLevel {
 public:
  /// Indexes the nodes of `context.tree` for the nearest-node search.
  explicit LowLevelRrt(const LowLevelContext& context);
  Index select_node(Index region) override;
  void node_added(Index node) override;
  void clear() override { nearest_->clear(); }

 private:
  LowLevelContext context_;
  std::unique_ptr<NearestNeighbours> nearest_;
  std::vector<Real> x_rand_, key_;
};

/// SyCLoP-EST (Hsu, Latombe and Motwani's density): an occupied coverage cell of the region, then
/// one of its nodes, each uniformly, so a node's chance is 1 / (occupied cells * nodes in its
/// cell). With probability goal_bias, the region's node nearest the goal (EST has no sample).
class LowLevelEst final : public LowLevel {
 public:
  /// Groups the nodes of `context.tree` by region and coverage cell.
  explicit LowLevelEst(const LowLevelContext& context);
  Index select_node(Index region) override;
  void node_added(Index node) override;
  void clear() override;

 private:
  LowLevelContext context_;
  std::vector<std::vector<Index>> cell_nodes_;          ///< per (region, coverage cell): its nodes
  std::vector<std::vector<std::size_t>> region_cells_;  ///< per region: its occupied cells
  std::vector<Index> region_best_;                      ///< per region: its node nearest the goal
};

/// The low level a Syclop planner uses: SyCLoP-RRT or SyCLoP-EST. A new low level derives from
/// LowLevel and joins here.
enum class LowLevelKind { kRrt, kEst };

}  // namespace physplan::syclop
