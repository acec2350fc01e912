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

/// A solution re-simulated for the pictures: lib's execution of its controls (every propagation
/// step's full state, 13 numbers per movable body, the robot first; see physics/world.hpp), up to
/// its first invalid step and no further, and what a picture needs besides.
struct Replay {
  Execution execution;           ///< the states; execution.all_steps_valid(): every step ran
  int steps_requested = 0;       ///< the sum of the segments' steps
  std::vector<int> body_offset;  ///< per scene body: where its 13 numbers start, -1 if fixed

  /// Whether every step was valid (physics' own checks; no rules).
  bool complete() const { return execution.all_steps_valid(); }
  /// Whether there is no state at all (no solution).
  bool empty() const { return execution.states.empty(); }
};

/// Replays `controls` (fx, fy per segment) for `steps` propagation steps each, chained, from
/// `start` (empty: the scene's start), in a push world of the scene without rules (lib's
/// execute()). Stops at the first invalid step (then complete() is false). Throws
/// std::invalid_argument if controls.size() != 2 * steps.size() or the start has the wrong
/// dimension.
Replay replay(const physics::Scene& scene, const std::vector<Real>& controls,
              const std::vector<int>& steps, const std::vector<Real>& start = {});

/// The same from an execution already made in `system` (the run's own check), up to its first
/// invalid step; `steps` are the segments' requested steps.
Replay as_replay(const physics::PushSystem& system, Execution executed,
                 const std::vector<int>& steps);

}  // namespace physplan::bench
