// SPDX-License-Identifier: BSD-3-Clause
// Assignment 01's given part (tutorials/coursework/01_est_selection/student_est.cpp) keeps its
// own density bookkeeping, written out for students to read next to the part they write. These
// tests keep it equal to the library's EST: the same cells, members and neighbourhood counts as
// EstDensity for the same milestones, the same grid, and the same settings' ranges as EstSettings.
// The student's select_milestone() is defined here (the inverse-density draw), as a reference.
#include <gtest/gtest.h>

#include <cstdint>
#include <stdexcept>
#include <vector>

#include <physplan/planners/est.hpp>
#include <physplan/planners/est_density.hpp>
#include <physplan/systems/point_mass.hpp>

#include "student_est.hpp"

namespace coursework {

// The draw the assignment asks for: a cell with weight members / neighbourhood, then one of its
// milestones uniformly.
Index StudentEst::select_milestone() {
  Real total = 0.0;
  for (Index c = 0; c < cell_count(); ++c)
    total += static_cast<Real>(milestones_in(c).size()) / static_cast<Real>(neighbourhood_count(c));
  Real target = rng_.uniform01() * total;
  Index cell = cell_count() - 1;
  for (Index c = 0; c < cell_count(); ++c) {
    target -=
        static_cast<Real>(milestones_in(c).size()) / static_cast<Real>(neighbourhood_count(c));
    if (target < 0.0) {
      cell = c;
      break;
    }
  }
  const std::vector<Index>& in_cell = milestones_in(cell);
  const auto pick = rng_.uniform_int(0, static_cast<std::int64_t>(in_cell.size()) - 1);
  return in_cell[static_cast<std::size_t>(pick)];
}

}  // namespace coursework

namespace {

using physplan::Index;

TEST(CourseworkEst, GivenDensityBookkeepingEqualsTheLibrarysEstDensity) {
  physplan::point_mass::PointMassSystem system(physplan::point_mass::open_field());
  const physplan::Problem& problem = system.problem();
  coursework::StudentEst est(problem, {.seed = 3});
  for (int i = 0; i < 600 && est.step() == physplan::StepOutcome::kContinue; ++i) {
  }
  const physplan::Tree& tree = est.tree();
  ASSERT_GT(tree.size(), 100);

  const physplan::EstSettings library;
  physplan::EstDensity density(
      physplan::grid_cell_sizes(problem.coverage_projection(), library.cells_per_axis, "Est"));
  std::vector<physplan::Real> projected(static_cast<std::size_t>(density.grid().dimension()));
  for (Index m = 0; m < tree.size(); ++m) {
    problem.coverage_projection().project(tree.state(m), projected);
    density.add(m, projected);
  }

  ASSERT_EQ(est.cell_count(), density.grid().size());
  for (Index m = 0; m < tree.size(); ++m) ASSERT_EQ(est.cell_of(m), density.cell_of(m)) << m;
  for (Index c = 0; c < est.cell_count(); ++c) {
    EXPECT_EQ(static_cast<Index>(est.milestones_in(c).size()), density.milestones_in(c)) << c;
    EXPECT_EQ(est.neighbourhood_count(c), density.neighbourhood_count(c)) << c;
  }
}

// Without the goal bias (the one place where the assignment's EST is simpler: it expands the
// milestone nearest the goal, the library's a rotation of goal candidates), the given part and
// the reference draw grow the library's tree, milestone for milestone.
TEST(CourseworkEst, WithoutGoalBiasTheTreeIsTheLibrarysEst) {
  physplan::point_mass::PointMassSystem system(physplan::point_mass::open_field());
  coursework::StudentEst student(system.problem(), {.goal_bias = 0.0, .seed = 5});
  physplan::Est library(system.problem(), {.goal_bias = 0.0, .seed = 5});
  for (int i = 0; i < 500; ++i) {
    student.step();
    library.step();
  }
  const physplan::Tree& a = student.tree();
  const physplan::Tree& b = library.tree();
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GT(a.size(), 100);
  for (Index m = 1; m < a.size(); ++m) {
    ASSERT_EQ(a.parent(m), b.parent(m)) << m;
    ASSERT_EQ(a.steps(m), b.steps(m)) << m;
    for (int k = 0; k < a.state_dimension(); ++k) ASSERT_EQ(a.state(m)[k], b.state(m)[k]) << m;
  }
}

TEST(CourseworkEst, SettingsAndRangesAreTheLibrarysEst) {
  const coursework::StudentEstSettings student;
  const physplan::EstSettings library;
  EXPECT_EQ(student.goal_bias, library.goal_bias);
  EXPECT_EQ(student.goal_control_samples, library.goal_control_samples);
  EXPECT_EQ(student.cells_per_axis, library.cells_per_axis);
  EXPECT_EQ(student.seed, library.seed);

  // Each value one side of a range's end is refused by both or by neither.
  struct Probe {
    double goal_bias;
    int goal_control_samples, cells_per_axis;
  };
  for (const Probe p :
       {Probe{-0.01, 4, 20}, Probe{1.0, 4, 20}, Probe{1.01, 4, 20}, Probe{0.1, 0, 20},
        Probe{0.1, 1, 20}, Probe{0.1, 4, 0}, Probe{0.1, 4, 100000}, Probe{0.1, 4, 100001}}) {
    const auto refused = [](const auto& settings) {
      try {
        settings.validate();
        return false;
      } catch (const std::invalid_argument&) {
        return true;
      }
    };
    const coursework::StudentEstSettings s{.goal_bias = p.goal_bias,
                                           .goal_control_samples = p.goal_control_samples,
                                           .cells_per_axis = p.cells_per_axis};
    const physplan::EstSettings l{.goal_bias = p.goal_bias,
                                  .goal_control_samples = p.goal_control_samples,
                                  .cells_per_axis = p.cells_per_axis};
    EXPECT_EQ(refused(s), refused(l))
        << p.goal_bias << " " << p.goal_control_samples << " " << p.cells_per_axis;
  }
}

}  // namespace
