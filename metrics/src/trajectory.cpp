// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/metrics/trajectory.hpp"

namespace physplan::metrics {

Trajectory record(const Problem& problem, const ControlPath& path, RobotLayout layout) {
  const int dim = problem.state_space->dimension();
  check(path.state_dimension == dim,
        "metrics::record: the path's state dimension differs from "
        "the problem's");
  Trajectory t;
  t.dt = problem.step_size();
  std::vector<Real> current(path.states.begin(), path.states.begin() + dim), next(dim);
  t.x.push_back(current[layout.x]);
  t.y.push_back(current[layout.y]);
  t.segment_begin.push_back(0);
  std::vector<Real> buffer;
  for (int i = 0; i < path.segment_count(); ++i) {
    const int steps = path.steps[i];
    const ControlView u = path.control(i);
    buffer.resize(static_cast<std::size_t>(steps) * dim);
    const int valid = problem.propagator->propagate_while_valid(current, u, steps, next, buffer);
    if (valid < steps) t.all_steps_valid = false;
    for (int k = 0; k < valid; ++k) {
      t.x.push_back(buffer[static_cast<std::size_t>(k) * dim + layout.x]);
      t.y.push_back(buffer[static_cast<std::size_t>(k) * dim + layout.y]);
      t.fx.push_back(u[layout.fx]);
      t.fy.push_back(u[layout.fy]);
      t.segment.push_back(i);
    }
    t.segment_begin.push_back(t.steps());
    std::swap(current, next);
  }
  return t;
}

}  // namespace physplan::metrics
