// SPDX-License-Identifier: BSD-3-Clause
// The paper's benchmark with tutorial 13's random tree in it: physplan-bench's program
// (physplan::bench::main), run after "my-random-tree" is registered. It takes physplan-bench's
// flags: my-bench --scenes paper_a --planners rrt,my-random-tree --runs 3 --out DIR
// [tutorial:my_bench]
#include "physplan/bench/main.hpp"
#include "../random_tree.hpp"

int main(int argc, char** argv) {
  register_random_tree();                    // before the command line names it
  return physplan::bench::main(argc, argv);  // every run is a child of this process: it is there
}
// [/tutorial:my_bench]
