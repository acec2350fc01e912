// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/state_space.hpp"

#include <cmath>

namespace physplan {

StateSpace::StateSpace(std::vector<Real> low, std::vector<Real> high, CoordinateProjection metric,
                       std::vector<std::string> names)
    : low_(std::move(low)),
      high_(std::move(high)),
      metric_(std::move(metric)),
      names_(std::move(names)) {
  check(!low_.empty(), "StateSpace: expected at least one coordinate");
  check(low_.size() == high_.size(), "StateSpace: low and high bounds differ in length");
  for (std::size_t i = 0; i < low_.size(); ++i)
    check(low_[i] <= high_[i], "StateSpace: bound " + std::to_string(i) + " has low > high");
  for (int c : metric_.coords())
    check(c < dimension(), "StateSpace: metric coordinate " + std::to_string(c) +
                               " is outside the state's " + std::to_string(dimension()) +
                               " coordinates");
  if (names_.empty()) {
    for (int i = 0; i < dimension(); ++i) names_.push_back("x" + std::to_string(i));
  }
  check(static_cast<int>(names_.size()) == dimension(),
        "StateSpace: expected one name per coordinate");
}

bool StateSpace::within_bounds(StateView x) const {
  for (std::size_t i = 0; i < low_.size(); ++i) {
    // Written so that NaN is out of bounds.
    if (!(x[i] >= low_[i] && x[i] <= high_[i])) return false;
  }
  return true;
}

Real StateSpace::distance(StateView a, StateView b) const {
  Real sum = 0.0;
  for (int i = 0; i < metric_.dimension(); ++i) {
    const int c = metric_.coords()[i];
    const Real d = metric_.weight(i) * (a[c] - b[c]);
    sum += d * d;
  }
  return std::sqrt(sum);
}

void StateSpace::sample_metric(Rng& rng, MutableStateView key) const {
  for (int i = 0; i < metric_.dimension(); ++i)
    key[i] = rng.uniform(metric_.low(i), metric_.high(i));
}

}  // namespace physplan
