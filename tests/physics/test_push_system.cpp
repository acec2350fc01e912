// SPDX-License-Identifier: BSD-3-Clause
// The push system as a propagator: the problem it hands out, exactness (the same stored state
// and control give the same bits, also with other worlds stepping in parallel threads), and the
// validity checks that stop a propagation.
#include <cmath>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "physplan/physics/push_system.hpp"
#include "physplan/rng.hpp"

namespace pp = physplan::physics;
using physplan::Real;

namespace {

const std::string kScenes = PHYSPLAN_SCENES_DIR;
constexpr std::uint64_t kSeed = 20150917;  // fixed: the tests are reproducible

bool same_bits(const std::vector<Real>& a, const std::vector<Real>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Real)) == 0;
}

// A chain of random controls from the start, each from the end of the previous one, as a
// planner's tree would grow it; returns every end state, concatenated.
std::vector<Real> random_chain(pp::PushSystem& system, std::uint64_t seed, int segments) {
  physplan::Rng rng(seed);
  const physplan::Problem problem = system.problem();
  std::vector<Real> x = system.start(), y(x.size()), out;
  std::vector<Real> u(2);
  for (int i = 0; i < segments; ++i) {
    problem.control_space->sample_uniform(rng, u);
    const int steps = static_cast<int>(rng.uniform_int(10, 50));
    const int k = system.propagator().propagate_while_valid(x, u, steps, y);
    out.insert(out.end(), y.begin(), y.end());
    if (k > 0) x = y;
  }
  return out;
}

}  // namespace

TEST(PushSystem, ProblemFollowsTheScene) {
  const pp::Scene scene = pp::load_scene(kScenes + "/paper_a.yaml");
  pp::PushSystem system(scene);
  const physplan::Problem p = system.problem();
  EXPECT_NO_THROW(p.validate());
  EXPECT_EQ(p.state_space->dimension(), 13 * 4);  // robot + 3 cubes
  EXPECT_EQ(p.control_space->dimension(), 2);
  EXPECT_DOUBLE_EQ(p.step_size(), 0.07);
  EXPECT_EQ(p.min_control_steps, 10);
  EXPECT_EQ(p.max_control_steps, 50);
  EXPECT_EQ(p.state_space->metric_dimension(), 2);
  EXPECT_EQ(p.state_space->name(13), "cube1.x");
  EXPECT_DOUBLE_EQ(p.start[0], -84.24);
  EXPECT_DOUBLE_EQ(p.start[2], 10.0);
  EXPECT_EQ(system.state_offset(scene.find_body("cube2")), 26);
  EXPECT_EQ(system.state_offset(scene.find_body("wall2")), -1);
  EXPECT_TRUE(p.propagator->is_valid(p.start));
  std::vector<Real> at_goal = p.start;
  at_goal[0] = 92.0;
  at_goal[1] = -95.0;
  EXPECT_TRUE(p.goal->is_satisfied(at_goal));
  EXPECT_FALSE(p.goal->is_satisfied(p.start));
  // The surroundings: each cube's (x, y), in the order of the state.
  ASSERT_NE(p.surroundings, nullptr);
  ASSERT_EQ(p.surroundings->dimension(), 6);
  std::vector<Real> where(6);
  p.surroundings->project(p.start, where);
  EXPECT_EQ(where, (std::vector<Real>{p.start[13], p.start[14], p.start[26], p.start[27],
                                      p.start[39], p.start[40]}));
  EXPECT_DOUBLE_EQ(where[0], 20.0);  // cube1 at (20, 100)
  EXPECT_DOUBLE_EQ(where[1], 100.0);
}

TEST(PushSystem, SameStateAndControlGiveIdenticalBits) {
  pp::PushSystem system(pp::load_scene(kScenes + "/paper_c.yaml"));
  const std::vector<Real> first = random_chain(system, kSeed, 40);
  const std::vector<Real> again = random_chain(system, kSeed, 40);
  EXPECT_TRUE(same_bits(first, again));
  pp::PushSystem other(pp::load_scene(kScenes + "/paper_c.yaml"));  // a second world, too
  EXPECT_TRUE(same_bits(first, random_chain(other, kSeed, 40)));
}

TEST(PushSystem, ParallelWorldsDoNotChangeEachOthersResults) {
  constexpr int kThreads = 4;
  std::vector<std::vector<Real>> reference(kThreads), parallel(kThreads);
  for (int t = 0; t < kThreads; ++t) {
    pp::PushSystem system(pp::load_scene(kScenes + "/paper_b.yaml"));
    reference[t] = random_chain(system, kSeed + t, 30);
  }
  // Several rounds: a race (such as ODE's shared default threading implementation, which each
  // World now replaces by its own) shows up in some rounds only.
  constexpr int kRounds = 5;
  for (int round = 0; round < kRounds; ++round) {
    std::vector<std::thread> threads;
    for (int t = 0; t < kThreads; ++t)
      threads.emplace_back([&, t] {
        pp::PushSystem system(pp::load_scene(kScenes + "/paper_b.yaml"));
        parallel[t] = random_chain(system, kSeed + t, 30);
      });
    for (std::thread& th : threads) th.join();
    for (int t = 0; t < kThreads; ++t)
      EXPECT_TRUE(same_bits(reference[t], parallel[t])) << "round " << round << ", thread " << t;
  }
}

TEST(PushSystem, SplittingAPropagationAtAStoredStateChangesNothing) {
  // 30 steps at once, or 12 steps, store, then 18 from the stored state: the same bits. This is
  // what makes a chained replay of a path equal to its replay from the stored states.
  pp::PushSystem system(pp::load_scene(kScenes + "/paper_a.yaml"));
  auto& prop = system.propagator();
  std::vector<Real> x = system.start();
  x[0] = -1.0;  // just west of cube1 at (20, 100), pushing it off-centre so that it turns
  x[1] = 106.0;
  const std::vector<Real> u = {10.0, -1.0};
  std::vector<Real> whole(x.size()), half(x.size()), rest(x.size());
  ASSERT_EQ(prop.propagate_while_valid(x, u, 30, whole), 30);
  ASSERT_EQ(prop.propagate_while_valid(x, u, 12, half), 12);
  ASSERT_EQ(prop.propagate_while_valid(half, u, 18, rest), 18);
  EXPECT_GT(std::fabs(whole[13 + pp::kQuat + 3]), 1e-4);  // cube1 turned
  EXPECT_TRUE(same_bits(whole, rest));
}

TEST(PushSystem, TrajectoryHoldsEveryStepAndEndsAtTo) {
  pp::PushSystem system(pp::load_scene(kScenes + "/paper_a.yaml"));
  const std::size_t dim = system.start().size();
  std::vector<Real> to(dim), trajectory(20 * dim);
  const std::vector<Real> u = {5.0, -5.0};
  ASSERT_EQ(system.propagator().propagate_while_valid(system.start(), u, 20, to, trajectory), 20);
  EXPECT_TRUE(std::equal(to.begin(), to.end(), trajectory.end() - static_cast<long>(dim)));
}

TEST(PushSystem, WithOrWithoutATrajectoryThePropagationIsTheSame) {
  // The states of a propagation are read out of ODE once each, into the trajectory when one is
  // asked for and into scratch otherwise: both must give the same bits, also when a step is
  // rejected (the validator below refuses the 7th of every propagation).
  struct SeventhRejected final : pp::StepValidator {
    int calls = 0;
    bool is_step_valid(physplan::StateView, physplan::StateView,
                       std::span<const pp::Contact>) override {
      return ++calls % 7 != 0;
    }
  };
  for (const bool rejecting : {false, true}) {
    SeventhRejected validator;
    pp::PushSystem system(pp::load_scene(kScenes + "/paper_b.yaml"));
    if (rejecting) system.set_validator(&validator);
    const std::size_t dim = system.start().size();
    physplan::Rng rng(kSeed);
    std::vector<Real> x = system.start(), alone(dim), with(dim), trajectory(50 * dim);
    std::vector<Real> u(2);
    for (int i = 0; i < 30; ++i) {
      system.problem().control_space->sample_uniform(rng, u);
      const int steps = static_cast<int>(rng.uniform_int(10, 50));
      validator.calls = 0;
      const int k = system.propagator().propagate_while_valid(x, u, steps, alone);
      validator.calls = 0;
      ASSERT_EQ(system.propagator().propagate_while_valid(x, u, steps, with, trajectory), k);
      ASSERT_TRUE(same_bits(alone, with)) << "propagation " << i;
      if (k > 0) {
        const auto last = trajectory.begin() + static_cast<long>((k - 1) * dim);
        EXPECT_TRUE(std::equal(with.begin(), with.end(), last));
        x = with;
      }
    }
  }
}

TEST(PushSystem, RobotTouchingAFixedBodyStopsThePropagation) {
  pp::PushSystem system(pp::load_scene(kScenes + "/paper_a.yaml"));
  auto& prop = system.propagator();
  std::vector<Real> to(system.start().size());
  std::vector<Real> x = system.start();
  x[1] = 130.0;  // 9 units from the north wall's face (y = 149)
  const std::vector<Real> north = {0.0, 10.0};
  const int k = prop.propagate_while_valid(x, north, 50, to);
  EXPECT_GT(k, 5);
  EXPECT_LT(k, 50);
  EXPECT_EQ(prop.last_stop_reason(), pp::StopReason::kRobotTouchesFixed);
  EXPECT_LT(to[1], 149.0 - 10.0);  // the last valid state does not touch it
  EXPECT_TRUE(prop.is_valid(to));
}

TEST(PushSystem, AFailedLcpSolveStopsThePropagation) {
  // Rigid constraints (cfm 0): pressing the cube into the east wall, the first ODE step's LCP
  // solve fails (test_world.cpp), so not even one propagation step is valid.
  const std::string text =
      "length_unit: mm\n"
      "world: {cfm: 0, contact: {soft_cfm: 0}, friction: {default: 0.15}}\n"
      "robot: {radius: 10, mass: 1, start: [118.9, 0]}\n"
      "goal: {position: [-100, 100], radius: 10}\n"
      "bodies:\n"
      "  - {name: east, shape: box, size: [2, 300, 50], pose: [150, 0, 0], category: fixed}\n"
      "  - {name: cube, shape: box, size: [20, 20, 20], pose: [138.9, 0, 0], mass: 0.5, "
      "category: free}\n";
  pp::PushSystem system(pp::parse_scene(text, "rigid.yaml"));
  auto& prop = system.propagator();
  std::vector<Real> to(system.start().size());
  const std::vector<Real> east = {10.0, 0.0};
  EXPECT_EQ(prop.propagate_while_valid(system.start(), east, 10, to), 0);
  EXPECT_EQ(prop.last_stop_reason(), pp::StopReason::kSolverFailed);
  EXPECT_EQ(prop.stops()[static_cast<std::size_t>(pp::StopReason::kSolverFailed)], 1);
  EXPECT_TRUE(same_bits(to, system.start()));  // the valid prefix is empty: `to` is the start
}

TEST(PushSystem, LeavingTheVelocityBoundsStopsThePropagation) {
  pp::PushSystem system(pp::load_scene(kScenes + "/paper_a.yaml"));
  auto& prop = system.propagator();
  std::vector<Real> x = system.start(), to(x.size());
  x[0] = -120.0;  // the robot in the open middle band, already at 18 units/s eastwards
  x[1] = 0.0;
  x[pp::kLinVel] = 18.0;
  const std::vector<Real> east = {10.0, 0.0};
  const int k = prop.propagate_while_valid(x, east, 50, to);
  EXPECT_EQ(prop.last_stop_reason(), pp::StopReason::kOutOfBounds);
  EXPECT_EQ(k, 2);  // 18.7, 19.4, then 20.1 > 20
  EXPECT_LE(to[pp::kLinVel], 20.0);
}

TEST(PushSystem, ValidatorSeesEveryStepAndCanStopIt) {
  struct CountingValidator final : pp::StepValidator {
    int calls = 0;
    int reject_at = 7;
    bool is_step_valid(physplan::StateView before, physplan::StateView after,
                       std::span<const pp::Contact> contacts) override {
      EXPECT_FALSE(contacts.empty());  // at least the floor
      EXPECT_NE(before[0], after[0]);  // the robot moves
      return ++calls < reject_at;
    }
  } validator;
  pp::PushSystem system(pp::load_scene(kScenes + "/paper_a.yaml"));
  system.set_validator(&validator);
  std::vector<Real> to(system.start().size());
  const std::vector<Real> u = {10.0, 0.0};
  EXPECT_EQ(system.propagator().propagate_while_valid(system.start(), u, 20, to), 6);
  EXPECT_EQ(system.propagator().last_stop_reason(), pp::StopReason::kRejectedByValidator);
  EXPECT_EQ(validator.calls, 7);
}

TEST(PushSystem, FreeCubePushedByTheRobotMovesAndStops) {
  pp::PushSystem system(pp::load_scene(kScenes + "/paper_a.yaml"));
  auto& prop = system.propagator();
  const int cube = system.state_offset(system.scene().find_body("cube1"));  // at (20, 100)
  std::vector<Real> x = system.start(), y(x.size());
  x[0] = -1.5;  // just west of cube1
  x[1] = 100.0;
  const std::vector<Real> push = {10.0, 0.0}, none = {0.0, 0.0};
  ASSERT_EQ(prop.propagate_while_valid(x, push, 10, y), 10);
  x = y;
  // Friction (0.74 N on the cube) slows the pair down: 4.7 units/s stop in under 10 s.
  for (int i = 0; i < 4; ++i) {
    ASSERT_EQ(prop.propagate_while_valid(x, none, 50, y), 50);
    x = y;
  }
  EXPECT_GT(y[cube] - 20.0, 5.0);                 // it moved
  EXPECT_NEAR(y[cube + pp::kLinVel], 0.0, 1e-6);  // and stopped
  EXPECT_NEAR(y[cube + 1], 100.0, 1e-3);          // straight, flat
  EXPECT_NEAR(y[cube + 2], 10.0, 1e-3);
}
