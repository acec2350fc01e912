# SPDX-License-Identifier: BSD-3-Clause
# my-bench: physplan-bench with tutorial 13's random tree, built against an installed physplan:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<physplan prefix> && cmake --build build
#   build/my-bench --scenes paper_a --planners rrt,my-random-tree --runs 3 --out results
cmake_minimum_required(VERSION 3.25)
project(my_bench LANGUAGES CXX)

find_package(physplan REQUIRED COMPONENTS bench)

add_executable(my-bench main.cpp)
target_link_libraries(my-bench PRIVATE physplan::bench)
