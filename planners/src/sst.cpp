// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/planners/sst.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "physplan/settings.hpp"

namespace physplan {

void SstSettings::validate() const {
  check_range("SstSettings.goal_bias", goal_bias, 0.0, 1.0);
  check_range("SstSettings.selection_radius", selection_radius, 0.0, 1.0, true,
              " (a fraction of the metric box's diagonal)");
  check_range("SstSettings.pruning_radius", pruning_radius, 0.0, 1.0, false,
              " (a fraction of the metric box's diagonal; 0: no pruning)");
  check_at_least("SstSettings.dead_end_failures", dead_end_failures, 0);
  check_at_least("SstSettings.cost_threshold", cost_threshold, 0.0);
  check(std::isfinite(cost_threshold),
        "SstSettings.cost_threshold = " + std::to_string(cost_threshold) +
            ": expected a finite value (0: no threshold)");
}

namespace {

// The diagonal of the box the metric embedding of every in-bounds state lies in. delta_BN and
// delta_s are fractions of it (a deviation: the paper gives them in state units), so that one
// default fits the point mass and the push scenes.
Real metric_diagonal(const StateSpace& space) {
  Real sum = 0.0;
  for (int a = 0; a < space.metric_dimension(); ++a) {
    const Real side = space.metric().high(a) - space.metric().low(a);
    sum += side * side;
  }
  return std::sqrt(sum);
}

}  // namespace

Sst::Sst(const Problem& problem, const SstSettings& settings)
    : Planner(problem, validated(settings).seed),
      settings_(settings),
      path_cost_(settings.objective, settings.layout, problem.step_size(),
                 problem.state_space->dimension()),
      tree_(problem.state_space->dimension(), problem.control_space->dimension()) {
  const auto n = static_cast<std::size_t>(problem.state_space->dimension());
  const auto m = static_cast<std::size_t>(problem.control_space->dimension());
  key_dim_ = static_cast<std::size_t>(problem.state_space->metric_dimension());
  full_dim_ = key_dim_ + (problem.surroundings != nullptr
                              ? static_cast<std::size_t>(problem.surroundings->dimension())
                              : 0);
  const Real diagonal = metric_diagonal(*problem.state_space);
  delta_bn_ = settings.selection_radius * diagonal;
  delta_s_ = settings.pruning_radius * diagonal;
  x_rand_.resize(key_dim_);
  key_.resize(full_dim_);
  x_new_.resize(n);
  u_.resize(m);
  trajectory_.resize(static_cast<std::size_t>(problem.max_control_steps) * n);
  // As many nodes as the tree reserves (Tree::kInitialCapacity), so that both grow together.
  const auto nodes = static_cast<std::size_t>(Tree::kInitialCapacity);
  cost_.reserve(nodes);
  tail_.reserve(nodes);
  failures_.reserve(nodes);
  keys_.reserve(nodes * full_dim_);
  children_.reserve(nodes);
  witness_of_.reserve(nodes);
  near_.reserve(256);
}

void Sst::setup() {
  witnesses_ = make_nearest(settings_.nearest, static_cast<int>(key_dim_));
  if (full_dim_ > key_dim_) rivals_ = make_nearest(settings_.nearest, static_cast<int>(full_dim_));
  witness_key_of(problem_.start, key_);
  const Index w = add_witness(key_);
  const Index root =
      add_node(kNoIndex, problem_.start, u_, 0, 0.0, path_cost_.start(problem_.start), w);
  representative_[static_cast<std::size_t>(w)] = root;
  set_best(root, problem_.goal->distance(problem_.start));
}

StepOutcome Sst::iterate() {
  const StateSpace& space = *problem_.state_space;

  // Step 1: sample x_rand, from the goal region with probability goal_bias.
  if (problem_.goal->can_sample() && rng_.uniform01() < settings_.goal_bias)
    problem_.goal->sample_metric(rng_, x_rand_);
  else
    space.sample_metric(rng_, x_rand_);

  // Step 2: x_selected, the cheapest active node within delta_BN of x_rand (or the nearest).
  const Index x_selected = select(x_rand_);

  // Step 3: a random control for a random duration from x_selected, valid for all of it (not
  // only a prefix, as in physplan's RRT). An active node whose last extensions all failed (not
  // cut short by solve()'s time limit) is retired as a dead end (a deviation): in a push world
  // under the paper's rules a valid state can have no valid successor (a door sliding off its
  // axis fails the next step whatever the robot does), and as the one active node of its ball,
  // nearest to much of the unexplored space, it would take the selection for ever. Then the
  // cost, and the bound (a deviation, as in the authors' own implementation): with costs that
  // are never negative, a node no cheaper than the best solution cannot lead to a better one.
  problem_.control_space->sample_uniform(rng_, u_);
  const int requested = sample_steps();
  const int steps =
      propagate(tree_.state(x_selected), u_, requested, x_new_,
                {trajectory_.data(), static_cast<std::size_t>(requested) * x_new_.size()});
  const auto sel = static_cast<std::size_t>(x_selected);
  if (steps < requested) {
    if (x_selected != 0 && !deadline_cut() && ++failures_[sel] == settings_.dead_end_failures)
      retire(x_selected);
    return StepOutcome::kContinue;
  }
  failures_[sel] = 0;
  PathTail tail;
  const Real cost = cost_[sel] + path_cost_.segment(tail_[sel], u_, trajectory_, steps, tail);
  if (!(cost < best_cost_)) return StepOutcome::kContinue;

  // Step 4: a solution. It is cheaper than the last (step 3), so it is the best one: a leaf
  // outside the witnesses, where it replaces the last best. (A deviation: in the paper it
  // competes like any node, so a cheaper node just outside the goal, within delta_s of it,
  // would discard a solution; and what follows it only costs more, so it is never extended.)
  const Real goal_distance = problem_.goal->distance(x_new_);
  if (problem_.goal->is_satisfied(x_new_)) {
    set_best(add_node(x_selected, x_new_, u_, steps, cost, tail, kNoIndex), goal_distance);
    best_cost_ = cost;
    record_improvement(cost);
    mark_solved();
    const bool good_enough = settings_.cost_threshold > 0.0 && cost <= settings_.cost_threshold;
    return good_enough ? StepOutcome::kSolved : StepOutcome::kContinue;
  }

  // Step 5: locally the best? The nearest witness within delta_s, or x_new as a new witness.
  witness_key_of(x_new_, key_);
  Index witness = (rivals_ ? *rivals_ : *witnesses_).nearest(key_);
  const bool is_new_witness = squared_distance(witness_key(witness), key_) > delta_s_ * delta_s_;
  if (!is_new_witness) {
    const Index peer = representative(witness);
    if (peer != kNoIndex && !(cost < cost_[static_cast<std::size_t>(peer)]))
      return StepOutcome::kContinue;
  }

  // Step 6: x_new represents the witness; the old representative turns inactive and is deleted
  // with its ancestors while each is an inactive leaf.
  if (is_new_witness) witness = add_witness(key_);
  const Index peer = representative(witness);
  const Index x_new = add_node(x_selected, x_new_, u_, steps, cost, tail, witness);
  representative_[static_cast<std::size_t>(witness)] = x_new;
  if (peer != kNoIndex) prune_from(peer);
  if (!solved() && goal_distance < best_distance_) set_best(x_new, goal_distance);
  return StepOutcome::kContinue;
}

// Every active node is the representative of a witness within delta_s of it (in the metric too,
// which is a part of the witnesses' keys). So the active nodes within delta_BN of x_rand are
// representatives of witnesses within delta_BN + delta_s; and an active node at distance d from
// x_rand is the nearest one if every witness within d + delta_s has been looked at. If w, the
// witness nearest x_rand (at distance d_w), has a representative, that is d_w + 2 delta_s; a
// witness whose representative was retired (step 3) may make the search look farther.
// Ties go to the smallest id, so the answer does not depend on the nearest-neighbour structure.
// (A deviation: the paper keeps the active nodes in a structure of their own; the witnesses'
// answers are the same, exactly. Step 5's query, with surroundings, uses a second structure over
// the whole keys.)
Index Sst::select(StateView x_rand) {
  const Index w_near = witnesses_->nearest(x_rand);
  const Real d_near = std::sqrt(squared_distance(witness_key(w_near).first(key_dim_), x_rand));
  const Real bn2 = delta_bn_ * delta_bn_;
  Real radius = std::max(delta_bn_ + delta_s_, d_near + 2.0 * delta_s_);
  for (;;) {  // ends: the root is always active
    near_.clear();
    witnesses_->within(x_rand, radius, near_);
    Index nearest = kNoIndex, cheapest = kNoIndex;
    Real nearest_d2 = std::numeric_limits<Real>::infinity(), cheapest_cost = nearest_d2;
    for (const Index w : near_) {
      const Index x = representative(w);
      if (x == kNoIndex) continue;
      const Real d2 = key_distance2(x, x_rand);
      if (d2 < nearest_d2 || (d2 == nearest_d2 && x < nearest)) {
        nearest = x;
        nearest_d2 = d2;
      }
      const Real c = cost_[static_cast<std::size_t>(x)];
      if (d2 <= bn2 && (c < cheapest_cost || (c == cheapest_cost && x < cheapest))) {
        cheapest = x;
        cheapest_cost = c;
      }
    }
    if (cheapest != kNoIndex) return cheapest;
    if (nearest != kNoIndex && std::sqrt(nearest_d2) + delta_s_ <= radius) return nearest;
    radius = nearest != kNoIndex ? std::sqrt(nearest_d2) + delta_s_ : 2.0 * radius;
  }
}

Index Sst::add_node(Index parent, StateView x, ControlView u, int steps, Real cost,
                    const PathTail& tail, Index witness) {
  const Index id = parent == kNoIndex ? tree_.add_root(x) : tree_.add(parent, x, u, steps);
  const auto i = static_cast<std::size_t>(id);
  if (i == cost_.size()) {  // a new slot; else a removed node's slot is reused
    cost_.emplace_back();
    tail_.emplace_back();
    failures_.emplace_back();
    keys_.resize(keys_.size() + key_dim_);
    children_.emplace_back();
    witness_of_.emplace_back();
  }
  cost_[i] = cost;
  tail_[i] = tail;
  witness_key_of(x, {keys_.data() + i * full_dim_, full_dim_});
  children_[i] = 0;
  failures_[i] = 0;
  witness_of_[i] = witness;
  if (parent != kNoIndex) ++children_[static_cast<std::size_t>(parent)];
  counters_.tree_size = tree_.node_count();
  return id;
}

Index Sst::add_witness(StateView key) {
  const auto w = static_cast<Index>(representative_.size());
  witness_keys_.insert(witness_keys_.end(), key.begin(), key.end());
  representative_.push_back(kNoIndex);
  witnesses_->add(key.first(key_dim_), w);
  if (rivals_) rivals_->add(key, w);
  return w;
}

// A witness's key: the state's metric and, where the problem has them, its surroundings (a
// deviation; a push world: every movable body's position), so that a state with a cube pushed
// aside is no rival of one with the cube still in the way and pruning keeps a push's progress.
// The selection (step 2) measures the metric alone.
void Sst::witness_key_of(StateView x, MutableStateView key) const {
  problem_.state_space->to_metric(x, key.first(key_dim_));
  if (problem_.surroundings != nullptr) problem_.surroundings->project(x, key.subspan(key_dim_));
}

// Deletes `node` and then its ancestors, while each is an inactive leaf. The root is the
// representative of its witness for ever (no path is cheaper than the empty one), so it stays.
void Sst::prune_from(Index node) {
  while (node != kNoIndex && children_[static_cast<std::size_t>(node)] == 0 && !is_active(node)) {
    const Index parent = tree_.parent(node);
    tree_.remove(node);
    ++nodes_pruned_;
    --children_[static_cast<std::size_t>(parent)];
    node = parent;
  }
  counters_.tree_size = tree_.node_count();
}

// A dead end leaves its witness without a representative (the next node to reach the ball
// takes it, whatever its cost) and turns inactive: pruned if it is a leaf.
void Sst::retire(Index node) {
  representative_[static_cast<std::size_t>(witness_of(node))] = kNoIndex;
  ++dead_ends_;
  prune_from(node);
}

// The result's node counts as one more child of its own, so that pruning keeps its path (a
// deviation: the paper may prune it).
void Sst::set_best(Index node, Real goal_distance) {
  const Index old = best_node_;
  best_node_ = node;
  best_distance_ = goal_distance;
  ++children_[static_cast<std::size_t>(node)];
  if (old == kNoIndex) return;
  --children_[static_cast<std::size_t>(old)];
  prune_from(old);
}

// The metric distance (squared) of a node to a metric key.
Real Sst::key_distance2(Index node, StateView key) const {
  return squared_distance({keys_.data() + static_cast<std::size_t>(node) * full_dim_, key_dim_},
                          key);
}

void Sst::reset() {
  tree_.clear();
  if (witnesses_) witnesses_->clear();
  if (rivals_) rivals_->clear();
  cost_.clear();
  tail_.clear();
  failures_.clear();
  keys_.clear();
  children_.clear();
  witness_of_.clear();
  witness_keys_.clear();
  representative_.clear();
  best_node_ = kNoIndex;
  best_distance_ = 0.0;
  best_cost_ = std::numeric_limits<Real>::infinity();
  nodes_pruned_ = 0;
  dead_ends_ = 0;
}

ControlPath Sst::best_path(Real& goal_distance) const {
  goal_distance = best_distance_;
  if (best_node_ == kNoIndex) return {};
  return tree_.path_to(best_node_, problem_.step_size());
}

}  // namespace physplan
