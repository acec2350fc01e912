// SPDX-License-Identifier: BSD-3-Clause
// SyCLoP's continuous layer: the low-level tree planner the high level (syclop.hpp) steers. The
// high level only says "expand the tree from this region" and reads back what happened; which
// node to expand is the low level's business:
//
//   LowLevelRrt  (SyCLoP-RRT): the node nearest, in the state space's metric, to a random state
//                whose (x, y) lies in the region (LaValle and Kuffner 2001; OMPL's SyclopRRT).
//   LowLevelEst  (SyCLoP-EST): a node of the region, with probability inversely proportional to
//                how many nodes share its coverage cell (Hsu, Latombe and Motwani's density).
//
// One expansion (LowLevel::expand):
//   a. select a node (select_node(): the one thing RRT and EST do differently);
//   b. apply a random control u for a random duration (min..max control steps) from it;
//   c. keep the valid end x_new as a new node if the motion lasted at least min_control_steps;
//   d. report x_new, its region and coverage cell, and each region boundary the motion crossed.
//
// Both grow one shared physplan::Tree (RegionTree below), which the high level reads too.
#pragma once

#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "physplan/nearest.hpp"
#include "physplan/planners/syclop/decomposition.hpp"
#include "physplan/problem.hpp"
#include "physplan/rng.hpp"
#include "physplan/tree.hpp"

namespace physplan::syclop {

// The tree both layers see: its nodes, and for each node its region, coverage cell and distance
// to the goal.
struct RegionTree {
  RegionTree(int state_dimension, int control_dimension, Index regions)
      : tree(state_dimension, control_dimension), region_nodes(static_cast<std::size_t>(regions)) {}
  void clear();
  Index region_size(Index region) const { return static_cast<Index>(region_nodes[region].size()); }

  Tree tree;
  std::vector<Location> location;                // per node
  std::vector<Real> goal_distance;               // per node
  std::vector<std::vector<Index>> region_nodes;  // per region: the nodes in it
};

// The tree entered region `to` from region `from` (adjacent or not), at coverage cell `cell`.
struct Crossing {
  Index from = kNoIndex;
  Index to = kNoIndex;
  int cell = 0;
};

// What one expansion reports to the high level.
struct Expansion {
  Index node = kNoIndex;                // x_new, or kNoIndex if the motion was too short to keep
  Location where;                       // x_new's region and coverage cell
  std::span<const Crossing> crossings;  // in the order crossed; valid until the next expand()
};

// The planner running a low level lends it propagation through itself, so that the planner's
// counters (propagations, steps, time inside the propagator) stay true.
class PropagationHost {
 public:
  virtual int propagate_motion(StateView from, ControlView u, int steps, MutableStateView to,
                               MutableStateView trajectory) = 0;

 protected:
  ~PropagationHost() = default;
};

// Everything a low level works with; all of it outlives the low level.
struct LowLevelContext {
  const Problem& problem;
  const Decomposition& decomposition;
  RegionTree& tree;
  Rng& rng;  // the planner's: one seed fixes both layers
  PropagationHost& host;
  Real goal_bias = 0.05;  // see each low level for what it biases
  NearestKind nearest = NearestKind::kKdTree;
};

class LowLevel {
 public:
  explicit LowLevel(const LowLevelContext& context);
  virtual ~LowLevel() = default;
  LowLevel(const LowLevel&) = delete;
  LowLevel& operator=(const LowLevel&) = delete;

  virtual std::string_view name() const = 0;
  // Adds the start as the root (node 0) of an empty tree.
  Index add_root(StateView start);
  // One expansion from `region`, which holds at least one node (steps a-d above).
  Expansion expand(Index region);
  // Forgets the low level's own index; the owner clears the RegionTree.
  virtual void clear() = 0;

 protected:
  // Step a: the node to expand, for an expansion from `region`.
  virtual Index select_node(Index region) = 0;
  // Called for every node added to the tree (the root included), to index it.
  virtual void node_added(Index node) = 0;

  const Problem& problem_;
  const Decomposition& decomposition_;
  RegionTree& tree_;
  Rng& rng_;
  Real goal_bias_;

 private:
  Index add_node(Index parent, StateView x, ControlView u, int steps);
  void find_crossings(Index parent, int steps);

  PropagationHost& host_;
  // Scratch, sized once: no allocation inside expand() beyond the tree's own growth.
  std::vector<Real> u_, x_new_, trajectory_;
  std::vector<Crossing> crossings_;
};

// SyCLoP-RRT's low level. Select: x_rand is a random metric key with its (x, y) drawn uniformly
// in the region (with probability goal_bias, a sample of the goal instead), and the node is the
// nearest to x_rand in the whole tree, as OMPL's SyclopRRT does by default.
class LowLevelRrt final : public LowLevel {
 public:
  explicit LowLevelRrt(const LowLevelContext& context);
  std::string_view name() const override { return "rrt"; }
  void clear() override;

 protected:
  Index select_node(Index region) override;
  void node_added(Index node) override;

 private:
  Index nearest_in_region(Index region);

  std::unique_ptr<NearestNeighbors> nearest_;
  std::vector<Real> x_rand_, key_;
};

// SyCLoP-EST's low level. Select: a coverage cell of the region holding nodes, uniformly, then
// one of its nodes, uniformly: a node's chance is 1 / (occupied cells * nodes in its cell), i.e.
// inversely proportional to the density around it. With probability goal_bias, the region's
// node nearest the goal instead (EST has no sample to bias, so it biases the milestone).
class LowLevelEst final : public LowLevel {
 public:
  explicit LowLevelEst(const LowLevelContext& context);
  std::string_view name() const override { return "est"; }
  void clear() override;

  // How many coverage cells of `region` hold nodes (for tests and pictures).
  int occupied_cells(Index region) const { return static_cast<int>(region_cells_[region].size()); }

 protected:
  Index select_node(Index region) override;
  void node_added(Index node) override;

 private:
  std::vector<Index> cell_slot_;                  // per (region, cell): its list, or kNoIndex
  std::vector<std::vector<Index>> cell_nodes_;    // per occupied cell: its nodes
  Index cells_in_use_ = 0;                        // cell_nodes_[0, this) are in use
  std::vector<std::vector<Index>> region_cells_;  // per region: its occupied cells' lists
  std::vector<Index> region_best_;                // per region: its node nearest the goal
  std::vector<Real> region_best_distance_;
};

enum class LowLevelKind { kRrt, kEst };
std::unique_ptr<LowLevel> make_low_level(LowLevelKind kind, const LowLevelContext& context);

}  // namespace physplan::syclop
