# SPDX-License-Identifier: BSD-3-Clause
# install.consumer_builds_against_installed_package: installs this build tree into a scratch
# prefix, then builds and runs tests/install/consumer, an outside project that only knows
# find_package(physplan). Catches headers left out of the install, a broken export set and
# dependencies that physplanConfig.cmake forgets to find. With the benchmark module it also runs
# the installed physplan-bench by scene name from another folder, and tutorial 13's my_bench (an
# own planner in the benchmark, from the installed package only) next to rrt on paper_a, and
# tests/install/plugin (a planner and a rule) as a plugin of the installed physplan-bench.
set(physplan_my_bench_dir "")
set(physplan_plugin_dir "")
if(TARGET physplan_bench)
  set(physplan_my_bench_dir "${PROJECT_SOURCE_DIR}/tutorials/13_own_planner/my_bench")
  set(physplan_plugin_dir "${CMAKE_CURRENT_SOURCE_DIR}/plugin")
endif()
add_test(NAME install.consumer_builds_against_installed_package
  COMMAND ${CMAKE_COMMAND} ${physplan_out_of_tree_args}
          -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer-work
          -DMY_BENCH_SOURCE_DIR=${physplan_my_bench_dir}
          -DPLUGIN_SOURCE_DIR=${physplan_plugin_dir}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(install.consumer_builds_against_installed_package PROPERTIES
  LABELS install
  TIMEOUT 600)

# install.debian_package: `cpack -G DEB` makes the Debian package of the installed layout, which
# is extracted with `dpkg -x` into a scratch folder (no system-wide install); its physplan-bench
# runs from another folder, finding its scenes beside its bin/, and tests/install/plugin is built
# against the extracted tree (CMAKE_PREFIX_PATH=<scratch>/usr) and run in it.
find_program(PHYSPLAN_DPKG dpkg)
if(TARGET physplan_bench AND PHYSPLAN_DPKG)
  add_test(NAME install.debian_package
    COMMAND ${CMAKE_COMMAND} ${physplan_out_of_tree_args}
            -DPLUGIN_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/plugin
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package-work
            -DCPACK=${CMAKE_CPACK_COMMAND}
            -DDPKG=${PHYSPLAN_DPKG}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_package.cmake)
  set_tests_properties(install.debian_package PROPERTIES LABELS install TIMEOUT 600)
elseif(TARGET physplan_bench)
  message(STATUS "dpkg not found: the test of the Debian package (install.debian_package) is not "
                 "registered")
endif()
