// SPDX-License-Identifier: BSD-3-Clause
// One run (runner.hpp's run_one): the scene's push world with the paper's rules, the planner
// made by name and run to its limit, its path executed once from the start and checked, its
// metrics and run 0's picture from that execution, a successful path's robustness (replayed in
// perturbed worlds); and what every run of a scene shares (prepare_scenes).
#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "physplan/bench/palette.hpp"
#include "physplan/bench/pictures.hpp"
#include "physplan/bench/resimulation.hpp"
#include "physplan/bench/runner.hpp"
#include "physplan/cost.hpp"
#include "physplan/knowledge/robustness.hpp"
#include "physplan/knowledge/rule_registry.hpp"
#include "physplan/knowledge/rule_set.hpp"
#include "physplan/metrics/metrics.hpp"
#include "physplan/planners/registry.hpp"
#include "physplan/replay.hpp"

namespace physplan::bench {

using Clock = std::chrono::steady_clock;

namespace {

// The configuration's rules (--rules, the paper's by default) for a scene, plugged into (or out
// of) a push system.
struct Rules {
  Rules(physics::PushSystem& system, const std::vector<std::string>& names)
      : knowledge(knowledge::derive_abstract_knowledge(system)),
        set(knowledge::make_rule_set(knowledge, names)) {}
  knowledge::AbstractKnowledge knowledge;
  knowledge::RuleSet set;
};

// What a planner is given: its seed, the scene's goal bias, and the configuration's settings.
ParameterMap planner_parameters(const Config& config, const physics::Scene& scene,
                                const std::string& planner, std::uint64_t seed) {
  ParameterMap p = planner_settings(config, planner);
  p["seed"] = std::to_string(seed);
  p["goal_bias"] = std::to_string(scene.planning.goal_bias);
  return p;
}

// The best cost over time of a successful run: an optimising planner's improvements (its own
// costs, which are the metrics of their replays: tests/planners/test_sst.cpp), or the one
// solution of a planner that stops at its first, at its planning time.
std::vector<RunRecord::CostSample> best_cost_over_time(const PlannerResult& result,
                                                       double replayed_cost) {
  std::vector<RunRecord::CostSample> series;
  for (const CostImprovement& c : result.improvements)
    series.push_back({c.cost, c.iterations, c.seconds});
  if (series.empty())
    series.push_back({replayed_cost, result.counters.iterations, result.counters.total_seconds});
  return series;
}

}  // namespace

ParameterMap planner_settings(const Config& config, const std::string& planner) {
  ParameterMap p = config.planner_settings;
  if (has_planner(planner) && planner_entry(planner).optimises) p["objective"] = config.objective;
  return p;
}

SharedEstimates shared_estimates(const Config& config, const physics::Scene& scene) {
  physics::PushSystem system(scene);
  Rules rules(system, config.rule_names);
  if (config.rules) system.set_validator(&rules.set);
  return {.syclop_free_volume = syclop::measure_free_volume(system.problem())};
}

std::vector<PreparedScene> prepare_scenes(const Config& config) {
  std::vector<PreparedScene> scenes;
  for (const SceneRef& s : config.scenes) {
    physics::Scene scene = physics::load_scene(s.file);
    const double pose_m = config.robustness.perturbation.pose_m;
    if (config.robustness.worlds > 0 && pose_m > 0.0 &&
        physics::metres_per_length_unit(scene.length_unit) == 0.0)
      throw std::invalid_argument("--perturb pose: scene '" + s.name + "' (" + s.file +
                                  ") has length_unit '" + scene.length_unit +
                                  "': expected mm, cm or m to jitter its start poses (or pose=0m)");
    SharedEstimates shared = shared_estimates(config, scene);
    scenes.push_back({std::move(scene), shared});
  }
  return scenes;
}

RunOutcome run_one(const Config& config, const PreparedScene& prepared, const Job& job,
                   const std::string& picture_file) {
  const auto t0 = Clock::now();
  const physics::Scene& scene = prepared.scene;
  RunOutcome outcome;
  RunRecord& r = outcome.record;
  r.scene = config.scenes[job.scene].name;
  r.planner = job.planner;
  r.run = job.run;
  r.seed = job.seed;

  physics::PushSystem system(scene);
  Rules planning_rules(system, config.rule_names);
  if (config.rules) system.set_validator(&planning_rules.set);
  const Problem problem = system.problem();

  // Plan.
  auto planner =
      make_planner(job.planner, problem, planner_parameters(config, scene, job.planner, job.seed),
                   prepared.shared);
  const std::int64_t moving_before = system.world().moving_body_steps();
  const PlannerResult result = planner->solve({.max_seconds = config.time_limit});
  r.moving_body_steps = system.world().moving_body_steps() - moving_before;  // planning's only
  r.status = std::string(to_string(result.status));
  r.time = result.counters.total_seconds;
  r.goal_distance = result.goal_distance;
  r.iterations = result.counters.iterations;
  r.propagations = result.counters.propagations;
  r.valid_steps = result.counters.valid_steps;
  r.invalid_steps = result.counters.invalid_steps;
  r.tree_size = result.counters.tree_size;
  r.propagate_seconds = result.counters.propagate_seconds;
  r.other_seconds = result.counters.other_seconds();
  for (const knowledge::RuleCount& c : planning_rules.set.counts())
    r.rule_rejections[c.name] = c.rejected;
  r.steps_checked = planning_rules.set.steps_checked();
  const auto& stops = system.propagator().stops();
  for (int reason = 1; reason < static_cast<int>(stops.size()); ++reason)
    r.physics_stops[physics::to_string(static_cast<physics::StopReason>(reason))] =
        stops[static_cast<std::size_t>(reason)];

  const ControlPath& path = result.path;
  r.segments = path.segment_count();
  r.controls = path.controls;
  r.steps = path.steps;

  // Check: execute the controls from the start (lib's execute()), once, and check the path on
  // that execution under the validator used for planning; the metrics and run 0's picture are
  // made from the same execution. Only with --no-rules does a second replay check the paper's
  // rules.
  planning_rules.set.reset_counts();  // from here on the rules count the check's steps only
  Execution executed;
  const ReplayReport planned = replay(problem, path, ReplayMode::kChained, &executed);
  r.replay_reaches_goal = planned.all_steps_valid && planned.reaches_goal;
  r.replay_error = planned.max_state_error;
  std::optional<double> replayed_cost;  // the objective's metric of the replay
  if (!path.empty()) {
    const metrics::Trajectory replayed = metrics::trajectory(path, executed);
    replayed_cost = metrics::measure(parse_objective(config.objective, "objective"), replayed);
    const metrics::Summary m = metrics::summarise(replayed);
    r.action = m.action;
    r.power = m.power;
    r.smoothness = m.smoothness;
    r.duration = m.duration;
    r.path_length = m.path_length;
  }
  if (config.rules) {
    r.rules_respected = planned.all_steps_valid;
    std::int64_t rejected = 0;
    for (const knowledge::RuleCount& c : planning_rules.set.counts()) rejected += c.rejected;
    if (rejected > 0) r.broken_rule = planning_rules.set.last_rejection().rule;
  } else {
    Rules checking_rules(system, {std::string(knowledge::kPaperRules)});
    system.set_validator(&checking_rules.set);
    const ReplayReport checked = replay(system.problem(), path);
    r.rules_respected = checked.all_steps_valid;
    if (!checked.all_steps_valid) r.broken_rule = checking_rules.set.last_rejection().rule;
  }
  r.success = result.status == Status::kExact && r.replay_reaches_goal && r.rules_respected;
  if (r.success) r.best_cost = best_cost_over_time(result, *replayed_cost);

  // Robustness: a successful run's controls replayed open-loop in perturbed worlds, each
  // seeded from the run's seed (knowledge/robustness.hpp).
  if (r.success && config.robustness.worlds > 0) {
    const auto t_robust = Clock::now();
    knowledge::RobustnessSettings check = config.robustness;
    check.rules = config.rules ? config.rule_names : std::vector<std::string>{};  // as planned
    const knowledge::Robustness robust =
        knowledge::check_robustness(scene, r.controls, r.steps, check, job.seed);
    r.robust_success = robust.fraction();
    r.robust_worlds = robust.worlds();
    r.robustness_seconds = std::chrono::duration<double>(Clock::now() - t_robust).count();
  }

  if (!picture_file.empty()) try {
      const PictureStyle style{planner_label(job.planner) + " on " + r.scene + ", run 0",
                               planner_colour(job.planner)};
      const Replay solution = path.empty() ? Replay{} : as_replay(system, executed, path.steps);
      draw_solution(scene, planner->exploration_tree(), &solution, picture_file, style);
    } catch (const std::exception& e) {
      outcome.picture_error = e.what();
    }
  r.wall_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return outcome;
}

}  // namespace physplan::bench
