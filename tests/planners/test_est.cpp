// SPDX-License-Identifier: BSD-3-Clause
// EST on the point mass: it draws milestones with probability inversely proportional to the
// milestones around them (measured over many draws), its density estimate adds up, the goal bias
// expands milestones near the goal and backs out of dead ends, every milestone lasts min..max
// steps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "physplan/planners/est.hpp"
#include "physplan/replay.hpp"
#include "physplan/systems/point_mass.hpp"
#include "physplan/testing_support/refusal.hpp"
#include "planner_test_support.hpp"

namespace physplan {
namespace {

using point_mass::PointMassSystem;

using testing_support::FreezablePropagator;
using testing_support::unreachable_goal;

TEST(Est, SelectsMilestonesInSparseCellsMoreOften) {
  PointMassSystem system(unreachable_goal(point_mass::open_field()));
  FreezablePropagator propagator(system.propagator());
  Problem problem = system.problem();
  problem.propagator = &propagator;
  Est est(problem, {.goal_bias = 0.0, .seed = 3});
  est.solve({.max_iterations = 1500});
  const Index cells = est.grid().size();
  ASSERT_GT(cells, 20);

  // Freeze the tree and draw many times from its selection distribution.
  propagator.frozen = true;
  std::vector<std::int64_t> before(static_cast<std::size_t>(cells));
  for (Index c = 0; c < cells; ++c) before[static_cast<std::size_t>(c)] = est.cell_selections(c);
  constexpr std::int64_t kDraws = 200000;
  est.solve({.max_iterations = kDraws});
  ASSERT_EQ(est.grid().size(), cells);

  // Every cell is drawn as often as its probability says (within 5 standard deviations) ...
  for (Index c = 0; c < cells; ++c) {
    const auto observed =
        static_cast<Real>(est.cell_selections(c) - before[static_cast<std::size_t>(c)]);
    const Real p = est.cell_probability(c);
    const Real expected = p * kDraws;
    EXPECT_NEAR(observed, expected, 5.0 * std::sqrt(expected * (1.0 - p)) + 1.0) << "cell " << c;
  }
  // ... and a milestone in the sparsest neighbourhood is drawn more often than one in the
  // densest, in the ratio of their neighbourhood counts.
  Index sparse = 0, dense = 0;
  for (Index c = 1; c < cells; ++c) {
    if (est.neighbourhood_count(c) < est.neighbourhood_count(sparse)) sparse = c;
    if (est.neighbourhood_count(c) > est.neighbourhood_count(dense)) dense = c;
  }
  ASSERT_GE(est.neighbourhood_count(dense), 4 * est.neighbourhood_count(sparse));
  const auto per_milestone = [&](Index c) {
    return static_cast<Real>(est.cell_selections(c) - before[static_cast<std::size_t>(c)]) /
           static_cast<Real>(est.milestones_in(c));
  };
  EXPECT_GT(per_milestone(sparse), 2.0 * per_milestone(dense));
  EXPECT_NEAR(
      est.cell_probability(sparse) / est.milestones_in(sparse) * est.neighbourhood_count(sparse),
      est.cell_probability(dense) / est.milestones_in(dense) * est.neighbourhood_count(dense),
      1e-12);
}

TEST(Est, DensityEstimateCountsEachCellAndItsAxisNeighbours) {
  PointMassSystem system(unreachable_goal(point_mass::narrow_passage()));
  Est est(system.problem(), {.seed = 8});
  est.solve({.max_iterations = 2000});
  const Grid& grid = est.grid();
  const Projection& projection = system.problem().coverage_projection();

  Index milestones = 0;
  Real total_probability = 0.0;
  std::vector<Index> around;
  for (Index c = 0; c < grid.size(); ++c) {
    around.clear();
    grid.neighbours(c, around);
    Index expected = est.milestones_in(c);
    for (Index n : around) expected += est.milestones_in(n);
    EXPECT_EQ(est.neighbourhood_count(c), expected) << "cell " << c;
    milestones += est.milestones_in(c);
    total_probability += est.cell_probability(c);
  }
  EXPECT_EQ(milestones, est.tree().size());
  EXPECT_NEAR(total_probability, 1.0, 1e-9);

  std::vector<Real> projected(static_cast<std::size_t>(projection.dimension()));
  for (Index i = 0; i < est.tree().size(); ++i) {
    projection.project(est.tree().state(i), projected);
    EXPECT_EQ(est.cell_of(i), grid.find(grid.locate(projected))) << "milestone " << i;
  }
}

TEST(Est, GoalBiasExpandsAMilestoneNearestTheGoalAndBacksOutOfDeadEnds) {
  point_mass::Scene scene = unreachable_goal(point_mass::open_field());
  scene.obstacles.clear();  // an empty room: the goal bias alone heads for the goal
  PointMassSystem system(scene);
  Est biased(system.problem(), {.goal_bias = 1.0, .seed = 2});
  Est unbiased(system.problem(), {.goal_bias = 0.0, .seed = 2});
  const PlannerResult r_biased = biased.solve({.max_iterations = 300});
  const PlannerResult r_unbiased = unbiased.solve({.max_iterations = 300});
  const EstCounters& s = biased.est_counters();
  EXPECT_EQ(s.goal_selections + s.density_selections, 300);
  EXPECT_GT(s.goal_selections, 250);
  // Running at the goal, the tree ends up too fast to stop before the room's wall: dead ends.
  EXPECT_GT(s.goal_dead_ends, 0);
  EXPECT_LT(r_biased.goal_distance, 0.25 * r_unbiased.goal_distance);
  // Backing out of dead ends, the biased tree kept growing.
  EXPECT_GT(biased.tree().size(), 150);
}

TEST(Est, EveryMilestoneLastsMinToMaxStepsAndPathsReplay) {
  point_mass::Scene scene = point_mass::narrow_passage();
  scene.min_control_steps = 5;
  scene.max_control_steps = 20;
  PointMassSystem system(scene);
  int solved = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    Est est(system.problem(), {.seed = seed});
    const PlannerResult result = est.solve({.max_iterations = 30000});
    for (Index i = 1; i < est.tree().size(); ++i) {
      ASSERT_GE(est.tree().steps(i), 5);
      ASSERT_LE(est.tree().steps(i), 20);
    }
    if (!result.solved()) continue;
    ++solved;
    EXPECT_TRUE(replay(system.problem(), result.path).ok()) << "seed " << seed;
    EXPECT_EQ(est.est_counters().density_selections + est.est_counters().goal_selections,
              result.counters.iterations);
  }
  EXPECT_EQ(solved, 5);
}

TEST(Est, ClearForgetsTheDensityEstimate) {
  PointMassSystem system(point_mass::open_field());
  Est est(system.problem(), {.seed = 4});
  const PlannerResult first = est.solve({.max_iterations = 30000});
  est.clear();
  EXPECT_EQ(est.grid().size(), 0);
  EXPECT_EQ(est.tree().size(), 0);
  EXPECT_EQ(est.est_counters().density_selections, 0);
  const PlannerResult again = est.solve({.max_iterations = 30000});
  EXPECT_EQ(first.path.states, again.path.states);
}

TEST(EstSettings, RejectBadValuesNamingTheField) {
  PointMassSystem system(point_mass::open_field());
  for (const auto& [field, settings] : std::vector<std::pair<std::string, EstSettings>>{
           {"goal_bias", {.goal_bias = -0.5}},
           {"goal_control_samples", {.goal_control_samples = 0}},
           {"cells_per_axis", {.cells_per_axis = 0}}}) {
    testing_support::expect_refusal_naming(field, [&] { Est(system.problem(), settings); });
  }
}

}  // namespace
}  // namespace physplan
