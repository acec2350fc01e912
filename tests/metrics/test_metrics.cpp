// SPDX-License-Identifier: BSD-3-Clause
// The metrics against values computed by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "physplan/cost.hpp"
#include "physplan/metrics/metrics.hpp"
#include "physplan/metrics/summary.hpp"
#include "physplan/systems/point_mass.hpp"
#include "physplan/testing_support/propagated_path.hpp"

namespace physplan::metrics {
namespace {

using point_mass::PointMassSystem;
using testing_support::propagate_path;
using testing_support::PropagatedPath;

// One segment of constant force F from rest in free space, duration T = n dt:
// distance covered eps = F T^2 / (2 m); action = |F| T eps; power = F . d / T = |F| eps / T.
TEST(Metrics, ConstantForceFromRestHasAnalyticActionAndPower) {
  PointMassSystem system(point_mass::open_field());
  const Problem problem = system.problem();  // start (1, 1) at rest, m = 1, dt = 0.1
  const std::vector<Real> u{0.6, 0.8};       // |F| = 1
  const std::vector<int> steps{10};
  const PropagatedPath made = propagate_path(problem, u, steps);
  ASSERT_TRUE(made.all_steps_valid());
  const Trajectory t = record(problem, made.path);
  ASSERT_TRUE(t.all_steps_valid);
  ASSERT_EQ(t.steps(), 10);
  const Real T = 1.0, eps = 1.0 * T * T / 2.0;
  EXPECT_NEAR(duration(t), T, 1e-12);
  EXPECT_NEAR(path_length(t), eps, 1e-12);  // a straight line
  EXPECT_NEAR(action(t), 1.0 * T * eps, 1e-12);
  EXPECT_NEAR(power(t), 1.0 * eps / T, 1e-12);
  // Constant acceleration: zero jerk everywhere (no force switch inside one segment).
  EXPECT_NEAR(smoothness(t), 0.0, 1e-9);
}

// Two segments by hand: +F for 5 steps, then -F for 5 steps along x, from rest.
TEST(Metrics, TwoSegmentCaseByHand) {
  PointMassSystem system(point_mass::open_field());
  const Problem problem = system.problem();
  const std::vector<Real> controls{1.0, 0.0, -1.0, 0.0};
  const std::vector<int> steps{5, 5};
  const PropagatedPath made = propagate_path(problem, controls, steps);
  ASSERT_TRUE(made.all_steps_valid());
  const Trajectory t = record(problem, made.path);
  // Segment 1: accelerate from rest for 0.5 s: eps1 = 0.5 * 0.25 = 0.125, v = 0.5.
  // Segment 2: decelerate from 0.5 to 0 in 0.5 s: eps2 = 0.5 * 0.5 - 0.125 = 0.125.
  EXPECT_NEAR(action(t), 1.0 * 0.5 * 0.125 + 1.0 * 0.5 * 0.125, 1e-12);
  // Power: (+1)(+0.125)/0.5 + (-1)(+0.125)/0.5 = 0.
  EXPECT_NEAR(power(t), 0.0, 1e-12);
  EXPECT_EQ(summarise(t).segments, 2);
  // The one force switch (delta a = 2 m/s^2, at a sample) is the only jerk. Past the switch
  // p_k = q(k) + (delta a dt^2 / 2) (k - s)^2 with q quadratic, so the third difference is
  // nonzero in exactly two windows, each giving jerk delta a / (2 dt):
  // S = 2 (delta a / (2 dt))^2 dt = delta a^2 / (2 dt).
  const Real delta_a = 2.0, dt = 0.1;
  const Real expected = delta_a * delta_a / (2 * dt);
  EXPECT_NEAR(smoothness(t), expected, 1e-6);
  // Work counts the braking as spent where power cancels it: each segment's force does
  // |F| eps = 0.125 of work, pushing along the motion, then against it.
  EXPECT_NEAR(work(t), 0.125 + 0.125, 1e-12);
  EXPECT_EQ(summarise(t).work, work(t));
}

// A planner's cost of a path, summed segment by segment over what its propagation produced
// (PathCost), is the metric of the replayed path, for every objective: on a random path of 12
// segments, some of one or two steps, so that the smoothness of a segment reaches back across
// more than one boundary.
TEST(PathCost, SegmentCostsAddUpToTheMetricsOfTheReplay) {
  PointMassSystem system(point_mass::Scene{});  // an empty room
  const Problem problem = system.problem();
  Rng rng(7);
  std::vector<Real> controls;
  std::vector<int> steps;
  for (int i = 0; i < 12; ++i) {
    // Forces of at most 0.3 N for 5.4 s move the robot less than 4.4 m from (1, 1): it stays
    // in the empty room, below the speed limit.
    controls.push_back(rng.uniform(-0.3, 0.3));
    controls.push_back(rng.uniform(-0.3, 0.3));
    steps.push_back(i % 3 == 0 ? 1 + i % 2 : 6);
  }
  const PropagatedPath made = propagate_path(problem, controls, steps);
  ASSERT_TRUE(made.all_steps_valid());
  const ControlPath& path = made.path;
  const Trajectory t = record(problem, path);
  ASSERT_TRUE(t.all_steps_valid);
  // measure() is the metric of each objective,
  EXPECT_EQ(measure(Objective::kDuration, t), duration(t));
  EXPECT_EQ(measure(Objective::kPathLength, t), path_length(t));
  EXPECT_EQ(measure(Objective::kAction, t), action(t));
  EXPECT_EQ(measure(Objective::kSmoothness, t), smoothness(t));
  EXPECT_EQ(measure(Objective::kWork, t), work(t));
  // and the segments' costs add up to it.
  for (Objective objective : kObjectives) {
    const PathCost cost(objective, {}, problem.step_size(), 4);
    PathTail tail = cost.start(problem.start);
    Real sum = 0.0;
    for (int i = 0; i < path.segment_count(); ++i)
      sum += cost.segment(tail, path.control(i), made.trajectories[static_cast<std::size_t>(i)],
                          path.steps[static_cast<std::size_t>(i)], tail);
    const Real expected = measure(objective, t);
    EXPECT_NEAR(sum, expected, 1e-12 * std::max(Real{1.0}, expected)) << to_string(objective);
    EXPECT_GT(sum, 0.0) << to_string(objective);
    if (objective == Objective::kAction) {
      EXPECT_EQ(sum, expected);  // summed in the same order
    }
  }
}

TEST(PathCost, ObjectivesByNameAndPowerIsNotOne) {
  for (Objective objective : kObjectives)
    EXPECT_EQ(parse_objective(to_string(objective)), objective);
  EXPECT_THROW(parse_objective("power", "--objective"), std::invalid_argument);
  try {
    parse_objective("energy", "--objective");
    ADD_FAILURE() << "accepted 'energy'";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--objective = 'energy': expected one of duration, "
                                         "path_length, action, smoothness, work"),
              std::string::npos)
        << e.what();
  }
}

// trajectory() on an execution already made is record(): the same numbers, also for a path
// whose first segment the wall cuts short.
TEST(Metrics, TrajectoryOfAnExecutionIsTheRecordedTrajectory) {
  PointMassSystem system(point_mass::narrow_passage());
  const Problem problem = system.problem();
  const std::vector<Real> start{4.05, 1.0, 1.0, 0.0}, controls{0.0, 0.0, -10.0, 0.5};
  const std::vector<int> steps{20, 2};
  const ControlPath path = propagate_path(problem, start, controls, steps).path;
  const Execution e = execute(problem, path.state(0), path.controls, path.steps);

  const Trajectory a = record(problem, path);
  const Trajectory b = trajectory(path, e);
  EXPECT_FALSE(a.all_steps_valid);
  EXPECT_EQ(a.all_steps_valid, b.all_steps_valid);
  EXPECT_EQ(a.dt, b.dt);
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.fx, b.fx);
  EXPECT_EQ(a.fy, b.fy);
  EXPECT_EQ(a.segment, b.segment);
  EXPECT_EQ(a.segment_begin, b.segment_begin);
  EXPECT_EQ(action(a), action(b));

  // What each holds, step by step: the executed positions, the force of the step's segment.
  const int cut = e.segment_end[0];
  ASSERT_EQ(b.steps(), cut + 2);
  EXPECT_EQ(b.segment_begin, (std::vector<int>{0, cut, cut + 2}));
  for (int k = 0; k <= b.steps(); ++k) {
    EXPECT_EQ(b.x[static_cast<std::size_t>(k)], e.state(k)[0]) << k;
    EXPECT_EQ(b.y[static_cast<std::size_t>(k)], e.state(k)[1]) << k;
  }
  for (int k = 0; k < b.steps(); ++k) {
    const int segment = k < cut ? 0 : 1;
    EXPECT_EQ(b.segment[static_cast<std::size_t>(k)], segment);
    EXPECT_EQ(b.fx[static_cast<std::size_t>(k)], path.control(segment)[0]);
    EXPECT_EQ(b.fy[static_cast<std::size_t>(k)], path.control(segment)[1]);
  }
}

TEST(Summary, DescribesASmallSample) {
  const Statistics s = describe({3, 1, 2, 5, 4, std::nan("")});
  EXPECT_EQ(s.n, 5);
  EXPECT_DOUBLE_EQ(s.mean, 3.0);
  EXPECT_DOUBLE_EQ(s.median, 3.0);
  EXPECT_NEAR(s.stddev, std::sqrt(2.5), 1e-12);
  const Real half = 2.776 * std::sqrt(2.5) / std::sqrt(5.0);
  EXPECT_NEAR(s.mean_ci.low, 3.0 - half, 1e-9);
  EXPECT_EQ(s.median_ci.low, 1.0);  // n = 5: the whole range
  EXPECT_EQ(s.median_ci.high, 5.0);
}

TEST(Summary, MedianIntervalFromOrderStatistics) {
  std::vector<Real> v;
  for (int i = 1; i <= 10; ++i) v.push_back(i);
  const Statistics s = describe(v);
  // n = 10: k = 1 (P(X <= 1) = 11/1024 < 2.5 %, P(X <= 2) = 56/1024 > 2.5 %): [x_2, x_9].
  EXPECT_EQ(s.median_ci.low, 2.0);
  EXPECT_EQ(s.median_ci.high, 9.0);
}

TEST(Summary, MedianWithInfinitiesCountsThemAsTheLargestValues) {
  constexpr Real kInf = std::numeric_limits<Real>::infinity();
  // Ten values, 1..7 and three infinities: the order statistics as for finite values.
  const Median m = median_with_infinities({kInf, 3.0, 1.0, kInf, 2.0, 7.0, 5.0, kInf, 4.0, 6.0});
  EXPECT_EQ(m.median, 5.5);  // (5 + 6) / 2
  EXPECT_EQ(m.ci.low, 2.0);  // x_(2) and x_(9), as describe's interval of ten values
  EXPECT_EQ(m.ci.high, kInf);
  EXPECT_EQ(median_with_infinities({1.0, kInf, kInf, kInf}).median, kInf);
  const Statistics finite = metrics::describe({1, 2, 3, 4, 5, 6, 7, 8, 9, 10});
  const Median same = median_with_infinities({1, 2, 3, 4, 5, 6, 7, 8, 9, 10});
  EXPECT_EQ(same.median, finite.median);
  EXPECT_EQ(same.ci.low, finite.median_ci.low);
  EXPECT_EQ(same.ci.high, finite.median_ci.high);
  EXPECT_THROW(median_with_infinities({}), std::invalid_argument);
  EXPECT_THROW(median_with_infinities({1.0, std::nan("")}), std::invalid_argument);
}

TEST(Summary, WilsonIntervalForSuccessRate) {
  const Rate r = success_rate(10, 10);
  EXPECT_EQ(r.rate, 1.0);
  EXPECT_NEAR(r.ci.low, 0.7225, 1e-3);
  EXPECT_EQ(r.ci.high, 1.0);
  EXPECT_EQ(success_rate(0, 0).rate, 0.0);
}

TEST(MannWhitney, ExactPValueForSeparatedSamples) {
  // Completely separated samples of 5 and 5: U = 0, p = 2 / C(10, 5) = 2 / 252.
  const UTest t = mann_whitney_u({1, 2, 3, 4, 5}, {6, 7, 8, 9, 10});
  EXPECT_TRUE(t.exact);
  EXPECT_EQ(t.u, 0.0);
  EXPECT_NEAR(t.p_value, 2.0 / 252.0, 1e-12);
}

TEST(MannWhitney, IdenticalSamplesGiveNoEvidence) {
  const UTest t = mann_whitney_u({1, 1, 1}, {1, 1, 1});
  EXPECT_FALSE(t.exact);
  EXPECT_EQ(t.p_value, 1.0);
  EXPECT_EQ(mann_whitney_u({}, {1.0}).p_value, 1.0);
}

TEST(MannWhitney, NormalApproximationWithTies) {
  std::vector<Real> a, b;
  for (int i = 0; i < 30; ++i) {
    a.push_back(i % 7);
    b.push_back(i % 7 + 3);
  }
  const UTest t = mann_whitney_u(a, b);
  EXPECT_FALSE(t.exact);
  EXPECT_LT(t.p_value, 1e-4);
}

TEST(FisherExact, MatchesTheHypergeometricTablesByHand) {
  // 3/4 against 1/4: tables with 0..4 successes in a (4 in all) have probabilities
  // 1, 16, 36, 16, 1 over 70; at most as likely as 16/70: 1 + 16 + 16 + 1 = 34 / 70.
  EXPECT_NEAR(fisher_exact(3, 4, 1, 4), 34.0 / 70.0, 1e-12);
  // 10/10 against 0/10: only the observed table and its mirror, 2 / C(20, 10).
  EXPECT_NEAR(fisher_exact(10, 10, 0, 10), 2.0 / 184756.0, 1e-15);
  EXPECT_NEAR(fisher_exact(8, 10, 1, 6), 0.034965034965, 1e-9);  // scipy.stats.fisher_exact
  EXPECT_EQ(fisher_exact(5, 5, 5, 5), 1.0);
  EXPECT_EQ(fisher_exact(0, 0, 3, 4), 1.0);
  EXPECT_THROW(fisher_exact(5, 4, 1, 4), std::invalid_argument);
  EXPECT_THROW(fisher_exact(-1, 4, 1, 4), std::invalid_argument);
}

TEST(Quantile, InterpolatesBetweenOrderStatistics) {
  const std::vector<Real> v{7.0, 1.0, 3.0, 5.0, NAN};  // numpy.quantile([1, 3, 5, 7], q)
  EXPECT_DOUBLE_EQ(quantile(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile(v, 0.25), 2.5);
  EXPECT_DOUBLE_EQ(quantile(v, 0.5), 4.0);
  EXPECT_DOUBLE_EQ(quantile(v, 1.0), 7.0);
  EXPECT_TRUE(std::isnan(quantile({}, 0.5)));
  EXPECT_THROW(quantile(v, 1.5), std::invalid_argument);
}

TEST(Bonferroni, DividesAlphaByTheNumberOfTests) {
  EXPECT_DOUBLE_EQ(bonferroni_threshold(0.05, 10), 0.005);
  EXPECT_DOUBLE_EQ(bonferroni_threshold(0.05, 0), 0.05);
}

}  // namespace
}  // namespace physplan::metrics
