// SPDX-License-Identifier: BSD-3-Clause
// Runs in worker processes: a run that faults (ODE's assertion, a signal, an exception, out of
// memory) or overruns its time limit by far is recorded as that run's failure, with its reason,
// in results.jsonl, runs.csv and summary.md; its worker is replaced, and every other run of the
// benchmark goes on. The faults come from planners only this test executable registers
// (fault_planners.hpp).
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "fault_planners.hpp"
#include "physplan/bench/runner.hpp"
#include "test_support.hpp"

namespace physplan::bench {
namespace {

namespace fs = std::filesystem;
using testing::contains;
using testing::text_of;

Config fault_config(const std::string& out, std::vector<std::string> planners) {
  testing::register_fault_planners();
  Config c;
  c.scenes = {resolve_scene("paper_a")};
  c.planners = std::move(planners);
  c.runs = 2;
  c.time_limit = 20.0;
  c.seed = 3;
  c.workers = 2;
  c.memory_limit_mb = can_limit_address_space() ? 1024 : 0;
  c.out_dir = (fs::path(PHYSPLAN_TEST_OUT_DIR) / out).string();
  fs::remove_all(c.out_dir);
  return c;
}

std::map<std::string, RunRecord> by_key(const Config& c) {
  std::map<std::string, RunRecord> runs;
  for (const RunRecord& r : read_records((fs::path(c.out_dir) / "results.jsonl").string()))
    runs.emplace(run_key(r), r);
  return runs;
}

TEST(Isolation, FaultyRunsAreRecordedWithTheirReasonAndTheOthersFinish) {
  const Config c =
      fault_config("faults", {"rrt", "test-ode-abort", "test-segv", "test-throw", "test-oom"});
  std::ostringstream progress;
  EXPECT_EQ(run_benchmark(c, false, progress), 10);
  const std::map<std::string, RunRecord> runs = by_key(c);
  ASSERT_EQ(runs.size(), 10u) << progress.str();
  const bool asan = !can_limit_address_space();  // AddressSanitizer reports some faults itself
  for (int run = 0; run < 2; ++run) {
    const std::string k = "/" + std::to_string(run);
    const RunRecord& rrt = runs.at("paper_a/rrt" + k);
    EXPECT_TRUE(rrt.finished());
    EXPECT_TRUE(rrt.success) << "the other runs plan as usual";

    const RunRecord& ode = runs.at("paper_a/test-ode-abort" + k);
    EXPECT_EQ(ode.status, kCrashed);
    EXPECT_FALSE(ode.success);
    EXPECT_TRUE(contains(ode.failure, "SIGABRT")) << ode.failure;
    EXPECT_TRUE(contains(ode.failure_output, "ODE INTERNAL ERROR")) << ode.failure_output;
    EXPECT_TRUE(contains(ode.failure_output, "bSafeNormalize4Fault")) << ode.failure_output;

    const RunRecord& segv = runs.at("paper_a/test-segv" + k);
    EXPECT_EQ(segv.status, kCrashed);
    if (asan) {  // its report, then exit status 1
      EXPECT_TRUE(contains(segv.failure_output, "SEGV")) << segv.failure_output;
    } else {
      EXPECT_TRUE(contains(segv.failure, "SIGSEGV")) << segv.failure;
    }

    const RunRecord& thrown = runs.at("paper_a/test-throw" + k);
    EXPECT_EQ(thrown.status, kCrashed);
    EXPECT_EQ(thrown.failure, "exception: test fault: thrown by iterate");

    const RunRecord& oom = runs.at("paper_a/test-oom" + k);
    EXPECT_EQ(oom.status, kCrashed);
    if (asan) {  // no address-space limit: ASan refuses a block, reports and exits
      EXPECT_TRUE(contains(oom.failure_output, "AddressSanitizer")) << oom.failure_output;
    } else {
      EXPECT_TRUE(contains(oom.failure, "out of memory") &&
                  contains(oom.failure, "--memory-limit 1024 MB"))
          << oom.failure;
    }
  }
  // The reasons reach every output a user reads.
  const std::string summary = text_of(fs::path(c.out_dir) / "summary.md");
  EXPECT_TRUE(contains(summary, "## Runs that did not finish")) << summary;
  EXPECT_TRUE(contains(summary, "8 of 10 runs ended without a result"));
  EXPECT_TRUE(contains(summary, "ODE INTERNAL ERROR"));
  EXPECT_TRUE(contains(summary, "exception: test fault: thrown by iterate"));
  EXPECT_TRUE(contains(text_of(fs::path(c.out_dir) / "runs.csv"), "SIGABRT"));
  EXPECT_TRUE(contains(text_of(fs::path(c.out_dir) / "paper_a.log"), "SIGABRT"));
  EXPECT_TRUE(contains(progress.str(), "paper_a/test-ode-abort/0 crashed"));
}

TEST(Isolation, ARunFarPastItsTimeLimitIsKilled) {
  Config c = fault_config("killed", {"test-hang", "rrt"});
  c.time_limit = 0.2;  // rrt may not solve in this: it only has to finish, picture included
  c.kill_margin = 3.0;
  c.runs = 1;
  std::ostringstream progress;
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(run_benchmark(c, false, progress), 2);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(seconds, 30.0) << "killed 3.4 s after it started, not left to hang";
  const std::map<std::string, RunRecord> runs = by_key(c);
  ASSERT_EQ(runs.size(), 2u);
  const RunRecord& hang = runs.at("paper_a/test-hang/0");
  EXPECT_EQ(hang.status, kKilled);
  EXPECT_EQ(hang.failure,
            "killed by the runner: still running 3.4 s after it started (2 x its time limit + "
            "3 s)");
  EXPECT_GE(hang.wall_seconds, 3.4);
  EXPECT_TRUE(runs.at("paper_a/rrt/0").finished());
}

// One worker: the runs after one that crashed, or one that threw, are planned by a new worker,
// as they would be alone; the second of them by the same worker as the first, after it.
TEST(Isolation, AWorkerThatCrashedIsReplacedAndTheRunsAfterItAreSolved) {
  Config c = fault_config("replaced", {"test-throw", "test-segv", "syclop-est"});
  c.workers = 1;
  std::ostringstream progress;
  EXPECT_EQ(run_benchmark(c, false, progress), 6);
  const std::map<std::string, RunRecord> runs = by_key(c);
  ASSERT_EQ(runs.size(), 6u) << progress.str();
  const PreparedScene scene = prepare_scenes(c)[0];
  for (int run = 0; run < 2; ++run) {
    const std::string k = "/" + std::to_string(run);
    EXPECT_EQ(runs.at("paper_a/test-throw" + k).status, kCrashed);
    EXPECT_EQ(runs.at("paper_a/test-segv" + k).status, kCrashed);
    const RunRecord& solved = runs.at("paper_a/syclop-est" + k);
    EXPECT_TRUE(solved.success) << run_key(solved);
    const Job job{.scene = 0, .planner = "syclop-est", .run = run, .seed = solved.seed};
    EXPECT_EQ(without_timing(solved), without_timing(run_one(c, scene, job).record))
        << run_key(solved) << ": the same record as a run in a process of its own";
  }
}

}  // namespace
}  // namespace physplan::bench
