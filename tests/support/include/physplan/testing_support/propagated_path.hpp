// SPDX-License-Identifier: BSD-3-Clause
// A control path made by hand for a test: its controls propagated segment by segment with the
// problem's own propagator, as a planner's tree would store them. Independent of execute() and
// replay(), which the tests check against it.
#pragma once

#include <algorithm>
#include <span>
#include <vector>

#include "physplan/control_path.hpp"
#include "physplan/problem.hpp"

namespace physplan::testing_support {

/// A path and what its propagation gave.
struct PropagatedPath {
  ControlPath path;                             ///< start, controls, steps, the segments' ends
  std::vector<std::vector<Real>> trajectories;  ///< per segment: the state after each valid step
  std::vector<int> valid_steps;                 ///< per segment: the steps the propagator took

  /// Whether no segment was cut short.
  bool all_steps_valid() const {
    for (std::size_t i = 0; i < valid_steps.size(); ++i)
      if (valid_steps[i] < path.steps[i]) return false;
    return true;
  }
};

/// From `start`, controls[i] (the problem's control dimension each, flat) held for steps[i]
/// propagation steps, segment after segment. A segment cut short by an invalid step stores the
/// state where it was cut, and the next segment starts there (as execute() does).
inline PropagatedPath propagate_path(const Problem& problem, StateView start,
                                     std::span<const Real> controls, std::span<const int> steps) {
  const auto dim = start.size();
  const auto control_dim = static_cast<std::size_t>(problem.control_space->dimension());
  PropagatedPath p;
  p.path.state_dimension = static_cast<int>(dim);
  p.path.control_dimension = static_cast<int>(control_dim);
  p.path.step_size = problem.step_size();
  p.path.states.assign(start.begin(), start.end());
  p.path.controls.assign(controls.begin(), controls.end());
  p.path.steps.assign(steps.begin(), steps.end());
  std::vector<Real> from(start.begin(), start.end()), to(dim);
  for (std::size_t i = 0; i < steps.size(); ++i) {
    std::vector<Real> trajectory(static_cast<std::size_t>(std::max(steps[i], 0)) * dim);
    const int valid = problem.propagator->propagate_while_valid(
        from, controls.subspan(i * control_dim, control_dim), steps[i], to, trajectory);
    trajectory.resize(static_cast<std::size_t>(valid) * dim);
    p.path.states.insert(p.path.states.end(), to.begin(), to.end());
    p.trajectories.push_back(std::move(trajectory));
    p.valid_steps.push_back(valid);
    from = to;
  }
  return p;
}

/// The same from the problem's start.
inline PropagatedPath propagate_path(const Problem& problem, std::span<const Real> controls,
                                     std::span<const int> steps) {
  return propagate_path(problem, problem.start, controls, steps);
}

}  // namespace physplan::testing_support
