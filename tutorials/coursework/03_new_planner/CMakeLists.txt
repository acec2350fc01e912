# SPDX-License-Identifier: BSD-3-Clause
# Assignment 03, built against an installed physplan:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<physplan prefix> && cmake --build build
#   build/grade            # prints the grading and the mini benchmark, writes grade.json
#   <prefix>/bin/physplan-bench --plugin build/libmy_planner_plugin.so --planners my-planner,rrt
#   build/bench --planners my-planner,rrt ...  # the same as one program of your own
#   (both when the install has physplan::bench)
cmake_minimum_required(VERSION 3.25)
project(new_planner LANGUAGES CXX)

find_package(physplan REQUIRED COMPONENTS planners contract)

add_executable(grade grade.cpp my_planner.cpp)
target_link_libraries(grade PRIVATE physplan::planners physplan::contract)
target_compile_options(grade PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion)

# The paper's benchmark with your planner in it, if physplan was installed with its benchmark: a
# plugin of the installed physplan-bench, and a program of your own (bench.cpp).
find_package(physplan QUIET COMPONENTS bench)
if(TARGET physplan::bench)
  physplan_add_planner_plugin(my_planner_plugin SOURCES plugin.cpp my_planner.cpp)
  add_executable(bench bench.cpp my_planner.cpp)
  target_link_libraries(bench PRIVATE physplan::bench)
  target_compile_options(bench PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion)
endif()
