// SPDX-License-Identifier: BSD-3-Clause
// RRT on the point mass: it solves both scenes within a fixed iteration budget, every path it
// returns replays to the goal within the problem's limits, and the same seed gives the same path.
#include <gtest/gtest.h>

#include <string>

#include "physplan/planners/registry.hpp"
#include "physplan/planners/rrt.hpp"
#include "physplan/replay.hpp"
#include "physplan/systems/point_mass.hpp"
#include "physplan/testing_support/refusal.hpp"

namespace physplan {
namespace {

using point_mass::PointMassSystem;

constexpr std::int64_t kIterationBudget = 20000;  // the scenes need a few thousand at most
constexpr int kSeeds = 20;

class RrtOnScene : public ::testing::TestWithParam<std::string> {};

TEST_P(RrtOnScene, SolvesAtLeast19Of20SeedsAndEveryPathReplays) {
  PointMassSystem system(point_mass::scene_by_name(GetParam()));
  const Problem problem = system.problem();
  int solved = 0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    Rrt rrt(problem, RrtSettings{.seed = static_cast<std::uint64_t>(seed)});
    const PlannerResult result = rrt.solve({.max_iterations = kIterationBudget});
    if (!result.solved()) continue;
    ++solved;
    const ReplayReport report = replay(problem, result.path);
    EXPECT_TRUE(report.ok()) << "seed " << seed << ": replay error " << report.max_state_error;
    EXPECT_TRUE(report.controls_in_bounds);
    EXPECT_TRUE(report.durations_in_limits);
  }
  EXPECT_GE(solved, 19) << GetParam();
}
INSTANTIATE_TEST_SUITE_P(PointMass, RrtOnScene, ::testing::Values("open_field", "narrow_passage"));

TEST(Rrt, SameSeedGivesTheIdenticalPath) {
  PointMassSystem a(point_mass::narrow_passage()), b(point_mass::narrow_passage());
  Rrt first(a.problem(), {.seed = 11}), second(b.problem(), {.seed = 11});
  const PlannerResult r1 = first.solve({.max_iterations = kIterationBudget});
  const PlannerResult r2 = second.solve({.max_iterations = kIterationBudget});
  ASSERT_TRUE(r1.solved());
  EXPECT_EQ(r1.path.states, r2.path.states);
  EXPECT_EQ(r1.path.controls, r2.path.controls);
  EXPECT_EQ(r1.path.steps, r2.path.steps);
  EXPECT_EQ(r1.counters.iterations, r2.counters.iterations);
}

TEST(Rrt, LinearAndKdTreeNearestGrowTheSameTree) {
  PointMassSystem system(point_mass::open_field());
  Rrt kd(system.problem(), {.nearest = NearestKind::kKdTree, .seed = 3});
  Rrt linear(system.problem(), {.nearest = NearestKind::kLinear, .seed = 3});
  const PlannerResult a = kd.solve({.max_iterations = 3000});
  const PlannerResult b = linear.solve({.max_iterations = 3000});
  EXPECT_EQ(a.path.states, b.path.states);
  EXPECT_EQ(kd.tree().size(), linear.tree().size());
}

TEST(Rrt, ClearStartsAfreshWithTheSameSeed) {
  PointMassSystem system(point_mass::open_field());
  Rrt rrt(system.problem(), {.seed = 5});
  const PlannerResult first = rrt.solve({.max_iterations = kIterationBudget});
  rrt.clear();
  EXPECT_EQ(rrt.tree().size(), 0);
  EXPECT_EQ(rrt.counters().iterations, 0);
  const PlannerResult again = rrt.solve({.max_iterations = kIterationBudget});
  EXPECT_EQ(first.path.states, again.path.states);
}

TEST(Rrt, RespectsTheIterationBudgetAndReportsApproximateTruthfully) {
  PointMassSystem system(point_mass::narrow_passage());
  Rrt rrt(system.problem(), {.seed = 1});
  const PlannerResult result = rrt.solve({.max_iterations = 50});
  EXPECT_EQ(result.counters.iterations, 50);
  ASSERT_EQ(result.status, Status::kApproximate);
  EXPECT_GT(result.goal_distance, 0.0);
  EXPECT_NEAR(system.goal().distance(result.path.final_state()), result.goal_distance, 1e-12);
  EXPECT_FALSE(replay(system.problem(), result.path).reaches_goal);
}

TEST(Rrt, HonoursATimeLimit) {
  point_mass::Scene scene = point_mass::narrow_passage();
  scene.goal_radius = 1e-6;  // practically unreachable: only the clock stops it
  PointMassSystem system(scene);
  Rrt rrt(system.problem(), {.seed = 1});
  const PlannerResult result = rrt.solve({.max_seconds = 0.2});
  EXPECT_GE(result.counters.total_seconds, 0.15);
  EXPECT_LT(result.counters.total_seconds, 2.0);  // a wide margin: this checks the limit, not speed
}

TEST(Rrt, CountersAddUp) {
  PointMassSystem system(point_mass::open_field());
  Rrt rrt(system.problem(), {.control_samples = 3, .seed = 2});
  const PlannerResult r = rrt.solve({.max_iterations = 500});
  EXPECT_EQ(r.counters.propagations, 3 * r.counters.iterations);
  EXPECT_EQ(r.counters.tree_size, rrt.tree().size());
  EXPECT_GT(r.counters.valid_steps, 0);
  EXPECT_LE(r.counters.propagate_seconds, r.counters.total_seconds);
}

TEST(Rrt, InvalidStartIsAStatusNotAnException) {
  point_mass::Scene scene = point_mass::open_field();
  PointMassSystem system(scene);
  Problem problem = system.problem();
  problem.start = {3.5, 3.0, 0.0, 0.0};  // inside an obstacle
  Rrt rrt(problem);
  const PlannerResult r = rrt.solve({.max_iterations = 100});
  EXPECT_EQ(r.status, Status::kInvalidStart);
  EXPECT_TRUE(r.path.empty());
}

TEST(RrtSettings, RejectBadValuesNamingTheField) {
  PointMassSystem system(point_mass::open_field());
  testing_support::expect_refusal_naming("goal_bias",
                                         [&] { Rrt(system.problem(), {.goal_bias = 1.5}); });
  testing_support::expect_refusal_naming("control_samples",
                                         [&] { Rrt(system.problem(), {.control_samples = 0}); });
}

TEST(Budget, AnEmptyBudgetIsRejected) {
  PointMassSystem system(point_mass::open_field());
  Rrt rrt(system.problem());
  EXPECT_THROW(rrt.solve({}), std::invalid_argument);
  EXPECT_THROW(rrt.solve({.max_iterations = -1}), std::invalid_argument);
}

TEST(Registry, MakesRrtByNameWithTextSettings) {
  PointMassSystem system(point_mass::open_field());
  auto planner = make_planner("rrt", system.problem(), {{"goal_bias", "0.1"}, {"seed", "4"}});
  EXPECT_EQ(planner->name(), "rrt");
  EXPECT_EQ(dynamic_cast<Rrt&>(*planner).settings().goal_bias, 0.1);
  EXPECT_TRUE(planner->solve({.max_iterations = kIterationBudget}).solved());
  EXPECT_TRUE(has_planner("rrt"));
  EXPECT_EQ(planner_names().front(), "rrt");
}

TEST(Registry, UnknownNamesAndSettingsAreErrorsThatListTheKnownOnes) {
  PointMassSystem system(point_mass::open_field());
  try {
    make_planner("rrt*", system.problem());
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("known planners: rrt"), std::string::npos) << e.what();
  }
  try {
    make_planner("rrt", system.problem(), {{"goal_bais", "0.1"}});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("goal_bais"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("goal_bias"), std::string::npos) << e.what();
  }
  EXPECT_THROW(make_planner("rrt", system.problem(), {{"goal_bias", "abc"}}),
               std::invalid_argument);
  EXPECT_THROW(make_planner("rrt", system.problem(), {{"nearest", "octree"}}),
               std::invalid_argument);
}

TEST(Registry, AcceptsAUserPlannerOnceOnly) {
  PlannerEntry entry{"my-rrt", "a user's copy of RRT",
                     [](const Problem& p, Parameters& params) -> std::unique_ptr<Planner> {
                       params.reject_unknown();
                       return std::make_unique<Rrt>(p);
                     }};
  register_planner(entry);
  EXPECT_TRUE(has_planner("my-rrt"));
  EXPECT_THROW(register_planner(entry), std::invalid_argument);
}

}  // namespace
}  // namespace physplan
