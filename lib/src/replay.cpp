// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/replay.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace physplan {

ReplayReport replay(const Problem& problem, const ControlPath& path, ReplayMode mode) {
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
  std::vector<Real> current(path.states.begin(), path.states.begin() + dim);
  std::vector<Real> next(static_cast<std::size_t>(dim));
  for (int i = 0; i < path.segment_count(); ++i) {
    const ControlView u = path.control(i);
    const int steps = path.steps[i];
    report.controls_in_bounds &= problem.control_space->within_bounds(u);
    report.durations_in_limits &=
        steps >= problem.min_control_steps && steps <= problem.max_control_steps;
    if (mode == ReplayMode::kFromStored) {
      const StateView stored = path.state(i);
      std::copy(stored.begin(), stored.end(), current.begin());
    }
    const int valid = problem.propagator->propagate_while_valid(current, u, steps, next);
    if (valid < steps && report.all_steps_valid) {
      report.all_steps_valid = false;
      report.first_invalid_segment = i;
    }
    const StateView stored_next = path.state(i + 1);
    for (int c = 0; c < dim; ++c)
      report.max_state_error =
          std::max(report.max_state_error, std::fabs(next[c] - stored_next[c]));
    std::swap(current, next);
  }
  report.final_goal_distance = problem.goal->distance(current);
  report.reaches_goal = problem.goal->is_satisfied(current);
  return report;
}

}  // namespace physplan
