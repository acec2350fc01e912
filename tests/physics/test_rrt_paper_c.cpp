// SPDX-License-Identifier: BSD-3-Clause
// The run that aborted the benchmark: RRT from the registry on the paper's scene (c), seed 20070,
// goal bias 0.05, the paper's rules as step validator, as physplan-bench runs it. Its tree
// reached the configuration where cube1 touches prism2 exactly and FCL reports a contact without
// a normal (test_degenerate_step.cpp); ODE then aborted the process. Since resting bodies sleep
// in groups, cube1 rests where it leans on prism2 instead of being pushed out to the exact touch,
// and the run takes another path: this test holds it to running past that iteration; the
// refusal of the degenerate step itself is test_degenerate_step.cpp's, with sleeping off.
#include <cstdint>
#include <string>

#include <gtest/gtest.h>

#include "physplan/knowledge/abstract_knowledge.hpp"
#include "physplan/knowledge/rule_set.hpp"
#include "physplan/physics/push_system.hpp"
#include "physplan/planners/registry.hpp"

namespace pp = physplan::physics;

namespace {
const std::string kScenes = PHYSPLAN_SCENES_DIR;
constexpr std::int64_t kIterationBudget = 5000;  // the abort came at iteration 3914
}  // namespace

TEST(RrtOnPaperC, Seed20070WithRulesRunsPastWhereItAborted) {
  pp::PushSystem system(pp::load_scene(kScenes + "/paper_c.yaml"));
  const auto knowledge = physplan::knowledge::derive_abstract_knowledge(system);
  auto rules = physplan::knowledge::RuleSet::paper_rules(knowledge);
  system.set_validator(&rules);
  auto rrt =
      physplan::make_planner("rrt", system.problem(), {{"seed", "20070"}, {"goal_bias", "0.05"}});
  const physplan::PlannerResult result = rrt->solve({.max_iterations = kIterationBudget});
  EXPECT_GT(result.counters.iterations, 3914);
}
