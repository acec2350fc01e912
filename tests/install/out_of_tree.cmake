# SPDX-License-Identifier: BSD-3-Clause
# Helpers for the -P scripts that build something against an *installed* physplan, as a user
# would: tests/install/run_consumer.cmake and tests/contract/run_coursework.cmake.
#   include(${CMAKE_CURRENT_LIST_DIR}/.../out_of_tree.cmake)
#   out_of_tree_start(<label>)                  checks -D variables, cleans WORK_DIR, installs
#   out_of_tree_step(<name> <command>...)       runs a command; on failure stops with its output
#   out_of_tree_configure_args(<var> <src> <build>)  cmake -S/-B args against the fresh prefix
# Each reads PHYSPLAN_BINARY_DIR, WORK_DIR, CONFIG and the optional GENERATOR, CXX_COMPILER and
# CXX_FLAGS given with -D, and sets `prefix` (WORK_DIR/prefix).

# out_of_tree_start(<label> <required -D variable>...)
macro(out_of_tree_start label)
  set(_oot_label "${label}")
  foreach(required PHYSPLAN_BINARY_DIR WORK_DIR ${ARGN})
    if(NOT DEFINED ${required} OR "${${required}}" STREQUAL "")
      message(FATAL_ERROR "${CMAKE_SCRIPT_MODE_FILE}: pass -D${required}=... before -P")
    endif()
  endforeach()
  if(NOT CONFIG)
    set(CONFIG Release)
  endif()
  set(prefix "${WORK_DIR}/prefix")
  file(REMOVE_RECURSE "${WORK_DIR}")  # start clean: nothing left over from an earlier run may help
  file(MAKE_DIRECTORY "${WORK_DIR}")
  unset(ENV{DESTDIR})                 # a DESTDIR from the caller would move the prefix
  out_of_tree_step("install ${PHYSPLAN_BINARY_DIR} into ${prefix}"
                   ${CMAKE_COMMAND} --install "${PHYSPLAN_BINARY_DIR}" --prefix "${prefix}"
                   --config ${CONFIG})
  file(GLOB_RECURSE _oot_config "${prefix}/*/physplanConfig.cmake")
  if(NOT _oot_config)
    message(FATAL_ERROR "${_oot_label}: 'cmake --install' ran but no physplanConfig.cmake is "
                        "under ${prefix}: is cmake/PhysplanInstall.cmake included?\n${step_output}")
  endif()
endmacro()

# out_of_tree_step(<name> <command>...): sets step_output to everything the command printed.
function(out_of_tree_step name)
  message(STATUS "[${_oot_label}] ${name}")
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result OUTPUT_VARIABLE output
                  ERROR_VARIABLE output)
  if(NOT result EQUAL 0)
    list(JOIN ARGN " " command)
    message(FATAL_ERROR "${_oot_label}: step '${name}' failed (exit ${result}).\n"
                        "command: ${command}\n--- output ---\n${output}--- end of output ---")
  endif()
  set(step_output "${output}" PARENT_SCOPE)
endfunction()

# out_of_tree_configure_args(<out var> <source dir> <build dir> [extra cmake args...])
function(out_of_tree_configure_args out source build)
  set(args -S "${source}" -B "${build}" "-DCMAKE_PREFIX_PATH=${prefix}"
           "-DCMAKE_BUILD_TYPE=${CONFIG}" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF ${ARGN})
  if(GENERATOR)
    list(APPEND args -G "${GENERATOR}")
  endif()
  if(CXX_COMPILER)
    list(APPEND args "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}")
  endif()
  if(CXX_FLAGS)
    list(APPEND args "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}")
  endif()
  set(${out} "${args}" PARENT_SCOPE)
endfunction()
