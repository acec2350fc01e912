// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <vector>

#include "physplan/replay.hpp"
#include "physplan/systems/point_mass.hpp"
#include "physplan/testing_support/propagated_path.hpp"

namespace physplan {
namespace {

using point_mass::PointMassSystem;

TEST(PointMass, ConstantForceInFreeSpaceMatchesTheClosedForm) {
  PointMassSystem system(point_mass::open_field());
  const std::vector<Real> from{1, 1, 0, 0}, u{0.5, 0.25};
  std::vector<Real> to(4);
  const int steps = system.propagator().propagate_while_valid(from, u, 10, to);
  ASSERT_EQ(steps, 10);
  const Real t = 1.0;  // 10 steps of 0.1 s
  EXPECT_NEAR(to[0], 1 + 0.5 * 0.5 * t * t, 1e-12);
  EXPECT_NEAR(to[1], 1 + 0.5 * 0.25 * t * t, 1e-12);
  EXPECT_NEAR(to[2], 0.5 * t, 1e-12);
  EXPECT_NEAR(to[3], 0.25 * t, 1e-12);
}

TEST(PointMass, StopsBeforeTheWallAndReportsTheValidPrefix) {
  PointMassSystem system(point_mass::narrow_passage());
  // From (4.05, 1) at 1 m/s towards the wall at x = 4.8: it gets there within the first second.
  const std::vector<Real> from{4.05, 1.0, 1.0, 0.0}, u{0.0, 0.0};
  std::vector<Real> to(4), trajectory(4 * 20);
  const int steps = system.propagator().propagate_while_valid(from, u, 20, to, trajectory);
  EXPECT_EQ(steps, 7);  // x = 4.75 after 7 steps; the 8th would end at 4.85, inside the wall
  EXPECT_NEAR(to[0], 4.75, 1e-12);
  EXPECT_EQ(trajectory[4 * 6 + 0], to[0]);
}

TEST(PointMass, ChordTestCatchesATunnellingStep) {
  point_mass::Scene scene = point_mass::open_field();
  scene.step_size = 1.0;  // a 2 m step would jump a 1 m wide box
  PointMassSystem system(scene);
  const std::vector<Real> from{2.0, 4.0, 2.0, 0.0}, u{0.0, 0.0};
  std::vector<Real> to(4);
  EXPECT_EQ(system.propagator().propagate_while_valid(from, u, 1, to), 0);
}

TEST(PointMass, SpeedLimitEndsPropagation) {
  PointMassSystem system(point_mass::open_field());
  const std::vector<Real> from{1, 1, 1.95, 0}, u{1.0, 0.0};
  std::vector<Real> to(4);
  EXPECT_EQ(system.propagator().propagate_while_valid(from, u, 10, to), 0);
}

TEST(PointMass, SceneValidationNamesTheField) {
  point_mass::Scene scene = point_mass::open_field();
  scene.mass = -1.0;
  try {
    PointMassSystem system(scene);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mass"), std::string::npos);
  }
  scene = point_mass::open_field();
  scene.start = {3.5, 3.0};  // inside the first box
  EXPECT_THROW(PointMassSystem{scene}, std::invalid_argument);
  EXPECT_THROW(point_mass::scene_by_name("nowhere"), std::invalid_argument);
}

TEST(Replay, ReproducesAHandMadePathBitForBit) {
  PointMassSystem system(point_mass::open_field());
  const Problem problem = system.problem();
  const std::vector<Real> controls{1, 1, 0.5, -0.2, -1, 1};
  const std::vector<int> steps{8, 8, 8};
  testing_support::PropagatedPath made = testing_support::propagate_path(problem, controls, steps);
  ASSERT_TRUE(made.all_steps_valid());
  ControlPath& path = made.path;
  const ReplayReport report = replay(problem, path);
  EXPECT_TRUE(report.all_steps_valid);
  EXPECT_EQ(report.max_state_error, 0.0);
  EXPECT_FALSE(report.reaches_goal);
  EXPECT_FALSE(report.ok());

  path.states[7] += 1e-3;  // tamper with a stored state
  EXPECT_GT(replay(problem, path).max_state_error, 0.0);
}

// execute(): every step's state, segments chained; a segment cut short by the wall ends there and
// the next starts from where it was cut. replay() hands out the execution it checked.
TEST(Execute, KeepsEveryStepAndGoesOnAfterAnInvalidSegment) {
  PointMassSystem system(point_mass::narrow_passage());
  const Problem problem = system.problem();
  const std::vector<Real> start{4.05, 1.0, 1.0, 0.0};
  const std::vector<Real> controls{0.0, 0.0, -10.0, 0.0};  // towards the wall, then back
  const std::vector<int> steps{20, 2};
  const Execution e = execute(problem, start, controls, steps);
  ASSERT_EQ(e.first_invalid_segment, 0);
  ASSERT_EQ(e.segment_end.size(), 2u);
  const int cut = e.segment_end[0];
  ASSERT_GT(cut, 0);
  ASSERT_LT(cut, 20);
  EXPECT_EQ(e.segment_end[1], cut + 2);
  EXPECT_EQ(e.steps(), cut + 2);
  EXPECT_EQ(e.dt, problem.step_size());

  // The same states, step by step, as the propagator gives them.
  std::vector<Real> x = start, next(4);
  for (int k = 1; k <= e.steps(); ++k) {
    const std::vector<Real> u = k <= cut ? std::vector<Real>{0.0, 0.0} : std::vector<Real>{-10, 0};
    ASSERT_EQ(system.propagator().propagate_while_valid(x, u, 1, next), 1) << k;
    for (int c = 0; c < 4; ++c) ASSERT_EQ(e.state(k)[c], next[c]) << k;
    x = next;
  }

  EXPECT_THROW(execute(problem, start, std::vector<Real>{1.0}, steps), std::invalid_argument);
  EXPECT_THROW(execute(problem, std::vector<Real>{1.0}, controls, steps), std::invalid_argument);
}

// AfterInvalid::kStop: the same execution up to the cut, and nothing after it.
TEST(Execute, StopsAtTheFirstInvalidSegmentWhenAsked) {
  PointMassSystem system(point_mass::narrow_passage());
  const Problem problem = system.problem();
  const std::vector<Real> start{4.05, 1.0, 1.0, 0.0};
  const std::vector<Real> controls{0.0, 0.0, -10.0, 0.0};
  const std::vector<int> steps{20, 2};
  const Execution on = execute(problem, start, controls, steps);
  const Execution stopped = execute(problem, start, controls, steps, AfterInvalid::kStop);
  EXPECT_EQ(stopped.first_invalid_segment, 0);
  ASSERT_EQ(stopped.segment_end.size(), 1u);
  EXPECT_EQ(stopped.segment_end[0], on.segment_end[0]);
  EXPECT_EQ(stopped.steps(), on.segment_end[0]);
  for (int k = 0; k <= stopped.steps(); ++k)
    for (int c = 0; c < 4; ++c) EXPECT_EQ(stopped.state(k)[c], on.state(k)[c]) << k;
  // A valid execution is the same either way.
  const std::vector<int> short_steps{2, 2};
  EXPECT_EQ(execute(problem, start, controls, short_steps, AfterInvalid::kStop).states,
            execute(problem, start, controls, short_steps).states);
}

TEST(Execute, ReplayHandsOutTheExecutionItChecked) {
  PointMassSystem system(point_mass::open_field());
  const Problem problem = system.problem();
  const std::vector<Real> controls{1, 1, 0.5, -0.2};
  const std::vector<int> steps{8, 6};
  const ControlPath path = testing_support::propagate_path(problem, controls, steps).path;
  const Execution direct = execute(problem, problem.start, path.controls, path.steps);
  Execution handed;
  const ReplayReport report = replay(problem, path, ReplayMode::kChained, &handed);
  EXPECT_TRUE(report.all_steps_valid);
  EXPECT_EQ(report.max_state_error, 0.0);
  EXPECT_EQ(handed.states, direct.states);
  EXPECT_EQ(handed.segment_end, (std::vector<int>{8, 14}));
}

}  // namespace
}  // namespace physplan
