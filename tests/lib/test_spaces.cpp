// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <cmath>

#include "physplan/control_space.hpp"
#include "physplan/goal.hpp"
#include "physplan/problem.hpp"
#include "physplan/state_space.hpp"
#include "physplan/systems/point_mass.hpp"

namespace physplan {
namespace {

StateSpace planar_space() {
  return StateSpace(
      {0, 0, -1, -1}, {10, 10, 1, 1},
      CoordinateProjection({0, 1, 2, 3}, {1, 1, 0.5, 0.5}, {0, 0, -1, -1}, {10, 10, 1, 1}));
}

TEST(StateSpace, DistanceIsWeightedEuclideanInTheMetric) {
  const StateSpace space = planar_space();
  const std::vector<Real> a{0, 0, 0, 0}, b{3, 4, 1, 0};
  EXPECT_DOUBLE_EQ(space.distance(a, b), std::sqrt(9.0 + 16.0 + 0.25));
  std::vector<Real> ka(4), kb(4);
  space.to_metric(a, ka);
  space.to_metric(b, kb);
  EXPECT_DOUBLE_EQ(std::sqrt(squared_distance(ka, kb)), space.distance(a, b));
}

TEST(StateSpace, BoundsRejectOutsideAndNaN) {
  const StateSpace space = planar_space();
  EXPECT_TRUE(space.within_bounds(std::vector<Real>{5, 5, 0, 0}));
  EXPECT_FALSE(space.within_bounds(std::vector<Real>{11, 5, 0, 0}));
  EXPECT_FALSE(space.within_bounds(std::vector<Real>{5, 5, std::nan(""), 0}));
}

TEST(StateSpace, SamplesTheMetricBox) {
  const StateSpace space = planar_space();
  Rng rng(1);
  std::vector<Real> key(4);
  for (int i = 0; i < 1000; ++i) {
    space.sample_metric(rng, key);
    ASSERT_GE(key[0], 0.0);
    ASSERT_LT(key[1], 10.0);
    ASSERT_GE(key[2], -0.5);  // velocities are scaled by their weight
    ASSERT_LT(key[3], 0.5);
  }
}

TEST(StateSpace, RejectsMetricCoordinateOutsideTheState) {
  EXPECT_THROW(StateSpace({0}, {1}, CoordinateProjection({3}, {1}, {0}, {1})),
               std::invalid_argument);
}

TEST(CoordinateProjection, RejectsNonPositiveWeightNamingIt) {
  try {
    CoordinateProjection({0, 1}, {1.0, 0.0}, {0, 0}, {1, 1});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("weights[1]"), std::string::npos) << e.what();
  }
}

TEST(ControlSpace, SamplesWithinBoundsAndChecksThem) {
  const ControlSpace controls({-10, -10}, {10, 10});
  Rng rng(2);
  std::vector<Real> u(2);
  for (int i = 0; i < 1000; ++i) {
    controls.sample_uniform(rng, u);
    ASSERT_TRUE(controls.within_bounds(u));
  }
  EXPECT_FALSE(controls.within_bounds(std::vector<Real>{10.5, 0}));
  EXPECT_THROW(ControlSpace({1}, {1}), std::invalid_argument);
}

TEST(BallGoal, DistanceIsZeroInsideAndSamplesLieInside) {
  const BallGoal goal({0, 1}, {9, 9}, 0.5, {0, 1}, 4);
  EXPECT_EQ(goal.distance(std::vector<Real>{9.2, 9.2, 5, 5}), 0.0);
  EXPECT_NEAR(goal.distance(std::vector<Real>{9, 7, 0, 0}), 1.5, 1e-12);
  Rng rng(3);
  std::vector<Real> key(4);
  for (int i = 0; i < 200; ++i) {
    goal.sample_metric(rng, key);
    ASSERT_TRUE(goal.is_satisfied(std::vector<Real>{key[0], key[1], 0, 0}));
    ASSERT_EQ(key[2], 0.0);
  }
}

TEST(Problem, ValidateNamesTheBadField) {
  point_mass::PointMassSystem system(point_mass::open_field());
  Problem p = system.problem();
  EXPECT_NO_THROW(p.validate());
  p.max_control_steps = 0;
  try {
    p.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("max_control_steps"), std::string::npos);
  }
  p = system.problem();
  p.start.pop_back();
  EXPECT_THROW(p.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace physplan
