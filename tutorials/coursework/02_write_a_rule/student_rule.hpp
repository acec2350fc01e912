// SPDX-License-Identifier: BSD-3-Clause
// Assignment 02: a manipulation rule of your own, "goal-stays-clear": the robot must never push a
// free body into the goal region. README.md gives the exact definition the grader checks.
#pragma once

#include <memory>

#include <physplan/knowledge/rules.hpp>

namespace coursework {

// A free body is in the goal region when its centre (x, y) is closer to the goal's centre than
// goal_radius + kGoalMargin (half a cube: the cube then overlaps the goal disc).
inline constexpr double kGoalMargin = 10.0;
// A body already in the goal region counts as pushed deeper if it ends a step closer to the
// goal's centre by more than this.
inline constexpr double kDeeperTolerance = 1e-6;

std::unique_ptr<physplan::knowledge::Rule> goal_stays_clear_rule();

}  // namespace coursework
