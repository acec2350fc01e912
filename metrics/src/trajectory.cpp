// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/metrics/trajectory.hpp"

namespace physplan::metrics {

Trajectory record(const Problem& problem, const ControlPath& path, RobotLayout layout) {
  check(path.state_dimension == problem.state_space->dimension(),
        "metrics::record: the path's state dimension differs from the problem's");
  return trajectory(path, execute(problem, path.state(0), path.controls, path.steps), layout);
}

Trajectory trajectory(const ControlPath& path, const Execution& executed, RobotLayout layout) {
  check(static_cast<int>(executed.segment_end.size()) == path.segment_count(),
        "metrics::trajectory: the execution has " + std::to_string(executed.segment_end.size()) +
            " segments, the path " + std::to_string(path.segment_count()));
  Trajectory t;
  t.dt = executed.dt;
  t.all_steps_valid = executed.all_steps_valid();
  t.segment_begin.push_back(0);
  for (int k = 0; k <= executed.steps(); ++k) {
    t.x.push_back(executed.state(k)[layout.x]);
    t.y.push_back(executed.state(k)[layout.y]);
  }
  for (int i = 0; i < path.segment_count(); ++i) {
    const ControlView u = path.control(i);
    for (int k = t.segment_begin.back(); k < executed.segment_end[static_cast<std::size_t>(i)];
         ++k) {
      t.fx.push_back(u[layout.fx]);
      t.fy.push_back(u[layout.fy]);
      t.segment.push_back(i);
    }
    t.segment_begin.push_back(t.steps());
  }
  return t;
}

}  // namespace physplan::metrics
