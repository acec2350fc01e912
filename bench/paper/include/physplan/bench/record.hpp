// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// What physplan-bench records: the configuration of a benchmark, and one record per run. A run
/// is identified by (scene, planner, run index); its seed is derived from the base seed and that
/// identity, so a run gives the same result whichever worker, shard or resumed session runs it.
/// Records are stored one JSON object per line (results.jsonl), appended as each run finishes.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "physplan/knowledge/robustness.hpp"

namespace physplan::bench {

/// The objective when --objective is not given (physplan/cost.hpp's names).
inline constexpr std::string_view kDefaultObjective = "action";

/// A scene of the benchmark: its name, its file and the file's content hash.
struct SceneRef {
  std::string name;  ///< "paper_a", or the file's stem
  std::string file;  ///< the YAML file (absolute or relative to where the benchmark started)
  std::string hash;  ///< content_hash() of the file when the benchmark started
};

/// A plugin the benchmark loaded (--plugin, plugin.hpp): its file and the file's content hash.
struct PluginRef {
  std::string file;  ///< the shared library, as an absolute path
  std::string hash;  ///< content_hash() of the file when the benchmark started
};

/// A benchmark's configuration (config.json): what runs, with which limits, where.
struct Config {
  std::vector<SceneRef> scenes;       ///< --scenes
  std::vector<std::string> planners;  ///< --planners, registry names
  int runs = 10;                      ///< runs per scene and planner, 1..kMaxRuns
  double time_limit = 30.0;           ///< seconds per run
  std::uint64_t seed = 1;             ///< the base seed
  bool rules = true;                  ///< plan with the knowledge module's rules
  /// --rules: the rules planned with (and checked), knowledge/rule_registry.hpp's names; "paper"
  /// is the paper's three. With --no-rules (`rules` false) the paper's check the replay.
  std::vector<std::string> rule_names{"paper"};
  /// --plugin: the shared libraries loaded before the flags were read, whose planners and
  /// rules the configuration may name. A resumed benchmark must load the same ones.
  std::vector<PluginRef> plugins;
  /// What every planner is given besides its seed and the scene's goal bias (e.g. from a flag).
  std::map<std::string, std::string> planner_settings;
  /// --objective: the cost optimising planners (sst) minimise, given to them alone, and the cost
  /// of every run's best-cost-over-time series (RunRecord::best_cost), whatever its planner.
  std::string objective = std::string(kDefaultObjective);
  int workers = 2;  ///< runs in parallel, 1..kMaxWorkers
  ///@{
  int shard_index = 1, shard_count = 1;  ///< --shard K/N
  ///@}
  std::string out_dir = "results";  ///< --out: the folder written
  std::string version;              ///< physplan's version
  /// Limits of the runs' processes (runner.hpp): a worker's address space, for all the runs it
  /// plans (0: none), and how far past its time limit a run may go before the runner kills it.
  std::int64_t memory_limit_mb = 0;
  double kill_margin = 10.0;  ///< seconds; killed after 2 x time_limit + kill_margin
  /// --robustness K and --perturb: every successful run's controls replayed in K perturbed
  /// worlds (knowledge/robustness.hpp); K = 0 turns it off.
  knowledge::RobustnessSettings robustness;
};

/// The rules of a configuration in words, for the report: "paper rules on" (the default), "paper
/// rules off" (--no-rules), or the names of --rules ("rules paper, my-rule").
std::string rules_in_words(const Config& c);

/// The most runs per scene and planner (--runs), and the most parallel runs (--workers).
///@{
inline constexpr int kMaxRuns = 10000;
inline constexpr int kMaxWorkers = 256;
///@}
/// The longest --time-limit accepted, in seconds (about 11.6 days).
inline constexpr double kMaxTimeLimit = 1e6;

/// The status of a run whose process ended without a record (a signal, an uncaught exception,
/// out of memory), and of one the runner killed for overrunning its time limit by far.
///@{
inline constexpr const char* kCrashed = "crashed";
inline constexpr const char* kKilled = "killed";
///@}

/// One run's record: a line of results.jsonl.
struct RunRecord {
  // Identity.
  std::string scene;       ///< the scene's name
  std::string planner;     ///< the planner's registry name
  int run = 0;             ///< the run's index, 0..runs-1
  std::uint64_t seed = 0;  ///< run_seed() of the configuration's seed and the identity
  // Outcome of planning.
  std::string status;          ///< physplan::to_string(Status): exact, approximate, none, ...
  double time = 0.0;           ///< planning time [s]
  double goal_distance = 0.0;  ///< of the path's end, as the planner reported it
  /// The planner's Counters at the end of the run.
  ///@{
  std::int64_t iterations = 0, propagations = 0, valid_steps = 0, invalid_steps = 0;
  std::int64_t tree_size = 0;
  double propagate_seconds = 0.0, other_seconds = 0.0;
  ///@}
  /// The movable bodies the push world integrated, summed over the ODE steps of planning only (not
  /// of the check or the robustness replays): World::moving_body_steps(). Over the steps taken
  /// (valid_steps + invalid_steps, one ODE step each on the shipped scenes), the mean number of
  /// bodies in motion per step.
  std::int64_t moving_body_steps = 0;
  // The check: the controls replayed from the start (chained), under the paper's rules.
  bool replay_reaches_goal = false;  ///< under the validator the planner used
  bool rules_respected = false;      ///< no paper rule broken along the replay
  std::string broken_rule;           ///< the first rule broken, if any
  double replay_error = 0.0;         ///< max |replayed - stored| state difference
  bool success = false;              ///< exact, reaches the goal, every rule respected
  /// Metrics on the re-simulated trajectory (present when the path is non-empty).
  ///@{
  std::optional<double> action, power, smoothness, duration, path_length;
  ///@}
  int segments = 0;  ///< of the solution
  /// The best cost over time, under Config::objective, of a successful run: every improvement of
  /// an optimising planner (its own cost of each path found, the last one its solution's), the
  /// one solution of any other planner (the metric of its replay, at its planning time). Costs
  /// never increase, times never decrease; empty for a run that did not succeed.
  struct CostSample {
    double cost = 0.0;            ///< under Config::objective
    std::int64_t iterations = 0;  ///< iterations done when it was found
    double seconds = 0.0;         ///< planning time when it was found
  };
  std::vector<CostSample> best_cost;  ///< see CostSample
  /// Explanations: steps rejected per rule, and physics' own stops, while planning; and the
  /// steps the rules checked.
  ///@{
  std::map<std::string, std::int64_t> rule_rejections;
  std::map<std::string, std::int64_t> physics_stops;
  std::int64_t steps_checked = 0;
  ///@}
  // The solution, so that pictures and animations can re-simulate it.
  std::vector<double> controls;  ///< segments * 2 (fx, fy)
  std::vector<int> steps;        ///< segments
  /// Robustness (a successful run, with Config::robustness.worlds > 0): the share of the
  /// perturbed worlds in which its controls, replayed open-loop, reach the goal with every rule
  /// respected; empty otherwise.
  std::optional<double> robust_success;
  int robust_worlds = 0;            ///< the perturbed worlds it was replayed in (0: none)
  double robustness_seconds = 0.0;  ///< the time those replays took (part of wall_seconds)
  double wall_seconds = 0.0;        ///< the whole run: planning, replay, metrics, robustness
  /// Only for a run that did not finish (status kCrashed or kKilled): why ("SIGABRT (Aborted)",
  /// "out of memory: ..."), and the last lines its process wrote to stderr.
  ///@{
  std::string failure, failure_output;
  ///@}
  /// Whether the run's process finished it (no failure).
  bool finished() const { return failure.empty(); }
};

/// The configuration as config.json holds it.
nlohmann::json to_json(const Config& c);
/// Reads a config.json; a missing or mistyped field is an error naming `file` and the field.
Config config_from_json(const nlohmann::json& j, const std::string& file);
/// Reads and parses `file` (config.json) the same way; a missing file is an error naming it.
Config read_config(const std::string& file);
/// A record as a line of results.jsonl holds it, and back.
///@{
nlohmann::json to_json(const RunRecord& r);
RunRecord record_from_json(const nlohmann::json& j);
///@}

/// The fields of a record that time the run: they differ from machine to machine and from one
/// run to the next. Every other field is the same for the same seed, however the runs are split
/// across processes, shards and resumed sessions.
inline const std::vector<std::string> kTimingFields{
    "time",         "propagate_seconds", "other_seconds",
    "wall_seconds", "best_cost_seconds", "robustness_seconds"};
/// The record as JSON without its timing fields.
nlohmann::json without_timing(const RunRecord& r);
/// Two records that agree on every non-timing field.
bool same_outcome(const RunRecord& a, const RunRecord& b);

/// A run's key, for resume and merge: "scene/planner/run".
std::string run_key(const std::string& scene, const std::string& planner, int run);
/// The same for a record.
inline std::string run_key(const RunRecord& r) { return run_key(r.scene, r.planner, r.run); }

/// A file's content hash: physplan::fnv1a (hash.hpp) of its bytes, in hex.
std::string content_hash(const std::string& file);  ///< throws std::invalid_argument naming it

/// The seed of one run: a hash of the base seed and the run's identity (SplitMix64 over FNV-1a).
std::uint64_t run_seed(std::uint64_t base, const std::string& scene, const std::string& planner,
                       int run);

/// Reads results.jsonl; a malformed line is an error naming the file and line. A truncated last
/// line (a run being written when the process died) is skipped with a warning on stderr.
std::vector<RunRecord> read_records(const std::string& path);

}  // namespace physplan::bench
