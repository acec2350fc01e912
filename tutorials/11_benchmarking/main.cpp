// SPDX-License-Identifier: BSD-3-Clause
// Tutorial 11: benchmarking like the paper, from C++, with physplan-bench's library.
//
// Builds a small bench::Config (scene (a), RRT, EST and KPIECE, 3 runs each, seeded), runs it
// into the scratch folder bench-out/ exactly as the physplan-bench command would, reads the run
// records back, summarises them per planner, tests one difference with the Mann-Whitney U test,
// shows --resume and --shard with merge, and copies the report's action figure to
// 11_benchmarking.svg.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "physplan/bench/record.hpp"
#include "physplan/bench/report.hpp"
#include "physplan/bench/runner.hpp"
#include "physplan/metrics/summary.hpp"

namespace bench = physplan::bench;
namespace fs = std::filesystem;
using physplan::Real;

namespace {

// The command line that runs the same benchmark (bench/paper/main.cpp reads these flags).
std::string command_line(const bench::Config& c) {
  std::string planners;
  for (const std::string& p : c.planners) planners += (planners.empty() ? "" : ",") + p;
  std::ostringstream out;
  out << "physplan-bench --scenes " << c.scenes.front().name << " --planners " << planners
      << " --runs " << c.runs << " --time-limit " << c.time_limit << " --seed " << c.seed
      << " --workers " << c.workers << " --out " << c.out_dir;
  return out.str();
}

// The records in a fixed order (the config's planners, then run index): results.jsonl holds them
// in the order they finished, which depends on the workers.
std::vector<bench::RunRecord> in_order(std::vector<bench::RunRecord> records,
                                       const bench::Config& c) {
  const auto rank = [&](const bench::RunRecord& r) {
    return std::find(c.planners.begin(), c.planners.end(), r.planner) - c.planners.begin();
  };
  std::sort(records.begin(), records.end(), [&](const auto& a, const auto& b) {
    return rank(a) != rank(b) ? rank(a) < rank(b) : a.run < b.run;
  });
  return records;
}

// Two runs planned alike: the same identity, seed, outcome and controls.
bool same_run(const bench::RunRecord& a, const bench::RunRecord& b) {
  return a.scene == b.scene && a.planner == b.planner && a.run == b.run && a.seed == b.seed &&
         a.status == b.status && a.success == b.success && a.iterations == b.iterations &&
         a.controls == b.controls && a.steps == b.steps;
}

}  // namespace

int main() {
  // [tutorial:config]
  bench::Config config;
  config.scenes = {bench::resolve_scene("paper_a")};  // bench/scenes/paper_a.yaml
  config.planners = {"rrt", "est", "kpiece"};         // any registered names

  config.runs = 3;           // per scene and planner (the paper: 10)
  config.time_limit = 10.0;  // seconds per run (the paper: 500)
  config.seed = 1;           // the base seed: each run's own seed derives from it
  config.workers = 2;        // runs in parallel, each with its own push world
  config.out_dir = "bench-out";
  config.version = PHYSPLAN_VERSION;
  bench::validate(config);  // throws std::invalid_argument naming the flag, as the CLI does
  std::printf("the same benchmark from the shell:\n  %s\n", command_line(config).c_str());
  // [/tutorial:config]

  // [tutorial:seeds]
  // Every run's seed is a hash of the base seed and the run's identity (scene, planner, run), so
  // a run plans the same way whichever worker, shard or resumed session runs it.
  std::printf("\n%zu runs, in the order they are handed to the workers:\n",
              bench::enumerate_jobs(config).size());
  for (const bench::Job& job : bench::enumerate_jobs(config))
    std::printf("  %-6s run %d: seed %llu\n", job.planner.c_str(), job.run,
                static_cast<unsigned long long>(job.seed));
  // [/tutorial:seeds]

  // [tutorial:run]
  // Plan, check (replay under the paper's rules), measure, write: results.jsonl grows one line
  // per finished run, then the report is written. The progress lines and the report's tables go
  // to `terminal` (physplan-bench passes std::cerr).
  fs::remove_all(config.out_dir);  // a fresh folder every time this program runs
  std::ostringstream terminal;
  const auto t0 = std::chrono::steady_clock::now();
  const int ran = bench::run_benchmark(config, /*resume=*/false, terminal);
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - t0;
  std::printf("\nrun_benchmark: %d runs in %.1f s, into %s/\n", ran, elapsed.count(),
              config.out_dir.c_str());
  // [/tutorial:run]

  // [tutorial:records]
  // One record per run: its identity and seed, what the planner reported, the check, the
  // counters, the metrics of the re-simulated trajectory, and the controls themselves.
  const std::vector<bench::RunRecord> records =
      in_order(bench::read_records(config.out_dir + "/results.jsonl"), config);
  for (const bench::RunRecord& r : records) {
    std::printf("  %-6s run %d: %s, %s, %5lld iterations, %4d segments, %.3f s\n",
                r.planner.c_str(), r.run, r.status.c_str(), r.success ? "success" : "FAILED",
                static_cast<long long>(r.iterations), r.segments, r.time);
  }
  // [/tutorial:records]

  // [tutorial:summary]
  // summarise() groups the records into cells (scene x planner, and "overall"): the numbers of
  // summary.md's tables, with their 95 % intervals.
  const bench::BenchmarkSummary summary = bench::summarise(config, records);
  std::printf("\nper planner on paper_a (as in summary.md's tables):\n");
  for (const std::string& planner : config.planners) {
    const bench::CellSummary& c = *summary.find("paper_a", planner);
    const physplan::metrics::Statistics& time = c.stats.at(bench::Metric::kTimeAll);
    const physplan::metrics::Statistics& action = c.stats.at(bench::Metric::kAction);
    std::printf(
        "  %-6s %d runs: %d succeeded (%d exact, %d approximate), 95 %% CI [%.0f %%, %.0f %%]; "
        "time median %.3f s; action median %.0f [%.0f, %.0f] N s mm\n",
        planner.c_str(), c.runs, c.successes, c.exact, c.approximate, 100 * c.success.ci.low,
        100 * c.success.ci.high, time.median, action.median, action.median_ci.low,
        action.median_ci.high);
  }
  // [/tutorial:summary]

  // [tutorial:utest]
  // Is KPIECE's action really higher than RRT's? The Mann-Whitney U test compares the two
  // samples by ranks only (no normal distribution assumed); p is two-sided.
  const auto action_of = [&](const std::string& planner) {
    std::vector<Real> values;
    for (const bench::RunRecord& r : records)
      if (r.planner == planner && r.success && r.action) values.push_back(*r.action);
    return values;
  };
  const physplan::metrics::UTest u =
      physplan::metrics::mann_whitney_u(action_of("rrt"), action_of("kpiece"));
  std::printf("\nRRT vs KPIECE, action: U = %.0f, p = %.3f (%s): %s\n", u.u, u.p_value,
              u.exact ? "exact" : "normal approximation",
              u.p_value < 0.05 ? "a difference at p < 0.05" : "no difference shown");
  // With 3 runs a side, even two samples that do not overlap at all give only this p:
  const Real smallest = physplan::metrics::mann_whitney_u({1, 2, 3}, {4, 5, 6}).p_value;
  std::printf("smallest two-sided p with 3 runs a side: %.3f (= 2 / C(6, 3))\n", smallest);
  // [/tutorial:utest]

  // [tutorial:resume]
  // --resume: the runs already in results.jsonl are kept and skipped. Without it, physplan-bench
  // refuses to touch a folder that holds results.
  const std::size_t kept = bench::read_records(config.out_dir + "/results.jsonl").size();
  const int again = bench::run_benchmark(config, /*resume=*/true, terminal);
  std::printf("\n--resume: %d runs to do, %zu already in %s/results.jsonl\n", again, kept,
              config.out_dir.c_str());
  try {
    bench::run_benchmark(config, /*resume=*/false, terminal);
  } catch (const std::invalid_argument& e) {
    std::printf("without --resume: %s\n", e.what());
  }
  // [/tutorial:resume]

  // [tutorial:shards]
  // --shard K/N: job i (in the order printed above) belongs to shard (i mod N) + 1. Run each
  // shard anywhere (another machine, a Slurm array task), then merge the folders.
  std::vector<std::string> shard_dirs;
  for (int k = 1; k <= 2; ++k) {
    bench::Config shard = config;
    shard.shard_index = k;
    shard.shard_count = 2;
    shard.out_dir = "shard-" + std::to_string(k);
    fs::remove_all(shard.out_dir);
    std::printf("--shard %d/2: %d runs\n", k, bench::run_benchmark(shard, false, terminal));
    shard_dirs.push_back(shard.out_dir);
  }
  fs::remove_all("merged");
  bench::merge_results(shard_dirs, "merged", terminal);  // physplan-bench merge ... --out merged
  const std::vector<bench::RunRecord> merged =
      in_order(bench::read_records("merged/results.jsonl"), config);
  const bool equal = merged.size() == records.size() &&
                     std::equal(merged.begin(), merged.end(), records.begin(), same_run);
  std::printf("merged: %zu runs; equal to the single run, run for run: %s\n", merged.size(),
              equal ? "yes" : "no");
  // [/tutorial:shards]

  // [tutorial:files]
  // What the report is made of (report.hpp describes each file).
  std::vector<std::string> files;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(config.out_dir))
    if (e.is_regular_file()) files.push_back(fs::relative(e.path(), config.out_dir).string());
  std::sort(files.begin(), files.end());
  std::printf("\n%s/ holds %zu files:", config.out_dir.c_str(), files.size());
  for (std::size_t i = 0; i < files.size(); ++i)
    std::printf("%s%s", i % 4 == 0 ? "\n  " : "  ", files[i].c_str());
  std::printf("\n");
  // The paper's Fig. 6 for this benchmark: mean action per planner with its 95 % interval.
  fs::copy_file(config.out_dir + "/figure_action.svg", "11_benchmarking.svg",
                fs::copy_options::overwrite_existing);
  std::printf("wrote 11_benchmarking.svg\n");
  // [/tutorial:files]

  bool all_succeeded = true;
  for (const bench::RunRecord& r : records) all_succeeded &= r.success;
  return ran == 9 && all_succeeded && again == 0 && equal ? 0 : 1;
}
