// SPDX-License-Identifier: BSD-3-Clause
// The given part of StudentEst: the tree, the density grid, propagation, the goal bias and the
// registry entry. You should not need to change anything here.
#include "student_est.hpp"

#include <algorithm>
#include <limits>
#include <memory>
#include <string>

#include <physplan/planners/registry.hpp>

namespace coursework {

using physplan::check;
using physplan::kNoIndex;

void StudentEstSettings::validate() const {
  check(goal_bias >= 0.0 && goal_bias <= 1.0,
        "StudentEstSettings.goal_bias = " + std::to_string(goal_bias) +
            ": expected a value in [0, 1]");
  check(goal_control_samples >= 1, "StudentEstSettings.goal_control_samples = " +
                                       std::to_string(goal_control_samples) + ": expected >= 1");
  check(cells_per_axis >= 1 && cells_per_axis <= 100000,
        "StudentEstSettings.cells_per_axis = " + std::to_string(cells_per_axis) +
            ": expected a value in [1, 100000]");
}

namespace {

const StudentEstSettings& validated(const StudentEstSettings& s) {
  s.validate();
  return s;
}

// Cells of 1/cells_per_axis of the coverage projection's extent on every axis.
std::vector<Real> cell_sizes(const physplan::Problem& problem, int cells_per_axis) {
  const physplan::Projection& projection = problem.coverage_projection();
  std::vector<Real> sizes;
  for (int axis = 0; axis < projection.dimension(); ++axis)
    sizes.push_back((projection.high(axis) - projection.low(axis)) / cells_per_axis);
  return sizes;
}

}  // namespace

StudentEst::StudentEst(const physplan::Problem& problem, const StudentEstSettings& settings)
    : Planner(problem, validated(settings).seed),
      settings_(settings),
      tree_(problem.state_space->dimension(), problem.control_space->dimension()),
      grid_(cell_sizes(problem, settings.cells_per_axis)) {
  const auto n = static_cast<std::size_t>(problem.state_space->dimension());
  const auto m = static_cast<std::size_t>(problem.control_space->dimension());
  projected_.resize(static_cast<std::size_t>(grid_.dimension()));
  x_new_.resize(n);
  x_try_.resize(n);
  u_.resize(m);
  u_try_.resize(m);
}

void StudentEst::setup() { add_milestone(kNoIndex, problem_.start, u_, 0); }

physplan::StepOutcome StudentEst::iterate() {
  // Step 1: select a milestone: the one nearest the goal (goal bias), or by density (yours).
  const bool goal_biased = rng_.uniform01() < settings_.goal_bias;
  const Index m = goal_biased ? best_node_ : select_milestone();
  check(m >= 0 && m < tree_.size(), "StudentEst: select_milestone() returned " + std::to_string(m) +
                                        ", expected a milestone in [0, " +
                                        std::to_string(tree_.size()) + ")");

  // Steps 2 and 3: a random control for a random duration from m; keep the valid prefix.
  const int steps = expand(m, goal_biased ? settings_.goal_control_samples : 1);
  if (steps < problem_.min_control_steps) return physplan::StepOutcome::kContinue;
  add_milestone(m, x_new_, u_, steps);

  // Step 4: stop as soon as a milestone lies in the goal region.
  return problem_.goal->is_satisfied(x_new_) ? physplan::StepOutcome::kSolved
                                             : physplan::StepOutcome::kContinue;
}

// Applies `tries` random controls from milestone m and keeps, in x_new_ and u_, the end nearest
// the goal (any, if tries is 1). Returns its valid steps (0 if none lasted min_control_steps).
int StudentEst::expand(Index m, int tries) {
  int best_steps = 0;
  Real best_d = std::numeric_limits<Real>::infinity();
  for (int attempt = 0; attempt < tries; ++attempt) {
    problem_.control_space->sample_uniform(rng_, u_try_);
    const int steps = propagate(tree_.state(m), u_try_, sample_steps(), x_try_);
    if (steps < problem_.min_control_steps) continue;
    const Real d = tries == 1 ? 0.0 : problem_.goal->distance(x_try_);
    if (d < best_d) {
      best_d = d;
      best_steps = steps;
      std::swap(x_new_, x_try_);
      std::swap(u_, u_try_);
    }
  }
  return best_steps;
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

int int_setting(physplan::Parameters& p, const std::string& key, int fallback) {
  const std::int64_t v = p.get_int(key, fallback);  // clamped, so that validate() names it
  return static_cast<int>(std::clamp<std::int64_t>(v, std::numeric_limits<int>::min(),
                                                   std::numeric_limits<int>::max()));
}

std::unique_ptr<physplan::Planner> make_student_est(const physplan::Problem& problem,
                                                    physplan::Parameters& p) {
  StudentEstSettings s;
  s.goal_bias = p.get_real("goal_bias", s.goal_bias);
  s.goal_control_samples = int_setting(p, "goal_control_samples", s.goal_control_samples);
  s.cells_per_axis = int_setting(p, "cells_per_axis", s.cells_per_axis);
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
