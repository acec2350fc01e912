// SPDX-License-Identifier: BSD-3-Clause
// Your planner as a plugin of the installed physplan-bench: `physplan-bench --plugin
// build/libmy_planner_plugin.so --planners my-planner,rrt ...` loads this library, and loading it
// runs the static registrar below (see the README).
#include "my_planner.hpp"

namespace {
const bool registered = (coursework::register_my_planner(), true);  // when the library is loaded
}  // namespace
