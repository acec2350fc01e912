// SPDX-License-Identifier: BSD-3-Clause
// The planner contract: every registered planner (a future one gets this for free) must
//   - respect iteration and time budgets,
//   - report a truthful status (exact only if the path ends in the goal),
//   - return paths that replay exactly, with controls in bounds and durations within limits,
//   - give the same result for the same seed, and start afresh after clear(),
//   - reject bad settings naming the field,
//   - solve both point-mass scenes in at least 19 of 20 seeds within a fixed iteration budget.
#include <gtest/gtest.h>

#include <string>

#include "physplan/planners/registry.hpp"
#include "physplan/replay.hpp"
#include "physplan/systems/point_mass.hpp"

namespace physplan {
namespace {

using point_mass::PointMassSystem;

constexpr std::int64_t kSolveBudget = 30000;  // iterations; the scenes need a few thousand
constexpr int kSeeds = 20;

std::unique_ptr<Planner> make(const std::string& name, const Problem& problem, int seed) {
  return make_planner(name, problem, {{"seed", std::to_string(seed)}});
}

class PlannerContract : public ::testing::TestWithParam<std::string> {};

TEST_P(PlannerContract, SolvesBothPointMassScenesIn19Of20SeedsAndPathsReplay) {
  for (const char* scene : {"open_field", "narrow_passage"}) {
    PointMassSystem system(point_mass::scene_by_name(scene));
    const Problem problem = system.problem();
    int solved = 0;
    for (int seed = 1; seed <= kSeeds; ++seed) {
      auto planner = make(GetParam(), problem, seed);
      const PlannerResult result = planner->solve({.max_iterations = kSolveBudget});
      if (result.status != Status::kExact) continue;
      ++solved;
      const ReplayReport report = replay(problem, result.path);
      EXPECT_TRUE(report.ok()) << scene << " seed " << seed << ": error "
                               << report.max_state_error << ", valid " << report.all_steps_valid
                               << ", goal " << report.reaches_goal;
      EXPECT_TRUE(report.controls_in_bounds) << scene << " seed " << seed;
      EXPECT_TRUE(report.durations_in_limits) << scene << " seed " << seed;
    }
    EXPECT_GE(solved, 19) << GetParam() << " on " << scene;
  }
}

TEST_P(PlannerContract, RespectsTheIterationBudgetAndTellsTheTruth) {
  PointMassSystem system(point_mass::narrow_passage());
  auto planner = make(GetParam(), system.problem(), 1);
  const PlannerResult r = planner->solve({.max_iterations = 40});
  EXPECT_LE(r.counters.iterations, 40);
  ASSERT_NE(r.status, Status::kExact) << "40 iterations cannot cross the passage";
  if (r.status == Status::kApproximate) {
    EXPECT_NEAR(system.goal().distance(r.path.final_state()), r.goal_distance, 1e-9);
    EXPECT_GT(r.goal_distance, 0.0);
    EXPECT_TRUE(replay(system.problem(), r.path).all_steps_valid);
  }
}

TEST_P(PlannerContract, HonoursATimeLimit) {
  point_mass::Scene scene = point_mass::narrow_passage();
  scene.goal_radius = 1e-6;  // practically unreachable: only the clock stops the planner
  PointMassSystem system(scene);
  auto planner = make(GetParam(), system.problem(), 1);
  const PlannerResult r = planner->solve({.max_seconds = 0.2});
  EXPECT_GE(r.counters.total_seconds, 0.15);
  EXPECT_LT(r.counters.total_seconds, 3.0);  // a wide margin: correctness, not speed
}

TEST_P(PlannerContract, SameSeedSameResultAndClearStartsAfresh) {
  PointMassSystem a(point_mass::open_field()), b(point_mass::open_field());
  auto first = make(GetParam(), a.problem(), 9);
  auto second = make(GetParam(), b.problem(), 9);
  const PlannerResult r1 = first->solve({.max_iterations = kSolveBudget});
  const PlannerResult r2 = second->solve({.max_iterations = kSolveBudget});
  EXPECT_EQ(r1.status, r2.status);
  EXPECT_EQ(r1.path.states, r2.path.states);
  EXPECT_EQ(r1.path.controls, r2.path.controls);
  EXPECT_EQ(r1.path.steps, r2.path.steps);
  EXPECT_EQ(r1.counters.iterations, r2.counters.iterations);

  first->clear();
  EXPECT_EQ(first->counters().iterations, 0);
  EXPECT_FALSE(first->solved());
  const PlannerResult again = first->solve({.max_iterations = kSolveBudget});
  EXPECT_EQ(again.path.states, r1.path.states);
}

TEST_P(PlannerContract, StepByStepEqualsSolve) {
  PointMassSystem a(point_mass::open_field()), b(point_mass::open_field());
  auto stepped = make(GetParam(), a.problem(), 4);
  auto solved = make(GetParam(), b.problem(), 4);
  for (int i = 0; i < 300 && stepped->step() == StepOutcome::kContinue; ++i) {
  }
  const PlannerResult r1 = stepped->result();
  const PlannerResult r2 = solved->solve({.max_iterations = r1.counters.iterations});
  EXPECT_EQ(r1.path.states, r2.path.states);
}

TEST_P(PlannerContract, InvalidStartIsAStatus) {
  PointMassSystem system(point_mass::open_field());
  Problem problem = system.problem();
  problem.start = {3.5, 3.0, 0.0, 0.0};  // inside an obstacle
  auto planner = make(GetParam(), problem, 1);
  EXPECT_EQ(planner->solve({.max_iterations = 100}).status, Status::kInvalidStart);
}

TEST_P(PlannerContract, RejectsBadSettingsNamingTheField) {
  PointMassSystem system(point_mass::open_field());
  const Problem problem = system.problem();
  for (const auto& [key, value] : std::vector<std::pair<std::string, std::string>>{
           {"goal_bias", "1.5"}, {"goal_bias", "-0.1"}, {"goal_bias", "x"}, {"no_such_setting", "1"}}) {
    try {
      make_planner(GetParam(), problem, {{key, value}});
      ADD_FAILURE() << GetParam() << " accepted " << key << " = " << value;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Registered, PlannerContract, ::testing::ValuesIn(planner_names()),
                         [](const ::testing::TestParamInfo<std::string>& param_info) {
                           std::string name = param_info.param;
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

}  // namespace
}  // namespace physplan
