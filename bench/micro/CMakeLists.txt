# SPDX-License-Identifier: BSD-3-Clause
# physplan-micro: Google Benchmark micro-benchmarks of planner internals (see docs/benchmarking.md).
# Not part of the test run: build and run it with the `bench` target, which writes JSON.
find_package(benchmark REQUIRED)

add_executable(physplan-micro
  main.cpp              # Google Benchmark's main, refusing CSV output (see there)
  bm_nearest.cpp
  bm_tree.cpp
  bm_grid.cpp
  bm_point_mass.cpp
  bm_est.cpp
  bm_kpiece.cpp
  bm_syclop_lead.cpp    # SyCLoP's lead (Dijkstra) and free volume against the number of regions
  heap_counter.cpp      # counting operator new/delete: allocations per step, bytes per node
)
target_link_libraries(physplan-micro PRIVATE physplan::planners benchmark::benchmark)
physplan_set_warnings(physplan-micro)

# physics ----------------------------------------------------------------------------------
# bm_physics.cpp (ODE state write/read, one step per paper scene, FCL vs ODE contacts) joins
# physplan-micro here, e.g.
#   target_sources(physplan-micro PRIVATE bm_physics.cpp)
#   target_link_libraries(physplan-micro PRIVATE physplan::physics)
# main.cpp is physplan-micro's main, so bm_physics.cpp must not define BENCHMARK_MAIN().
# bm_support.cpp: the paper scenes, their workloads and the ODE-only world, shared by the
# push-world benchmarks (bm_physics, bm_ode_state, bm_contacts, bm_rules).
if(TARGET physplan_physics)
  target_sources(physplan-micro PRIVATE bm_physics.cpp bm_support.cpp bm_ode_state.cpp
                                        bm_contacts.cpp bm_clutter.cpp)
  target_link_libraries(physplan-micro PRIVATE physplan::physics)
  target_compile_definitions(physplan-micro PRIVATE
    PHYSPLAN_SCENES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../scenes")
endif()
# end physics --------------------------------------------------------------------------------

# The rules as the propagator's step validator (knowledge) and the paper's metrics (metrics).
if(TARGET physplan_knowledge)
  target_sources(physplan-micro PRIVATE bm_rules.cpp)
  target_link_libraries(physplan-micro PRIVATE physplan::knowledge)
endif()
if(TARGET physplan_metrics)
  target_sources(physplan-micro PRIVATE bm_metrics.cpp)
  target_link_libraries(physplan-micro PRIVATE physplan::metrics)
endif()

# `bench`: build physplan-micro and run it: the console table on the terminal, the JSON
# (--benchmark_out, --benchmark_out_format=json) in PHYSPLAN_BENCH_DIR/physplan-micro.json.
# Extra flags go in PHYSPLAN_BENCH_ARGS (a ;-list), e.g.
#   cmake --preset release -DPHYSPLAN_BENCH_ARGS="--benchmark_repetitions=5"
# or in Google Benchmark's environment variables (BENCHMARK_FILTER=Nearest, ...).
set(PHYSPLAN_BENCH_DIR "${CMAKE_BINARY_DIR}/bench-results" CACHE PATH
    "Where the bench target writes its JSON results")
set(PHYSPLAN_BENCH_ARGS "" CACHE STRING "Extra Google Benchmark flags for the bench target")
add_custom_target(bench
  COMMAND ${CMAKE_COMMAND} -E make_directory ${PHYSPLAN_BENCH_DIR}
  COMMAND physplan-micro --benchmark_out_format=json
          --benchmark_out=${PHYSPLAN_BENCH_DIR}/physplan-micro.json ${PHYSPLAN_BENCH_ARGS}
  COMMAND ${CMAKE_COMMAND} -E echo "bench: JSON results in ${PHYSPLAN_BENCH_DIR}/physplan-micro.json"
  DEPENDS physplan-micro
  USES_TERMINAL
  COMMENT "Running physplan-micro (pin it with taskset for steady figures: see docs/benchmarking.md)"
  VERBATIM)
