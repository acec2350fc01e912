// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/planners/syclop/low_level.hpp"

#include <algorithm>

namespace physplan::syclop {

Index RegionTree::add(Index parent, StateView x, ControlView u, int steps, Location where,
                      Real distance) {
  const Index node = parent == kNoIndex ? tree.add_root(x) : tree.add(parent, x, u, steps);
  location.push_back(where);
  goal_distance.push_back(distance);
  region_nodes[where.region].push_back(node);
  return node;
}

void RegionTree::clear() {
  tree.clear();
  location.clear();
  goal_distance.clear();
  for (std::vector<Index>& nodes : region_nodes) nodes.clear();
}

namespace {

class LowLevelRrt final : public LowLevel {
 public:
  explicit LowLevelRrt(const LowLevelContext& context)
      : context_(context),
        nearest_(make_nearest(context.nearest, context.problem.state_space->metric_dimension())),
        x_rand_(static_cast<std::size_t>(context.problem.state_space->metric_dimension())),
        key_(x_rand_.size()) {}

  Index select_node(Index region) override {
    const Problem& problem = context_.problem;
    Rng& rng = context_.rng;
    if (problem.goal->can_sample() && rng.uniform01() < context_.goal_bias) {
      problem.goal->sample_metric(rng, x_rand_);  // with probability goal_bias, a goal sample
    } else {
      problem.state_space->sample_metric(rng, x_rand_);  // else a random key with (x, y) in region
      const Point low = context_.decomposition.region_low(region);
      const Point high = context_.decomposition.region_high(region);
      context_.decomposition.write_to_metric(
          {rng.uniform(low[0], high[0]), rng.uniform(low[1], high[1])}, x_rand_);
    }
    return nearest_->nearest(x_rand_);
  }

  void node_added(Index node) override {
    context_.problem.state_space->to_metric(context_.tree.tree.state(node), key_);
    nearest_->add(key_, node);
  }

  void clear() override { nearest_->clear(); }

 private:
  LowLevelContext context_;
  std::unique_ptr<NearestNeighbours> nearest_;
  std::vector<Real> x_rand_, key_;
};

// SyCLoP-EST: an occupied cell of the region, then one of its nodes, each uniformly (a node's
// chance: 1 / (occupied cells * nodes in its cell)); goal bias: the node nearest the goal.
class LowLevelEst final : public LowLevel {
 public:
  explicit LowLevelEst(const LowLevelContext& context)
      : context_(context),
        cell_nodes_(static_cast<std::size_t>(context.decomposition.region_count()) *
                    static_cast<std::size_t>(context.decomposition.cells_per_region())),
        region_cells_(static_cast<std::size_t>(context.decomposition.region_count())),
        region_best_(region_cells_.size(), kNoIndex) {}

  Index select_node(Index region) override {
    Rng& rng = context_.rng;
    if (rng.uniform01() < context_.goal_bias) return region_best_[region];
    const std::vector<std::size_t>& cells = region_cells_[region];
    const std::vector<Index>& nodes =
        cell_nodes_[cells[static_cast<std::size_t>(rng.uniform_int(0, std::ssize(cells) - 1))]];
    return nodes[static_cast<std::size_t>(rng.uniform_int(0, std::ssize(nodes) - 1))];
  }

  void node_added(Index node) override {
    const Location where = context_.tree.location[node];
    const std::size_t cell =
        static_cast<std::size_t>(where.region * context_.decomposition.cells_per_region()) +
        static_cast<std::size_t>(where.cell);
    std::vector<Index>& nodes = cell_nodes_[cell];
    if (nodes.empty()) region_cells_[where.region].push_back(cell);
    nodes.push_back(node);
    Index& best = region_best_[where.region];
    const std::vector<Real>& distance = context_.tree.goal_distance;
    if (best == kNoIndex || distance[node] < distance[best]) best = node;
  }

  // The lists keep their capacity: a restart (step 6) allocates nothing.
  void clear() override {
    for (std::vector<std::size_t>& cells : region_cells_) {
      for (const std::size_t cell : cells) cell_nodes_[cell].clear();
      cells.clear();
    }
    std::fill(region_best_.begin(), region_best_.end(), kNoIndex);
  }

 private:
  LowLevelContext context_;
  std::vector<std::vector<Index>> cell_nodes_;          // per (region, coverage cell): its nodes
  std::vector<std::vector<std::size_t>> region_cells_;  // per region: its occupied cells
  std::vector<Index> region_best_;                      // per region: its node nearest the goal
};

}  // namespace

std::unique_ptr<LowLevel> make_low_level(LowLevelKind kind, const LowLevelContext& context) {
  if (kind == LowLevelKind::kRrt) return std::make_unique<LowLevelRrt>(context);
  return std::make_unique<LowLevelEst>(context);
}

}  // namespace physplan::syclop
