// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The planner contract: what every physplan planner promises, as plain functions that run a
/// planner and return a PropertyResult. The project's GoogleTest suite (tests/planners/
/// test_contract.cpp) and the coursework graders (tutorials/coursework) call the same functions.
///```
///
///   contract::PlannerUnderTest p = contract::registered("est");  // or {name, your factory}
///   contract::PropertyResult r = contract::check_replay(p);
///```
///   if (!r.passed) std::cerr << r.name << ": " << r.message << '\n';
///
/// A planner under test is made from a point-mass problem and settings as text; it must accept
/// the settings "seed" and "goal_bias" (and reject bad ones, see check_rejects_bad_settings).
/// Every check catches what the planner throws and reports it as a failure. Checks use fixed
/// seeds and iteration budgets, except check_time_limit, which is about the clock.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "physplan/planner.hpp"
#include "physplan/planners/registry.hpp"

namespace physplan::contract {

/// One property's verdict on a planner.
struct PropertyResult {
  std::string name;     ///< stable, snake_case: "solves_point_mass_scenes", ...
  bool passed = false;  ///< whether the planner has the property
  std::string message;  ///< what was measured if passed, what went wrong if not
};

/// A planner to check: its name and how to make it.
struct PlannerUnderTest {
  std::string name;  ///< for messages
  /// Makes the planner for a problem, from its settings as text.
  std::function<std::unique_ptr<Planner>(const Problem&, const ParameterMap&)> make;
};
/// A planner in the registry (make_planner); throws std::invalid_argument if the name is unknown.
PlannerUnderTest registered(const std::string& name);

/// The budgets and thresholds of the checks (the defaults are the project's own).
struct ContractOptions {
  std::int64_t solve_budget = 30000;  ///< iterations per run; the scenes need a few thousand
  int seeds = 20;                     ///< runs per point-mass scene, seeds 1..seeds
  int min_solved = 19;                ///< runs of `seeds` that must solve, on each scene
  double time_limit = 0.2;            ///< seconds given to check_time_limit's unreachable goal
  /// Settings of the planner's own that check_rejects_bad_settings must see rejected by name,
  /// e.g. {{"delta_s", "-1"}}: values outside the ranges its settings struct declares.
  std::vector<std::pair<std::string, std::string>> bad_settings{};
};

/// Solves open_field and narrow_passage in at least min_solved of `seeds` runs each: an exact
/// solution within solve_budget iterations (an optimising planner is stopped at its first).
PropertyResult check_solves_point_mass_scenes(const PlannerUnderTest& planner,
                                              const ContractOptions& options = {});
/// Every exact solution of those runs replays bit for bit into the goal, with every step valid,
/// controls in bounds and durations in min..max control steps.
PropertyResult check_replay(const PlannerUnderTest& planner, const ContractOptions& options = {});
/// solve({.max_iterations = 40}) stops within 40 iterations and (on the narrow passage) unsolved.
PropertyResult check_iteration_budget(const PlannerUnderTest& planner,
                                      const ContractOptions& options = {});
/// After 40 iterations the status is true: an approximate path ends goal_distance (> 0) from the
/// goal and replays with every step valid; an exact one would end in the goal.
PropertyResult check_truthful_status(const PlannerUnderTest& planner,
                                     const ContractOptions& options = {});
/// With an unreachable goal, solve({.max_seconds = t}) returns after t (within 0.75 t .. 3 s);
/// and within t + 0.5 s of wall time when one propagation step costs a second (the planner hands
/// its propagations solve()'s deadline, as Planner::propagate() does).
PropertyResult check_time_limit(const PlannerUnderTest& planner,
                                const ContractOptions& options = {});
/// Two planners with the same seed give the same status, path and iteration count.
PropertyResult check_same_seed_same_result(const PlannerUnderTest& planner,
                                           const ContractOptions& options = {});
/// After clear(): no iterations, not solved, and the next solve() gives the first path again.
PropertyResult check_clear_resets(const PlannerUnderTest& planner,
                                  const ContractOptions& options = {});
/// Up to 300 step() calls give the same path as solve() with that many iterations.
PropertyResult check_step_equals_solve(const PlannerUnderTest& planner,
                                       const ContractOptions& options = {});
/// A start inside an obstacle is the status kInvalidStart, not an exception.
PropertyResult check_invalid_start(const PlannerUnderTest& planner,
                                   const ContractOptions& options = {});
/// A start that satisfies the goal is solved at once: the first step() says solved, the status is
/// kExact with the empty path from the start, after no iteration and no propagation.
PropertyResult check_start_in_goal(const PlannerUnderTest& planner,
                                   const ContractOptions& options = {});
/// goal_bias = 1.5, -0.1 or "x", an unknown setting, "x" for every setting the planner declares
/// (the known settings its unknown-setting error lists) and options.bad_settings all throw
/// std::invalid_argument naming the setting.
PropertyResult check_rejects_bad_settings(const PlannerUnderTest& planner,
                                          const ContractOptions& options = {});

/// Every check above, in the order listed.
std::vector<PropertyResult> check_contract(const PlannerUnderTest& planner,
                                           const ContractOptions& options = {});

/// Runs `body` (which returns the result) and turns anything it throws into a failed property.
PropertyResult guarded(const std::string& name, const std::function<PropertyResult()>& body);

}  // namespace physplan::contract
