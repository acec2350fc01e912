// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The goal: how far a state is from it, whether a state satisfies it, and (optionally) a sample
/// of it in the metric embedding, which is what the goal bias of RRT-like planners draws.
#pragma once

#include <vector>

#include "physplan/rng.hpp"
#include "physplan/types.hpp"

namespace physplan {

/// A goal region of the state space. Planners only ask it for distance() and is_satisfied();
/// those with a goal bias also for a sample.
class Goal {
 public:
  virtual ~Goal() = default;
  /// Distance from x to the goal region: 0 inside it.
  virtual Real distance(StateView x) const = 0;
  /// Whether x lies in the goal region (distance 0, unless a goal says otherwise).
  virtual bool is_satisfied(StateView x) const { return distance(x) <= 0.0; }
  /// Whether sample_metric() is available.
  virtual bool can_sample() const { return false; }
  /// A point of the goal region in the state space's metric embedding.
  virtual void sample_metric(Rng& rng, MutableStateView key) const;
};

/// A ball around a point of a few state coordinates: "the robot's (x, y) within `radius` of
/// (gx, gy)". The metric embedding must contain those coordinates with weight 1 at the same axes;
/// other axes of a sampled key are set to `other_axes` (e.g. zero velocity).
class BallGoal final : public Goal {
 public:
  /// coords: which state coordinates; centre: the goal point in those coordinates; radius > 0.
  /// metric_axes: where those coordinates sit in the metric key; metric_dimension: key length.
  BallGoal(std::vector<int> coords, std::vector<Real> centre, Real radius,
           std::vector<int> metric_axes, int metric_dimension);

  Real distance(StateView x) const override;
  bool can_sample() const override { return true; }
  void sample_metric(Rng& rng, MutableStateView key) const override;

  /// The goal point and the ball's radius.
  ///@{
  const std::vector<Real>& centre() const { return centre_; }
  Real radius() const { return radius_; }
  ///@}

 private:
  std::vector<int> coords_;
  std::vector<Real> centre_;
  Real radius_;
  std::vector<int> metric_axes_;
  int metric_dimension_;
};

}  // namespace physplan
