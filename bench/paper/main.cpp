// SPDX-License-Identifier: BSD-3-Clause
// physplan-bench: the paper's benchmark in one command.
//
//   physplan-bench [--scenes paper_a,paper_b,paper_c | FILE.yaml ...] [--planners rrt,est,...]
//                  [--runs N] [--time-limit SECONDS] [--seed S] [--workers N] [--out DIR]
//                  [--resume] [--shard K/N] [--no-rules]
//   physplan-bench merge DIR... --out DIR
//
// Every run is seeded from --seed and its identity (scene, planner, run index), appended to
// DIR/results.jsonl as soon as it finishes, and checked by replaying its controls from the start
// under the paper's rules. At the end DIR holds the tables, CSV, OMPL logs and figures.
#include <malloc.h>
#include <CLI/CLI.hpp>

#include <iostream>
#include <sstream>
#include <thread>

#include "physplan/planners/registry.hpp"
#include "runner.hpp"

namespace {

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ',');)
    if (!part.empty()) parts.push_back(part);
  return parts;
}

// The default per-run time limit. Most runs take well under a second (bench/RESULTS.md), so the
// default benchmark (3 scenes x 5 planners x 10 runs on 2 workers) ends in a minute or two; the
// limit, the one of OMPL's reference run, only bounds a rare slow run. --time-limit 500 gives
// the paper's.
constexpr double kDefaultTimeLimit = 60.0;

// Keeps freed memory in the process for the next run. Each run builds a fresh planner whose tree
// reserves about 18 MB on a paper scene (Tree::kInitialCapacity nodes of 584 B); with glibc's
// defaults that is an mmap, touched
// page by page, and a munmap at the end of the run. With two workers in one process those page
// faults and unmaps serialise on the process's memory map, and each unmap interrupts the other
// core to flush its TLB: on the team's 2-vCPU VM every run took 16 % longer with two workers than
// alone, while two separate processes did not slow each other. Retained, a run
// reuses pages an earlier run already touched.
void retain_freed_memory() {
  mallopt(M_MMAP_MAX, 0);         // every chunk from the heap, so a free keeps its pages
  mallopt(M_TRIM_THRESHOLD, -1);  // and the heap is never given back to the kernel
}

}  // namespace

int main(int argc, char** argv) {
  using namespace physplan;
  CLI::App app{
      "physplan-bench: the paper's benchmark (scenes x planners x runs), its metrics, "
      "tables, OMPL logs and figures"};
  app.require_subcommand(0, 1);

  std::string scenes_text = "paper_a,paper_b,paper_c";
  std::vector<std::string> scene_files;
  std::string planners_text;
  for (const std::string& name : planner_names())
    if (name.rfind("my-", 0) != 0) planners_text += (planners_text.empty() ? "" : ",") + name;
  bench::Config config;
  config.time_limit = kDefaultTimeLimit;
  config.workers = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::string shard = "1/1";
  bool resume = false, no_rules = false;

  app.add_option("--scenes", scenes_text, "comma-separated scene names or .yaml files")
      ->capture_default_str();
  app.add_option("files", scene_files, "scene files (instead of --scenes)");
  app.add_option("--planners", planners_text, "comma-separated registered planners")
      ->capture_default_str();
  app.add_option("--runs", config.runs, "runs per scene and planner")->capture_default_str();
  app.add_option("--time-limit", config.time_limit, "seconds per run (the paper: 500)")
      ->capture_default_str();
  app.add_option("--seed", config.seed, "base seed; each run's seed derives from it")
      ->capture_default_str();
  app.add_option("--workers", config.workers, "parallel runs (default: the number of cores)")
      ->capture_default_str();
  app.add_option("--out", config.out_dir, "output folder")->capture_default_str();
  app.add_flag("--resume", resume, "continue the runs already in --out");
  app.add_option("--shard", shard, "run only shard K of N (K/N), e.g. for a Slurm array")
      ->capture_default_str();
  app.add_flag("--no-rules", no_rules,
               "plan with physics' own checks only (no manipulation rules)");

  CLI::App* merge = app.add_subcommand("merge", "join the results of several shards and report");
  std::vector<std::string> merge_dirs;
  std::string merge_out;
  merge->add_option("dirs", merge_dirs, "result folders")->required();
  merge->add_option("--out", merge_out, "output folder")->required();

  CLI11_PARSE(app, argc, argv);

  retain_freed_memory();
  try {
    if (*merge) {
      bench::merge_results(merge_dirs, merge_out, std::cout);
      return 0;
    }
    for (const std::string& name : scene_files.empty() ? split(scenes_text) : scene_files)
      config.scenes.push_back(bench::resolve_scene(name));
    config.planners = split(planners_text);
    config.rules = !no_rules;
    config.version = PHYSPLAN_VERSION;
    if (std::sscanf(shard.c_str(), "%d/%d", &config.shard_index, &config.shard_count) != 2)
      throw std::invalid_argument("--shard '" + shard + "': expected K/N, e.g. 2/4");
    bench::validate(config);
    const int ran = bench::run_benchmark(config, resume, std::cerr);
    std::cerr << "physplan-bench: " << ran << " runs done; results in " << config.out_dir << "/\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "physplan-bench: " << e.what() << "\n";
    return 2;
  }
}
