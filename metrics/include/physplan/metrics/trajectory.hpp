// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The re-simulated trajectory that every metric is computed on: a solution's controls replayed
/// from the start state, with the robot's position and the applied force recorded at every
/// propagation step (not only at the tree's nodes).
#pragma once

#include <vector>

#include "physplan/control_path.hpp"
#include "physplan/cost.hpp"
#include "physplan/problem.hpp"
#include "physplan/replay.hpp"

namespace physplan::metrics {

/// A solution replayed step by step: the robot's position and the force at every propagation
/// step.
struct Trajectory {
  Real dt = 0.0;                   ///< one propagation step [s]
  std::vector<Real> x;             ///< the robot's x at t = k dt, k = 0..steps (start included)
  std::vector<Real> y;             ///< its y, likewise
  std::vector<Real> fx;            ///< the force's x during step k (k = 0..steps-1) [N]
  std::vector<Real> fy;            ///< its y, likewise
  std::vector<int> segment;        ///< which path segment step k belongs to
  std::vector<int> segment_begin;  ///< first step of each segment; segment_begin.back() = steps
  bool all_steps_valid = true;     ///< the propagator accepted every step of the replay

  /// Propagation steps, and path segments.
  ///@{
  int steps() const { return static_cast<int>(fx.size()); }
  int segments() const { return static_cast<int>(segment_begin.size()) - 1; }
  ///@}
};

/// Where the robot's position and force live (lib's physplan::RobotLayout, shared with the
/// planners' costs): the defaults fit both the point mass and the push world (robot first).
using physplan::RobotLayout;

/// Replays `path` from its first state under `problem`'s propagator (segments chained, as the
/// robot would execute them) and records every step: trajectory(path, execute(...)).
Trajectory record(const Problem& problem, const ControlPath& path, RobotLayout layout = {});

/// The same from an execution of `path` already made (e.g. by the replay that checked it), so
/// the path is not propagated again.
Trajectory trajectory(const ControlPath& path, const Execution& executed, RobotLayout layout = {});

}  // namespace physplan::metrics
