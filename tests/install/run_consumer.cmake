# SPDX-License-Identifier: BSD-3-Clause
# cmake -DPHYSPLAN_BINARY_DIR=... -DCONSUMER_SOURCE_DIR=... -DWORK_DIR=... [-DCONFIG=Release]
#       [-DGENERATOR=Ninja] [-DCXX_COMPILER=g++] [-DCXX_FLAGS=...] -P run_consumer.cmake
#
# 1. install the physplan build tree into WORK_DIR/prefix
# 2. configure tests/install/consumer against that prefix only
# 3. build it
# 4. run it and check that it prints "consumer ok"
# 5. run the installed physplan-bench by scene name from another folder
# 6. with -DMY_BENCH_SOURCE_DIR: build that project (an own planner, physplan::bench::main) and
#    run it next to rrt on paper_a, checking its records and report
# 7. with -DPLUGIN_SOURCE_DIR: build that plugin project (a planner and a rule) and run it in the
#    installed physplan-bench next to rrt on paper_a, checking its records and report
# Each step that fails stops the script with FATAL_ERROR, its command and its output.
cmake_minimum_required(VERSION 3.25)

include(${CMAKE_CURRENT_LIST_DIR}/out_of_tree.cmake)

# Step 1: install the build tree (into WORK_DIR/prefix, after cleaning WORK_DIR).
out_of_tree_start("install test" CONSUMER_SOURCE_DIR)
set(build "${WORK_DIR}/build")

# Step 2: configure the consumer, seeing only the fresh prefix (and the system's own packages).
out_of_tree_configure_args(configure_args "${CONSUMER_SOURCE_DIR}" "${build}")
out_of_tree_step("configure the consumer" ${CMAKE_COMMAND} ${configure_args})

# Step 3: build it.
out_of_tree_step("build the consumer"
                 ${CMAKE_COMMAND} --build "${build}" --config ${CONFIG} --parallel 2)

# Step 4: run it.
find_program(consumer physplan_consumer PATHS "${build}" "${build}/${CONFIG}" NO_DEFAULT_PATH)
if(NOT consumer)
  message(FATAL_ERROR "install test: the consumer built, but no physplan_consumer executable "
                      "is in ${build}")
endif()
out_of_tree_step("run the consumer" "${consumer}")
if(NOT step_output MATCHES "consumer ok")
  message(FATAL_ERROR "install test: ${consumer} exited 0 but did not print 'consumer ok'.\n"
                      "--- output ---\n${step_output}--- end of output ---")
endif()
string(STRIP "${step_output}" step_output)
message(STATUS "[install test] consumer: ${step_output}")

# Step 5: the installed physplan-bench, run from a folder that is neither the build nor the source
# tree, finds paper_a by name in the install's share/physplan/scenes (config.json records the file
# each scene was read from).
set(elsewhere "${WORK_DIR}/elsewhere")
out_of_tree_run_bench("${elsewhere}")

# Step 6: an executable of one's own (tutorial 13's my_bench: the random tree registered, then
# physplan::bench::main) built against the prefix, runs next to rrt on paper_a; every run of the
# new planner is recorded, replayed, and in the report.
if(MY_BENCH_SOURCE_DIR)
  set(my_build "${WORK_DIR}/my_bench")
  out_of_tree_configure_args(my_args "${MY_BENCH_SOURCE_DIR}" "${my_build}")
  out_of_tree_step("configure my_bench" ${CMAKE_COMMAND} ${my_args})
  out_of_tree_step("build my_bench" ${CMAKE_COMMAND} --build "${my_build}" --config ${CONFIG})
  find_program(my_bench my-bench PATHS "${my_build}" "${my_build}/${CONFIG}" NO_DEFAULT_PATH)
  if(NOT my_bench)
    message(FATAL_ERROR "install test: my_bench built, but no my-bench executable is in "
                        "${my_build}")
  endif()
  out_of_tree_step("run my-bench: rrt and my-random-tree on paper_a, 2 runs each"
                   ${CMAKE_COMMAND} -E chdir "${elsewhere}" "${my_bench}" --scenes paper_a
                   --planners rrt,my-random-tree --runs 2 --time-limit 2 --workers 2
                   --out my-bench-out)
  out_of_tree_check_report("${elsewhere}/my-bench-out" my-random-tree 2)
  out_of_tree_check_report("${elsewhere}/my-bench-out" rrt 2)
  message(STATUS "[install test] my-bench: 2 runs of my-random-tree next to 2 of rrt, replayed "
                 "and reported")
endif()

# Step 7: with -DPLUGIN_SOURCE_DIR: that plugin project (a planner and a rule) built against the
# prefix, loaded by the installed physplan-bench, run next to rrt on paper_a.
if(PLUGIN_SOURCE_DIR)
  out_of_tree_plugin("${prefix}/bin/physplan-bench" "${PLUGIN_SOURCE_DIR}" "${elsewhere}")
endif()
