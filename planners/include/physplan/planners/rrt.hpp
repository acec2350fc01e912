// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Kinodynamic RRT: grow a tree from the start by applying random controls from the node nearest
/// to a random sample, until a node reaches the goal.
///
/// S. M. LaValle and J. J. Kuffner, "Randomized kinodynamic planning", International Journal of
/// Robotics Research 20(5), 2001; as described in section 2 of Muhayyuddin, Akbari and Rosell,
/// "Physics-based motion planning: evaluation criteria and benchmarking", ROBOT 2015.
///
/// One iteration (step()):
///   1. Sample x_rand: with probability goal_bias from the goal region, else uniformly.
///   2. Find x_near, the tree node nearest to x_rand.
///   3. Apply a random control u for a random duration (min..max steps) from x_near; with
///      control_samples = k > 1, try k controls and keep the one whose end is nearest x_rand.
///   4. Keep the valid prefix as x_new, if it lasts at least min steps, as a child of x_near.
///   5. Stop if x_new satisfies the goal.
///
/// Deviations from the paper:
///   - The paper keeps "the configuration nearest to q_near" among those reached; we keep the end
///     of the control nearest to x_rand (as OMPL's RRT and the LaValle-Kuffner paper do).
///   - Distances are Euclidean in the state space's metric embedding, and nearest neighbours come
///     from a k-d tree (exact, like the linear scan, only faster).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "physplan/nearest.hpp"
#include "physplan/planner.hpp"
#include "physplan/tree.hpp"

namespace physplan {

/// RRT's settings, with their defaults.
struct RrtSettings {
  Real goal_bias = 0.05;                       ///< probability of sampling the goal, in [0, 1]
  int control_samples = 1;                     ///< k controls tried per iteration, >= 1
  NearestKind nearest = NearestKind::kKdTree;  ///< kd-tree or linear scan (same answers)
  std::uint64_t seed = 1;                      ///< the planner's random generator

  /// Throws std::invalid_argument naming the field.
  void validate() const;
};

/// Kinodynamic RRT; rrt.hpp gives the paper, the steps and the deviations.
class Rrt final : public Planner {
 public:
  /// Throws std::invalid_argument naming the field if `settings` are out of range.
  Rrt(const Problem& problem, const RrtSettings& settings = {});
  std::string_view name() const override { return "rrt"; }

  /// The settings and the tree.
  ///@{
  const RrtSettings& settings() const { return settings_; }
  const Tree& tree() const { return tree_; }
  ///@}
  const Tree* exploration_tree() const override { return &tree_; }

 protected:
  void setup() override;
  StepOutcome iterate() override;
  void reset() override;
  ControlPath best_path(Real& goal_distance) const override;

 private:
  void add_node(Index parent, StateView x, ControlView u, int steps);

  RrtSettings settings_;
  Tree tree_;
  std::unique_ptr<NearestNeighbours> nearest_;
  Index best_node_ = kNoIndex;  ///< the node nearest the goal so far
  Real best_distance_ = 0.0;
  // Scratch space, sized once: no allocation inside step().
  std::vector<Real> x_rand_, key_;
  ControlTrials trials_;  ///< x_new and u of step 3
};

}  // namespace physplan
