// SPDX-License-Identifier: BSD-3-Clause
// SST on the paper's scene (a), with the paper's rules, as physplan-bench runs it: its cost of
// its path is the metric of the re-simulated path (action exactly, smoothness to rounding), and
// the path replays bit for bit under the rules.
#include <cmath>
#include <cstdint>
#include <string>

#include <gtest/gtest.h>

#include "physplan/knowledge/abstract_knowledge.hpp"
#include "physplan/knowledge/rule_set.hpp"
#include "physplan/metrics/metrics.hpp"
#include "physplan/physics/push_system.hpp"
#include "physplan/planners/registry.hpp"
#include "physplan/replay.hpp"

namespace pp = physplan::physics;

namespace {
const std::string kScenes = PHYSPLAN_SCENES_DIR;
constexpr std::int64_t kIterationBudget = 6000;  // the first solution takes a few thousand

class SstOnPaperA : public ::testing::TestWithParam<const char*> {};

TEST_P(SstOnPaperA, CostOfItsPathIsTheReSimulatedMetricAndThePathReplays) {
  pp::PushSystem system(pp::load_scene(kScenes + "/paper_a.yaml"));
  const auto knowledge = physplan::knowledge::derive_abstract_knowledge(system);
  auto rules = physplan::knowledge::RuleSet::paper_rules(knowledge);
  system.set_validator(&rules);
  const physplan::Problem problem = system.problem();
  auto sst = physplan::make_planner(
      "sst", problem, {{"seed", "1"}, {"goal_bias", "0.05"}, {"objective", GetParam()}});
  const physplan::PlannerResult r = sst->solve({.max_iterations = kIterationBudget});
  ASSERT_TRUE(r.solved());
  ASSERT_FALSE(r.improvements.empty());
  EXPECT_TRUE(physplan::replay(problem, r.path).ok(0.0));
  const physplan::metrics::Trajectory t = physplan::metrics::record(problem, r.path);
  ASSERT_TRUE(t.all_steps_valid);
  const double cost = r.improvements.back().cost;
  if (std::string(GetParam()) == "action") {
    EXPECT_EQ(cost, physplan::metrics::action(t));
  } else {
    const double s = physplan::metrics::smoothness(t);
    EXPECT_NEAR(cost, s, 1e-12 * s);
  }
}

INSTANTIATE_TEST_SUITE_P(Objectives, SstOnPaperA, ::testing::Values("action", "smoothness"));
}  // namespace
