// SPDX-License-Identifier: BSD-3-Clause
// The paper's benchmark with your planner in it: physplan-bench's program, run after
// kPlannerName is registered (build/bench takes physplan-bench's flags; see the README).
#include <physplan/bench/main.hpp>

#include "my_planner.hpp"

int main(int argc, char** argv) {
  coursework::register_my_planner();         // before the command line names it
  return physplan::bench::main(argc, argv);  // each run is a child of this process
}
