# SPDX-License-Identifier: BSD-3-Clause
# A project outside physplan that uses the installed package, as a student's would:
#   cmake -S tests/install/consumer -B /tmp/consumer -DCMAKE_PREFIX_PATH=<physplan prefix>
cmake_minimum_required(VERSION 3.25)
project(physplan_consumer LANGUAGES CXX)

find_package(physplan REQUIRED)
message(STATUS "Found physplan ${physplan_VERSION} in ${physplan_DIR}")
foreach(target physplan::physplan physplan::core)
  if(NOT TARGET ${target})
    message(FATAL_ERROR "find_package(physplan) did not define ${target}")
  endif()
endforeach()

# No CMAKE_CXX_STANDARD here on purpose: C++20 must come with physplan::core's usage requirements.
add_executable(physplan_consumer main.cpp)
target_link_libraries(physplan_consumer PRIVATE physplan::physplan)
