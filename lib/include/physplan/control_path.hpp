// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// A control path: the solution a kinodynamic planner returns. Segment i applies controls[i] for
/// steps[i] propagation steps, taking the system from states[i] to states[i + 1].
#pragma once

#include <vector>

#include "physplan/types.hpp"

namespace physplan {

/// Segments of a path, stored flat: the states passed through, the controls and how many steps
/// each lasted.
struct ControlPath {
  /// The sizes of one state and one control, and the seconds of one propagation step.
  ///@{
  int state_dimension = 0;
  int control_dimension = 0;
  Real step_size = 0.0;
  ///@}
  std::vector<Real> states;    ///< (segments + 1) * state_dimension; states[0..dim) is the start
  std::vector<Real> controls;  ///< segments * control_dimension
  std::vector<int> steps;      ///< segments

  /// Segments, and whether there is none (a path that is only its start, or no path).
  ///@{
  int segment_count() const { return static_cast<int>(steps.size()); }
  bool empty() const { return steps.empty(); }
  ///@}
  /// State i (0: the start, segment_count(): the end) and the control of segment i, as views.
  ///@{
  StateView state(int i) const {
    return {states.data() + static_cast<std::size_t>(i) * state_dimension,
            static_cast<std::size_t>(state_dimension)};
  }
  ControlView control(int i) const {
    return {controls.data() + static_cast<std::size_t>(i) * control_dimension,
            static_cast<std::size_t>(control_dimension)};
  }
  ///@}
  /// The state the path ends in.
  StateView final_state() const { return state(segment_count()); }
  /// Total duration in seconds.
  Real duration() const;
  /// Propagation steps over all segments.
  int total_steps() const;
};

}  // namespace physplan
