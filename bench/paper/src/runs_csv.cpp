// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/bench/runs_csv.hpp"

#include <functional>
#include <utility>

#include "physplan/bench/format.hpp"
#include "physplan/bench/summary.hpp"

namespace physplan::bench {

namespace {

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string boolean(bool b) { return b ? "true" : "false"; }

}  // namespace

void write_runs_csv(const std::vector<RunRecord>& records, const std::string& file) {
  using Column = std::pair<std::string, std::function<std::string(const RunRecord&)>>;
  auto integer = [](auto v) { return std::to_string(v); };
  std::vector<Column> columns{
      {"scene", [](const RunRecord& r) { return r.scene; }},
      {"planner", [](const RunRecord& r) { return r.planner; }},
      {"run", [&](const RunRecord& r) { return integer(r.run); }},
      {"seed", [&](const RunRecord& r) { return integer(r.seed); }},
      {"status", [](const RunRecord& r) { return r.status; }},
      {"time", [](const RunRecord& r) { return exact_number(r.time); }},
      {"goal_distance", [](const RunRecord& r) { return exact_number(r.goal_distance); }},
      {"iterations", [&](const RunRecord& r) { return integer(r.iterations); }},
      {"propagations", [&](const RunRecord& r) { return integer(r.propagations); }},
      {"valid_steps", [&](const RunRecord& r) { return integer(r.valid_steps); }},
      {"invalid_steps", [&](const RunRecord& r) { return integer(r.invalid_steps); }},
      {"tree_size", [&](const RunRecord& r) { return integer(r.tree_size); }},
      {"moving_body_steps", [&](const RunRecord& r) { return integer(r.moving_body_steps); }},
      {"propagate_seconds", [](const RunRecord& r) { return exact_number(r.propagate_seconds); }},
      {"other_seconds", [](const RunRecord& r) { return exact_number(r.other_seconds); }},
      {"replay_reaches_goal", [](const RunRecord& r) { return boolean(r.replay_reaches_goal); }},
      {"rules_respected", [](const RunRecord& r) { return boolean(r.rules_respected); }},
      {"broken_rule", [](const RunRecord& r) { return r.broken_rule; }},
      {"replay_error", [](const RunRecord& r) { return exact_number(r.replay_error); }},
      {"success", [](const RunRecord& r) { return boolean(r.success); }},
      {"action", [](const RunRecord& r) { return exact_number(r.action); }},
      {"power", [](const RunRecord& r) { return exact_number(r.power); }},
      {"smoothness", [](const RunRecord& r) { return exact_number(r.smoothness); }},
      {"duration", [](const RunRecord& r) { return exact_number(r.duration); }},
      {"path_length", [](const RunRecord& r) { return exact_number(r.path_length); }},
      {"segments", [&](const RunRecord& r) { return integer(r.segments); }},
      {"steps_checked", [&](const RunRecord& r) { return integer(r.steps_checked); }},
      {"robust_success", [](const RunRecord& r) { return exact_number(r.robust_success); }},
      {"robust_worlds", [&](const RunRecord& r) { return integer(r.robust_worlds); }},
      {"robustness_seconds", [](const RunRecord& r) { return exact_number(r.robustness_seconds); }},
      {"wall_seconds", [](const RunRecord& r) { return exact_number(r.wall_seconds); }},
      // The best cost under config.json's "objective" that the run reached, when, and how many
      // samples its best-cost-over-time series has; the first two empty without a solution.
      {"best_cost",
       [](const RunRecord& r) {
         return r.best_cost.empty() ? std::string() : exact_number(r.best_cost.back().cost);
       }},
      {"best_cost_seconds",
       [](const RunRecord& r) {
         return r.best_cost.empty() ? std::string() : exact_number(r.best_cost.back().seconds);
       }},
      {"best_cost_samples", [&](const RunRecord& r) { return integer(r.best_cost.size()); }},
      {"failure", [](const RunRecord& r) { return r.failure; }},
      {"failure_output", [](const RunRecord& r) { return r.failure_output; }},
  };
  // The maps flattened, one column per key any record has (0 where a record has none).
  for (const std::string& key : counter_names(records, &RunRecord::rule_rejections))
    columns.push_back({"rule_" + key,
                       [key](const RunRecord& r) { return counter_text(r.rule_rejections, key); }});
  for (const std::string& key : counter_names(records, &RunRecord::physics_stops))
    columns.push_back(
        {"stop_" + key, [key](const RunRecord& r) { return counter_text(r.physics_stops, key); }});
  std::string text;
  for (std::size_t i = 0; i < columns.size(); ++i)
    text += (i ? "," : "") + csv_field(columns[i].first);
  text += "\n";
  for (const RunRecord& r : records) {
    for (std::size_t i = 0; i < columns.size(); ++i)
      text += (i ? "," : "") + csv_field(columns[i].second(r));
    text += "\n";
  }
  write_text(file, text);
}

}  // namespace physplan::bench
