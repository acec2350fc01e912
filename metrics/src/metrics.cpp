// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/metrics/metrics.hpp"

#include <cmath>
#include <stdexcept>

namespace physplan::metrics {

namespace {
Point position(const Trajectory& t, int k) { return {t.x[k], t.y[k]}; }

// Arc length of the robot's path from step a to step b (positions a..b).
Real arc_length(const Trajectory& t, int a, int b) {
  Real length = 0.0;
  for (int k = a; k < b; ++k) length += terms::step_length(position(t, k), position(t, k + 1));
  return length;
}
}  // namespace

// Each metric sums lib's terms (physplan/cost.hpp), the ones the planners' costs sum.

Real action(const Trajectory& t) {
  Real sum = 0.0;
  for (int i = 0; i < t.segments(); ++i) {
    const int a = t.segment_begin[i], b = t.segment_begin[i + 1];
    if (a == b) continue;
    // The force is constant over the segment.
    sum += terms::segment_action(t.fx[a], t.fy[a], (b - a) * t.dt, arc_length(t, a, b));
  }
  return sum;
}

Real power(const Trajectory& t) {
  Real sum = 0.0;
  for (int i = 0; i < t.segments(); ++i) {
    const int a = t.segment_begin[i], b = t.segment_begin[i + 1];
    if (a == b) continue;
    sum += terms::segment_power(t.fx[a], t.fy[a], position(t, a), position(t, b), (b - a) * t.dt);
  }
  return sum;
}

Real smoothness(const Trajectory& t) {
  const int n = static_cast<int>(t.x.size());
  Real sum = 0.0;
  for (int k = 3; k < n; ++k)
    sum += terms::step_smoothness(position(t, k), position(t, k - 1), position(t, k - 2),
                                  position(t, k - 3), t.dt);
  return sum;
}

Real work(const Trajectory& t) {
  Real sum = 0.0;
  for (int k = 0; k < t.steps(); ++k)
    sum += terms::step_work(t.fx[k], t.fy[k], position(t, k), position(t, k + 1));
  return sum;
}

Real duration(const Trajectory& t) { return t.steps() * t.dt; }

Real path_length(const Trajectory& t) { return arc_length(t, 0, static_cast<int>(t.x.size()) - 1); }

Real measure(Objective objective, const Trajectory& t) {
  switch (objective) {
    case Objective::kDuration: return duration(t);
    case Objective::kPathLength: return path_length(t);
    case Objective::kAction: return action(t);
    case Objective::kSmoothness: return smoothness(t);
    case Objective::kWork: return work(t);
  }
  throw std::invalid_argument("metrics::measure: unknown objective");
}

Summary summarise(const Trajectory& t) {
  return {action(t), power(t), smoothness(t), work(t), duration(t), path_length(t), t.segments()};
}

}  // namespace physplan::metrics
