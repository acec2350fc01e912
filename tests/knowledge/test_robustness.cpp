// SPDX-License-Identifier: BSD-3-Clause
// A plan replayed in perturbed worlds: the same seed gives the same worlds and the same
// fraction, no world means no replay, and a perturbation of zero is the unperturbed replay
// itself (a verified solution then succeeds in every world).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "physplan/knowledge/robustness.hpp"
#include "physplan/knowledge/rule_registry.hpp"
#include "physplan/knowledge/rule_set.hpp"
#include "physplan/knowledge/rules.hpp"
#include "physplan/planners/rrt.hpp"
#include "physplan/replay.hpp"
#include "physplan/testing_support/refusal.hpp"

namespace physplan::knowledge {
namespace {

std::string scene_path(const std::string& name) {
  return std::string(PHYSPLAN_SCENE_DIR) + "/" + name + ".yaml";
}

constexpr std::int64_t kBudget = 40000;  // iterations; RRT with seed 2 needs far fewer here

// RRT's solution on a paper scene under the paper's rules, and its check: the replay reaches
// the goal with every rule respected.
struct Solution {
  physics::Scene scene;
  ControlPath path;
  std::vector<Real> replayed_end;
};

Solution solve(const std::string& name) {
  Solution s{physics::load_scene(scene_path(name)), {}, {}};
  physics::PushSystem system(s.scene);
  const AbstractKnowledge k = derive_abstract_knowledge(system);
  RuleSet rules = RuleSet::paper_rules(k);
  system.set_validator(&rules);
  Rrt rrt(system.problem(), {.goal_bias = s.scene.planning.goal_bias, .seed = 2});
  const PlannerResult result = rrt.solve({.max_iterations = kBudget});
  EXPECT_EQ(result.status, Status::kExact) << name;
  s.path = result.path;
  Execution executed;
  EXPECT_TRUE(replay(system.problem(), s.path, ReplayMode::kChained, &executed).ok()) << name;
  s.replayed_end.assign(executed.final_state().begin(), executed.final_state().end());
  return s;
}

// K worlds of the default model, or of `model`.
RobustnessSettings worlds(int k, const physics::Perturbation& model = {}) {
  RobustnessSettings s;
  s.worlds = k;
  s.perturbation = model;
  return s;
}

const physics::Perturbation kNone{
    .mass = 0.0, .friction = 0.0, .pose_m = 0.0, .angle_deg = 0.0, .force = 0.0};

class EveryScene : public ::testing::TestWithParam<const char*> {};

TEST_P(EveryScene, ZeroPerturbationReproducesTheVerifiedReplayInEveryWorld) {
  const Solution s = solve(GetParam());
  const Robustness r =
      check_robustness(s.scene, s.path.controls, s.path.steps, worlds(3, kNone), 7);
  ASSERT_EQ(r.worlds(), 3);
  EXPECT_EQ(r.succeeded, 3);
  EXPECT_EQ(r.fraction(), 1.0);
  for (const WorldReplay& w : r.replays) {
    EXPECT_TRUE(w.success());
    EXPECT_EQ(w.final_state, s.replayed_end);  // bit for bit
  }
}

INSTANTIATE_TEST_SUITE_P(PaperScenes, EveryScene,
                         ::testing::Values("paper_a", "paper_b", "paper_c"));

TEST(Robustness, TheSameSeedGivesTheSameWorldsAndFraction) {
  const Solution s = solve("paper_a");
  const RobustnessSettings settings = worlds(4);
  const Robustness a = check_robustness(s.scene, s.path.controls, s.path.steps, settings, 11);
  const Robustness b = check_robustness(s.scene, s.path.controls, s.path.steps, settings, 11);
  ASSERT_EQ(a.worlds(), 4);
  EXPECT_EQ(a.succeeded, b.succeeded);
  for (int k = 0; k < a.worlds(); ++k)
    EXPECT_EQ(a.replays[k].final_state, b.replays[k].final_state) << "world " << k;
  // World k depends on the seed and k alone: checking fewer worlds gives the first ones again.
  const Robustness first = check_robustness(s.scene, s.path.controls, s.path.steps, worlds(2), 11);
  EXPECT_EQ(first.replays[1].final_state, a.replays[1].final_state);
  // Another seed, other worlds.
  const Robustness other = check_robustness(s.scene, s.path.controls, s.path.steps, settings, 12);
  EXPECT_NE(other.replays[0].final_state, a.replays[0].final_state);
}

TEST(Robustness, NoWorldsMeansNoReplay) {
  const Solution s = solve("paper_a");
  const Robustness r = check_robustness(s.scene, s.path.controls, s.path.steps, worlds(0), 1);
  EXPECT_EQ(r.worlds(), 0);
  EXPECT_EQ(r.fraction(), 0.0);
}

TEST(Robustness, ForceScaleOfOneIsTheNominalReplay) {
  const Solution s = solve("paper_c");
  const WorldReplay w = replay_in_world(s.scene, s.path.controls, s.path.steps, 1.0);
  EXPECT_TRUE(w.success());
  EXPECT_EQ(w.final_state, s.replayed_end);
  const WorldReplay pushed = replay_in_world(s.scene, s.path.controls, s.path.steps, 1.5);
  EXPECT_NE(pushed.final_state, s.replayed_end);
}

TEST(Robustness, ReplaysRespectTheRulesTheSettingsName) {
  const Solution s = solve("paper_a");
  register_rule({"test-robust-never", "rejects every step", [](const AbstractKnowledge&) {
                   return make_rule(
                       "test-robust-never", "rejects every step",
                       [](const InstantiatedKnowledge&) { return Verdict::fail("no"); });
                 }});
  RobustnessSettings settings = worlds(2, kNone);
  settings.rules = {"paper", "test-robust-never"};  // a rule of one's own, as --rules adds it
  const Robustness own = check_robustness(s.scene, s.path.controls, s.path.steps, settings, 3);
  EXPECT_EQ(own.succeeded, 0);
  EXPECT_EQ(own.replays[0].broken_rule, "test-robust-never");
  settings.rules = {};  // physics' checks only, as planning with --no-rules
  EXPECT_EQ(check_robustness(s.scene, s.path.controls, s.path.steps, settings, 3).succeeded, 2);
}

TEST(Robustness, SettingsRefuseWorldsOutOfRangeNamingTheField) {
  testing_support::expect_refusal_naming(
      "RobustnessSettings.worlds = -1: expected a number of "
      "worlds in [0, 10000]",
      [] { worlds(-1).validate(); });
  physics::Perturbation heavy;
  heavy.mass = 2.0;
  testing_support::expect_refusal_naming("Perturbation.mass", [&] { worlds(1, heavy).validate(); });
}

}  // namespace
}  // namespace physplan::knowledge
