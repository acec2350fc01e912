// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The control space: a box of per-axis bounds, e.g. a planar force (fx, fy) in [-10, 10] N.
#pragma once

#include <vector>

#include "physplan/rng.hpp"
#include "physplan/types.hpp"

namespace physplan {

/// A box of controls: per-axis bounds [low(i), high(i)].
class ControlSpace {
 public:
  /// One bound per axis, at least one axis, low[i] < high[i] (std::invalid_argument otherwise).
  ControlSpace(std::vector<Real> low, std::vector<Real> high);

  /// Axes, and the bounds of axis i.
  ///@{
  int dimension() const { return static_cast<int>(low_.size()); }
  Real low(int i) const { return low_[i]; }
  Real high(int i) const { return high_[i]; }
  ///@}
  /// Whether every axis of `u` lies within its bounds.
  bool within_bounds(ControlView u) const;
  /// Uniform sample in the box: this is the random control u of every kinodynamic planner.
  void sample_uniform(Rng& rng, MutableControlView u) const {
    for (std::size_t i = 0; i < low_.size(); ++i) u[i] = rng.uniform(low_[i], high_[i]);
  }

 private:
  std::vector<Real> low_, high_;
};

}  // namespace physplan
