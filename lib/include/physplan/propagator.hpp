// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The propagator: integrates the system under a control, and says which states are valid.
///
/// Validity is part of propagation: in physics-based planning a state's validity depends on the
/// contacts met on the way there (touching a wall, pushing a cube from the wrong side), so the
/// propagator checks every step and stops at the first invalid one ("propagate while valid").
#pragma once

#include <chrono>

#include "physplan/types.hpp"

namespace physplan {

/// When propagating must stop: the moment a planner's time budget (solve(Budget)'s max_seconds)
/// runs out. The planner hands it to every propagation it asks for, so that one long propagation
/// (a tiny ODE step, many bodies) cannot run far past the budget. A propagator whose integration
/// steps are costly asks stop_now() before each of them; once it says yes, that step is not taken
/// and the propagation returns its valid prefix. A default Deadline never passes and reads no
/// clock; the planner makes one per solve().
class Deadline {
 public:
  /// The monotonic clock the deadline is read on.
  using Clock = std::chrono::steady_clock;
  Deadline() = default;  ///< never
  /// Passes at `at`.
  explicit Deadline(Clock::time_point at) : at_(at), set_(true) {}

  /// Whether the deadline has passed (one clock read). Once it has said yes it keeps saying so
  /// without reading the clock, and cut() is true: whoever handed the deadline over can tell a
  /// propagation it cut short from one that met an invalid step.
  bool stop_now() const {
    if (set_ && !cut_ && Clock::now() >= at_) cut_ = true;
    return cut_;
  }
  /// Whether stop_now() has said yes: the propagation was cut short by the deadline.
  bool cut() const { return cut_; }

 private:
  Clock::time_point at_{};
  bool set_ = false;
  mutable bool cut_ = false;  ///< what stop_now() found: part of the answer, not of the moment
};

/// The system's dynamics and validity, one control at a time. Planners only call
/// propagate_while_valid(), through Planner::propagate().
class Propagator {
 public:
  virtual ~Propagator() = default;

  /// Applies control `u` from state `from` for at most `steps` steps of step_size() seconds,
  /// stopping before the first invalid step. Returns the number of valid steps k (0..steps) and
  /// writes the state after step k into `to` (`from` itself when k == 0). If `trajectory` is not
  /// empty it must hold steps * dimension values; the state after step j (1-based) goes to
  /// trajectory[(j-1)*dim, j*dim) for j = 1..k, and what follows is unspecified (the invalid
  /// step may have been written there). `to` may not alias `from` or `trajectory`.
  ///
  /// A propagator checks `deadline` between its integration steps and stops once it has passed,
  /// without taking the step (k is then the steps completed before it). One whose steps cost
  /// nanoseconds (the point mass) may ignore it: the planner checks the time between iterations.
  virtual int propagate_while_valid(StateView from, ControlView u, int steps, MutableStateView to,
                                    MutableStateView trajectory = {},
                                    const Deadline& deadline = {}) = 0;

  /// Whether a state on its own is valid (used for the start state).
  virtual bool is_valid(StateView x) = 0;

  /// The fixed integration step of one propagation step, in seconds.
  virtual Real step_size() const = 0;
};

}  // namespace physplan
