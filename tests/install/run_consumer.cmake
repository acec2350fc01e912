# SPDX-License-Identifier: BSD-3-Clause
# cmake -DPHYSPLAN_BINARY_DIR=... -DCONSUMER_SOURCE_DIR=... -DWORK_DIR=... [-DCONFIG=Release]
#       [-DGENERATOR=Ninja] [-DCXX_COMPILER=g++] [-DCXX_FLAGS=...] -P run_consumer.cmake
#
# 1. install the physplan build tree into WORK_DIR/prefix
# 2. configure tests/install/consumer against that prefix only
# 3. build it
# 4. run it and check that it prints "consumer ok"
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
message(STATUS "[install test] passed: ${step_output}")
