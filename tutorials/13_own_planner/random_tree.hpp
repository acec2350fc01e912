// SPDX-License-Identifier: BSD-3-Clause
// Tutorial 13's planner, the random tree, and its registration as "my-random-tree": used by the
// tutorial's program (main.cpp) and by my_bench/, the paper benchmark with it in.
#pragma once

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "physplan/planner.hpp"
#include "physplan/planners/registry.hpp"

using physplan::ControlPath;
using physplan::Index;
using physplan::kNoIndex;
using physplan::Real;
using physplan::StepOutcome;

// [tutorial:header]
// A random tree: grow a tree from the start by applying a random control, for a random
// duration, from a node chosen at random, until a node reaches the goal.
//
// The textbook baseline of sampling-based planning; RRT (LaValle 1998) was introduced as its
// improvement, choosing the node nearest a random sample instead (the "Voronoi bias").
//
// One iteration (step()):
//   1. Choose a node: with probability goal_bias the node nearest the goal; else a node drawn
//      uniformly and kept with probability 1 / (1 + child_weight * children), else redrawn.
//   2. Apply a random control u for a random duration (min..max steps) from it.
//   3. Keep the valid prefix as a new node, if it lasts at least min steps.
//   4. Stop if the new node satisfies the goal.
struct RandomTreeSettings {
  Real goal_bias = 0.05;    // probability of expanding the node nearest the goal, in [0, 1]
  Real child_weight = 1.0;  // how much children discourage a node, >= 0 (0: uniform)
  std::uint64_t seed = 1;   // the planner's random generator

  // Throws std::invalid_argument naming the field.
  void validate() const {
    if (!(goal_bias >= 0.0 && goal_bias <= 1.0))
      throw std::invalid_argument("RandomTreeSettings.goal_bias = " + std::to_string(goal_bias) +
                                  ": expected a value in [0, 1]");
    if (!(child_weight >= 0.0))
      throw std::invalid_argument(
          "RandomTreeSettings.child_weight = " + std::to_string(child_weight) + ": expected >= 0");
  }
};
// [/tutorial:header]

// [tutorial:class]
class RandomTree final : public physplan::Planner {
 public:
  RandomTree(const physplan::Problem& problem, const RandomTreeSettings& settings = {})
      : Planner(problem, validated(settings).seed),
        settings_(settings),
        tree_(problem.state_space->dimension(), problem.control_space->dimension()),
        x_new_(static_cast<std::size_t>(problem.state_space->dimension())),
        u_(static_cast<std::size_t>(problem.control_space->dimension())) {}
  std::string_view name() const override { return "my-random-tree"; }
  const physplan::Tree& tree() const { return tree_; }
  const physplan::Tree* exploration_tree() const override { return &tree_; }

 protected:
  // What every planner implements (the base class calls them): setup() plants the root, before
  // the first iteration and again after clear(); iterate() is one iteration; reset() forgets the
  // tree (clear() also resets the counters and the generator); best_path() is the path to the
  // node nearest the goal.
  void setup() override;
  StepOutcome iterate() override;
  void reset() override;
  ControlPath best_path(Real& goal_distance) const override;

 private:
  static const RandomTreeSettings& validated(const RandomTreeSettings& s) {
    s.validate();  // before the base class is built: bad settings never make a planner
    return s;
  }
  Index choose_node();
  void add_node(Index parent, int steps);

  RandomTreeSettings settings_;
  physplan::Tree tree_;         // states, controls, durations and parents, as flat arrays
  std::vector<int> children_;   // children_[i]: how many children node i has
  Index best_node_ = kNoIndex;  // the node nearest the goal so far
  Real best_distance_ = 0.0;
  std::vector<Real> x_new_, u_;  // scratch, sized once: step() allocates only as the tree grows
};
// [/tutorial:class]

// [tutorial:methods]
inline void RandomTree::setup() {
  tree_.add_root(problem_.start);
  children_.assign(1, 0);
  best_node_ = 0;
  best_distance_ = problem_.goal->distance(problem_.start);
  counters_.tree_size = 1;
}

inline StepOutcome RandomTree::iterate() {
  // Step 1: choose the node to expand.
  const Index from = choose_node();

  // Step 2: a random control for a random duration. propagate() keeps the counters true.
  problem_.control_space->sample_uniform(rng_, u_);
  const int steps = propagate(tree_.state(from), u_, sample_steps(), x_new_);

  // Step 3: keep the valid prefix, if it lasts at least min_control_steps.
  if (steps < problem_.min_control_steps) return StepOutcome::kContinue;
  add_node(from, steps);

  // Step 4: stop once the new node satisfies the goal.
  return problem_.goal->is_satisfied(x_new_) ? StepOutcome::kSolved : StepOutcome::kContinue;
}

inline Index RandomTree::choose_node() {
  if (rng_.uniform01() < settings_.goal_bias) return best_node_;
  // Rejection sampling: draw a node uniformly, keep it with probability 1 / (1 + w c). Most
  // nodes of a tree are leaves (c = 0), so a draw is kept after about two tries.
  while (true) {
    const auto i = static_cast<Index>(rng_.uniform_int(0, tree_.size() - 1));
    if (rng_.uniform01() * (1.0 + settings_.child_weight * children_[i]) < 1.0) return i;
  }
}

inline void RandomTree::add_node(Index parent, int steps) {
  const Index id = tree_.add(parent, x_new_, u_, steps);
  children_.push_back(0);
  ++children_[parent];
  counters_.tree_size = tree_.size();
  const Real d = problem_.goal->distance(x_new_);
  if (d < best_distance_) {
    best_node_ = id;
    best_distance_ = d;
  }
}

inline void RandomTree::reset() {
  tree_.clear();
  children_.clear();
  best_node_ = kNoIndex;
  best_distance_ = 0.0;
}

inline ControlPath RandomTree::best_path(Real& goal_distance) const {
  goal_distance = best_distance_;
  if (best_node_ == kNoIndex) return {};
  return tree_.path_to(best_node_, problem_.step_size());
}
// [/tutorial:methods]

// [tutorial:register]
// Registers it under a name, with a factory that reads its settings from text. Names starting
// with "my-" are left out of physplan-bench's default list of planners.
inline void register_random_tree() {
  physplan::register_planner(
      {"my-random-tree", "random tree: expand a random node, preferring nodes with few children",
       [](const physplan::Problem& problem,
          physplan::Parameters& p) -> std::unique_ptr<physplan::Planner> {
         RandomTreeSettings s;
         s.goal_bias = p.get_real("goal_bias", s.goal_bias);
         s.child_weight = p.get_real("child_weight", s.child_weight);
         s.seed = p.get_seed("seed", s.seed);
         p.reject_unknown();  // a misspelt setting is an error, not a silent default
         return std::make_unique<RandomTree>(problem, s);
       }});
}
// [/tutorial:register]
