// SPDX-License-Identifier: BSD-3-Clause
// A plugin for physplan-bench: registers a planner, "my-rrt" (RRT trying 3 controls per
// iteration), and a rule, "my-rule" (the robot moves at most 100 length units in one step), when
// it is loaded. Everything physplan it uses is bound to physplan-bench's own at load time.
#include <memory>

#include "physplan/knowledge/rule_registry.hpp"
#include "physplan/planners/registry.hpp"
#include "physplan/planners/rrt.hpp"

namespace {

std::unique_ptr<physplan::Planner> make_my_rrt(const physplan::Problem& problem,
                                               physplan::Parameters& p) {
  physplan::RrtSettings s;
  s.control_samples = p.get_int("control_samples", 3);
  s.goal_bias = p.get_real("goal_bias", s.goal_bias);
  s.seed = p.get_seed("seed", s.seed);
  p.reject_unknown();
  return std::make_unique<physplan::Rrt>(problem, s);
}

std::unique_ptr<physplan::knowledge::Rule> make_my_rule(
    const physplan::knowledge::AbstractKnowledge&) {
  return physplan::knowledge::make_rule(
      "my-rule", "the robot moves at most 100 length units in one step",
      [](const physplan::knowledge::InstantiatedKnowledge& now) {
        return now.robot().displacement.norm() <= 100.0
                   ? physplan::knowledge::Verdict::pass()
                   : physplan::knowledge::Verdict::fail("the robot jumped");
      });
}

// The static registrar: runs when physplan-bench loads the library.
const bool registered = [] {
  physplan::register_planner({"my-rrt", "RRT trying 3 controls per iteration", make_my_rrt});
  physplan::knowledge::register_rule(
      {"my-rule", "the robot moves at most 100 length units in one step", make_my_rule});
  return true;
}();

}  // namespace
