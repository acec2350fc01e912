// SPDX-License-Identifier: BSD-3-Clause
// physplan-bench: the paper's benchmark in one command. The program is physplan::bench::main
// (include/physplan/bench/main.hpp), which an executable of one's own calls the same way after
// registering its planners.
#include "physplan/bench/main.hpp"

int main(int argc, char** argv) { return physplan::bench::main(argc, argv); }
