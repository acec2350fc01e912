# SPDX-License-Identifier: BSD-3-Clause
# bench: programs on top of every module (the demo, the benchmarks, the tools).
find_package(CLI11 REQUIRED)

add_executable(physplan-demo demo/main.cpp)
target_link_libraries(physplan-demo PRIVATE physplan::planners CLI11::CLI11)
physplan_set_warnings(physplan-demo)

# physics ----------------------------------------------------------------------------------
# physplan-scene (bench/tools). bm_physics.cpp joins physplan-micro (bench/micro/CMakeLists.txt).
if(TARGET physplan_physics)
  add_subdirectory(tools)
endif()
# end physics ------------------------------------------------------------------------------

# The paper benchmark (bench/paper): needs every module.
if(TARGET physplan_knowledge AND TARGET physplan_metrics AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/paper/src/report.cpp)
  add_subdirectory(paper)
endif()

# The micro-benchmarks (bench/micro) and the `bench` target that runs them.
if(PHYSPLAN_BUILD_BENCH)
  add_subdirectory(micro)
endif()

