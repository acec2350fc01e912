// SPDX-License-Identifier: BSD-3-Clause
// SyCLoP on the point mass: the decomposition, the lead and its weights, free volume, region
// selection and the two-layer loop. (The planner contract, test_contract.cpp, covers both
// registered variants too: budgets, truthful status, replay, seeds, clear(), settings.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "physplan/planners/registry.hpp"
#include "physplan/planners/syclop/syclop.hpp"
#include "physplan/systems/point_mass.hpp"

namespace physplan {
namespace {

using point_mass::PointMassSystem;
using syclop::Decomposition;
using syclop::LeadGraph;
using syclop::LowLevelKind;

// Region of the point (x, y) in the default 10 x 10 grid over the 10 m x 10 m room.
Index region_at(const Decomposition& d, Real x, Real y) {
  return d.locate(syclop::Point{x, y}).region;
}

// A lead must start in `from`, end in `to`, and step between adjacent regions, none twice.
void expect_chain(const Decomposition& d, std::span<const Index> lead, Index from, Index to) {
  ASSERT_FALSE(lead.empty());
  EXPECT_EQ(lead.front(), from);
  EXPECT_EQ(lead.back(), to);
  for (std::size_t i = 0; i + 1 < lead.size(); ++i)
    EXPECT_TRUE(d.adjacent(lead[i], lead[i + 1])) << lead[i] << " -> " << lead[i + 1];
  std::vector<Index> sorted(lead.begin(), lead.end());
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end()) << "a region twice";
}

// A wall region of the narrow passage: column 4 or 5 (the wall is x in [4.8, 5.2]).
bool touches_wall(const Decomposition& d, Index r) { return d.column(r) == 4 || d.column(r) == 5; }

TEST(SyclopDecomposition, NumbersRegionsRowByRowAndLinksTheEightNeighbours) {
  PointMassSystem system(point_mass::open_field());
  const Decomposition d(system.problem());
  EXPECT_EQ(d.region_count(), 100);
  EXPECT_EQ(region_at(d, 1.5, 0.5), 1);
  EXPECT_EQ(region_at(d, 0.5, 1.5), 10);
  EXPECT_EQ(region_at(d, 10.0, 10.0), 99);  // the upper bound belongs to the last region
  EXPECT_EQ(d.neighbours(0).size(), 3u);    // a corner
  EXPECT_EQ(d.neighbours(5).size(), 5u);    // a side
  EXPECT_EQ(d.neighbours(55).size(), 8u);   // inside
  for (Index e = 0; e < d.edge_count(); ++e)
    EXPECT_NE(d.find_edge(d.edge_target(e), d.edge_source(e)), kNoIndex) << "edge " << e;
  EXPECT_FALSE(d.adjacent(0, 2));
  const syclop::Location where = d.locate(syclop::Point{0.99, 0.01});
  EXPECT_EQ(where.region, 0);
  EXPECT_EQ(where.cell, d.settings().coverage_cells - 1);  // last column, first row of cells
}

TEST(SyclopDecomposition, FreeVolumeIsLowerWhereTheNarrowPassageWallIs) {
  PointMassSystem system(point_mass::narrow_passage());
  const Decomposition d(system.problem());
  ASSERT_TRUE(d.free_volume_estimated());
  EXPECT_EQ(d.free_volume_checks(), 100 * d.settings().free_volume_samples);
  for (Index r = 0; r < d.region_count(); ++r) {
    if (touches_wall(d, r)) {
      // The wall covers 0.2 m of the region's 1 m width (less in the two gap rows).
      EXPECT_LT(d.free_volume(r), 0.95) << "region " << r;
      EXPECT_NEAR(d.free_volume(r), 0.8, 0.1) << "region " << r;
    } else {
      EXPECT_EQ(d.free_volume(r), 1.0) << "region " << r;
    }
  }
}

TEST(SyclopDecomposition, RegionsInsideAnObstacleKeepHalfASampleOfFreeVolume) {
  PointMassSystem system(point_mass::open_field());  // the box x in [3, 4], y in [2, 7]
  const Decomposition d(system.problem());
  EXPECT_EQ(d.free_volume(region_at(d, 3.5, 4.5)), 0.5 / d.settings().free_volume_samples);
}

TEST(SyclopLead, ShortestAndRandomLeadsAreChainsOfAdjacentRegionsFromStartToGoal) {
  PointMassSystem system(point_mass::open_field());
  const Decomposition d(system.problem());
  LeadGraph graph(d);
  std::vector<Index> lead;
  const Index start = region_at(d, 1.0, 1.0), goal = region_at(d, 9.0, 9.0);
  graph.shortest_lead(start, goal, lead);
  expect_chain(d, lead, start, goal);
  Rng rng(3);
  for (int i = 0; i < 50; ++i) {
    graph.random_lead(start, goal, rng, lead);
    expect_chain(d, lead, start, goal);
  }
  graph.shortest_lead(start, start, lead);
  EXPECT_EQ(lead, std::vector<Index>{start});
}

TEST(SyclopLead, ShortestLeadGoesAroundRegionsWithoutFreeVolume) {
  PointMassSystem system(point_mass::open_field());
  const Decomposition d(system.problem());
  LeadGraph graph(d);
  std::vector<Index> lead;
  graph.shortest_lead(region_at(d, 1.0, 1.0), region_at(d, 9.0, 9.0), lead);
  for (const Index r : lead) EXPECT_EQ(d.free_volume(r), 1.0) << "region " << r;
  // The straight diagonal would cross the blocked regions (3, 3) and (6, 6); the lead is longer.
  EXPECT_GT(lead.size(), 9u);
}

TEST(SyclopLead, EdgeCostGrowsWithSelectionsAndFallsWithConnection) {
  PointMassSystem system(point_mass::open_field());
  const Decomposition d(system.problem());
  LeadGraph graph(d);
  const Index a = region_at(d, 0.5, 0.5), b = region_at(d, 1.5, 0.5);
  const Index edge = d.find_edge(a, b);
  ASSERT_NE(edge, kNoIndex);
  const Real fresh = graph.edge_cost(edge);

  // Before the tree crosses it, each lead through the edge makes it dearer.
  const std::vector<Index> lead{a, b};
  graph.add_lead(lead);
  const Real once = graph.edge_cost(edge);
  graph.add_lead(lead);
  EXPECT_GT(once, fresh);
  EXPECT_GT(graph.edge_cost(edge), once);

  // Once crossed, selections count crossings: more crossings in the same spot, dearer...
  EXPECT_TRUE(graph.add_crossing(edge, 0));
  const Real crossed = graph.edge_cost(edge);
  EXPECT_FALSE(graph.add_crossing(edge, 0));
  EXPECT_GT(graph.edge_cost(edge), crossed);
  // ...while crossings into new coverage cells (progress) make it cheaper.
  const Real before_progress = graph.edge_cost(edge);
  EXPECT_TRUE(graph.add_crossing(edge, 5));
  EXPECT_LT(graph.edge_cost(edge), before_progress);
  EXPECT_EQ(graph.edge_crossings(edge), 3);
  EXPECT_EQ(graph.edge_coverage(edge), 2);

  // Region weights fall with selections and with coverage.
  const Real w0 = graph.region_weight(a);
  graph.add_selection(a);
  EXPECT_LT(graph.region_weight(a), w0);
  const Real w1 = graph.region_weight(a);
  EXPECT_TRUE(graph.add_coverage(a, 7));
  EXPECT_FALSE(graph.add_coverage(a, 7));
  EXPECT_LT(graph.region_weight(a), w1);
  EXPECT_EQ(graph.coverage(a), 1);

  graph.clear();
  EXPECT_EQ(graph.edge_cost(edge), fresh);
}

TEST(SyclopRegionSelection, PrefersRegionsWithMoreFreeVolume) {
  PointMassSystem system(point_mass::narrow_passage());
  const Decomposition d(system.problem());
  const LeadGraph graph(d);
  const Index open = region_at(d, 2.5, 0.5), walled = region_at(d, 4.5, 0.5);
  ASSERT_GT(d.free_volume(open), d.free_volume(walled));
  const Real ratio = graph.region_weight(open) / graph.region_weight(walled);
  EXPECT_NEAR(ratio, std::pow(d.free_volume(open) / d.free_volume(walled), 4), 1e-9);

  Rng rng(7);
  const std::vector<Index> available{open, walled};
  int picked_open = 0;
  constexpr int kDraws = 20000;
  for (int i = 0; i < kDraws; ++i)
    picked_open += syclop::sample_region(available, graph, rng) == open;
  EXPECT_NEAR(static_cast<Real>(picked_open) / kDraws, ratio / (1.0 + ratio), 0.02);
}

// A stand-in for the planner under a low level: instead of integrating the dynamics it plays
// back scripted motions (each a list of (x, y) states, one a step), then reports motions too
// short to keep; it records where every expansion started.
class ScriptedHost final : public syclop::PropagationHost {
 public:
  std::vector<std::vector<syclop::Point>> script;
  std::vector<syclop::Point> starts;

  int propagate_motion(StateView from, ControlView, int steps, MutableStateView to,
                       MutableStateView trajectory) override {
    starts.push_back({from[0], from[1]});
    std::copy(from.begin(), from.end(), to.begin());
    if (next_ >= script.size()) return 0;
    const std::vector<syclop::Point>& motion = script[next_++];
    const int valid = std::min(steps, static_cast<int>(motion.size()));
    for (int j = 0; j < valid; ++j) {
      const Real state[4] = {motion[j][0], motion[j][1], 0.0, 0.0};
      std::copy(state, state + 4, trajectory.begin() + 4 * static_cast<std::ptrdiff_t>(j));
      std::copy(state, state + 4, to.begin());
    }
    return valid;
  }

 private:
  std::size_t next_ = 0;
};

// A low level on the open field with start (0.5, 0.5), driven by a ScriptedHost, controls of
// exactly two steps, and no goal bias.
struct ScriptedLowLevel {
  explicit ScriptedLowLevel(LowLevelKind kind)
      : system(point_mass::open_field()),
        problem([&] {
          Problem p = system.problem();
          p.start = {0.5, 0.5, 0.0, 0.0};
          p.min_control_steps = p.max_control_steps = 2;
          return p;
        }()),
        decomposition(problem),
        tree(4, 2, decomposition.region_count()),
        low_level(syclop::make_low_level(kind, {.problem = problem,
                                                .decomposition = decomposition,
                                                .tree = tree,
                                                .rng = rng,
                                                .host = host,
                                                .goal_bias = 0.0})) {
    low_level->add_root(problem.start);
  }
  PointMassSystem system;
  Problem problem;
  Decomposition decomposition;
  syclop::RegionTree tree;
  Rng rng{11};
  ScriptedHost host;
  std::unique_ptr<syclop::LowLevel> low_level;
};

TEST(SyclopLowLevel, ReportsEveryRegionBoundaryItsMotionCrossed) {
  for (const LowLevelKind kind : {LowLevelKind::kRrt, LowLevelKind::kEst}) {
    ScriptedLowLevel s(kind);
    const Decomposition& d = s.decomposition;
    // From the root in region 0, one motion through region 1 into region 2 (x in [2, 3]).
    s.host.script = {{{1.5, 0.5}, {2.25, 0.95}}};
    const syclop::Expansion e = s.low_level->expand(0);
    ASSERT_NE(e.node, kNoIndex);
    EXPECT_EQ(e.where.region, 2);
    EXPECT_EQ(e.where.cell, d.locate(syclop::Point{2.25, 0.95}).cell);
    ASSERT_EQ(e.crossings.size(), 2u);
    EXPECT_EQ(e.crossings[0].from, 0);
    EXPECT_EQ(e.crossings[0].to, 1);
    EXPECT_EQ(e.crossings[1].from, 1);
    EXPECT_EQ(e.crossings[1].to, 2);
    EXPECT_EQ(e.crossings[1].cell, e.where.cell);
    EXPECT_EQ(s.tree.region_size(2), 1);
    // A motion too short to keep adds nothing.
    EXPECT_EQ(s.low_level->expand(0).node, kNoIndex);
    EXPECT_EQ(s.tree.tree.size(), 2);
  }
}

TEST(SyclopLowLevel, EstSelectsNodesInSparseCellsMoreOften) {
  ScriptedLowLevel s(LowLevelKind::kEst);
  // Region 0 gets 20 nodes crowded into one coverage cell and one node alone in another (the
  // root has a third cell to itself).
  for (int i = 0; i < 20; ++i)
    s.host.script.push_back({{0.01 + 0.001 * i, 0.02}, {0.01 + 0.001 * i, 0.02}});
  s.host.script.push_back({{0.95, 0.95}, {0.95, 0.95}});
  for (int i = 0; i < 21; ++i) ASSERT_NE(s.low_level->expand(0).node, kNoIndex);
  ASSERT_EQ(s.tree.region_size(0), 22);

  // From now on no motion is kept; count where the expansions start.
  s.host.starts.clear();
  constexpr int kExpansions = 6000;
  for (int i = 0; i < kExpansions; ++i) s.low_level->expand(0);
  int alone = 0, crowded = 0;
  for (const syclop::Point& p : s.host.starts) {
    alone += p[0] == 0.95;
    crowded += p[0] < 0.1;
  }
  // Each occupied cell is picked a third of the time: the lone node gets a third of the
  // expansions, each crowded node a sixtieth (a uniform pick would give every node 1/22).
  EXPECT_NEAR(static_cast<Real>(alone) / kExpansions, 1.0 / 3.0, 0.03);
  EXPECT_NEAR(static_cast<Real>(crowded) / kExpansions, 1.0 / 3.0, 0.03);
}

TEST(Syclop, EstimatesFreeVolumeOncePerPlannerNotOncePerRun) {
  PointMassSystem system(point_mass::narrow_passage());
  for (const LowLevelKind kind : {LowLevelKind::kRrt, LowLevelKind::kEst}) {
    Syclop planner(system.problem(), kind, {.seed = 2});
    EXPECT_EQ(planner.free_volume_estimates(), 0);
    const PlannerResult first = planner.solve({.max_iterations = 30000});
    ASSERT_TRUE(first.solved()) << planner.name();
    EXPECT_EQ(planner.free_volume_estimates(), 1);
    const syclop::Decomposition* decomposition = planner.decomposition();
    ASSERT_NE(decomposition, nullptr);
    planner.clear();
    const PlannerResult again = planner.solve({.max_iterations = 30000});
    EXPECT_EQ(planner.free_volume_estimates(), 1) << planner.name();
    EXPECT_EQ(planner.decomposition(), decomposition);
    EXPECT_EQ(again.path.states, first.path.states) << "the kept estimate changes nothing";

    // A decomposition built once can serve any number of planners, on this system or an
    // identical one (e.g. one a thread): none of them estimates free volume again.
    PointMassSystem twin(point_mass::narrow_passage());
    Syclop sharing(twin.problem(), kind, {.seed = 2}, *decomposition);
    const PlannerResult shared = sharing.solve({.max_iterations = 30000});
    EXPECT_EQ(sharing.free_volume_estimates(), 0);
    EXPECT_EQ(shared.path.states, first.path.states);
  }
}

TEST(Syclop, RejectsASharedDecompositionOfAnotherPlane) {
  PointMassSystem system(point_mass::narrow_passage());
  const Decomposition decomposition(system.problem());
  point_mass::Scene wider = point_mass::narrow_passage();
  wider.x_max = 20.0;
  PointMassSystem other(wider);
  EXPECT_THROW(Syclop(other.problem(), LowLevelKind::kRrt, {}, decomposition),
               std::invalid_argument);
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
                                                          {"num_tree_expansions", "99999999999"}}) {
      try {
        make_planner(name, system.problem(), {{key, value}});
        ADD_FAILURE() << name << " accepted " << key << " = " << value;
      } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
      }
    }
  }
  EXPECT_NO_THROW(make_planner("syclop-rrt", system.problem(), {{"nearest", "linear"}}));
  EXPECT_THROW(make_planner("syclop-est", system.problem(), {{"nearest", "linear"}}),
               std::invalid_argument);  // EST has no nearest-neighbour structure
}

}  // namespace
}  // namespace physplan
