# SPDX-License-Identifier: BSD-3-Clause
# install.consumer_builds_against_installed_package: installs this build tree into a scratch
# prefix, then builds and runs tests/install/consumer, an outside project that only knows
# find_package(physplan). Catches headers left out of the install, a broken export set and
# dependencies that physplanConfig.cmake forgets to find. With the benchmark module it also runs
# the installed physplan-bench by scene name from another folder, and tutorial 13's my_bench (an
# own planner in the benchmark, from the installed package only) next to rrt on paper_a.
set(physplan_my_bench_dir "")
if(TARGET physplan_bench)
  set(physplan_my_bench_dir "${PROJECT_SOURCE_DIR}/tutorials/13_own_planner/my_bench")
endif()
add_test(NAME install.consumer_builds_against_installed_package
  COMMAND ${CMAKE_COMMAND} ${physplan_out_of_tree_args}
          -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer-work
          -DMY_BENCH_SOURCE_DIR=${physplan_my_bench_dir}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(install.consumer_builds_against_installed_package PROPERTIES
  LABELS install
  TIMEOUT 600)
