# SPDX-License-Identifier: BSD-3-Clause
# A plugin for physplan-bench, built against an installed physplan only: a planner and a rule
# of its own (my_plugin.cpp), for tests/install and tests/package.
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<physplan prefix> && cmake --build build
#   physplan-bench --plugin build/libmy_plugin.so --planners rrt,my-rrt --rules paper,my-rule
cmake_minimum_required(VERSION 3.25)
project(my_plugin LANGUAGES CXX)

find_package(physplan REQUIRED COMPONENTS bench)
physplan_add_planner_plugin(my_plugin SOURCES my_plugin.cpp)
