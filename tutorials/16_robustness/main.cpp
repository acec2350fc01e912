// SPDX-License-Identifier: BSD-3-Clause
// Tutorial 16: robustness, a plan in slightly different worlds.
//
// Plans a push on the paper's scene (c) with RRT under the paper's rules, checks that a
// perturbation of zero replays it exactly, then replays its controls open-loop in worlds whose
// masses, friction and start poses differ a little (physics::perturb, knowledge's
// check_robustness) and counts the worlds in which it still succeeds; draws the robot's path in
// the nominal world and in perturbed ones into 16_robustness.svg.
// See README.md beside this file for the walk-through.
#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "physplan/knowledge/robustness.hpp"
#include "physplan/knowledge/rule_set.hpp"
#include "physplan/physics/perturbation.hpp"
#include "physplan/physics/scene_svg.hpp"
#include "physplan/planners/rrt.hpp"
#include "physplan/replay.hpp"

namespace knowledge = physplan::knowledge;
namespace physics = physplan::physics;
using physplan::Real;

namespace {

// The robot's (x, y) at every step of an execution (the robot's numbers come first).
std::vector<std::pair<Real, Real>> robot_path(const physplan::Execution& e) {
  std::vector<std::pair<Real, Real>> points;
  for (int k = 0; k <= e.steps(); ++k) points.emplace_back(e.state(k)[0], e.state(k)[1]);
  return points;
}

}  // namespace

int main() {
  // [tutorial:plan]
  // A plan: RRT on scene (c) under the paper's rules, its controls checked by replaying them.
  const physics::Scene scene = physics::load_scene(PHYSPLAN_SCENE_DIR "/paper_c.yaml");
  physics::PushSystem system(scene);
  const knowledge::AbstractKnowledge k = knowledge::derive_abstract_knowledge(system);
  knowledge::RuleSet rules = knowledge::RuleSet::paper_rules(k);
  system.set_validator(&rules);
  physplan::Rrt rrt(system.problem(), {.goal_bias = scene.planning.goal_bias, .seed = 2});
  const physplan::PlannerResult result = rrt.solve({.max_iterations = 40000});
  const physplan::ControlPath& path = result.path;
  physplan::Execution nominal;
  const bool verified =
      replay(system.problem(), path, physplan::ReplayMode::kChained, &nominal).ok();
  std::printf("rrt on paper_c, seed 2: %s, %d segments, replay verified: %s\n",
              std::string(to_string(result.status)).c_str(), path.segment_count(),
              verified ? "yes" : "no");
  // [/tutorial:plan]

  // [tutorial:zero]
  // A perturbation of zero: every world is the scene itself, and the replay is the plan's own.
  knowledge::RobustnessSettings zero;
  zero.worlds = 5;
  zero.perturbation = {.mass = 0, .friction = 0, .pose_m = 0, .angle_deg = 0, .force = 0};
  const knowledge::Robustness same =
      knowledge::check_robustness(scene, path.controls, path.steps, zero, 1);
  bool identical = true;
  for (const knowledge::WorldReplay& w : same.replays)
    identical = identical && w.final_state == std::vector<Real>(nominal.final_state().begin(),
                                                                nominal.final_state().end());
  std::printf(
      "perturbation 0: %d of %d worlds succeed, each ends where the plan's replay ends: %s\n",
      same.succeeded, same.worlds(), identical ? "yes" : "no");
  // [/tutorial:zero]

  // [tutorial:sweep]
  // One source of uncertainty at a time, then the default model, 20 worlds each; the first
  // reason a world failed, counted.
  struct Case {
    const char* name;
    physics::Perturbation model;
  };
  const physics::Perturbation none = zero.perturbation;
  const auto only = [&](auto field, double value) {
    physics::Perturbation p = none;
    p.*field = value;
    return p;
  };
  const std::vector<Case> cases{
      {"mass +-0.1 %", only(&physics::Perturbation::mass, 0.001)},
      {"mass +-1 %", only(&physics::Perturbation::mass, 0.01)},
      {"mass +-10 %", only(&physics::Perturbation::mass, 0.1)},
      {"friction +-20 %", only(&physics::Perturbation::friction, 0.2)},
      {"start within 1 mm", only(&physics::Perturbation::pose_m, 0.001)},
      {"start yaw +-1 deg", only(&physics::Perturbation::angle_deg, 1.0)},
      {"force +-5 %", only(&physics::Perturbation::force, 0.05)},
      {"the default model", physics::Perturbation{}},
  };
  for (const Case& c : cases) {
    knowledge::RobustnessSettings settings;
    settings.perturbation = c.model;
    const knowledge::Robustness r =
        knowledge::check_robustness(scene, path.controls, path.steps, settings, 1);
    std::map<std::string, int> why;
    for (const knowledge::WorldReplay& w : r.replays)
      if (!w.success()) ++why[w.rules_respected ? "misses the goal" : w.broken_rule];
    std::string reasons;
    for (const auto& [reason, n] : why)
      reasons += (reasons.empty() ? "" : ", ") + reason + " " + std::to_string(n);
    std::printf("%-18s %2d of %d worlds succeed%s%s\n", c.name, r.succeeded, r.worlds(),
                reasons.empty() ? "" : "; failed: ", reasons.c_str());
  }
  // [/tutorial:sweep]

  // [tutorial:picture]
  // The robot's path in the nominal world (red) and in eight worlds of the default model: blue
  // where the plan still succeeds, grey where it fails (a cross where the replay stopped).
  physplan::Svg svg = physics::scene_canvas(scene, 600, 0.0, 20.0);
  physics::draw_scene(svg, scene);
  int drawn_successes = 0;
  for (int w = 0; w < 8; ++w) {
    const physics::PerturbedScene world =
        physics::perturb(scene, physics::Perturbation{}, knowledge::world_seed(1, w));
    physplan::Execution e;
    const knowledge::WorldReplay r =
        knowledge::replay_in_world(world.scene, path.controls, path.steps, world.force_scale, &e);
    drawn_successes += r.success() ? 1 : 0;
    svg.polyline(robot_path(e), r.success() ? R"(stroke="#1d4ed8" stroke-width="1.2")"
                                            : R"(stroke="#888" stroke-width="1")");
    if (!r.success()) {
      const Real x = r.final_state[0], y = r.final_state[1];
      svg.line(x - 3, y - 3, x + 3, y + 3, R"(stroke="#444" stroke-width="1.5")");
      svg.line(x - 3, y + 3, x + 3, y - 3, R"(stroke="#444" stroke-width="1.5")");
    }
  }
  svg.polyline(robot_path(nominal), R"(stroke="#d62828" stroke-width="2.5")");
  svg.text(scene.bounds.x[0], scene.bounds.y[0] - 12,
           "red: the plan; blue: a perturbed world it solves; grey: one it fails (x: stopped)");
  svg.save("16_robustness.svg");
  std::printf("wrote 16_robustness.svg (8 perturbed worlds, %d solved)\n", drawn_successes);
  // [/tutorial:picture]
  return 0;
}
