// SPDX-License-Identifier: BSD-3-Clause
// A plugin whose registrar fails: it registers a planner under a name physplan's own RRT has.
// physplan-bench --plugin must report the registry's error, naming the plugin, and exit 2.
#include <memory>

#include "physplan/planners/registry.hpp"
#include "physplan/planners/rrt.hpp"

namespace {

const bool registered = [] {
  physplan::register_planner(
      {"rrt", "a second rrt", [](const physplan::Problem& problem, physplan::Parameters& p) {
         p.reject_unknown();
         return std::unique_ptr<physplan::Planner>(std::make_unique<physplan::Rrt>(problem));
       }});
  return true;
}();

}  // namespace
