// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// A planning problem: start, goal, spaces, propagator, and the duration limits of a control.
///
/// A Problem refers to its parts; it does not own them. A *system* (point_mass::PointMassSystem,
/// physics::PushSystem) owns them and hands out problems, and must outlive every planner using
/// them. The propagator is not thread-safe: give each planner (each thread) its own system.
#pragma once

#include <vector>

#include "physplan/control_space.hpp"
#include "physplan/goal.hpp"
#include "physplan/projection.hpp"
#include "physplan/propagator.hpp"
#include "physplan/state_space.hpp"

namespace physplan {

/// What a planner is given: pointers to the parts a system owns, the start, and how long one
/// control may last.
struct Problem {
  /// The parts; all must be set (validate()).
  ///@{
  const StateSpace* state_space = nullptr;
  const ControlSpace* control_space = nullptr;
  Propagator* propagator = nullptr;
  const Goal* goal = nullptr;
  ///@}
  /// The projection used by coverage-based planners (EST, KPIECE) and, over its first two axes,
  /// SyCLoP's workspace decomposition (the robot's x, y). Null: the state space's metric.
  const Projection* projection = nullptr;
  /// What the metric leaves out of a state but what decides where it can lead: in a push world
  /// the (x, y) of every movable body. A planner that discards a state for a cheaper one nearby
  /// (SST) compares the two in the metric and here, so that a state with a cube pushed aside is
  /// no rival of one with the cube still in the way. Null: the metric says it all.
  const Projection* surroundings = nullptr;
  /// The start state (state_space->dimension() values).
  std::vector<Real> start;
  int min_control_steps = 1;   ///< a control lasts min..max propagation steps
  int max_control_steps = 10;  ///< >= min_control_steps

  /// Seconds of one propagation step (the propagator's).
  Real step_size() const { return propagator->step_size(); }
  /// The projection for coverage grids: `projection`, or the state space's metric if null.
  const Projection& coverage_projection() const {
    return projection != nullptr ? *projection : state_space->metric();
  }
  /// Throws std::invalid_argument naming the first missing or inconsistent part.
  void validate() const;
};

}  // namespace physplan
