// SPDX-License-Identifier: BSD-3-Clause
// The OMPL benchmark log of one scene: see ompl_log.hpp.
#include "physplan/bench/ompl_log.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <set>

#include <fmt/format.h>

#include "physplan/bench/format.hpp"
#include "physplan/bench/palette.hpp"
#include "physplan/bench/summary.hpp"
#include "physplan/physics/scene.hpp"

namespace physplan::bench {

namespace {

// The enum line OMPL 1.5 writes; a status value is its index after the name, from 0.
constexpr const char* kStatusEnum =
    "status|Unknown status|Invalid start|Invalid goal|Unrecognized goal type|Timeout|"
    "Approximate solution|Exact solution|Crash|Unknown status";

int ompl_status(const std::string& status) {
  if (status == "exact") return 6;          // Exact solution
  if (status == "approximate") return 5;    // Approximate solution
  if (status == "none") return 4;           // Timeout
  if (status == "invalid start") return 1;  // Invalid start
  if (status == kKilled) return 4;          // Timeout: killed long past its time limit
  if (status == kCrashed) return 7;         // Crash
  return 0;                                 // Unknown status
}

std::string ompl_real(double v) { return std::isfinite(v) ? exact_number(v) : ""; }
std::string ompl_real(const std::optional<double>& v) { return v ? ompl_real(*v) : ""; }
std::string ompl_bool(bool b) { return b ? "1" : "0"; }

// A value on one line of the log (no newlines, no "; " that would split a run line).
std::string one_line(std::string s) {
  std::replace(s.begin(), s.end(), '\n', ' ');
  std::replace(s.begin(), s.end(), ';', ',');
  return s;
}

std::string single_token(const std::string& s) {
  std::string out = one_line(s);
  std::replace(out.begin(), out.end(), ' ', '_');
  return out.empty() ? "unknown" : out;
}

struct RunProperty {
  std::string name;  // "name TYPE" as the log declares it
  std::function<std::string(const RunRecord&)> value;
};

// The run properties of one scene's log: OMPL's own names first, then physplan's.
std::vector<RunProperty> run_properties(const std::vector<RunRecord>& records) {
  std::vector<RunProperty> p{
      {"time REAL", [](const RunRecord& r) { return ompl_real(r.time); }},
      {"solved BOOLEAN", [](const RunRecord& r) { return ompl_bool(r.success); }},
      {"status ENUM", [](const RunRecord& r) { return std::to_string(ompl_status(r.status)); }},
      {"approximate solution BOOLEAN",
       [](const RunRecord& r) { return ompl_bool(r.status == "approximate"); }},
      {"correct solution BOOLEAN",
       [](const RunRecord& r) { return ompl_bool(r.replay_reaches_goal && r.rules_respected); }},
      {"graph states INTEGER", [](const RunRecord& r) { return std::to_string(r.tree_size); }},
      {"solution length REAL", [](const RunRecord& r) { return ompl_real(r.duration); }},
      {"solution segments INTEGER", [](const RunRecord& r) { return std::to_string(r.segments); }},
      {"iterations INTEGER", [](const RunRecord& r) { return std::to_string(r.iterations); }},
      {"propagations INTEGER", [](const RunRecord& r) { return std::to_string(r.propagations); }},
      {"valid steps INTEGER", [](const RunRecord& r) { return std::to_string(r.valid_steps); }},
      {"invalid steps INTEGER", [](const RunRecord& r) { return std::to_string(r.invalid_steps); }},
      {"moving body steps INTEGER",
       [](const RunRecord& r) { return std::to_string(r.moving_body_steps); }},
      {"propagation time REAL", [](const RunRecord& r) { return ompl_real(r.propagate_seconds); }},
      {"other time REAL", [](const RunRecord& r) { return ompl_real(r.other_seconds); }},
      {"goal distance REAL", [](const RunRecord& r) { return ompl_real(r.goal_distance); }},
      {"replay reaches goal BOOLEAN",
       [](const RunRecord& r) { return ompl_bool(r.replay_reaches_goal); }},
      {"rules respected BOOLEAN", [](const RunRecord& r) { return ompl_bool(r.rules_respected); }},
      {"broken rule VARCHAR(128)", [](const RunRecord& r) { return one_line(r.broken_rule); }},
      {"replay error REAL", [](const RunRecord& r) { return ompl_real(r.replay_error); }},
      {"action REAL", [](const RunRecord& r) { return ompl_real(r.action); }},
      {"power REAL", [](const RunRecord& r) { return ompl_real(r.power); }},
      {"smoothness REAL", [](const RunRecord& r) { return ompl_real(r.smoothness); }},
      {"path length REAL", [](const RunRecord& r) { return ompl_real(r.path_length); }},
      {"steps checked INTEGER", [](const RunRecord& r) { return std::to_string(r.steps_checked); }},
      {"robust success REAL", [](const RunRecord& r) { return ompl_real(r.robust_success); }},
      {"robust worlds INTEGER", [](const RunRecord& r) { return std::to_string(r.robust_worlds); }},
      {"robustness time REAL", [](const RunRecord& r) { return ompl_real(r.robustness_seconds); }},
      {"run index INTEGER", [](const RunRecord& r) { return std::to_string(r.run); }},
      {"run seed VARCHAR(24)", [](const RunRecord& r) { return std::to_string(r.seed); }},
      {"wall time REAL", [](const RunRecord& r) { return ompl_real(r.wall_seconds); }},
      {"failure VARCHAR(512)", [](const RunRecord& r) { return one_line(r.failure); }},
  };
  // The maps as columns: names made into SQL identifiers, kept distinct.
  std::set<std::string> taken;
  auto add_map = [&](const char* prefix, std::map<std::string, std::int64_t> RunRecord::*member) {
    for (const std::string& key : counter_names(records, member)) {
      std::string column = identifier(key);
      for (int k = 2; taken.count(prefix + column) > 0; ++k)
        column = identifier(key) + fmt::format("_{}", k);
      taken.insert(prefix + column);
      p.push_back({fmt::format("{}{} INTEGER", prefix, column),
                   [member, key](const RunRecord& r) { return counter_text(r.*member, key); }});
    }
  };
  add_map("rule rejections ", &RunRecord::rule_rejections);
  add_map("physics stops ", &RunRecord::physics_stops);
  return p;
}

// The progress properties (OMPL's planners' "best cost" over time): per run, in the order of
// the run lines, its best-cost series as samples "time,cost,iterations," each ended by ";".
std::string progress_block(const std::vector<const RunRecord*>& runs) {
  std::string out =
      "3 progress properties for each run\ntime REAL\nbest cost REAL\n"
      "iterations INTEGER\n";
  out += fmt::format("{} runs\n", runs.size());
  for (const RunRecord* r : runs) {
    for (const RunRecord::CostSample& s : r->best_cost)
      out += fmt::format("{},{},{},;", ompl_real(s.seconds), ompl_real(s.cost), s.iterations);
    out += "\n";
  }
  return out;
}

std::string cpu_info() {
  std::ifstream in("/proc/cpuinfo");
  std::string line, model;
  int count = 0;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) {
      ++count;
      model = line.substr(line.find(':') + 1);
      model.erase(0, model.find_first_not_of(' '));
    }
  return count == 0 ? "" : fmt::format("{} x {}\n", count, model);
}

}  // namespace

void write_ompl_log(const Config& config, const std::string& scene,
                    const std::vector<RunRecord>& records, const std::string& file,
                    const OmplLogOptions& options) {
  std::vector<RunRecord> mine;
  for (const RunRecord& r : records)
    if (r.scene == scene) mine.push_back(r);
  std::string scene_file;
  for (const SceneRef& ref : config.scenes)
    if (ref.name == scene) scene_file = ref.file;
  std::optional<physics::Scene> loaded;
  if (!scene_file.empty()) try {
      loaded = physics::load_scene(scene_file);
    } catch (const std::exception&) {
      // Without the file the log loses the scene's planning defaults, nothing else.
    }
  const BenchmarkSummary summary = summarise(config, mine);
  std::vector<std::string> planners;
  for (const std::string& p : summary.planners)
    if (summary.find(scene, p) != nullptr) planners.push_back(p);

  std::string out;
  out += fmt::format("physplan version {}\n",
                     config.version.empty() ? "0.0.0" : single_token(config.version));
  out += fmt::format("Experiment {}\n", single_token(scene));
  // Experiment properties: "name TYPE = value"; the script drops spaces from names and cannot
  // read an empty value, and names such as "seed" or "version" are its own columns already.
  std::vector<std::string> properties;
  auto property = [&](const char* name_and_type, const std::string& value) {
    const std::string v = one_line(value);
    properties.push_back(fmt::format("{} = {}", name_and_type, v.empty() ? "unknown" : v));
  };
  property("scene VARCHAR(128)", scene);
  property("rules BOOLEAN", ompl_bool(config.rules));
  property("base_seed VARCHAR(24)", std::to_string(config.seed));
  property("cost_objective VARCHAR(32)", config.objective);
  property("robustness_worlds INTEGER", std::to_string(config.robustness.worlds));
  property("robustness_model VARCHAR(256)", config.robustness.perturbation.describe());
  property("physplan_version VARCHAR(128)", config.version);
  if (!scene_file.empty()) property("scene_file VARCHAR(512)", scene_file);
  if (loaded) {
    property("length_unit VARCHAR(16)", loaded->length_unit);
    property("propagation_step REAL", exact_number(loaded->planning.propagation_step));
    property("goal_radius REAL", exact_number(loaded->goal.radius));
  }
  out += fmt::format("{} experiment properties\n", properties.size());
  for (const std::string& p : properties) out += p + "\n";
  out += fmt::format("Running on {}\n",
                     single_token(options.host.empty() ? host_name() : options.host));
  out +=
      fmt::format("Starting at {}\n", options.started_at.empty() ? now_text() : options.started_at);
  out += "<<<|\n";
  out += fmt::format(
      "physplan-bench: scene {}{}, planners {}, {} runs each, {} s per run, base seed {}, "
      "{}.\n",
      one_line(scene), scene_file.empty() ? "" : " (" + one_line(scene_file) + ")",
      fmt::join(planners, ", "), config.runs, exact_number(config.time_limit), config.seed,
      rules_in_words(config));
  out +=
      "solved = physplan's success: an exact solution whose controls, replayed from the start, "
      "reach the goal with every rule respected. status = what the planner reported. correct "
      "solution = the replay reaches the goal with every rule respected. solution length = the "
      "trajectory's duration [s]. time = planning time [s]. MB per run: the address-space "
      "limit of each worker process, which plans run after run (0: none). failure: why a run's "
      "process ended without a result. robust success = the share of the robustness_worlds "
      "perturbed worlds (robustness_model) in which a solved run's controls, replayed open-loop, "
      "reach the goal with every rule respected (empty: not checked). The seconds "
      "spent to collect the data sum every run's wall time (runs ran in parallel).\n";
  out += "|>>>\n";
  if (const std::string cpu = cpu_info(); !cpu.empty()) out += "<<<|\n" + cpu + "|>>>\n";
  double total = 0.0;
  for (const RunRecord& r : mine) total += r.wall_seconds;
  out += fmt::format("{} is the random seed\n", config.seed);
  out += fmt::format("{} seconds per run\n", exact_number(config.time_limit));
  out += fmt::format("{} MB per run\n", config.memory_limit_mb);
  out += fmt::format("{} runs per planner\n", config.runs);
  out += fmt::format("{} seconds spent to collect the data\n", exact_number(total));
  out += "1 enum type\n";
  out += std::string(kStatusEnum) + "\n";
  out += fmt::format("{} planners\n", planners.size());

  const std::vector<RunProperty> props = run_properties(mine);
  for (const std::string& planner : planners) {
    out += "control_" + single_token(planner_label(planner)) + "\n";
    std::map<std::string, std::string> common{{"planner", planner},
                                              {"time_limit", exact_number(config.time_limit)},
                                              {"rules", config.rules ? "on" : "off"}};
    if (loaded) {
      const physics::PlanningDefaults& d = loaded->planning;
      common["goal_bias"] = exact_number(d.goal_bias);
      common["control_bounds"] = fmt::format("[{}, {}]", d.control_bounds[0], d.control_bounds[1]);
      common["propagation_step"] = exact_number(d.propagation_step);
      common["control_steps"] = fmt::format("[{}, {}]", d.min_control_steps, d.max_control_steps);
    }
    if (const auto it = options.planner_settings.find(planner);
        it != options.planner_settings.end())
      for (const auto& [key, value] : it->second) common[key] = one_line(value);
    out += fmt::format("{} common properties\n", common.size());
    for (const auto& [key, value] : common) out += key + " = " + value + "\n";
    out += fmt::format("{} properties for each run\n", props.size());
    for (const RunProperty& p : props) out += p.name + "\n";
    std::vector<const RunRecord*> runs;
    for (const RunRecord& r : mine)
      if (r.planner == planner) runs.push_back(&r);
    std::sort(runs.begin(), runs.end(),
              [](const RunRecord* a, const RunRecord* b) { return a->run < b->run; });
    out += fmt::format("{} runs\n", runs.size());
    for (const RunRecord* r : runs) {
      for (const RunProperty& p : props) out += one_line(p.value(*r)) + "; ";
      out += "\n";
    }
    out += progress_block(runs);
    out += ".\n";
  }
  write_text(file, out);
}

}  // namespace physplan::bench
