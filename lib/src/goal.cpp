// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/goal.hpp"

#include <cmath>
#include <string>

namespace physplan {

void Goal::sample_metric(Rng& /*rng*/, MutableStateView /*key*/) const {
  throw std::logic_error("Goal::sample_metric: this goal cannot be sampled (check can_sample())");
}

BallGoal::BallGoal(std::vector<int> coords, std::vector<Real> centre, Real radius,
                   std::vector<int> metric_axes, int metric_dimension)
    : coords_(std::move(coords)),
      centre_(std::move(centre)),
      radius_(radius),
      metric_axes_(std::move(metric_axes)),
      metric_dimension_(metric_dimension) {
  check(!coords_.empty(), "BallGoal: expected at least one coordinate");
  check(centre_.size() == coords_.size(), "BallGoal: centre must have one value per coordinate");
  check(metric_axes_.size() == coords_.size(),
        "BallGoal: metric_axes must have one axis per coordinate");
  check(radius_ > 0.0, "BallGoal.radius = " + std::to_string(radius_) + ": expected > 0");
  for (int axis : metric_axes_)
    check(axis >= 0 && axis < metric_dimension_,
          "BallGoal.metric_axes: axis " + std::to_string(axis) + " outside the metric key");
}

Real BallGoal::distance(StateView x) const {
  Real sum = 0.0;
  for (std::size_t i = 0; i < coords_.size(); ++i) {
    const Real d = x[coords_[i]] - centre_[i];
    sum += d * d;
  }
  return std::max(0.0, std::sqrt(sum) - radius_);
}

void BallGoal::sample_metric(Rng& rng, MutableStateView key) const {
  for (int i = 0; i < metric_dimension_; ++i) key[i] = 0.0;
  // Rejection sampling in the ball's bounding box: uniform in the ball, and simple.
  const std::size_t k = coords_.size();
  for (;;) {
    Real sum = 0.0;
    for (std::size_t i = 0; i < k; ++i) {
      const Real offset = rng.uniform(-radius_, radius_);
      key[metric_axes_[i]] = centre_[i] + offset;
      sum += offset * offset;
    }
    if (sum <= radius_ * radius_) return;
  }
}

}  // namespace physplan
