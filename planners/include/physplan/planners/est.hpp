// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Kinodynamic EST (expansive-spaces tree): expand a milestone chosen with probability inversely
/// proportional to how many milestones lie near it, so that the tree keeps pushing into the parts
/// of the space it has barely visited.
///
/// D. Hsu, J.-C. Latombe and R. Motwani, "Path planning in expansive configuration spaces", ICRA
/// 1997; D. Hsu, R. Kindel, J.-C. Latombe and S. Rock, "Randomized kinodynamic motion planning
/// with moving obstacles", IJRR 21(3), 2002; as described in Muhayyuddin, Akbari and Rosell, 2015.
///
/// One iteration (step()):
///   1. Select a milestone m: with probability goal_bias the next goal candidate, else with
///      probability 1 / (milestones around m) (EstDensity, est_density.hpp).
///   2. Apply a random control for a random duration from m; a goal-biased expansion keeps the
///      best of goal_control_samples controls, the end nearest the goal.
///   3. Keep the valid prefix as a milestone x_new if it lasts min_control_steps. A goal candidate
///      none of whose controls lasted is dropped; one that moved goes back in turn.
///   4. Endgame: stop as soon as x_new lies in the goal region.
///
/// Deviations from the paper:
///   - Neighbours are counted on a grid over a projection (m's cell and its 2k axis-neighbours),
///     not in a ball in configuration x time, so that updates and draws are logarithmic.
///   - A goal bias (the paper's endgame region does the goal's work): the kGoalCandidates
///     milestones nearest the goal, taken in turn (CloseSamples, as OMPL's KPIECE1).
///   - No valid-state sampler: a milestone is only ever the end of a valid propagation.
#pragma once

#include <cstdint>
#include <vector>

#include "physplan/grid.hpp"
#include "physplan/planner.hpp"
#include "physplan/planners/close_samples.hpp"
#include "physplan/planners/est_density.hpp"
#include "physplan/tree.hpp"

namespace physplan {

/// EST's settings, with their defaults.
struct EstSettings {
  Real goal_bias = 0.05;         ///< probability of expanding a milestone near the goal, in [0, 1]
  int goal_control_samples = 4;  ///< controls tried in a goal-biased expansion, >= 1
  int cells_per_axis = 20;       ///< density grid: cells per projected axis, in [1, 100000]
  std::uint64_t seed = 1;        ///< the planner's random generator

  /// Throws std::invalid_argument naming the field.
  void validate() const;
};

/// What EST did, beyond the common counters. Always on.
struct EstCounters {
  std::int64_t density_selections = 0;  ///< milestones drawn by the density weights
  std::int64_t goal_selections = 0;     ///< goal-biased expansions
  std::int64_t short_expansions = 0;    ///< propagations shorter than min_control_steps (dropped)
  std::int64_t goal_dead_ends = 0;      ///< goal candidates dropped: no control from them lasted
};

/// Kinodynamic EST; est.hpp gives the paper, the steps and the deviations.
class Est final : public Planner {
 public:
  /// Throws std::invalid_argument naming the field if `settings` are out of range.
  Est(const Problem& problem, const EstSettings& settings = {});
  std::string_view name() const override { return "est"; }

  /// The settings, EST's own counters and the tree of milestones.
  ///@{
  const EstSettings& settings() const { return settings_; }
  const EstCounters& est_counters() const { return est_counters_; }
  const Tree& tree() const { return tree_; }
  ///@}
  const Tree* exploration_tree() const override { return &tree_; }
  /// The density estimate of step 1 and its grid, for tests and pictures.
  ///@{
  const EstDensity& density() const { return density_; }
  const Grid& grid() const { return density_.grid(); }
  ///@}
  /// The density cell of milestone `node`, and what the density estimate holds for a cell.
  ///@{
  Index cell_of(Index node) const { return density_.cell_of(node); }
  Index milestones_in(Index cell) const { return density_.milestones_in(cell); }
  Index neighbourhood_count(Index cell) const { return density_.neighbourhood_count(cell); }
  ///@}
  /// The probability that one density selection draws `cell` (the sum over its milestones).
  Real cell_probability(Index cell) const { return density_.cell_probability(cell); }
  /// How many density selections drew `cell` so far.
  std::int64_t cell_selections(Index cell) const { return density_.cell_selections(cell); }

 protected:
  void setup() override;
  StepOutcome iterate() override;
  void reset() override;
  ControlPath best_path(Real& goal_distance) const override;

 private:
  void add_milestone(Index parent, StateView x, ControlView u, int steps);

  EstSettings settings_;
  EstCounters est_counters_;
  Tree tree_;
  EstDensity density_;  ///< the milestones' cells and the weights of step 1
  /// Step 1's goal bias: enough candidates to back out of a dead end or two.
  static constexpr std::size_t kGoalCandidates = 8;
  CloseSamples goal_candidates_{kGoalCandidates};
  Index best_node_ = kNoIndex;  ///< the milestone nearest the goal so far
  Real best_distance_ = 0.0;
  // Scratch space, sized once: no allocation inside step() (except when the tree grows).
  std::vector<Real> projected_;
  ControlTrials trials_;  ///< x_new and u of step 2
};

}  // namespace physplan
