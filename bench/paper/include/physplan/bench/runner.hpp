// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The benchmark runner: scenes x planners x runs, each run seeded from its identity and run in
/// one of `workers` worker processes (process_pool.hpp), forked once the scenes are prepared;
/// a worker does run after run, and one that dies is replaced for the next. The runner is the
/// only writer of the output folder, which it locks; every finished run, and every run whose
/// process died, is appended to results.jsonl and fsynced at once (output_files.hpp), so that an
/// interrupted benchmark loses nothing and --resume goes on from there.
#pragma once

#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

#include "physplan/bench/process_pool.hpp"  // Interrupted
#include "physplan/bench/record.hpp"
#include "physplan/physics/scene.hpp"
#include "physplan/planners/registry.hpp"

namespace physplan::bench {

/// One run to do: which scene, planner and run index, and its seed.
struct Job {
  std::size_t scene = 0;   ///< index into Config::scenes
  std::string planner;     ///< registry name
  int run = 0;             ///< 0..runs-1
  std::uint64_t seed = 0;  ///< run_seed() of the configuration's seed and the job
};

/// Every job of the configuration in a fixed order (scene, planner, run), then those of this
/// shard: job i belongs to shard (i mod N) + 1.
std::vector<Job> enumerate_jobs(const Config& config);

/// What every run on one scene is handed instead of computing it alike (SyCLoP's free volume),
/// computed once on a push system and rule set of its own, so that no run's counters include it.
SharedEstimates shared_estimates(const Config& config, const physics::Scene& scene);

/// What the runner prepares once per scene before any run, and every run of the scene reads
/// (in a worker process: a copy, never changed by a run, so that no run's record depends on the
/// runs its worker did before).
struct PreparedScene {
  physics::Scene scene;    ///< loaded and validated
  SharedEstimates shared;  ///< shared_estimates(config, scene)
};
/// Loads every scene of the configuration and measures its shared estimates, in the runner
/// before any child is started; throws naming the file that cannot be loaded.
std::vector<PreparedScene> prepare_scenes(const Config& config);

/// What run_one() returns.
struct RunOutcome {
  RunRecord record;           ///< the run's record
  std::string picture_error;  ///< why the picture could not be written; empty if it was (or none)
};

/// The settings `planner` is given besides its seed and the scene's goal bias: the
/// configuration's planner_settings, and for an optimising planner (PlannerEntry::optimises)
/// the configuration's objective.
ParameterMap planner_settings(const Config& config, const std::string& planner);

/// Plans one run and checks it: replay from the start under the paper's rules, metrics on the
/// re-simulated trajectory. When `picture_file` is not empty, draws the scene, tree and solution;
/// a picture that cannot be written is reported in the outcome, the record is kept.
RunOutcome run_one(const Config& config, const PreparedScene& scene, const Job& job,
                   const std::string& picture_file = {});

/// Resolves a --scenes entry: a path to a scene file (it contains '/' or ends in .yaml, or names
/// an existing file) is taken as it is and named by its stem; any other name is looked up as
/// NAME.yaml in $PHYSPLAN_SCENES, then in share/physplan/scenes beside the program's bin/ folder
/// (an installed physplan-bench), then in the source tree's bench/scenes; in each also in its
/// clutter/ and lane/ folders.
/// Throws std::invalid_argument when it is neither, listing the known names.
SceneRef resolve_scene(const std::string& name_or_file);

/// Runs the benchmark into config.out_dir (config.json, results.jsonl, pictures, the report).
/// With `resume`, runs already in results.jsonl are kept and skipped. Returns the number of runs
/// done now. Progress goes to `progress` (a bar on a terminal, plain lines otherwise).
/// Throws std::invalid_argument for a refused setting or folder (before any run), Interrupted on
/// SIGINT/SIGTERM (every run recorded so far is on disk), std::runtime_error when results.jsonl
/// cannot be written (at once, the records before whole), and OutputIncomplete at the end when
/// every run is recorded and the report attempted, but a picture or report file could not be
/// written (it names them).
int run_benchmark(const Config& config, bool resume, std::ostream& progress);

struct OutputIncomplete : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Joins the results of several output folders (shards) into `out_dir`, with their pictures/
/// (each run 0's tree picture is in the folder of the shard that ran it), and writes the report.
/// Refused before any work: a folder without results.jsonl or config.json, configurations that
/// differ but for the shard and --runs (scenes' content, planners, their settings, objective,
/// limit, seed, rules, plugins by content), a run recorded twice with different outcomes, and an
/// `out_dir` that already holds results unless `force`. A report file that cannot be written:
/// OutputIncomplete, at the end.
void merge_results(const std::vector<std::string>& dirs, const std::string& out_dir,
                   std::ostream& log, bool force = false);

/// Checks the configuration before any work starts; throws std::invalid_argument naming the flag.
void validate(const Config& config);
/// Refuses (std::invalid_argument, starting with `where`) a folder whose saved configuration
/// differs from `now` in what decides its records: plugins (by content), scenes (by content),
/// planners and their settings, objective, time limit, seed, rules, robustness; with `resume`,
/// the shard too (merge joins different shards, and may see more runs in one folder).
void check_same_experiment(const Config& saved, const Config& now, const std::string& where,
                           bool resume);

}  // namespace physplan::bench
