// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// SyCLoP's continuous layer, the tree planner underneath (RRT or EST), as far as the two differ:
/// which node to expand from the region the high level chose (syclop.hpp's step 4a).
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
  void clear();  ///< removes every node
  /// Nodes in a region.
  Index region_size(Index region) const { return static_cast<Index>(region_nodes[region].size()); }

  Tree tree;                                     ///< the nodes
  std::vector<Location> location;                ///< per node
  std::vector<Real> goal_distance;               ///< per node
  std::vector<std::vector<Index>> region_nodes;  ///< per region: the nodes in it
};

/// What a low level works with; all of it outlives the low level.
struct LowLevelContext {
  const Problem& problem;              ///< the problem planned
  const Decomposition& decomposition;  ///< its regions
  const RegionTree& tree;              ///< the tree the low level selects from
  Rng& rng;                            ///< the planner's: one seed fixes both layers
  Real goal_bias = 0.05;  ///< RRT: x_rand a goal sample; EST: the region's node nearest the goal
  NearestKind nearest = NearestKind::kKdTree;  ///< SyCLoP-RRT's nearest-neighbour structure
};

/// SyCLoP's continuous layer: the choice of the node to expand from a region (step 4a).
class LowLevel {
 public:
  virtual ~LowLevel() = default;
  virtual Index select_node(Index region) = 0;  ///< step 4a, from a region holding a node
  virtual void node_added(Index node) = 0;      ///< indexes a new node (the root included)
  virtual void clear() = 0;                     ///< forgets the index; the owner clears the tree
};

/// The low level a Syclop planner uses; a new one derives from LowLevel and joins here and in
/// make_low_level().
enum class LowLevelKind {
  kRrt,  ///< SyCLoP-RRT (LaValle and Kuffner): the node nearest x_rand, a random key in the region
  kEst,  ///< SyCLoP-EST (Hsu, Latombe and Motwani): an occupied cell, then one of its nodes
};

/// A low level of that kind over `context`, indexing the nodes the tree gains from now on.
std::unique_ptr<LowLevel> make_low_level(LowLevelKind kind, const LowLevelContext& context);

}  // namespace physplan::syclop
