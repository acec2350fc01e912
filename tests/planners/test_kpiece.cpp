// SPDX-License-Identifier: BSD-3-Clause
// KPIECE on the point mass: cell scores fall by the bad factor after a failed expansion and by the
// good factor after one that lasts, the importance is the product of its five terms, the cell
// expanded is the most important of its heap, exterior cells are chosen at least at the border
// fraction, every motion lies in one cell, and the pieces of a control make one path segment.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "physplan/planners/kpiece.hpp"
#include "physplan/replay.hpp"
#include "physplan/systems/point_mass.hpp"
#include "physplan/testing_support/refusal.hpp"
#include "planner_test_support.hpp"

namespace physplan {
namespace {

using point_mass::PointMassSystem;

using testing_support::FreezablePropagator;
using testing_support::unreachable_goal;

TEST(Kpiece, PenalisesCellAfterFailedExpansion) {
  PointMassSystem system(point_mass::open_field());
  FreezablePropagator propagator(system.propagator());
  Problem problem = system.problem();
  problem.propagator = &propagator;
  Kpiece kpiece(problem, {.seed = 1});
  kpiece.solve({.max_iterations = 200});
  ASSERT_GT(kpiece.grid().size(), 5);

  // With every propagation failing, each iteration multiplies the score of the cell it expanded
  // by bad_score_factor, and the cell's importance falls.
  propagator.frozen = true;
  const std::int64_t failed_before = kpiece.kpiece_counters().failed_expansions;
  for (int i = 0; i < 20; ++i) {
    std::vector<Real> scores, importances;
    for (Index c = 0; c < kpiece.grid().size(); ++c) {
      scores.push_back(kpiece.cell_score(c));
      importances.push_back(kpiece.cell_importance(c));
    }
    kpiece.step();
    const Index cell = kpiece.last_expanded_cell();
    const auto at = static_cast<std::size_t>(cell);
    EXPECT_NEAR(kpiece.cell_score(cell), 0.45 * scores[at], 1e-12 * scores[at]);
    EXPECT_LT(kpiece.cell_importance(cell), 0.45 * importances[at] * (1.0 + 1e-12));
  }
  EXPECT_EQ(kpiece.kpiece_counters().failed_expansions - failed_before, 20);
}

TEST(Kpiece, ScoresACellByTheGoodFactorAfterAnExpansionThatLasts) {
  PointMassSystem system(point_mass::open_field());
  Kpiece kpiece(system.problem(), {.goal_bias = 0.0, .seed = 5});
  kpiece.step();  // the first iteration expands the root's cell, cell 0
  ASSERT_EQ(kpiece.last_expanded_cell(), 0);
  ASSERT_EQ(kpiece.kpiece_counters().failed_expansions, 0);
  // The score started at 1 / (goal distance + 1e-3), with the root's goal distance.
  const Real start_score = 1.0 / (system.goal().distance(system.problem().start) + 1e-3);
  EXPECT_NEAR(kpiece.cell_score(0), 0.9 * start_score, 1e-12);
  EXPECT_EQ(kpiece.cell_selections(0), 2);  // every cell starts with one selection
}

TEST(Kpiece, ImportanceIsTheProductOfItsFiveTerms) {
  PointMassSystem system(unreachable_goal(point_mass::narrow_passage()));
  Kpiece kpiece(system.problem(), {.seed = 6});
  kpiece.solve({.max_iterations = 3000});
  const Grid& grid = kpiece.grid();
  for (Index c = 0; c < grid.size(); ++c) {
    const Real expected = (1.0 + std::log(static_cast<Real>(kpiece.cell_created(c)))) *
                          kpiece.cell_score(c) /
                          (kpiece.cell_coverage(c) * static_cast<Real>(kpiece.cell_selections(c)) *
                           (grid.neighbour_count(c) + 1));
    EXPECT_NEAR(kpiece.cell_importance(c), expected, 1e-9 * expected) << "cell " << c;
  }
}

TEST(Kpiece, ExpandsTheMostImportantCellOfTheChosenHeap) {
  PointMassSystem system(unreachable_goal(point_mass::open_field()));
  Kpiece kpiece(system.problem(), {.goal_bias = 0.0, .seed = 7});
  kpiece.solve({.max_iterations = 500});
  for (int i = 0; i < 500; ++i) {
    const Grid& grid = kpiece.grid();
    Real best[2] = {-1.0, -1.0};  // interior, exterior
    std::vector<Real> importance;
    for (Index c = 0; c < grid.size(); ++c) {
      importance.push_back(kpiece.cell_importance(c));
      if (kpiece.expandable_motions(c) == 0) continue;
      Real& b = best[grid.is_interior(c) ? 0 : 1];
      b = std::max(b, importance.back());
    }
    kpiece.step();
    const Index cell = kpiece.last_expanded_cell();
    const Real chosen = importance[static_cast<std::size_t>(cell)];
    EXPECT_TRUE(chosen == best[0] || chosen == best[1]) << "iteration " << i;
  }
}

TEST(Kpiece, PrefersExteriorCellsAtTheBorderFraction) {
  PointMassSystem system(unreachable_goal(point_mass::open_field()));
  for (const Real fraction : {0.8, 0.95}) {
    Kpiece kpiece(system.problem(), {.goal_bias = 0.0, .border_fraction = fraction, .seed = 2});
    kpiece.solve({.max_iterations = 20000});
    const KpieceCounters& s = kpiece.kpiece_counters();
    ASSERT_GT(s.border_choices, 5000) << "interior and exterior cells should both exist";
    // An exterior cell is chosen with probability max(border_fraction, share of exterior cells),
    // so at least at the border fraction (less 4 standard deviations).
    const Real n = static_cast<Real>(s.border_choices);
    const Real share = static_cast<Real>(s.exterior_choices) / n;
    EXPECT_GE(share, fraction - 4.0 * std::sqrt(fraction * (1.0 - fraction) / n)) << fraction;
    EXPECT_GT(s.interior_selections, 0);
    EXPECT_EQ(s.exterior_selections + s.interior_selections, kpiece.counters().iterations);
  }
  // border_fraction 1: interior cells only when no exterior cell can be expanded.
  Kpiece always(system.problem(), {.goal_bias = 0.0, .border_fraction = 1.0, .seed = 2});
  always.solve({.max_iterations = 5000});
  EXPECT_EQ(always.kpiece_counters().exterior_choices, always.kpiece_counters().border_choices);
}

TEST(Kpiece, EveryMotionLiesInOneCell) {
  PointMassSystem system(unreachable_goal(point_mass::open_field()));
  const Problem problem = system.problem();
  Kpiece kpiece(problem, {.seed = 3});
  kpiece.solve({.max_iterations = 2000});
  const Tree& tree = kpiece.tree();
  const Grid& grid = kpiece.grid();
  const Projection& projection = problem.coverage_projection();
  const auto dim = static_cast<std::size_t>(tree.state_dimension());
  std::vector<Real> end(dim), trajectory(dim * static_cast<std::size_t>(problem.max_control_steps));
  std::vector<Real> projected(static_cast<std::size_t>(projection.dimension()));
  Index split = 0;
  for (Index i = 1; i < tree.size(); ++i) {
    const int steps = tree.steps(i);
    ASSERT_EQ(system.propagator().propagate_while_valid(tree.state(tree.parent(i)), tree.control(i),
                                                        steps, end, trajectory),
              steps);
    for (int k = 0; k < steps; ++k) {
      projection.project(StateView(trajectory.data() + static_cast<std::size_t>(k) * dim, dim),
                         projected);
      ASSERT_EQ(grid.find(grid.locate(projected)), kpiece.cell_of(i)) << "motion " << i;
    }
    if (kpiece.cell_of(tree.parent(i)) != kpiece.cell_of(i)) ++split;
  }
  EXPECT_GT(split, tree.size() / 4) << "most motions should start in another cell";
}

TEST(Kpiece, ThePiecesOfAControlMakeOnePathSegmentWithinTheDurationLimits) {
  point_mass::Scene scene = point_mass::narrow_passage();
  scene.min_control_steps = 5;
  scene.max_control_steps = 20;
  PointMassSystem system(scene);
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    Kpiece kpiece(system.problem(), {.seed = seed});
    const PlannerResult result = kpiece.solve({.max_iterations = 30000});
    ASSERT_TRUE(result.solved()) << "seed " << seed;
    const ReplayReport report = replay(system.problem(), result.path);
    EXPECT_TRUE(report.ok()) << "seed " << seed << ": durations " << report.durations_in_limits
                             << ", error " << report.max_state_error;
    // The tree holds pieces shorter than a control may last; the path's segments are whole.
    Index short_pieces = 0;
    for (Index i = 1; i < kpiece.tree().size(); ++i) short_pieces += kpiece.tree().steps(i) < 5;
    EXPECT_GT(short_pieces, 0) << "seed " << seed;
    for (int k = 0; k < result.path.segment_count(); ++k) {
      EXPECT_GE(result.path.steps[static_cast<std::size_t>(k)], 5);
      EXPECT_LE(result.path.steps[static_cast<std::size_t>(k)], 20);
    }
  }
}

TEST(KpieceSettings, RejectBadValuesNamingTheField) {
  PointMassSystem system(point_mass::open_field());
  for (const auto& [field, settings] : std::vector<std::pair<std::string, KpieceSettings>>{
           {"goal_bias", {.goal_bias = 1.5}},
           {"border_fraction", {.border_fraction = 0.0}},
           {"good_score_factor", {.good_score_factor = 0.0}},
           {"bad_score_factor", {.bad_score_factor = 1.5}},
           {"max_close_samples", {.max_close_samples = 0}},
           {"covered_keep_probability", {.covered_keep_probability = -0.1}},
           {"cells_per_axis", {.cells_per_axis = 0}}}) {
    testing_support::expect_refusal_naming(field, [&] { Kpiece(system.problem(), settings); });
  }
}

}  // namespace
}  // namespace physplan
