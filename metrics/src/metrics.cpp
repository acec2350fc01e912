// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/metrics/metrics.hpp"

#include <cmath>

namespace physplan::metrics {

namespace {
// Arc length of the robot's path from step a to step b (positions a..b).
Real arc_length(const Trajectory& t, int a, int b) {
  Real length = 0.0;
  for (int k = a; k < b; ++k) length += std::hypot(t.x[k + 1] - t.x[k], t.y[k + 1] - t.y[k]);
  return length;
}
}  // namespace

Real action(const Trajectory& t) {
  Real sum = 0.0;
  for (int i = 0; i < t.segments(); ++i) {
    const int a = t.segment_begin[i], b = t.segment_begin[i + 1];
    if (a == b) continue;
    const Real force = std::hypot(t.fx[a], t.fy[a]);  // constant over the segment
    const Real dt_i = (b - a) * t.dt;
    sum += force * dt_i * arc_length(t, a, b);
  }
  return sum;
}

Real power(const Trajectory& t) {
  Real sum = 0.0;
  for (int i = 0; i < t.segments(); ++i) {
    const int a = t.segment_begin[i], b = t.segment_begin[i + 1];
    if (a == b) continue;
    const Real dx = t.x[b] - t.x[a], dy = t.y[b] - t.y[a];
    const Real dt_i = (b - a) * t.dt;
    sum += (t.fx[a] * dx + t.fy[a] * dy) / dt_i;
  }
  return sum;
}

Real smoothness(const Trajectory& t) {
  const int n = static_cast<int>(t.x.size());
  const Real dt3 = t.dt * t.dt * t.dt;
  Real sum = 0.0;
  for (int k = 3; k < n; ++k) {
    const Real jx = (t.x[k] - 3 * t.x[k - 1] + 3 * t.x[k - 2] - t.x[k - 3]) / dt3;
    const Real jy = (t.y[k] - 3 * t.y[k - 1] + 3 * t.y[k - 2] - t.y[k - 3]) / dt3;
    sum += (jx * jx + jy * jy) * t.dt;
  }
  return sum;
}

Real duration(const Trajectory& t) { return t.steps() * t.dt; }

Real path_length(const Trajectory& t) { return arc_length(t, 0, static_cast<int>(t.x.size()) - 1); }

Summary summarize(const Trajectory& t) {
  return {action(t), power(t), smoothness(t), duration(t), path_length(t), t.segments()};
}

}  // namespace physplan::metrics
