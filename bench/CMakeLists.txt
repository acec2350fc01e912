# SPDX-License-Identifier: BSD-3-Clause
# bench: programs on top of every module (the demo, the benchmarks, the tools).
find_package(CLI11 REQUIRED)

add_executable(physplan-demo demo/main.cpp)
target_link_libraries(physplan-demo PRIVATE physplan::planners CLI11::CLI11)
physplan_set_warnings(physplan-demo)
