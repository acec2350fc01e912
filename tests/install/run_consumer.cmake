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

foreach(required PHYSPLAN_BINARY_DIR CONSUMER_SOURCE_DIR WORK_DIR)
  if(NOT DEFINED ${required} OR "${${required}}" STREQUAL "")
    message(FATAL_ERROR "run_consumer.cmake: pass -D${required}=... before -P")
  endif()
endforeach()
if(NOT CONFIG)
  set(CONFIG Release)
endif()

set(prefix "${WORK_DIR}/prefix")
set(build "${WORK_DIR}/build")
file(REMOVE_RECURSE "${WORK_DIR}")  # start clean: nothing left over from an earlier run may help
file(MAKE_DIRECTORY "${WORK_DIR}")
unset(ENV{DESTDIR})                 # a DESTDIR from the caller would move the prefix

# run_step(<name> <command>...): runs the command; on failure stops with everything it printed.
function(run_step name)
  message(STATUS "[install test] ${name}")
  execute_process(COMMAND ${ARGN}
                  RESULT_VARIABLE result
                  OUTPUT_VARIABLE output
                  ERROR_VARIABLE output)
  if(NOT result EQUAL 0)
    list(JOIN ARGN " " command)
    message(FATAL_ERROR "install test: step '${name}' failed (exit ${result}).\n"
                        "command: ${command}\n--- output ---\n${output}--- end of output ---")
  endif()
  set(step_output "${output}" PARENT_SCOPE)
endfunction()

# Step 1: install the build tree.
run_step("install ${PHYSPLAN_BINARY_DIR} into ${prefix}"
         ${CMAKE_COMMAND} --install "${PHYSPLAN_BINARY_DIR}" --prefix "${prefix}" --config ${CONFIG})
file(GLOB_RECURSE config_files "${prefix}/*/physplanConfig.cmake")
if(NOT config_files)
  message(FATAL_ERROR "install test: 'cmake --install' ran but no physplanConfig.cmake is under "
                      "${prefix}: is cmake/PhysplanInstall.cmake included?\n${step_output}")
endif()

# Step 2: configure the consumer, seeing only the fresh prefix (and the system's own packages).
set(configure_args -S "${CONSUMER_SOURCE_DIR}" -B "${build}"
                   "-DCMAKE_PREFIX_PATH=${prefix}" "-DCMAKE_BUILD_TYPE=${CONFIG}"
                   -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
if(GENERATOR)
  list(APPEND configure_args -G "${GENERATOR}")
endif()
if(CXX_COMPILER)
  list(APPEND configure_args "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}")
endif()
if(CXX_FLAGS)
  list(APPEND configure_args "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}")
endif()
run_step("configure the consumer" ${CMAKE_COMMAND} ${configure_args})

# Step 3: build it.
run_step("build the consumer" ${CMAKE_COMMAND} --build "${build}" --config ${CONFIG} --parallel 2)

# Step 4: run it.
find_program(consumer physplan_consumer PATHS "${build}" "${build}/${CONFIG}" NO_DEFAULT_PATH)
if(NOT consumer)
  message(FATAL_ERROR "install test: the consumer built, but no physplan_consumer executable "
                      "is in ${build}")
endif()
run_step("run the consumer" "${consumer}")
if(NOT step_output MATCHES "consumer ok")
  message(FATAL_ERROR "install test: ${consumer} exited 0 but did not print 'consumer ok'.\n"
                      "--- output ---\n${step_output}--- end of output ---")
endif()
string(STRIP "${step_output}" step_output)
message(STATUS "[install test] passed: ${step_output}")
