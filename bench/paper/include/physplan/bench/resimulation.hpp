// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// A solution re-simulated: its controls replayed from a start state in a push world built from
/// the scene, every propagation step recorded. The pictures and animations draw this, so what
/// they show is what the physics does at every step, not straight lines between tree nodes.
#pragma once

#include <vector>

#include "physplan/physics/push_system.hpp"
#include "physplan/physics/scene.hpp"
#include "physplan/replay.hpp"
#include "physplan/types.hpp"

namespace physplan::bench {

/// Every propagation step's full state (13 numbers per movable body, the robot first; see
/// physics/world.hpp).
struct Replay {
  Real dt = 0.0;                 ///< one propagation step [s]
  int state_dimension = 0;       ///< 13 per movable body, the robot included
  std::vector<Real> states;      ///< (steps() + 1) * state_dimension, the start first
  std::vector<int> segment_end;  ///< the step index at which each replayed segment ends
  int steps_requested = 0;       ///< the sum of the segments' steps
  bool complete = true;          ///< every step was valid (physics' own checks; no rules)
  std::vector<int> body_offset;  ///< per scene body: where its 13 numbers start, -1 if fixed

  /// Propagation steps replayed, whether there is none, and the state after step k (0: start).
  ///@{
  int steps() const {
    return state_dimension == 0 ? 0 : static_cast<int>(states.size()) / state_dimension - 1;
  }
  bool empty() const { return states.empty(); }
  StateView state(int k) const {
    return {states.data() + static_cast<std::size_t>(k) * state_dimension,
            static_cast<std::size_t>(state_dimension)};
  }
  ///@}
};

/// Replays `controls` (fx, fy per segment) for `steps` propagation steps each, chained, from
/// `start` (empty: the scene's start), in a push world of the scene without rules (lib's
/// execute()). Stops at the first invalid step (then complete = false). Throws
/// std::invalid_argument if controls.size() != 2 * steps.size() or the start has the wrong
/// dimension.
Replay replay(const physics::Scene& scene, const std::vector<Real>& controls,
              const std::vector<int>& steps, const std::vector<Real>& start = {});

/// The same from an execution already made in `system` (the run's own check), up to its first
/// invalid step; `steps` are the segments' requested steps.
Replay as_replay(const physics::PushSystem& system, Execution executed,
                 const std::vector<int>& steps);

}  // namespace physplan::bench
