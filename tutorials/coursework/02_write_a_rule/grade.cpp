// SPDX-License-Identifier: BSD-3-Clause
// The grader of assignment 02: the rule "goal-stays-clear" on hand-built steps of the paper's
// scenes (which must pass, which must fail, and that a failure names the body), then RRT planning
// with it on paper scene (a), whose solution must replay with every rule respected. Prints a
// summary per property, writes grade.json, exits 0 only if every property passes.
//
//   ./grade [--json FILE]
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <physplan/contract/grading.hpp>
#include <physplan/knowledge/rule_set.hpp>
#include <physplan/physics/scene.hpp>
#include <physplan/planners/rrt.hpp>
#include <physplan/replay.hpp>

#include "student_rule.hpp"

namespace {

namespace knowledge = physplan::knowledge;
namespace physics = physplan::physics;
using physplan::Real;
using physplan::contract::guarded;
using physplan::contract::PropertyResult;

constexpr std::int64_t kPlanningBudget = 40000;  // iterations; seed 2 needs a few thousand
constexpr std::uint64_t kPlanningSeed = 2;

std::string scene_path(const std::string& scene) {
  return std::string(COURSEWORK_SCENE_DIR) + "/" + scene + ".yaml";
}

// A paper scene and what the rules know about it.
struct Scene {
  explicit Scene(const std::string& name)
      : system(physics::load_scene(scene_path(name))),
        knowledge(knowledge::derive_abstract_knowledge(system)) {}
  physics::PushSystem system;
  knowledge::AbstractKnowledge knowledge;
};

// One step of a scene: `body` ("robot", a body's name, or "" for nothing) moves from `before` to
// `after`, both given relative to the goal's centre; everything else stays at its start.
struct Step {
  const char* property;
  const char* scene;
  const char* body;
  Eigen::Vector2d before, after;
  bool must_pass;  // else the rule must fail it, naming the body
};

// goal_radius = 10 on every paper scene, so a free body's centre is in the goal region within 20.
const std::vector<Step> kSteps = {
    {"passes_when_nothing_moves", "paper_a", "", {0, 0}, {0, 0}, true},
    {"rejects_a_free_cube_pushed_into_the_goal", "paper_a", "cube3", {40, 0}, {5, 0}, false},
    {"rejects_a_free_cube_just_entering", "paper_a", "cube1", {0, -25}, {0, -19.9}, false},
    {"passes_a_free_cube_stopping_just_outside", "paper_a", "cube2", {40, 0}, {20.1, 0}, true},
    {"passes_a_free_cube_resting_in_the_goal", "paper_a", "cube3", {5, 0}, {5, 0}, true},
    {"passes_a_free_cube_pushed_out_of_the_goal", "paper_a", "cube3", {5, 0}, {25, 0}, true},
    {"rejects_a_free_cube_pushed_deeper", "paper_a", "cube3", {15, 0}, {5, 0}, false},
    {"passes_a_free_cube_circling_at_the_same_distance", "paper_a", "cube2", {0, 8}, {8, 0}, true},
    {"ignores_the_robot", "paper_a", "robot", {40, 0}, {0, 0}, true},
    {"ignores_the_constrained_goal_cube", "paper_c", "goal_cube", {10, 0}, {2, 0}, true},
};

std::vector<Real> state_with(const Scene& s, int offset, const Eigen::Vector2d& relative) {
  std::vector<Real> x = s.system.start();
  if (offset < 0) return x;
  const Eigen::Vector2d p = s.knowledge.goal_position + relative;
  x[static_cast<std::size_t>(offset)] = p.x();
  x[static_cast<std::size_t>(offset + 1)] = p.y();
  return x;
}

std::string text(const Eigen::Vector2d& v) {
  std::ostringstream out;
  out << '(' << v.x() << ", " << v.y() << ')';
  return out.str();
}

PropertyResult check_step(const Step& step) {
  return guarded(step.property, [&] {
    const Scene s(step.scene);
    const std::string body = step.body;
    int offset = -1;
    if (body == "robot") {
      offset = s.knowledge.robot_state_offset;
    } else if (!body.empty()) {
      offset = s.system.state_offset(s.system.scene().find_body(body));
    }
    const std::vector<Real> before = state_with(s, offset, step.before);
    const std::vector<Real> after = state_with(s, offset, step.after);
    knowledge::InstantiatedKnowledge now(s.knowledge);
    now.update(before, after, {});
    const knowledge::Verdict v = coursework::goal_stays_clear_rule()->check(now);

    const std::string what = body.empty() ? std::string("nothing moves")
                                          : body + " moves from goal + " + text(step.before) +
                                                " to goal + " + text(step.after);
    if (step.must_pass)
      return PropertyResult{
          step.property, v.ok,
          v.ok ? what + ": passes" : what + ": expected a pass, got '" + v.reason + "'"};
    if (v.ok)
      return PropertyResult{step.property, false, what + ": expected a rejection, got a pass"};
    const bool named = v.reason.find(body) != std::string::npos;
    return PropertyResult{step.property, named,
                          what + ": rejected (" + v.reason + ")" +
                              (named ? "" : ", but the reason does not name " + body)};
  });
}

// RRT plans on paper scene (a) with the paper's rules and yours; the solution must replay with
// all of them (yours included) respected, bit for bit.
PropertyResult check_planning() {
  const char* name = "plans_on_paper_a_respecting_the_rule";
  return guarded(name, [&] {
    Scene s("paper_a");
    knowledge::RuleSet rules = knowledge::RuleSet::paper_rules(s.knowledge);
    rules.add(coursework::goal_stays_clear_rule());
    s.system.set_validator(&rules);
    physplan::Rrt rrt(s.system.problem(),
                      {.goal_bias = s.system.scene().planning.goal_bias, .seed = kPlanningSeed});
    const physplan::PlannerResult result = rrt.solve({.max_iterations = kPlanningBudget});
    if (!result.solved())
      return PropertyResult{name, false,
                            "RRT (seed 2) found no solution in " + std::to_string(kPlanningBudget) +
                                " iterations; " + rules.report()};
    knowledge::RuleSet checker = knowledge::RuleSet::paper_rules(s.knowledge);
    checker.add(coursework::goal_stays_clear_rule());
    s.system.set_validator(&checker);
    const physplan::ReplayReport replayed = physplan::replay(s.system.problem(), result.path);
    if (!replayed.ok())
      return PropertyResult{
          name, false,
          "the solution does not replay under the rules: " + checker.last_rejection().rule + ": " +
              checker.last_rejection().verdict.reason};
    const knowledge::RuleCount yours = rules.counts().back();
    return PropertyResult{name, true,
                          "solved after " + std::to_string(result.counters.iterations) +
                              " iterations, replays with every rule; " + yours.name + " rejected " +
                              std::to_string(yours.rejected) + " of " +
                              std::to_string(rules.steps_checked()) + " steps"};
  });
}

}  // namespace

int main(int argc, char** argv) {
  namespace contract = physplan::contract;
  const contract::GradeArguments args =
      contract::parse_grade_arguments(argc, argv, 0, "[--json FILE]");
  contract::Report report{.assignment = "02_write_a_rule", .planner = ""};
  report.properties.push_back(guarded("names_itself", [] {
    const auto rule = coursework::goal_stays_clear_rule();
    const bool ok = rule->name() == "goal-stays-clear" && !rule->description().empty();
    return PropertyResult{"names_itself", ok,
                          "name '" + rule->name() + "', description '" + rule->description() + "'"};
  }));
  for (const Step& step : kSteps) report.properties.push_back(check_step(step));
  report.properties.push_back(check_planning());
  return contract::finish(report, args.json_path);
}
