// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// A projection maps a state to a point of R^k (k small: 1 to 4). Planners use projections for
/// three things: the distance between states (a metric embedding, so that a k-d tree can index it),
/// the coverage grids of EST and KPIECE, and SyCLoP's workspace decomposition.
#pragma once

#include <vector>

#include "physplan/types.hpp"

namespace physplan {

/// A map from states to R^k, with the box its image lies in.
class Projection {
 public:
  virtual ~Projection() = default;
  /// k, the number of projected axes.
  virtual int dimension() const = 0;
  /// Writes the projection of `x` into `out` (out.size() == dimension()).
  virtual void project(StateView x, MutableStateView out) const = 0;
  /// The box the projection of any in-bounds state lies in (for grids and sampling).
  ///@{
  virtual Real low(int axis) const = 0;
  virtual Real high(int axis) const = 0;
  ///@}
};

/// The most common projection: a few coordinates of the state, each times a weight.
/// Example: the robot's (x, y) in a push world is CoordinateProjection({0, 1}, {1, 1}, ...).
class CoordinateProjection final : public Projection {
 public:
  /// An empty projection (no axis), to be assigned.
  CoordinateProjection() = default;
  /// coords[i] is the state coordinate of axis i, weights[i] its scale, [low[i], high[i]] the
  /// coordinate's bounds before scaling.
  CoordinateProjection(std::vector<int> coords, std::vector<Real> weights, std::vector<Real> low,
                       std::vector<Real> high);

  int dimension() const override { return static_cast<int>(coords_.size()); }
  void project(StateView x, MutableStateView out) const override {
    for (std::size_t i = 0; i < coords_.size(); ++i) out[i] = weights_[i] * x[coords_[i]];
  }
  Real low(int axis) const override { return low_[axis]; }
  Real high(int axis) const override { return high_[axis]; }

  /// The state coordinate and the weight of each axis.
  ///@{
  const std::vector<int>& coords() const { return coords_; }
  Real weight(int axis) const { return weights_[axis]; }
  ///@}

 private:
  std::vector<int> coords_;
  std::vector<Real> weights_;
  std::vector<Real> low_, high_;  ///< after scaling
};

}  // namespace physplan
