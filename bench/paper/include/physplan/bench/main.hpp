// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// physplan-bench's whole program as a function, so that an executable of one's own can run the
/// paper's benchmark with planners (and rules) of its own registered first:
///
///   ```
///   #include "physplan/bench/main.hpp"
///   #include "physplan/planners/registry.hpp"
///   int main(int argc, char** argv) {
///     physplan::register_planner({"my-planner", "one line", make_my_planner});
///     return physplan::bench::main(argc, argv);  // the flags of command_line.hpp
///   }
///   ```
///
/// Every run is planned in a worker process forked from the caller's, so what the caller
/// registered before the call is what every run sees. Names starting with "my-" are left out of
/// the default --planners list: name them (--planners rrt,my-planner).
#pragma once

namespace physplan::bench {

/// Parses the command line (argv[1..argc)), runs the benchmark or merge it asks for, and returns
/// the exit status: 0 done; 1 every run recorded, but a picture or report file could not be
/// written; 2 refused or stopped by an error (the message, on std::cerr, says which); 130
/// interrupted (SIGINT or SIGTERM; every finished run is kept for --resume).
int main(int argc, char** argv);

}  // namespace physplan::bench
