# SPDX-License-Identifier: BSD-3-Clause
# cmake -DPHYSPLAN_BINARY_DIR=... -DSKELETONS=<dir;dir;...> -DWORK_DIR=... [-DCONFIG=Release]
#       [-DGENERATOR=Ninja] [-DCXX_COMPILER=g++] [-DCXX_FLAGS=...] -P run_coursework.cmake
#
# The coursework skeletons as a student gets them, against an installed physplan:
# 1. install the physplan build tree into WORK_DIR/prefix (tests/install/out_of_tree.cmake)
# 2. for each skeleton: configure it against that prefix only, build it (warnings are errors),
# 3. run its grader, which must say the work is not yet done: a non-zero exit, a FAIL line,
#    "NOT YET DONE", and a grade.json with "passed": false.
# Each step that fails stops the script with FATAL_ERROR, its command and its output.
cmake_minimum_required(VERSION 3.25)

include(${CMAKE_CURRENT_LIST_DIR}/../install/out_of_tree.cmake)

# Step 1: install the build tree (into WORK_DIR/prefix, after cleaning WORK_DIR).
out_of_tree_start("coursework test" SKELETONS)

foreach(skeleton IN LISTS SKELETONS)
  get_filename_component(name "${skeleton}" NAME)
  set(build "${WORK_DIR}/${name}")

  # Step 2: configure and build the skeleton, seeing only the fresh prefix.
  out_of_tree_configure_args(configure_args "${skeleton}" "${build}"
                             -DCMAKE_COMPILE_WARNING_AS_ERROR=ON)
  out_of_tree_step("configure ${name}" ${CMAKE_COMMAND} ${configure_args})
  out_of_tree_step("build ${name}" ${CMAKE_COMMAND} --build "${build}" --config ${CONFIG} --parallel 2)

  # Step 3: the grader must report the skeleton as not yet done.
  unset(grader)  # find_program skips the search while the variable holds an earlier result
  find_program(grader grade PATHS "${build}" "${build}/${CONFIG}" NO_DEFAULT_PATH NO_CACHE)
  if(NOT grader)
    message(FATAL_ERROR "coursework test: ${name} built, but there is no grade executable in ${build}")
  endif()
  message(STATUS "[coursework test] grade ${name}")
  execute_process(COMMAND "${grader}" --json "${build}/grade.json" --no-benchmark
                  WORKING_DIRECTORY "${build}" RESULT_VARIABLE result OUTPUT_VARIABLE output
                  ERROR_VARIABLE output)
  set(problems "")
  if(result EQUAL 0)
    string(APPEND problems "  it exited 0 (graded as done), expected a non-zero exit\n")
  elseif(NOT result MATCHES "^[0-9]+$")
    string(APPEND problems "  it did not exit normally: ${result}\n")
  endif()
  if(NOT output MATCHES "\n  FAIL  ")
    string(APPEND problems "  no property was reported as FAIL\n")
  endif()
  if(NOT output MATCHES "properties pass: NOT YET DONE")
    string(APPEND problems "  the summary does not end with 'NOT YET DONE'\n")
  endif()
  if(EXISTS "${build}/grade.json")
    file(READ "${build}/grade.json" json)
    string(JSON passed ERROR_VARIABLE json_error GET "${json}" passed)
    if(json_error)
      string(APPEND problems "  grade.json has no \"passed\": ${json_error}\n")
    elseif(NOT passed STREQUAL "OFF")
      string(APPEND problems "  grade.json says \"passed\": ${passed}, expected false\n")
    endif()
  else()
    string(APPEND problems "  it wrote no grade.json\n")
  endif()
  if(problems)
    message(FATAL_ERROR "coursework test: the grader of ${name} should report 'not yet done':\n"
                        "${problems}--- output ---\n${output}--- end of output ---")
  endif()
  string(REGEX MATCH "[0-9]+ of [0-9]+ properties pass" verdict "${output}")
  message(STATUS "[coursework test] ${name}: ${verdict}: not yet done, as it should be")
endforeach()
