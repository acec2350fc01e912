// SPDX-License-Identifier: BSD-3-Clause
// SST on the point mass: its cost of its path is the metric of the re-simulated path, its
// pruning keeps the witness invariant, and with more iterations its cost never increases. (The
// contract suite, test_contract.cpp, covers what every planner promises; test_physics_sst the
// push world.)
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "physplan/contract/contract.hpp"
#include "physplan/metrics/metrics.hpp"
#include "physplan/planners/registry.hpp"
#include "physplan/planners/sst.hpp"
#include "physplan/replay.hpp"
#include "physplan/systems/point_mass.hpp"
#include "planner_test_support.hpp"

namespace physplan {
namespace {

using point_mass::PointMassSystem;

constexpr std::int64_t kBudget = 4000;  // iterations: the first solution comes after a few hundred

class SstObjective : public ::testing::TestWithParam<Objective> {};

// The planner sums lib's terms per segment as it grows the tree; the metrics sum the same terms
// over the replayed trajectory. Action sums per segment in the same order: equal to the bit.
// The others sum per step, so they agree to the rounding of a different grouping.
TEST_P(SstObjective, CostOfItsPathIsTheReSimulatedMetric) {
  PointMassSystem system(point_mass::open_field());
  const Problem problem = system.problem();
  Sst sst(problem, {.objective = GetParam(), .seed = 3});
  const PlannerResult r = sst.solve({.max_iterations = kBudget});
  ASSERT_TRUE(r.solved());
  ASSERT_FALSE(r.improvements.empty());
  EXPECT_TRUE(replay(problem, r.path).ok());
  const Real cost = r.improvements.back().cost;
  EXPECT_EQ(cost, sst.best_cost());
  const metrics::Trajectory t = metrics::record(problem, r.path);
  const Real m = metrics::measure(GetParam(), t);
  if (GetParam() == Objective::kAction)
    EXPECT_EQ(cost, m);
  else
    EXPECT_NEAR(cost, m, 1e-12 * std::max(Real{1.0}, std::fabs(m)));
  EXPECT_GT(cost, 0.0);
}

INSTANTIATE_TEST_SUITE_P(AllObjectives, SstObjective, ::testing::ValuesIn(kObjectives),
                         [](const ::testing::TestParamInfo<Objective>& param_info) {
                           return std::string(to_string(param_info.param));
                         });

// The witness invariant, after many iterations with pruning at work:
//   - witnesses lie more than delta_s apart (a new one is made only farther than that);
//   - each has a representative, a live, active node within delta_s of it, or none once its
//     representative was retired as a dead end (until a node reaches the ball again); without
//     retirement the representative is the cheapest of the live nodes assigned to the witness;
//   - every live node is active exactly when it represents its witness, and no inactive node is
//     a leaf (pruning deletes those), except the result's node, which counts as its own child;
//   - the only node without a witness is the best solution;
//   - child counts match the tree, costs never decrease from parent to child.
// Parameter: dead_end_failures (0: no node is ever retired).
class SstInvariant : public ::testing::TestWithParam<int> {};

TEST_P(SstInvariant, PruningKeepsTheWitnessInvariant) {
  PointMassSystem system(point_mass::narrow_passage());
  Sst sst(system.problem(),
          {.objective = Objective::kAction, .dead_end_failures = GetParam(), .seed = 5});
  sst.solve({.max_iterations = 6000});
  ASSERT_TRUE(sst.solved());
  const bool retiring = GetParam() > 0;
  const Tree& tree = sst.tree();
  const Real ds2 = sst.pruning_radius() * sst.pruning_radius();

  for (Index a = 0; a < sst.witness_count(); ++a)
    for (Index b = 0; b < a; ++b)
      ASSERT_GT(squared_distance(sst.witness_key(a), sst.witness_key(b)), ds2)
          << "witnesses " << a << " and " << b;

  std::vector<Real> key(sst.witness_key_dimension());
  Index represented = 0;
  for (Index w = 0; w < sst.witness_count(); ++w) {
    const Index rep = sst.representative(w);
    if (rep == kNoIndex) {
      EXPECT_TRUE(retiring) << "witness " << w << " has no representative";
      continue;
    }
    ++represented;
    ASSERT_FALSE(tree.removed(rep));
    EXPECT_EQ(sst.witness_of(rep), w);
    sst.witness_key_of(tree.state(rep), key);
    EXPECT_LE(squared_distance(key, sst.witness_key(w)), ds2) << "witness " << w;
  }
  EXPECT_GE(represented, sst.witness_count() - sst.dead_ends());

  std::vector<Index> children(static_cast<std::size_t>(tree.size()), 0);
  Index live = 0, inactive = 0;
  for (Index i = 0; i < tree.size(); ++i) {
    if (tree.removed(i)) continue;
    ++live;
    if (tree.parent(i) != kNoIndex) {
      ++children[static_cast<std::size_t>(tree.parent(i))];
      EXPECT_GE(sst.cost(i), sst.cost(tree.parent(i))) << "node " << i;
    }
    if (sst.witness_of(i) == kNoIndex) {  // a solution: only the best one is kept
      EXPECT_EQ(i, sst.best_node());
      EXPECT_TRUE(system.goal().is_satisfied(tree.state(i)));
      continue;
    }
    if (!retiring) {
      EXPECT_LE(sst.cost(sst.representative(sst.witness_of(i))), sst.cost(i)) << "node " << i;
    }
  }
  for (Index i = 0; i < tree.size(); ++i) {
    if (tree.removed(i)) continue;
    const Index pinned = i == sst.best_node() ? 1 : 0;
    EXPECT_EQ(sst.child_count(i), children[static_cast<std::size_t>(i)] + pinned) << "node " << i;
    if (sst.is_active(i)) continue;
    ++inactive;
    EXPECT_GT(sst.child_count(i), 0) << "node " << i << " is an inactive leaf";
  }
  EXPECT_EQ(live, sst.counters().tree_size);
  EXPECT_EQ(live - inactive, represented);  // one active node per represented witness
  EXPECT_GT(sst.nodes_pruned(), 0) << "nothing was pruned: the test does not test pruning";
  if (retiring) {
    EXPECT_GT(sst.dead_ends(), 0) << "nothing was retired: the test does not test retiring";
  } else {
    EXPECT_EQ(sst.dead_ends(), 0);
  }
}

INSTANTIATE_TEST_SUITE_P(DeadEndFailures, SstInvariant, ::testing::Values(0, 20));

// A node none of whose extensions is valid is retired after dead_end_failures of them; with
// every propagation failing, every active node but the root is retired in the end, and the
// selection still finds one (the root, which is never retired).
TEST(Sst, RetiresDeadEndsAndKeepsTheRoot) {
  PointMassSystem system(point_mass::open_field());
  testing_support::FreezablePropagator propagator(system.propagator());
  Problem problem = system.problem();
  problem.propagator = &propagator;
  Sst sst(problem, {.dead_end_failures = 5, .seed = 4});
  for (int i = 0; i < 300; ++i) sst.step();
  const Index witnesses = sst.witness_count();
  const std::int64_t retired_before = sst.dead_ends();
  ASSERT_GT(witnesses, 20);
  propagator.frozen = true;
  for (int i = 0; i < 20000; ++i) sst.step();
  EXPECT_GT(sst.dead_ends(), retired_before);
  EXPECT_EQ(sst.witness_count(), witnesses);  // nothing new grew
  Index represented = 0;
  for (Index w = 0; w < sst.witness_count(); ++w) represented += sst.representative(w) != kNoIndex;
  EXPECT_EQ(represented, 1);
  EXPECT_TRUE(sst.is_active(0));
  // Every empty witness lost its representative to a retirement (a witness may have lost one
  // before, and been reached again, while the propagator still worked).
  EXPECT_GE(sst.dead_ends(), sst.witness_count() - represented);
}

// Anytime: the recorded costs fall strictly, at non-decreasing times and iterations; solving
// on (more time) never gives a costlier path; the last record is the cost of the path.
TEST(Sst, CostNeverIncreasesWithMoreIterations) {
  PointMassSystem system(point_mass::open_field());
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    Sst sst(system.problem(), {.objective = Objective::kDuration, .seed = seed});
    Real previous = std::numeric_limits<Real>::infinity();
    for (int round = 0; round < 6; ++round) {
      const PlannerResult r = sst.solve({.max_iterations = 1000});
      if (!r.solved()) continue;
      const Real cost = r.improvements.back().cost;
      EXPECT_LE(cost, previous) << "seed " << seed << ", round " << round;
      previous = cost;
    }
    const std::vector<CostImprovement>& h = sst.improvements();
    ASSERT_FALSE(h.empty()) << "seed " << seed;
    for (std::size_t i = 1; i < h.size(); ++i) {
      EXPECT_LT(h[i].cost, h[i - 1].cost) << "seed " << seed;
      EXPECT_GE(h[i].seconds, h[i - 1].seconds);
      EXPECT_GT(h[i].iterations, h[i - 1].iterations);
    }
    EXPECT_LE(h.back().seconds, sst.counters().total_seconds);
    EXPECT_LE(h.back().iterations, sst.counters().iterations);
    EXPECT_GT(h.size(), 1u) << "seed " << seed << ": the first solution was never improved";
  }
}

// After its first solution SST goes on (kContinue, solved() true, the status exact); with a cost
// threshold it stops once a solution costs at most that.
TEST(Sst, GoesOnAfterTheFirstSolutionUnlessTheCostThresholdIsMet) {
  PointMassSystem system(point_mass::open_field());
  Sst sst(system.problem(), {.seed = 2});
  std::int64_t first = 0;
  while (!sst.solved() && sst.counters().iterations < kBudget) sst.step();
  ASSERT_TRUE(sst.solved());
  first = sst.counters().iterations;
  EXPECT_EQ(sst.result().status, Status::kExact);
  EXPECT_EQ(sst.step(), StepOutcome::kContinue);
  EXPECT_EQ(sst.counters().iterations, first + 1);

  Sst bounded(system.problem(), {.cost_threshold = 1e9, .seed = 2});
  const PlannerResult r = bounded.solve({.max_iterations = kBudget});
  EXPECT_EQ(r.status, Status::kExact);
  EXPECT_EQ(r.counters.iterations, first) << "a threshold every solution meets stops at the first";
  EXPECT_EQ(bounded.step(), StepOutcome::kSolved);
}

TEST(Sst, LinearAndKdTreeWitnessesGrowTheSameTree) {
  PointMassSystem system(point_mass::open_field());
  Sst kd(system.problem(), {.nearest = NearestKind::kKdTree, .seed = 3});
  Sst linear(system.problem(), {.nearest = NearestKind::kLinear, .seed = 3});
  const PlannerResult a = kd.solve({.max_iterations = 2000});
  const PlannerResult b = linear.solve({.max_iterations = 2000});
  EXPECT_EQ(a.path.states, b.path.states);
  EXPECT_EQ(kd.tree().size(), linear.tree().size());
  EXPECT_EQ(kd.witness_count(), linear.witness_count());
}

TEST(Sst, RegistryTakesTheObjectiveAndRejectsPowerSayingWhy) {
  PointMassSystem system(point_mass::open_field());
  const auto planner = make_planner("sst", system.problem(), {{"objective", "smoothness"}});
  EXPECT_EQ(dynamic_cast<const Sst&>(*planner).settings().objective, Objective::kSmoothness);
  EXPECT_TRUE(planner_entry("sst").optimises);
  EXPECT_FALSE(planner_entry("rrt").optimises);
  try {
    make_planner("sst", system.problem(), {{"objective", "power"}});
    ADD_FAILURE() << "objective power was accepted";
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("objective"), std::string::npos) << message;
    EXPECT_NE(message.find("signed"), std::string::npos) << message;
    EXPECT_NE(message.find("work"), std::string::npos) << message;
  }
}

// The contract's check, with SST's own ranges: each value just outside what SstSettings accepts.
TEST(Sst, RejectsOutOfRangeSettingsNamingThem) {
  contract::ContractOptions options;
  options.bad_settings = {
      {"selection_radius", "0"}, {"selection_radius", "1.5"}, {"pruning_radius", "-0.1"},
      {"pruning_radius", "1.5"}, {"cost_threshold", "-1"},    {"dead_end_failures", "-1"},
      {"objective", "power"},    {"objective", "speed"},      {"nearest", "octree"}};
  const contract::PropertyResult r =
      contract::check_rejects_bad_settings(contract::registered("sst"), options);
  EXPECT_TRUE(r.passed) << r.message;
}

}  // namespace
}  // namespace physplan
