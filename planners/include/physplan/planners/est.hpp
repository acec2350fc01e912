// SPDX-License-Identifier: BSD-3-Clause
// Kinodynamic EST (expansive-spaces tree): grow a tree of milestones, each time expanding a
// milestone chosen with probability inversely proportional to how many milestones lie near it, so
// that the tree keeps pushing into the parts of the space it has barely visited.
//
// D. Hsu, R. Kindel, J.-C. Latombe and S. Rock, "Randomized kinodynamic motion planning with
// moving obstacles", International Journal of Robotics Research 21(3), 2002; D. Hsu, J.-C.
// Latombe and R. Motwani, "Path planning in expansive configuration spaces", ICRA 1997; as
// described in section 2 of Muhayyuddin, Akbari and Rosell, ROBOT 2015.
//
// How density is estimated: a Grid over problem.coverage_projection() (the robot's x, y), cells of
// 1/cells_per_axis of the projection's extent per axis. The neighbours of a milestone m are the
// milestones in m's cell and in its 2k axis-neighbour cells; m has weight w(m) = 1 / neighbours.
// All milestones of a cell c share that weight, so c is drawn with weight W(c) = count(c) /
// neighbours(c) (a Fenwick tree over cells: O(log cells) per draw and per update), and then a
// milestone uniformly inside c. Adding a milestone changes W for its cell and the 2k around it.
// The estimate and the draw are EstDensity (est_density.hpp).
//
// One iteration (step()):
//   1. Select a milestone m: with probability goal_bias one of the few nearest the goal, else by
//      the density weights w(m) above.
//   2. Apply a random control u for a random duration (min..max steps) from m; a goal-biased
//      expansion tries goal_control_samples controls and keeps the end nearest the goal.
//   3. Keep the valid prefix as a new milestone x_new, if it lasts at least min_control_steps.
//   4. Endgame: stop as soon as x_new lies in the goal region.
//
// Deviations from the paper:
//   - The paper counts neighbours within a ball of a fixed radius in the configuration x time
//     space; we count them on a grid over a projection (the cell and its axis-neighbours), which
//     makes every update and draw logarithmic instead of a scan of the tree.
//   - The paper's EST has no goal bias (its endgame region does the goal's work); ours expands the
//     milestone nearest the goal with the best of a few controls, with probability goal_bias. It
//     keeps the 8 milestones nearest the goal, takes turns among them (as OMPL's KPIECE1 does with
//     its close samples), and drops one once none of its controls lasts (e.g. it is heading into
//     a wall too fast to stop), so the bias backs out of dead ends.
//   - No valid-state sampler: a milestone is only ever the end of a valid propagation (OMPL's EST
//     spends most of its time sampling states near the milestone and steering towards them).
#pragma once

#include <cstdint>
#include <vector>

#include "physplan/grid.hpp"
#include "physplan/planner.hpp"
#include "physplan/planners/est_density.hpp"
#include "physplan/tree.hpp"

namespace physplan {

struct EstSettings {
  Real goal_bias = 0.05;         // probability of expanding a milestone near the goal, in [0, 1]
  int goal_control_samples = 4;  // controls tried in a goal-biased expansion, >= 1
  int cells_per_axis = 20;       // density grid: cells per projected axis, in [1, 100000]
  std::uint64_t seed = 1;        // the planner's random generator

  // Throws std::invalid_argument naming the field.
  void validate() const;
};

// What EST did, beyond the common counters. Always on.
struct EstStats {
  std::int64_t density_selections = 0;  // milestones drawn by the density weights
  std::int64_t goal_selections = 0;     // goal-biased expansions
  std::int64_t short_expansions = 0;    // propagations shorter than min_control_steps (dropped)
  std::int64_t goal_dead_ends = 0;      // goal candidates dropped: no control from them lasted
};

class Est final : public Planner {
 public:
  Est(const Problem& problem, const EstSettings& settings = {});
  std::string_view name() const override { return "est"; }

  const EstSettings& settings() const { return settings_; }
  const EstStats& stats() const { return stats_; }
  const Tree& tree() const { return tree_; }
  const Tree* exploration_tree() const override { return &tree_; }
  const EstDensity& density() const { return density_; }
  const Grid& grid() const { return density_.grid(); }
  // The density cell of milestone `node`, and what the density estimate holds for a cell.
  Index cell_of(Index node) const { return density_.cell_of(node); }
  Index milestones_in(Index cell) const { return density_.milestones_in(cell); }
  Index neighbourhood_count(Index cell) const { return density_.neighbourhood_count(cell); }
  // The probability that one density selection draws `cell` (the sum over its milestones).
  Real cell_probability(Index cell) const { return density_.cell_probability(cell); }
  // How many density selections drew `cell` so far.
  std::int64_t cell_selections(Index cell) const { return density_.cell_selections(cell); }

 protected:
  void setup() override;
  StepOutcome iterate() override;
  void reset() override;
  ControlPath best_path(Real& goal_distance) const override;

 private:
  int expand(Index m, int tries);
  void add_milestone(Index parent, StateView x, ControlView u, int steps);
  void consider_goal_candidate(Index node, Real distance);
  void requeue_goal_candidate(bool moved);

  EstSettings settings_;
  EstStats stats_;
  Tree tree_;
  EstDensity density_;  // the milestones' cells and the weights of step 1
  // The goal bias expands the nearest of the few milestones nearest the goal, nearest first.
  static constexpr std::size_t kGoalCandidates = 8;  // enough to back out of a dead end or two
  // An expanded candidate goes back this much farther than the mean of the nearest and farthest
  // candidates (OMPL's KPIECE1 rotates its close samples the same way).
  static constexpr Real kGoalCandidateInflation = 1.1;
  std::vector<Index> goal_candidates_;
  std::vector<Real> goal_candidate_distances_;
  Index best_node_ = kNoIndex;  // the milestone nearest the goal so far
  Real best_distance_ = 0.0;
  // Scratch space, sized once: no allocation inside step() (except when the tree grows).
  std::vector<Real> projected_, x_new_, x_try_, u_, u_try_;
};

}  // namespace physplan
