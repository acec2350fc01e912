// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Replay: re-propagate a control path and compare with the states it claims. Every solution a
/// planner returns is checked this way (tests, the demo, the benchmark).
#pragma once

#include "physplan/control_path.hpp"
#include "physplan/problem.hpp"

namespace physplan {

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
/// state with the one the path stores.
ReplayReport replay(const Problem& problem, const ControlPath& path,
                    ReplayMode mode = ReplayMode::kChained);

}  // namespace physplan
