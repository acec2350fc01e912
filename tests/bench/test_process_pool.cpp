// SPDX-License-Identifier: BSD-3-Clause
// The worker processes on their own (no planning): a worker does job after job, each answered
// whole and with its own stderr; one that dies, is killed past a deadline or asks to be
// replaced ends only its own job, and the next job gets a new worker.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <thread>

#include "physplan/bench/process_pool.hpp"
#include "test_support.hpp"

namespace physplan::bench {
namespace {

using testing::contains;

// Runs jobs 0 .. count-1 through `pool`, at most pool.workers() at a time, and returns their
// ends by job.
std::map<std::size_t, JobEnd> run_all(ProcessPool& pool, std::size_t count,
                                      double kill_after = 60.0) {
  std::map<std::size_t, JobEnd> ends;
  std::size_t next = 0;
  while (next < count || pool.busy() > 0) {
    for (; next < count && pool.busy() < pool.workers(); ++next) pool.start(next, kill_after);
    for (JobEnd& end : pool.wait()) ends.emplace(end.job, std::move(end));
  }
  return ends;
}

// What the jobs answer: the worker's process id and the job's number.
Answer who_did(std::size_t job) {
  return {.message = std::to_string(::getpid()) + " " + std::to_string(job)};
}

TEST(ProcessPool, OneWorkerDoesJobAfterJob) {
  ProcessPool pool(who_did, 1, 0);
  const std::map<std::size_t, JobEnd> ends = run_all(pool, 5);
  ASSERT_EQ(ends.size(), 5u);
  for (const auto& [job, end] : ends) {
    EXPECT_TRUE(end.answered) << job;
    EXPECT_EQ(end.message, std::to_string(ends.at(0).worker) + " " + std::to_string(job));
    EXPECT_EQ(end.worker, ends.at(0).worker) << "one worker, forked once";
  }
  EXPECT_NE(ends.at(0).worker, ::getpid());
}

TEST(ProcessPool, AWorkerThatDiedIsReplacedForTheNextJob) {
  ProcessPool pool(
      [](std::size_t job) {
        if (job == 1) {
          std::fprintf(stderr, "about to abort\n");
          std::abort();
        }
        return who_did(job);
      },
      1, 0);
  const std::map<std::size_t, JobEnd> ends = run_all(pool, 4);
  ASSERT_EQ(ends.size(), 4u);
  const JobEnd& died = ends.at(1);
  EXPECT_FALSE(died.answered);
  EXPECT_FALSE(died.killed);
  EXPECT_TRUE(contains(died.how, "SIGABRT")) << died.how;
  EXPECT_EQ(died.stderr_tail, "about to abort");
  EXPECT_EQ(died.worker, ends.at(0).worker);
  for (std::size_t job : {0, 2, 3}) EXPECT_TRUE(ends.at(job).answered) << job;
  EXPECT_NE(ends.at(2).worker, ends.at(1).worker) << "a new worker after the one that died";
  EXPECT_EQ(ends.at(3).worker, ends.at(2).worker) << "which then stays";
}

TEST(ProcessPool, AJobPastItsDeadlineIsKilledAndTheNextGetsANewWorker) {
  ProcessPool pool(
      [](std::size_t job) {
        if (job == 0)
          for (;;) std::this_thread::sleep_for(std::chrono::hours(1));
        return who_did(job);
      },
      1, 0);
  const std::map<std::size_t, JobEnd> ends = run_all(pool, 2, 0.3);
  ASSERT_EQ(ends.size(), 2u);
  EXPECT_TRUE(ends.at(0).killed);
  EXPECT_FALSE(ends.at(0).answered);
  EXPECT_GE(ends.at(0).seconds, 0.3);
  EXPECT_LT(ends.at(0).seconds, 30.0) << "killed soon after its deadline";
  EXPECT_TRUE(ends.at(1).answered);
  EXPECT_NE(ends.at(1).worker, ends.at(0).worker);
}

TEST(ProcessPool, AWorkerThatAsksToBeReplacedIsReplacedAfterItsAnswer) {
  ProcessPool pool(
      [](std::size_t job) {
        Answer a = who_did(job);
        a.replace_worker = job == 0;
        return a;
      },
      1, 0);
  const std::map<std::size_t, JobEnd> ends = run_all(pool, 3);
  ASSERT_EQ(ends.size(), 3u);
  for (const auto& [job, end] : ends) EXPECT_TRUE(end.answered) << job;
  EXPECT_NE(ends.at(1).worker, ends.at(0).worker);
  EXPECT_EQ(ends.at(2).worker, ends.at(1).worker);
}

TEST(ProcessPool, EachJobGetsItsOwnAnswerAndStderrWhateverTheirSize) {
  constexpr std::size_t kBig = std::size_t{3} << 20;  // far more than a socket's buffer
  ProcessPool pool(
      [](std::size_t job) {
        std::fprintf(stderr, "job %zu\n", job);
        return Answer{.message =
                          std::string(job % 2 == 0 ? kBig : 1, static_cast<char>('a' + job))};
      },
      2, 0);
  const std::map<std::size_t, JobEnd> ends = run_all(pool, 6);
  ASSERT_EQ(ends.size(), 6u);
  for (const auto& [job, end] : ends) {
    ASSERT_TRUE(end.answered) << job;
    EXPECT_EQ(end.message, std::string(job % 2 == 0 ? kBig : 1, static_cast<char>('a' + job)));
    EXPECT_EQ(end.stderr_tail, "job " + std::to_string(job));
  }
}

TEST(ProcessPool, StartsNoMoreJobsThanWorkers) {
  ProcessPool pool(who_did, 1, 0);
  pool.start(0, 60.0);
  EXPECT_EQ(pool.busy(), 1u);
  EXPECT_THROW(pool.start(1, 60.0), std::logic_error);
  EXPECT_EQ(pool.wait().size(), 1u);
  EXPECT_EQ(pool.busy(), 0u);
}

}  // namespace
}  // namespace physplan::bench
