// SPDX-License-Identifier: BSD-3-Clause
// lib's Planner, under what every concrete planner inherits: solve()'s time limit reaching into
// a long propagation as a Deadline, and a start already in the goal solved at once. The planner
// here is the simplest one there is (each iteration shoots one fixed control from the start), over
// the point mass's spaces and goal.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <string_view>
#include <thread>
#include <vector>

#include "physplan/planner.hpp"
#include "physplan/systems/point_mass.hpp"

namespace physplan {
namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

// A stand-in for an expensive physics step: each step takes kStepTime of wall time and changes
// nothing; it honours the deadline between steps, as the push world does between ODE steps.
// Every state is valid: the planner below never leaves the start.
class SlowPropagator final : public Propagator {
 public:
  static constexpr milliseconds kStepTime{20};
  int propagate_while_valid(StateView from, ControlView /*u*/, int steps, MutableStateView to,
                            MutableStateView /*trajectory*/, const Deadline& deadline) override {
    int k = 0;
    for (; k < steps && !deadline.stop_now(); ++k) std::this_thread::sleep_for(kStepTime);
    std::copy(from.begin(), from.end(), to.begin());
    return k;
  }
  bool is_valid(StateView /*x*/) override { return true; }
  Real step_size() const override { return 0.1; }
};

// Step 1: propagate one fixed control from the start for `steps` steps. Nothing is kept: the
// best path is the start alone, no segment.
class ShootingPlanner final : public Planner {
 public:
  ShootingPlanner(const Problem& problem, int steps)
      : Planner(problem, 1), steps_(steps), to_(problem.start.size()) {}
  std::string_view name() const override { return "shooting"; }
  int last_valid = -1;
  int setups = 0;

 protected:
  void setup() override { ++setups; }
  StepOutcome iterate() override {
    last_valid = propagate(problem_.start, u_, steps_, to_);
    return StepOutcome::kContinue;
  }
  void reset() override {}
  ControlPath best_path(Real& goal_distance) const override {
    ControlPath path;
    path.state_dimension = static_cast<int>(problem_.start.size());
    path.control_dimension = 2;
    path.step_size = problem_.step_size();
    path.states = problem_.start;
    goal_distance = problem_.goal->distance(problem_.start);
    return path;
  }

 private:
  int steps_;
  std::vector<Real> u_ = {0.0, 0.0};
  std::vector<Real> to_;
};

struct SlowWorld {
  point_mass::PointMassSystem system{point_mass::open_field()};
  SlowPropagator slow;
  Problem problem() {
    Problem p = system.problem();
    p.propagator = &slow;
    return p;
  }
};

TEST(Deadline, ADefaultOneNeverPasses) {
  const Deadline never;
  EXPECT_FALSE(never.stop_now());
  EXPECT_FALSE(never.cut());
}

TEST(Deadline, OncePassedItSaysSoAndRemembersThatItCut) {
  const Deadline future(Clock::now() + std::chrono::hours(1));
  EXPECT_FALSE(future.stop_now());
  EXPECT_FALSE(future.cut());
  const Deadline past(Clock::now() - milliseconds(1));
  EXPECT_FALSE(past.cut());  // nothing asked yet
  EXPECT_TRUE(past.stop_now());
  EXPECT_TRUE(past.cut());
  EXPECT_TRUE(past.stop_now());
}

TEST(Planner, TheTimeLimitReachesIntoAPropagation) {
  // One propagation of 500 steps would take 10 s; the limit is 0.2 s.
  SlowWorld world;
  ShootingPlanner planner(world.problem(), 500);
  constexpr double kLimit = 0.2, kMargin = 0.5;  // generous: a loaded machine
  const auto t0 = Clock::now();
  const PlannerResult r = planner.solve({.max_seconds = kLimit});
  const double took = std::chrono::duration<double>(Clock::now() - t0).count();
  EXPECT_GE(took, kLimit);
  EXPECT_LT(took, kLimit + kMargin);
  EXPECT_EQ(r.counters.iterations, 1);
  EXPECT_EQ(r.counters.propagations, 1);
  EXPECT_LT(planner.last_valid, 500);
  EXPECT_EQ(r.counters.valid_steps, planner.last_valid);
  EXPECT_EQ(r.counters.invalid_steps, 0);  // cut by the deadline: no step was invalid
  EXPECT_EQ(r.status, Status::kNone);      // nothing was kept
}

TEST(Planner, TheDeadlineEndsWithSolveAndStepAloneHasNone) {
  SlowWorld world;
  ShootingPlanner planner(world.problem(), 3);
  planner.solve({.max_seconds = 0.01});  // the deadline passes in the first propagation
  EXPECT_LT(planner.last_valid, 3);
  planner.step();  // no deadline: all three steps
  EXPECT_EQ(planner.last_valid, 3);
  EXPECT_EQ(planner.counters().invalid_steps, 0);
}

TEST(Planner, AStartInTheGoalIsSolvedAtOnceWithTheEmptyPath) {
  point_mass::PointMassSystem system(point_mass::open_field());
  Problem problem = system.problem();
  problem.start = {system.scene().goal[0], system.scene().goal[1], 0.0, 0.0};
  ShootingPlanner planner(problem, 3);
  EXPECT_EQ(planner.step(), StepOutcome::kSolved);
  const PlannerResult r = planner.result();
  EXPECT_EQ(r.status, Status::kExact);
  EXPECT_TRUE(r.path.empty());
  EXPECT_EQ(r.path.states, problem.start);  // the start is the path's final state
  EXPECT_EQ(r.path.state_dimension, 4);
  EXPECT_EQ(r.path.control_dimension, 2);
  EXPECT_EQ(r.goal_distance, 0.0);
  EXPECT_EQ(r.counters.iterations, 0);
  EXPECT_EQ(r.counters.propagations, 0);
  EXPECT_EQ(planner.setups, 0);  // nothing to set up for
  planner.clear();               // and after clear(), the same again
  EXPECT_EQ(planner.solve({.max_iterations = 10}).status, Status::kExact);
  EXPECT_EQ(planner.setups, 0);
}

}  // namespace
}  // namespace physplan
