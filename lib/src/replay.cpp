// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/replay.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace physplan {

Execution execute(const Problem& problem, StateView start, std::span<const Real> controls,
                  std::span<const int> steps, AfterInvalid after) {
  const int dim = problem.state_space->dimension();
  const auto control_dim = static_cast<std::size_t>(problem.control_space->dimension());
  check(static_cast<int>(start.size()) == dim,
        "execute: the start state has " + std::to_string(start.size()) +
            " numbers, the problem's states have " + std::to_string(dim));
  check(controls.size() == control_dim * steps.size(),
        "execute: expected " + std::to_string(control_dim) + " control values per segment, got " +
            std::to_string(controls.size()) + " for " + std::to_string(steps.size()) + " segments");
  Execution e;
  e.dt = problem.step_size();
  e.dimension = dim;
  e.states.assign(start.begin(), start.end());
  std::vector<Real> from(start.begin(), start.end()), to(static_cast<std::size_t>(dim)), taken;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    taken.resize(static_cast<std::size_t>(std::max(steps[i], 0)) * static_cast<std::size_t>(dim));
    const ControlView u = controls.subspan(i * control_dim, control_dim);
    const int valid = problem.propagator->propagate_while_valid(from, u, steps[i], to, taken);
    e.states.insert(e.states.end(), taken.begin(),
                    taken.begin() + static_cast<std::ptrdiff_t>(valid) * dim);
    e.segment_end.push_back(e.steps());
    if (valid < steps[i] && e.first_invalid_segment < 0) {
      e.first_invalid_segment = static_cast<int>(i);
      if (after == AfterInvalid::kStop) break;
    }
    std::swap(from, to);
  }
  return e;
}

namespace {

// kFromStored: each segment from its stored state, compared with the next stored state.
void replay_from_stored(const Problem& problem, const ControlPath& path, ReplayReport& report,
                        std::vector<Real>& current) {
  const int dim = problem.state_space->dimension();
  std::vector<Real> next(static_cast<std::size_t>(dim));
  for (int i = 0; i < path.segment_count(); ++i) {
    const StateView stored = path.state(i);
    std::copy(stored.begin(), stored.end(), current.begin());
    const int valid =
        problem.propagator->propagate_while_valid(current, path.control(i), path.steps[i], next);
    if (valid < path.steps[i] && report.all_steps_valid) {
      report.all_steps_valid = false;
      report.first_invalid_segment = i;
    }
    const StateView stored_next = path.state(i + 1);
    for (int c = 0; c < dim; ++c)
      report.max_state_error =
          std::max(report.max_state_error, std::fabs(next[c] - stored_next[c]));
    std::swap(current, next);
  }
}

}  // namespace

ReplayReport replay(const Problem& problem, const ControlPath& path, ReplayMode mode,
                    Execution* executed) {
  ReplayReport report;
  const int dim = problem.state_space->dimension();
  check(path.state_dimension == dim,
        "replay: the path's state dimension (" + std::to_string(path.state_dimension) +
            ") differs from the problem's (" + std::to_string(dim) + ")");
  check(static_cast<int>(path.states.size()) == (path.segment_count() + 1) * dim,
        "replay: the path holds " + std::to_string(path.states.size()) +
            " state values; expected (segments + 1) * dimension");

  report.starts_at_start =
      std::equal(problem.start.begin(), problem.start.end(), path.states.begin());
  for (int i = 0; i < path.segment_count(); ++i) {
    report.controls_in_bounds &= problem.control_space->within_bounds(path.control(i));
    report.durations_in_limits &=
        path.steps[i] >= problem.min_control_steps && path.steps[i] <= problem.max_control_steps;
  }

  std::vector<Real> final_state(path.states.begin(), path.states.begin() + dim);
  if (mode == ReplayMode::kFromStored) {
    replay_from_stored(problem, path, report, final_state);
  } else {
    Execution e = execute(problem, path.state(0), path.controls, path.steps);
    report.all_steps_valid = e.all_steps_valid();
    report.first_invalid_segment = e.first_invalid_segment;
    for (int i = 0; i < path.segment_count(); ++i) {
      const StateView replayed = e.state(e.segment_end[static_cast<std::size_t>(i)]);
      const StateView stored = path.state(i + 1);
      for (int c = 0; c < dim; ++c)
        report.max_state_error =
            std::max(report.max_state_error, std::fabs(replayed[c] - stored[c]));
    }
    const StateView last = e.final_state();
    std::copy(last.begin(), last.end(), final_state.begin());
    if (executed) *executed = std::move(e);
  }
  report.final_goal_distance = problem.goal->distance(final_state);
  report.reaches_goal = problem.goal->is_satisfied(final_state);
  return report;
}

}  // namespace physplan
