// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/planners/syclop/low_level.hpp"

#include <algorithm>
#include <limits>

namespace physplan::syclop {

void RegionTree::clear() {
  tree.clear();
  location.clear();
  goal_distance.clear();
  for (std::vector<Index>& nodes : region_nodes) nodes.clear();
}

// ---------------------------------------------------------------------------------------------
// LowLevel: the expansion both low levels share

LowLevel::LowLevel(const LowLevelContext& context)
    : problem_(context.problem),
      decomposition_(context.decomposition),
      tree_(context.tree),
      rng_(context.rng),
      goal_bias_(context.goal_bias),
      host_(context.host) {
  const auto n = static_cast<std::size_t>(problem_.state_space->dimension());
  u_.resize(static_cast<std::size_t>(problem_.control_space->dimension()));
  x_new_.resize(n);
  trajectory_.resize(n * static_cast<std::size_t>(problem_.max_control_steps));
  crossings_.reserve(static_cast<std::size_t>(problem_.max_control_steps));
}

Index LowLevel::add_root(StateView start) {
  const Index root = tree_.tree.add_root(start);
  tree_.location.push_back(decomposition_.locate(start));
  tree_.goal_distance.push_back(problem_.goal->distance(start));
  tree_.region_nodes[tree_.location[root].region].push_back(root);
  node_added(root);
  return root;
}

Expansion LowLevel::expand(Index region) {
  // Step a: the node to expand (RRT or EST).
  const Index parent = select_node(region);

  // Step b: a random control for a random duration, keeping the states along the way.
  problem_.control_space->sample_uniform(rng_, u_);
  const int steps =
      static_cast<int>(rng_.uniform_int(problem_.min_control_steps, problem_.max_control_steps));
  const std::size_t n = x_new_.size();
  const int valid =
      host_.propagate_motion(tree_.tree.state(parent), u_, steps, x_new_,
                             {trajectory_.data(), n * static_cast<std::size_t>(steps)});

  // Step c: keep x_new if the motion lasted long enough.
  Expansion expansion;
  if (valid < problem_.min_control_steps) return expansion;
  expansion.node = add_node(parent, x_new_, u_, valid);
  expansion.where = tree_.location[expansion.node];

  // Step d: the region boundaries the motion crossed, from the states along it.
  find_crossings(parent, valid);
  expansion.crossings = crossings_;
  return expansion;
}

Index LowLevel::add_node(Index parent, StateView x, ControlView u, int steps) {
  const Index node = tree_.tree.add(parent, x, u, steps);
  tree_.location.push_back(decomposition_.locate(x));
  tree_.goal_distance.push_back(problem_.goal->distance(x));
  tree_.region_nodes[tree_.location[node].region].push_back(node);
  node_added(node);
  return node;
}

void LowLevel::find_crossings(Index parent, int steps) {
  crossings_.clear();
  const std::size_t n = x_new_.size();
  Index previous = tree_.location[parent].region;
  for (int j = 0; j < steps; ++j) {
    const Location here =
        decomposition_.locate(StateView{trajectory_.data() + static_cast<std::size_t>(j) * n, n});
    if (here.region == previous) continue;
    crossings_.push_back({previous, here.region, here.cell});
    previous = here.region;
  }
}

// ---------------------------------------------------------------------------------------------
// LowLevelRrt

LowLevelRrt::LowLevelRrt(const LowLevelContext& context)
    : LowLevel(context),
      nearest_(make_nearest(context.nearest, context.problem.state_space->metric_dimension())) {
  x_rand_.resize(static_cast<std::size_t>(problem_.state_space->metric_dimension()));
  key_.resize(x_rand_.size());
}

Index LowLevelRrt::select_node(Index region) {
  // With probability goal_bias, x_rand is a sample of the goal region.
  if (problem_.goal->can_sample() && rng_.uniform01() < goal_bias_) {
    problem_.goal->sample_metric(rng_, x_rand_);
    return nearest_->nearest(x_rand_);
  }
  // Otherwise a random metric key whose (x, y) lies in `region`.
  problem_.state_space->sample_metric(rng_, x_rand_);
  if (!decomposition_.can_use_metric_keys()) return nearest_in_region(region);
  const Point low = decomposition_.region_low(region), high = decomposition_.region_high(region);
  const Point p{rng_.uniform(low[0], high[0]), rng_.uniform(low[1], high[1])};
  decomposition_.write_point_to_metric(p, x_rand_);
  return nearest_->nearest(x_rand_);
}

void LowLevelRrt::node_added(Index node) {
  problem_.state_space->to_metric(tree_.tree.state(node), key_);
  nearest_->add(key_, node);
}

// The fallback when the region's (x, y) cannot be written into a metric key: the region's node
// nearest to the (unconstrained) x_rand, by a linear scan.
Index LowLevelRrt::nearest_in_region(Index region) {
  Index best = kNoIndex;
  Real best_d2 = std::numeric_limits<Real>::infinity();
  for (const Index node : tree_.region_nodes[region]) {
    problem_.state_space->to_metric(tree_.tree.state(node), key_);
    const Real d2 = squared_distance(key_, x_rand_);
    if (d2 < best_d2) {
      best_d2 = d2;
      best = node;
    }
  }
  return best;
}

void LowLevelRrt::clear() { nearest_->clear(); }

// ---------------------------------------------------------------------------------------------
// LowLevelEst

LowLevelEst::LowLevelEst(const LowLevelContext& context)
    : LowLevel(context),
      cell_slot_(static_cast<std::size_t>(decomposition_.region_count()) *
                     static_cast<std::size_t>(decomposition_.cells_per_region()),
                 kNoIndex),
      region_cells_(static_cast<std::size_t>(decomposition_.region_count())),
      region_best_(static_cast<std::size_t>(decomposition_.region_count()), kNoIndex),
      region_best_distance_(static_cast<std::size_t>(decomposition_.region_count()), 0.0) {}

Index LowLevelEst::select_node(Index region) {
  // With probability goal_bias, the region's node nearest the goal.
  if (rng_.uniform01() < goal_bias_) return region_best_[region];
  // Otherwise a sparse spot: an occupied cell uniformly, then one of its nodes uniformly.
  const std::vector<Index>& cells = region_cells_[region];
  const std::vector<Index>& nodes = cell_nodes_[cells[static_cast<std::size_t>(
      rng_.uniform_int(0, static_cast<std::int64_t>(cells.size()) - 1))]];
  return nodes[static_cast<std::size_t>(
      rng_.uniform_int(0, static_cast<std::int64_t>(nodes.size()) - 1))];
}

void LowLevelEst::node_added(Index node) {
  const Location where = tree_.location[node];
  Index& slot = cell_slot_[static_cast<std::size_t>(where.region) *
                               static_cast<std::size_t>(decomposition_.cells_per_region()) +
                           static_cast<std::size_t>(where.cell)];
  if (slot == kNoIndex) {
    slot = cells_in_use_++;
    if (static_cast<std::size_t>(slot) == cell_nodes_.size())
      cell_nodes_.emplace_back();
    else
      cell_nodes_[static_cast<std::size_t>(slot)].clear();  // a list kept from before a restart
    region_cells_[where.region].push_back(slot);
  }
  cell_nodes_[slot].push_back(node);
  const Real d = tree_.goal_distance[node];
  if (region_best_[where.region] == kNoIndex || d < region_best_distance_[where.region]) {
    region_best_[where.region] = node;
    region_best_distance_[where.region] = d;
  }
}

void LowLevelEst::clear() {
  std::fill(cell_slot_.begin(), cell_slot_.end(), kNoIndex);
  cells_in_use_ = 0;  // the lists keep their capacity: a restart (step 6) allocates nothing
  for (std::vector<Index>& cells : region_cells_) cells.clear();
  std::fill(region_best_.begin(), region_best_.end(), kNoIndex);
}

// ---------------------------------------------------------------------------------------------

std::unique_ptr<LowLevel> make_low_level(LowLevelKind kind, const LowLevelContext& context) {
  switch (kind) {
    case LowLevelKind::kRrt: return std::make_unique<LowLevelRrt>(context);
    case LowLevelKind::kEst: return std::make_unique<LowLevelEst>(context);
  }
  throw std::invalid_argument("syclop::make_low_level: unknown LowLevelKind");
}

}  // namespace physplan::syclop
