// SPDX-License-Identifier: BSD-3-Clause
// The given part of StudentEst: the tree, the density grid, propagation, the goal bias and the
// registry entry. You should not need to change anything here. It is the library's EST
// (planners/src/est.cpp) written out in one file, with a simpler goal bias; a test of the library
// (tests/planners/test_coursework_est.cpp) keeps the two growing the same tree.
#include "student_est.hpp"

#include <memory>
#include <string>

#include <physplan/planners/registry.hpp>
#include <physplan/settings.hpp>

namespace coursework {

using physplan::check;
using physplan::kNoIndex;

void StudentEstSettings::validate() const {
  physplan::check_range("StudentEstSettings.goal_bias", goal_bias, 0.0, 1.0);
  physplan::check_at_least("StudentEstSettings.goal_control_samples", goal_control_samples, 1);
  physplan::check_range("StudentEstSettings.cells_per_axis", cells_per_axis, 1, 100000);
}

StudentEst::StudentEst(const physplan::Problem& problem, const StudentEstSettings& settings)
    : Planner(problem, physplan::validated(settings).seed),
      settings_(settings),
      tree_(problem.state_space->dimension(), problem.control_space->dimension()),
      grid_(physplan::grid_cell_sizes(problem.coverage_projection(), settings.cells_per_axis,
                                      "StudentEst")),
      projected_(static_cast<std::size_t>(grid_.dimension())),
      trials_(problem) {}

void StudentEst::setup() { add_milestone(kNoIndex, problem_.start, trials_.u, 0); }

physplan::StepOutcome StudentEst::iterate() {
  // Step 1: select a milestone: the one nearest the goal (goal bias), or by density (yours).
  const bool goal_biased = rng_.uniform01() < settings_.goal_bias;
  const Index m = goal_biased ? best_node_ : select_milestone();
  check(m >= 0 && m < tree_.size(), "StudentEst: select_milestone() returned " + std::to_string(m) +
                                        ", expected a milestone in [0, " +
                                        std::to_string(tree_.size()) + ")");

  // Steps 2 and 3: a random control for a random duration from m (towards the goal: the best of
  // a few, the library's best_of_controls()); keep the valid prefix.
  const int steps = best_of_controls(
      tree_.state(m), goal_biased ? settings_.goal_control_samples : 1,
      [&](physplan::StateView x) { return problem_.goal->distance(x); }, trials_);
  if (steps < problem_.min_control_steps) return physplan::StepOutcome::kContinue;
  add_milestone(m, trials_.x_new, trials_.u, steps);

  // Step 4: stop as soon as a milestone lies in the goal region.
  return problem_.goal->is_satisfied(trials_.x_new) ? physplan::StepOutcome::kSolved
                                                    : physplan::StepOutcome::kContinue;
}

// Adds a milestone to the tree and to the density estimate: its cell gains a member, and the
// neighbourhood count of its cell and of the cells around it grows by one.
void StudentEst::add_milestone(Index parent, physplan::StateView x, physplan::ControlView u,
                               int steps) {
  const Index id = parent == kNoIndex ? tree_.add_root(x) : tree_.add(parent, x, u, steps);
  counters_.tree_size = tree_.size();

  problem_.coverage_projection().project(x, projected_);
  const physplan::CellCoord coord = grid_.locate(projected_);
  Index cell = grid_.find(coord);
  around_.clear();
  if (cell == kNoIndex) {
    cell = grid_.add(coord);
    members_.emplace_back();
    grid_.neighbours(cell, around_);
    Index already_around = 0;  // milestones in the new cell's neighbours
    for (Index c : around_) already_around += static_cast<Index>(milestones_in(c).size());
    neighbourhood_.push_back(already_around);
  } else {
    grid_.neighbours(cell, around_);
  }
  members_[static_cast<std::size_t>(cell)].push_back(id);
  cell_of_.push_back(cell);
  ++neighbourhood_[static_cast<std::size_t>(cell)];
  for (Index c : around_) ++neighbourhood_[static_cast<std::size_t>(c)];

  const Real d = problem_.goal->distance(x);
  if (best_node_ == kNoIndex || d < best_distance_) {
    best_node_ = id;
    best_distance_ = d;
  }
}

void StudentEst::reset() {
  tree_.clear();
  grid_.clear();
  cell_of_.clear();
  members_.clear();
  neighbourhood_.clear();
  best_node_ = kNoIndex;
  best_distance_ = 0.0;
}

physplan::ControlPath StudentEst::best_path(Real& goal_distance) const {
  goal_distance = best_distance_;
  if (best_node_ == kNoIndex) return {};
  return tree_.path_to(best_node_, problem_.step_size());
}

namespace {

std::unique_ptr<physplan::Planner> make_student_est(const physplan::Problem& problem,
                                                    physplan::Parameters& p) {
  StudentEstSettings s;
  s.goal_bias = p.get_real("goal_bias", s.goal_bias);
  s.goal_control_samples = p.get_int("goal_control_samples", s.goal_control_samples);
  s.cells_per_axis = p.get_int("cells_per_axis", s.cells_per_axis);
  s.seed = p.get_seed("seed", s.seed);
  p.reject_unknown();
  return std::make_unique<StudentEst>(problem, s);
}

}  // namespace

void register_student_est() {
  if (!physplan::has_planner("student-est"))
    physplan::register_planner(
        {"student-est", "assignment 01: EST with your milestone selection", make_student_est});
}

}  // namespace coursework
