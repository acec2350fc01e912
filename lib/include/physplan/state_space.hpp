// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The state space: its dimension, its bounds, and its distance.
///
/// physplan's distance is Euclidean in a *metric embedding* of the state: a CoordinateProjection
/// that picks and weights a few coordinates (the point mass uses x, y and scaled velocities; a push
/// world uses only the robot's x, y, as in the paper's setup). That one choice lets every planner
/// index its tree with a k-d tree, and lets planners sample x_rand directly in the embedding.
#pragma once

#include <string>
#include <vector>

#include "physplan/projection.hpp"
#include "physplan/rng.hpp"
#include "physplan/types.hpp"

namespace physplan {

/// A box of states, and the metric embedding its distance is measured in.
class StateSpace {
 public:
  /// `low` and `high` bound every coordinate (a state outside them is invalid); `metric` embeds a
  /// state for distances. `names` (optional) labels coordinates in messages and output files.
  StateSpace(std::vector<Real> low, std::vector<Real> high, CoordinateProjection metric,
             std::vector<std::string> names = {});

  /// Coordinates, the bounds of coordinate i, and its name ("x0", "x1", ... when none given).
  ///@{
  int dimension() const { return static_cast<int>(low_.size()); }
  Real low(int i) const { return low_[i]; }
  Real high(int i) const { return high_[i]; }
  const std::string& name(int i) const { return names_[i]; }
  ///@}
  /// Whether every coordinate lies within its bounds (NaN does not).
  bool within_bounds(StateView x) const;

  /// The metric embedding and the distance it induces.
  ///@{
  const CoordinateProjection& metric() const { return metric_; }
  int metric_dimension() const { return metric_.dimension(); }
  void to_metric(StateView x, MutableStateView key) const { metric_.project(x, key); }
  Real distance(StateView a, StateView b) const;
  ///@}
  /// Uniform sample in the embedding's box: this is x_rand for RRT-like planners.
  void sample_metric(Rng& rng, MutableStateView key) const;

 private:
  std::vector<Real> low_, high_;
  CoordinateProjection metric_;
  std::vector<std::string> names_;
};

}  // namespace physplan
