// SPDX-License-Identifier: BSD-3-Clause
// The SyCLoP planner on the point mass: its loops, what one expansion teaches the estimates, free
// volume measured once, restarts, and records that do not depend on what ran before. (The
// planner contract, test_contract.cpp, covers both registered variants too.)
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <string>
#include <vector>

#include "../planner_test_support.hpp"
#include "physplan/planners/registry.hpp"
#include "physplan/planners/syclop/syclop.hpp"
#include "physplan/systems/point_mass.hpp"
#include "physplan/testing_support/refusal.hpp"
#include "syclop_test_support.hpp"

namespace physplan {
namespace {

using point_mass::PointMassSystem;
using syclop::Decomposition;
using syclop::expect_chain;
using syclop::LowLevelKind;
using syclop::Point;
using syclop::region_at;
using testing_support::FreezablePropagator;

// Plays back scripted motions instead of integrating the dynamics (each a list of (x, y) states,
// one a step), then motions too short to keep. Every state is valid.
class ScriptedPropagator final : public Propagator {
 public:
  std::vector<std::vector<Point>> script;
  int propagate_while_valid(StateView from, ControlView, int steps, MutableStateView to,
                            MutableStateView trajectory, const Deadline&) override {
    std::copy(from.begin(), from.end(), to.begin());
    if (next_ >= script.size()) return 0;
    const std::vector<Point>& motion = script[next_++];
    const int valid = std::min(steps, static_cast<int>(motion.size()));
    for (int j = 0; j < valid; ++j) {
      const Real state[4] = {motion[j][0], motion[j][1], 0.0, 0.0};
      std::copy(state, state + 4, trajectory.begin() + 4 * static_cast<std::ptrdiff_t>(j));
      std::copy(state, state + 4, to.begin());
    }
    return valid;
  }
  bool is_valid(StateView) override { return true; }
  Real step_size() const override { return 0.1; }

 private:
  std::size_t next_ = 0;
};

TEST(Syclop, AnExpansionCreditsEveryRegionBoundaryItsMotionCrossed) {
  for (const LowLevelKind kind : {LowLevelKind::kRrt, LowLevelKind::kEst}) {
    PointMassSystem system(point_mass::open_field());
    ScriptedPropagator scripted;
    // From the root in region 0, one motion through region 1 into region 2 (x in [2, 3]).
    scripted.script = {{{1.5, 0.5}, {2.25, 0.95}}};
    Problem problem = system.problem();
    problem.propagator = &scripted;
    problem.start = {0.5, 0.5, 0.0, 0.0};
    problem.min_control_steps = problem.max_control_steps = 2;
    Syclop planner(problem, kind, {.goal_bias = 0.0, .seed = 3});
    ASSERT_EQ(planner.step(), StepOutcome::kContinue);

    const Decomposition& d = *planner.decomposition();
    const syclop::RegionTree& t = planner.region_tree();
    ASSERT_EQ(t.tree.size(), 2);
    EXPECT_EQ(t.location[1].region, 2);
    EXPECT_EQ(t.location[1].cell, d.locate(Point{2.25, 0.95}).cell);
    EXPECT_EQ(t.region_size(2), 1);
    EXPECT_EQ(planner.syclop_counters().crossings, 2);
    const syclop::LeadGraph& g = *planner.lead_graph();
    EXPECT_EQ(g.edge_coverage(d.find_edge(0, 1)), 1);
    EXPECT_EQ(g.edge_coverage(d.find_edge(1, 2)), 1);
    EXPECT_FALSE(d.adjacent(0, 2)) << "so the motion was credited to two edges, not one";
    EXPECT_EQ(g.coverage(2), 1);
    // A motion too short to keep adds nothing.
    planner.step();
    EXPECT_EQ(t.tree.size(), 2);
    EXPECT_EQ(planner.syclop_counters().crossings, 2);
  }
}

TEST(Syclop, MeasuresFreeVolumeOncePerPlannerNotOncePerRun) {
  PointMassSystem system(point_mass::narrow_passage());
  for (const LowLevelKind kind : {LowLevelKind::kRrt, LowLevelKind::kEst}) {
    Syclop planner(system.problem(), kind, {.seed = 2});
    EXPECT_EQ(planner.decomposition(), nullptr);
    const PlannerResult first = planner.solve({.max_iterations = 30000});
    ASSERT_TRUE(first.solved()) << planner.name();
    const Decomposition* decomposition = planner.decomposition();
    ASSERT_NE(decomposition, nullptr);
    EXPECT_EQ(decomposition->free_volume_checks(),
              100 * decomposition->settings().free_volume_samples);
    planner.clear();
    const PlannerResult again = planner.solve({.max_iterations = 30000});
    EXPECT_EQ(planner.decomposition(), decomposition) << "kept across clear()";
    EXPECT_EQ(again.path.states, first.path.states) << "the kept estimate changes nothing";

    // A free volume measured once, on another system of the same scene, can serve any number of
    // planners: none of them measures it again, and each plans as if it had.
    PointMassSystem elsewhere(point_mass::narrow_passage());
    const syclop::FreeVolume known = syclop::measure_free_volume(elsewhere.problem());
    EXPECT_EQ(known.share.size(), 100u);
    PointMassSystem twin(point_mass::narrow_passage());
    Syclop sharing(twin.problem(), kind, {.seed = 2}, &known);
    const PlannerResult shared = sharing.solve({.max_iterations = 30000});
    EXPECT_EQ(sharing.decomposition()->free_volume_checks(), 0);
    EXPECT_EQ(shared.path.states, first.path.states);
    for (Index r = 0; r < decomposition->region_count(); ++r)
      EXPECT_EQ(sharing.decomposition()->free_volume(r), decomposition->free_volume(r));
  }
}

TEST(Syclop, RestartsAfterAWindowWithoutProgressThatDoublesEachTime) {
  PointMassSystem system(point_mass::narrow_passage());
  FreezablePropagator propagator(system.propagator());
  Problem problem = system.problem();
  problem.propagator = &propagator;
  for (const LowLevelKind kind : {LowLevelKind::kRrt, LowLevelKind::kEst}) {
    Syclop planner(problem, kind, {.restart_after = 100, .seed = 4});
    propagator.frozen = false;
    for (int i = 0; i < 50; ++i) ASSERT_EQ(planner.step(), StepOutcome::kContinue);
    ASSERT_GT(planner.tree().size(), 1);
    // From now on nothing comes nearer the goal: a restart at most 100 iterations on (the best
    // node may be older), then one 200 iterations after that, then 400 after that.
    propagator.frozen = true;
    std::vector<std::int64_t> restarted_at;
    while (planner.counters().iterations < 50 + 100 + 200 + 400 + 1) {
      const std::int64_t restarts = planner.syclop_counters().restarts;
      planner.step();
      if (planner.syclop_counters().restarts == restarts) continue;
      restarted_at.push_back(planner.counters().iterations - 1);
      EXPECT_EQ(planner.tree().size(), 1) << "a restart starts again from the root";
    }
    ASSERT_EQ(restarted_at.size(), 3u) << planner.name();
    EXPECT_LE(restarted_at[0], 150);
    EXPECT_EQ(restarted_at[1] - restarted_at[0], 200);
    EXPECT_EQ(restarted_at[2] - restarted_at[1], 400);
    EXPECT_EQ(planner.decomposition()->free_volume_checks(), 100 * 64)
        << "a restart keeps the free volume";
    // And it plans again as before once motions take steps again.
    propagator.frozen = false;
    EXPECT_TRUE(planner.solve({.max_iterations = 30000}).solved()) << planner.name();
  }
  // restart_after = 0: never.
  propagator.frozen = true;
  Syclop never(problem, LowLevelKind::kRrt, {.restart_after = 0, .seed = 4});
  never.solve({.max_iterations = 3000});
  EXPECT_EQ(never.syclop_counters().restarts, 0);
}

TEST(Syclop, RejectsAFreeVolumeMeasuredOnAnotherGrid) {
  PointMassSystem system(point_mass::narrow_passage());
  const syclop::FreeVolume known = syclop::measure_free_volume(system.problem());
  point_mass::Scene wider = point_mass::narrow_passage();
  wider.x_max = 20.0;
  PointMassSystem other(wider);
  EXPECT_THROW(Syclop(other.problem(), LowLevelKind::kRrt, {}, &known), std::invalid_argument);
  SyclopSettings coarser;
  coarser.decomposition.grid_columns = 5;
  EXPECT_THROW(Syclop(system.problem(), LowLevelKind::kEst, coarser, &known),
               std::invalid_argument);
  EXPECT_THROW(make_planner("syclop-rrt", system.problem(), {{"free_volume_samples", "32"}},
                            {.syclop_free_volume = known}),
               std::invalid_argument);
  SyclopSettings other_cells;  // coverage cells do not enter the free volume
  other_cells.decomposition.coverage_cells = 4;
  EXPECT_NO_THROW(Syclop(system.problem(), LowLevelKind::kEst, other_cells, &known));
}

// Every counter of one SyCLoP run: the planner's, SyCLoP's, the validity checks its problem's
// propagator answered (what a push world's rule counters count), and the path.
std::vector<std::int64_t> counters_of_run(const point_mass::Scene& scene, const char* planner,
                                          std::uint64_t seed, const SharedEstimates& shared = {}) {
  PointMassSystem system(scene);
  testing_support::CountingPropagator counting(system.propagator());
  Problem problem = system.problem();
  problem.propagator = &counting;
  const auto p = make_planner(planner, problem, {{"seed", std::to_string(seed)}}, shared);
  const PlannerResult r = p->solve({.max_iterations = 3000});
  const Counters& c = r.counters;
  const SyclopCounters& s = dynamic_cast<const Syclop&>(*p).syclop_counters();
  std::vector<std::int64_t> all{c.iterations,
                                c.propagations,
                                c.valid_steps,
                                c.invalid_steps,
                                c.tree_size,
                                s.leads,
                                s.random_leads,
                                s.abandoned_leads,
                                s.region_selections,
                                s.crossings,
                                s.restarts,
                                counting.validity_checks,
                                counting.propagations,
                                static_cast<std::int64_t>(r.status)};
  for (const Real x : r.path.states) all.push_back(std::bit_cast<std::int64_t>(x));
  return all;
}

TEST(Syclop, RecordIndependentOfProcessHistory) {
  const point_mass::Scene scene = point_mass::narrow_passage();
  for (const char* name : {"syclop-rrt", "syclop-est"}) {
    const std::vector<std::int64_t> alone = counters_of_run(scene, name, 7);
    // Other SyCLoP runs first, in this process: another scene, another seed, the other layer.
    counters_of_run(point_mass::open_field(), name, 7);
    counters_of_run(scene, "syclop-rrt", 8);
    counters_of_run(scene, "syclop-est", 9);
    EXPECT_EQ(counters_of_run(scene, name, 7), alone) << name;

    // With the free volume measured once elsewhere and handed in: the same run, every counter
    // the same, but for the validity checks of the measurement, which the run no longer makes.
    PointMassSystem elsewhere(scene);
    const SharedEstimates shared{.syclop_free_volume =
                                     syclop::measure_free_volume(elsewhere.problem())};
    std::vector<std::int64_t> with_shared = counters_of_run(scene, name, 7, shared);
    ASSERT_EQ(with_shared.size(), alone.size()) << name;
    constexpr std::size_t kValidityChecks = 11;
    EXPECT_EQ(with_shared[kValidityChecks], alone[kValidityChecks] - 100 * 64) << name;
    with_shared[kValidityChecks] = alone[kValidityChecks];
    EXPECT_EQ(with_shared, alone) << name;
    EXPECT_EQ(counters_of_run(scene, name, 7, shared), counters_of_run(scene, name, 7, shared));
  }
}

TEST(Syclop, EveryLeadRunsFromTheStartsRegionToAGoalRegion) {
  PointMassSystem system(point_mass::narrow_passage());
  for (const LowLevelKind kind : {LowLevelKind::kRrt, LowLevelKind::kEst}) {
    Syclop planner(system.problem(), kind, {.prob_shortest_path = 0.5, .seed = 5});
    std::int64_t last_leads = 0;
    for (int i = 0; i < 3000 && planner.step() == StepOutcome::kContinue; ++i) {
      if (planner.syclop_counters().leads == last_leads) continue;
      last_leads = planner.syclop_counters().leads;
      const Decomposition& d = *planner.decomposition();
      const std::span<const Index> goals = planner.goal_regions();
      ASSERT_FALSE(goals.empty());
      const Index goal = planner.lead().back();
      EXPECT_NE(std::find(goals.begin(), goals.end(), goal), goals.end());
      expect_chain(d, planner.lead(), region_at(d, 1.0, 1.0), goal);
      // The available regions lie on the lead and hold tree nodes.
      for (const Index r : planner.available_regions()) {
        EXPECT_NE(std::find(planner.lead().begin(), planner.lead().end(), r), planner.lead().end());
        EXPECT_GT(planner.region_tree().region_size(r), 0);
      }
    }
    EXPECT_GT(planner.syclop_counters().leads, 5) << planner.name();
    EXPECT_GT(planner.syclop_counters().random_leads, 0) << planner.name();
  }
}

TEST(Syclop, OneStepIsOneLowLevelExpansion) {
  PointMassSystem system(point_mass::narrow_passage());
  for (const LowLevelKind kind : {LowLevelKind::kRrt, LowLevelKind::kEst}) {
    Syclop planner(system.problem(), kind, {.num_tree_expansions = 3, .seed = 1});
    for (int i = 0; i < 500 && planner.step() == StepOutcome::kContinue; ++i) {
      EXPECT_EQ(planner.counters().propagations, planner.counters().iterations);
    }
    EXPECT_GT(planner.syclop_counters().crossings, 0);
    EXPECT_LE(planner.syclop_counters().region_selections * 3, planner.counters().iterations + 2);
  }
}

TEST(Syclop, TreeRegionsAgreeWithTheDecomposition) {
  PointMassSystem system(point_mass::open_field());
  Syclop planner(system.problem(), LowLevelKind::kEst, {.seed = 3});
  planner.solve({.max_iterations = 2000});
  const Decomposition& d = *planner.decomposition();
  const syclop::RegionTree& t = planner.region_tree();
  Index total = 0;
  for (Index r = 0; r < d.region_count(); ++r) {
    for (const Index node : t.region_nodes[r]) EXPECT_EQ(d.locate(t.tree.state(node)).region, r);
    total += t.region_size(r);
  }
  EXPECT_EQ(total, t.tree.size());
}

TEST(Syclop, RejectsBadSettingsNamingTheField) {
  PointMassSystem system(point_mass::open_field());
  for (const char* name : {"syclop-rrt", "syclop-est"}) {
    for (const auto& [key, value] :
         std::vector<std::pair<std::string, std::string>>{{"grid_columns", "0"},
                                                          {"grid_rows", "5000"},
                                                          {"coverage_cells", "65"},
                                                          {"free_volume_samples", "0"},
                                                          {"prob_shortest_path", "1.5"},
                                                          {"prob_keep_adding_available", "-1"},
                                                          {"prob_abandon_lead_early", "2"},
                                                          {"num_region_expansions", "0"},
                                                          {"num_tree_expansions", "99999999999"},
                                                          {"restart_after", "-1"},
                                                          {"restart_after", "2000000000"},
                                                          {"restart_after", "1.5"},
                                                          {"restart_after", "often"}}) {
      SCOPED_TRACE(std::string(name) + ": " + key + " = " + value);
      testing_support::expect_refusal_naming(key, [&] {
        make_planner(name, system.problem(), {{key, value}});
      });
    }
  }
  EXPECT_NO_THROW(make_planner("syclop-rrt", system.problem(), {{"nearest", "linear"}}));
  EXPECT_THROW(make_planner("syclop-est", system.problem(), {{"nearest", "linear"}}),
               std::invalid_argument);  // EST has no nearest-neighbour structure
  try {
    Syclop(system.problem(), LowLevelKind::kRrt, {.restart_after = -1});
    ADD_FAILURE() << "accepted restart_after = -1";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("restart_after"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("expected a value in [0, 1000000000] (0: never restart)"),
              std::string::npos)
        << e.what();
  }
}

TEST(Syclop, RegistryTakesRestartAfterAsText) {
  PointMassSystem system(point_mass::open_field());
  for (const char* name : {"syclop-rrt", "syclop-est"}) {
    const auto restart_after = [&](const ParameterMap& settings) {
      const auto planner = make_planner(name, system.problem(), settings);
      return dynamic_cast<const Syclop&>(*planner).settings().restart_after;
    };
    EXPECT_EQ(restart_after({}), SyclopSettings{}.restart_after) << name;
    EXPECT_EQ(restart_after({{"restart_after", "500"}}), 500) << name;
    EXPECT_EQ(restart_after({{"restart_after", "0"}}), 0) << name << ": 0 means never";
    EXPECT_EQ(restart_after({{"restart_after", "1000000000"}}), 1000000000) << name;
  }
}

}  // namespace
}  // namespace physplan
