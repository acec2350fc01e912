# SPDX-License-Identifier: BSD-3-Clause
# libmy_random_tree.so: tutorial 13's random tree as a plugin of the installed physplan-bench,
# built against an installed physplan:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<physplan prefix> && cmake --build build
#   <physplan prefix>/bin/physplan-bench --plugin build/libmy_random_tree.so \
#       --scenes paper_a --planners rrt,my-random-tree --runs 3 --out results
cmake_minimum_required(VERSION 3.25)
project(my_plugin LANGUAGES CXX)

find_package(physplan REQUIRED COMPONENTS bench)

# A MODULE library that leaves physplan's symbols to physplan-bench (cmake/PhysplanPlugin.cmake).
physplan_add_planner_plugin(my_random_tree SOURCES plugin.cpp)
