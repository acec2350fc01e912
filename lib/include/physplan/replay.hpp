// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Replay: re-propagate a control path and compare with the states it claims. Every solution a
/// planner returns is checked this way (tests, the demo, the benchmark).
///
/// execute() is the one re-simulation of a path: its controls applied one segment after the
/// other from a start state, as the robot would, every propagation step's state kept. replay()
/// checks a path on it, the metrics measure it (metrics/trajectory.hpp), the benchmark's pictures
/// draw it: one propagation serves all three.
#pragma once

#include <span>
#include <vector>

#include "physplan/control_path.hpp"
#include "physplan/problem.hpp"

namespace physplan {

/// A path executed: the start, then one state per propagation step taken.
struct Execution {
  Real dt = 0.0;                   ///< one propagation step [s]
  int dimension = 0;               ///< values per state (the problem's state dimension)
  std::vector<Real> states;        ///< (steps() + 1) * dimension, the start first
  std::vector<int> segment_end;    ///< steps taken when each segment ended
  int first_invalid_segment = -1;  ///< the first segment cut short by an invalid step, or -1

  /// Whether no segment was cut short by an invalid step.
  bool all_steps_valid() const { return first_invalid_segment < 0; }
  /// Propagation steps taken (states stored, less the start).
  int steps() const { return dimension == 0 ? 0 : static_cast<int>(states.size()) / dimension - 1; }
  /// The state after `k` steps, 0..steps() (0: the start).
  StateView state(int k) const {
    return {states.data() + static_cast<std::size_t>(k) * dimension,
            static_cast<std::size_t>(dimension)};
  }
  /// The state where the execution ended.
  StateView final_state() const { return state(steps()); }
};

/// What execute() does after a segment cut short by an invalid step.
enum class AfterInvalid {
  kGoOn,  ///< the next segment starts where it was cut (as a robot that cannot be stopped)
  kStop,  ///< the execution ends there (a check that fails on any invalid step needs no more)
};

/// Applies controls[i] (control_dimension numbers each) for steps[i] propagation steps, segment
/// after segment, from `start`. A segment cut short by an invalid step ends where it was cut;
/// `after` says whether the next one starts there or the execution ends. Throws
/// std::invalid_argument if the sizes do not fit the problem.
Execution execute(const Problem& problem, StateView start, std::span<const Real> controls,
                  std::span<const int> steps, AfterInvalid after = AfterInvalid::kGoOn);

/// Where each replayed segment starts.
enum class ReplayMode {
  kChained,     ///< each segment starts from the end of the replayed previous one (execution)
  kFromStored,  ///< each segment starts from its stored state (as it did in the planner's tree)
};

/// What replay() found.
struct ReplayReport {
  bool all_steps_valid = true;  ///< the propagator accepted every step of every segment
  /// Every control lies in the control space's bounds.
  bool controls_in_bounds = true;
  bool durations_in_limits = true;  ///< min..max control steps of the problem
  bool reaches_goal = false;        ///< the replayed final state satisfies the goal
  bool starts_at_start = true;      ///< states[0] is the problem's start
  /// The first segment with an invalid step, -1 if none.
  int first_invalid_segment = -1;
  Real max_state_error = 0.0;  ///< max |replayed - stored| over all coordinates and segments
  /// Goal distance of the replayed final state.
  Real final_goal_distance = 0.0;

  /// Everything a claimed exact solution must satisfy, with `tolerance` on the state error
  /// (0 asks for bit-identical states).
  bool ok(Real tolerance = 0.0) const {
    return all_steps_valid && controls_in_bounds && durations_in_limits && reaches_goal &&
           starts_at_start && max_state_error <= tolerance;
  }
};

/// Re-propagates every segment of `path` under `problem`'s propagator and compares each end
/// state with the one the path stores. In kChained mode, `executed` (if given) receives the
/// execution the check was made on, so that nothing needs to propagate the path a second time.
ReplayReport replay(const Problem& problem, const ControlPath& path,
                    ReplayMode mode = ReplayMode::kChained, Execution* executed = nullptr);

}  // namespace physplan
