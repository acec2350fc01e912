// SPDX-License-Identifier: BSD-3-Clause
// physplan-bench's runner: seeds from identities, every run on disk as it finishes, --resume
// neither loses nor repeats runs, shards partition the jobs and merge joins them, bad settings
// stop before any work. Real runs, kept small: paper_a, KPIECE (quick to solve, also under
// AddressSanitizer, so that no run meets its 20 s limit and every record is repeatable).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "physplan/bench/runner.hpp"
#include "test_support.hpp"

namespace physplan::bench {
namespace {

namespace fs = std::filesystem;

Config small_config(const std::string& out, int runs) {
  Config c;
  c.scenes = {resolve_scene("paper_a")};
  c.planners = {"kpiece"};
  c.runs = runs;
  c.time_limit = 20.0;
  c.seed = 3;
  c.workers = 2;
  c.out_dir = (fs::path(PHYSPLAN_TEST_OUT_DIR) / out).string();
  fs::remove_all(c.out_dir);
  return c;
}

std::vector<RunRecord> records_of(const Config& c) {
  return read_records((fs::path(c.out_dir) / "results.jsonl").string());
}

std::string identity(const RunRecord& r) {
  return run_key(r) + " " + std::to_string(r.seed) + " " + r.status + " " +
         std::to_string(r.iterations) + " " + std::to_string(r.segments);
}

TEST(Runner, SeedsComeFromTheRunsIdentity) {
  EXPECT_EQ(run_seed(1, "paper_a", "rrt", 0), run_seed(1, "paper_a", "rrt", 0));
  EXPECT_NE(run_seed(1, "paper_a", "rrt", 0), run_seed(1, "paper_a", "rrt", 1));
  EXPECT_NE(run_seed(1, "paper_a", "rrt", 0), run_seed(1, "paper_a", "kpiece", 0));
  EXPECT_NE(run_seed(1, "paper_a", "rrt", 0), run_seed(2, "paper_a", "rrt", 0));
}

TEST(Runner, ResumeNeitherLosesNorRepeatsRuns) {
  // The whole benchmark in one go...
  Config whole = small_config("whole", 4);
  std::ostringstream quiet;
  EXPECT_EQ(run_benchmark(whole, false, quiet), 4);
  std::set<std::string> expected;
  for (const RunRecord& r : records_of(whole)) expected.insert(identity(r));
  ASSERT_EQ(expected.size(), 4u);

  // ... and interrupted: two runs finished, a third being written when the process died.
  Config interrupted = small_config("interrupted", 4);
  fs::create_directories(interrupted.out_dir);
  const std::vector<RunRecord> all = records_of(whole);
  {
    std::ofstream cfg(fs::path(interrupted.out_dir) / "config.json");
    cfg << to_json(interrupted).dump(2);
    std::ofstream out(fs::path(interrupted.out_dir) / "results.jsonl");
    out << to_json(all[0]).dump() << "\n" << to_json(all[1]).dump() << "\n";
    out << to_json(all[2]).dump().substr(0, 40);  // a truncated last line, no newline
  }
  // Without --resume the folder is refused, and left as it is.
  EXPECT_THROW(run_benchmark(interrupted, false, quiet), std::invalid_argument);
  // With --resume only the two missing runs are done.
  EXPECT_EQ(run_benchmark(interrupted, true, quiet), 2);
  std::multiset<std::string> got;
  for (const RunRecord& r : records_of(interrupted)) got.insert(identity(r));
  EXPECT_EQ(got.size(), 4u) << "no run lost, none repeated";
  EXPECT_EQ(std::set<std::string>(got.begin(), got.end()), expected) << "bit-identical runs";
  // Resuming a finished benchmark does nothing.
  EXPECT_EQ(run_benchmark(interrupted, true, quiet), 0);
}

TEST(Runner, ResumeRefusesOtherSettings) {
  Config first = small_config("settings", 1);
  std::ostringstream quiet;
  run_benchmark(first, false, quiet);
  Config other = first;
  other.seed = 99;
  try {
    run_benchmark(other, true, quiet);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--seed"), std::string::npos) << e.what();
  }
}

TEST(Runner, ShardsPartitionTheJobsAndMergeJoinsThem) {
  Config c = small_config("shards", 3);
  c.planners = {"rrt", "kpiece"};
  std::set<std::string> keys;
  std::size_t total = 0;
  for (int k = 1; k <= 3; ++k) {
    c.shard_index = k;
    c.shard_count = 3;
    for (const Job& j : enumerate_jobs(c)) keys.insert(run_key("paper_a", j.planner, j.run));
    total += enumerate_jobs(c).size();
  }
  EXPECT_EQ(total, 6u);
  EXPECT_EQ(keys.size(), 6u);

  std::vector<std::string> dirs;
  std::ostringstream quiet;
  for (int k = 1; k <= 2; ++k) {
    Config shard = small_config("shard" + std::to_string(k), 2);
    shard.shard_index = k;
    shard.shard_count = 2;
    run_benchmark(shard, false, quiet);
    dirs.push_back(shard.out_dir);
  }
  const std::string merged = (fs::path(PHYSPLAN_TEST_OUT_DIR) / "merged").string();
  fs::remove_all(merged);
  merge_results(dirs, merged, quiet);
  EXPECT_EQ(read_records((fs::path(merged) / "results.jsonl").string()).size(), 2u);
  EXPECT_TRUE(fs::exists(fs::path(merged) / "summary.md"));
  EXPECT_TRUE(fs::exists(fs::path(merged) / "paper_a.log"));
}

// The same seed gives the same record however the runs are split: all in one benchmark, in two
// shards, or interrupted and resumed. Every non-timing field, the counters included (SyCLoP's
// once depended on which runs had shared its process).
TEST(Runner, SameSeedSameRecordWholeShardedOrResumed) {
  std::ostringstream quiet;
  Config whole = small_config("split_whole", 2);
  whole.planners = {"syclop-est", "kpiece"};
  EXPECT_EQ(run_benchmark(whole, false, quiet), 4);
  std::map<std::string, nlohmann::json> expected;
  for (const RunRecord& r : records_of(whole)) expected[run_key(r)] = without_timing(r);
  ASSERT_EQ(expected.size(), 4u);
  const auto check_same = [&](const std::vector<RunRecord>& records, const std::string& how) {
    std::set<std::string> seen;
    for (const RunRecord& r : records) {
      EXPECT_TRUE(seen.insert(run_key(r)).second) << how << ": " << run_key(r) << " twice";
      ASSERT_TRUE(expected.count(run_key(r))) << how << ": " << run_key(r);
      EXPECT_EQ(without_timing(r), expected.at(run_key(r))) << how << ": " << run_key(r);
    }
    EXPECT_EQ(seen.size(), expected.size()) << how;
  };

  std::vector<RunRecord> sharded;
  for (int k = 1; k <= 2; ++k) {
    Config shard = whole;
    shard.out_dir = small_config("split_shard" + std::to_string(k), 2).out_dir;
    shard.shard_index = k;
    shard.shard_count = 2;
    run_benchmark(shard, false, quiet);
    for (const RunRecord& r : records_of(shard)) sharded.push_back(r);
  }
  check_same(sharded, "--shard K/2");

  // Interrupted after the first two runs had finished, then resumed by another process.
  Config resumed = whole;
  resumed.out_dir = small_config("split_resumed", 2).out_dir;
  fs::create_directories(resumed.out_dir);
  fs::copy_file(fs::path(whole.out_dir) / "config.json", fs::path(resumed.out_dir) / "config.json");
  {
    std::ifstream in(fs::path(whole.out_dir) / "results.jsonl");
    std::ofstream out(fs::path(resumed.out_dir) / "results.jsonl");
    std::string line;
    for (int i = 0; i < 2 && std::getline(in, line); ++i) out << line << "\n";
  }
  EXPECT_EQ(run_benchmark(resumed, true, quiet), 2);
  check_same(records_of(resumed), "interrupted, then --resume");
}

TEST(Runner, BadSettingsStopBeforeAnyWorkNamingTheFlag) {
  const auto message = [](const Config& c) -> std::string {
    try {
      validate(c);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  Config c = small_config("bad", 1);
  c.runs = 0;
  EXPECT_NE(message(c).find("--runs"), std::string::npos);
  c = small_config("bad", 1);
  c.time_limit = -1;
  EXPECT_NE(message(c).find("--time-limit"), std::string::npos);
  c = small_config("bad", 1);
  c.planners = {"rrt", "astar"};
  EXPECT_NE(message(c).find("unknown planner 'astar'"), std::string::npos);
  c = small_config("bad", 1);
  c.shard_index = 3;
  c.shard_count = 2;
  EXPECT_NE(message(c).find("--shard"), std::string::npos);
  EXPECT_THROW(resolve_scene("paper_z"), std::invalid_argument);
  EXPECT_FALSE(fs::exists(c.out_dir));
}

TEST(Runner, EverySuccessReplaysUnderTheRules) {
  Config c = small_config("replay", 2);
  std::ostringstream quiet;
  run_benchmark(c, false, quiet);
  for (const RunRecord& r : records_of(c)) {
    EXPECT_TRUE(r.success) << run_key(r);
    EXPECT_TRUE(r.rules_respected);
    EXPECT_EQ(r.replay_error, 0.0);
    EXPECT_TRUE(r.action.has_value());
  }
}

TEST(Runner, ARunsRecordIsTheSameWhateverRanBeforeIt) {
  Config c = small_config("history", 1);
  c.planners = {"syclop-rrt", "syclop-est"};
  const PreparedScene scene = prepare_scenes(c)[0];
  const Job job{.scene = 0, .planner = "syclop-est", .run = 0, .seed = 5};
  const nlohmann::json alone = without_timing(run_one(c, scene, job).record);
  EXPECT_GT(alone["steps_checked"].get<std::int64_t>(), 0);
  // Planning's moving bodies: at most every movable body at every step taken (one ODE step each).
  const auto steps_taken =
      alone["valid_steps"].get<std::int64_t>() + alone["invalid_steps"].get<std::int64_t>();
  const auto movable = std::count_if(scene.scene.bodies.begin(), scene.scene.bodies.end(),
                                     [](const auto& b) { return b.movable(); });
  EXPECT_GT(alone["moving_body_steps"].get<std::int64_t>(), 0);
  EXPECT_LE(alone["moving_body_steps"].get<std::int64_t>(), steps_taken * movable);
  run_one(c, scene, {.scene = 0, .planner = "syclop-rrt", .run = 1, .seed = 6});
  EXPECT_EQ(without_timing(run_one(c, scene, job).record), alone);
  // With estimates measured anew (as another process would): the same record.
  const PreparedScene anew{scene.scene, shared_estimates(c, scene.scene)};
  EXPECT_EQ(without_timing(run_one(c, anew, job).record), alone);
}

TEST(Runner, ASuccessRecordsItsBestCostOverTime) {
  Config c = small_config("best_cost", 1);
  c.objective = "action";
  const PreparedScene scene = prepare_scenes(c)[0];
  // A planner that stops at its first solution: one sample, its replay's action at its time.
  const RunRecord kpiece =
      run_one(c, scene, {.scene = 0, .planner = "kpiece", .run = 0, .seed = 5}).record;
  ASSERT_TRUE(kpiece.success);
  ASSERT_EQ(kpiece.best_cost.size(), 1u);
  EXPECT_DOUBLE_EQ(kpiece.best_cost[0].cost, *kpiece.action);
  EXPECT_EQ(kpiece.best_cost[0].iterations, kpiece.iterations);
  EXPECT_EQ(kpiece.best_cost[0].seconds, kpiece.time);
  // SST, given the objective, improves until its limit: costs never rise, times and iterations
  // grow, the last cost is the action of the replayed solution.
  c.time_limit = 3.0;
  const RunRecord sst =
      run_one(c, scene, {.scene = 0, .planner = "sst", .run = 0, .seed = 5}).record;
  ASSERT_TRUE(sst.success);
  ASSERT_FALSE(sst.best_cost.empty());
  for (std::size_t i = 1; i < sst.best_cost.size(); ++i) {
    EXPECT_LT(sst.best_cost[i].cost, sst.best_cost[i - 1].cost) << i;
    EXPECT_GE(sst.best_cost[i].seconds, sst.best_cost[i - 1].seconds) << i;
    EXPECT_GT(sst.best_cost[i].iterations, sst.best_cost[i - 1].iterations) << i;
  }
  EXPECT_LE(sst.best_cost.back().seconds, sst.time);
  EXPECT_NEAR(sst.best_cost.back().cost, *sst.action, 1e-9 * *sst.action);
  // The series goes through results.jsonl unchanged, its times a timing field.
  EXPECT_EQ(record_from_json(to_json(sst)).best_cost.size(), sst.best_cost.size());
  EXPECT_EQ(without_timing(record_from_json(to_json(sst))), without_timing(sst));
  EXPECT_FALSE(without_timing(sst).contains("best_cost_seconds"));
  EXPECT_TRUE(without_timing(sst).contains("best_cost"));
}

TEST(Runner, AFamilyOfScenesGetsTheScalingTableAndFigure) {
  // Two clutter scenes (9 and 18 movable bodies), one run each with a short limit: summary.md
  // has the scaling table and figure_scaling.svg a median per scene; one scene has neither.
  Config family = small_config("family", 1);
  family.scenes = {resolve_scene("clutter-10"), resolve_scene("clutter-20")};
  family.time_limit = 2.0;
  std::ostringstream quiet;
  ASSERT_EQ(run_benchmark(family, false, quiet), 2);
  const fs::path dir(family.out_dir);
  const std::string md = testing::text_of(dir / "summary.md");
  EXPECT_TRUE(testing::contains(md, "## Scaling with the number of movable bodies"));
  EXPECT_TRUE(testing::contains(md, "| KPIECE  |                9 | clutter-10 |"));
  EXPECT_TRUE(testing::contains(md, "| KPIECE  |               18 | clutter-20 |"));
  EXPECT_TRUE(testing::contains(md, "- KPIECE: the median time went from "));
  const std::string svg = testing::text_of(dir / "figure_scaling.svg");
  int medians = 0;
  for (std::size_t at = svg.find("class=\"median\""); at != std::string::npos;
       at = svg.find("class=\"median\"", at + 1))
    ++medians;
  EXPECT_EQ(medians, 2);
  EXPECT_TRUE(testing::contains(svg, "class=\"band\""));
  EXPECT_TRUE(testing::contains(testing::text_of(dir / "index.html"), "figure_scaling.svg"));

  Config one = small_config("family_of_one", 1);
  one.scenes = {resolve_scene("clutter-10")};
  one.time_limit = 2.0;
  ASSERT_EQ(run_benchmark(one, false, quiet), 1);
  EXPECT_FALSE(fs::exists(fs::path(one.out_dir) / "figure_scaling.svg"));
  EXPECT_FALSE(
      testing::contains(testing::text_of(fs::path(one.out_dir) / "summary.md"), "## Scaling"));
}

}  // namespace
}  // namespace physplan::bench
