// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/problem.hpp"

#include <string>

namespace physplan {

void Problem::validate() const {
  check(state_space != nullptr, "Problem.state_space: missing");
  check(control_space != nullptr, "Problem.control_space: missing");
  check(propagator != nullptr, "Problem.propagator: missing");
  check(goal != nullptr, "Problem.goal: missing");
  check(static_cast<int>(start.size()) == state_space->dimension(),
        "Problem.start: has " + std::to_string(start.size()) + " values; the state space has " +
            std::to_string(state_space->dimension()));
  check(min_control_steps >= 1,
        "Problem.min_control_steps = " + std::to_string(min_control_steps) + ": expected >= 1");
  check(max_control_steps >= min_control_steps,
        "Problem.max_control_steps = " + std::to_string(max_control_steps) +
            ": expected >= min_control_steps (" + std::to_string(min_control_steps) + ")");
  check(propagator->step_size() > 0.0, "Problem: the propagator's step size must be > 0");
  if (projection != nullptr)
    check(projection->dimension() >= 1, "Problem.projection: expected at least one axis");
  if (surroundings != nullptr)
    check(surroundings->dimension() >= 1, "Problem.surroundings: expected at least one axis");
}

}  // namespace physplan
