# SPDX-License-Identifier: BSD-3-Clause
# Helpers for the -P scripts that build something against an *installed* physplan, as a user
# would: tests/install/run_consumer.cmake and tests/contract/run_coursework.cmake.
#   include(${CMAKE_CURRENT_LIST_DIR}/.../out_of_tree.cmake)
#   out_of_tree_start(<label>)                  checks -D variables, cleans WORK_DIR, installs
#   out_of_tree_prepare(<label>)                the same without the install (set `prefix` then)
#   out_of_tree_step(<name> <command>...)       runs a command; on failure stops with its output
#   out_of_tree_configure_args(<var> <src> <build>)  cmake -S/-B args against the fresh prefix
#   out_of_tree_run_bench(<folder>)             prefix's physplan-bench on paper_a from <folder>
#   out_of_tree_check_report(<out> <planner> <runs>)  the planner's runs on paper_a, in the report
#   out_of_tree_plugin(<physplan-bench> <plugin source> <run folder>)  builds and runs a plugin
# Each reads PHYSPLAN_BINARY_DIR, WORK_DIR, CONFIG and the optional GENERATOR, CXX_COMPILER and
# CXX_FLAGS given with -D, and sets `prefix` (WORK_DIR/prefix).

# out_of_tree_prepare(<label> <required -D variable>...): checks the -D variables, cleans WORK_DIR.
macro(out_of_tree_prepare label)
  set(_oot_label "${label}")
  foreach(required PHYSPLAN_BINARY_DIR WORK_DIR ${ARGN})
    if(NOT DEFINED ${required} OR "${${required}}" STREQUAL "")
      message(FATAL_ERROR "${CMAKE_SCRIPT_MODE_FILE}: pass -D${required}=... before -P")
    endif()
  endforeach()
  if(NOT CONFIG)
    set(CONFIG Release)
  endif()
  file(REMOVE_RECURSE "${WORK_DIR}")  # start clean: nothing left over from an earlier run may help
  file(MAKE_DIRECTORY "${WORK_DIR}")
  unset(ENV{DESTDIR})                 # a DESTDIR from the caller would move the prefix
endmacro()

# out_of_tree_start(<label> <required -D variable>...): out_of_tree_prepare, then the install.
macro(out_of_tree_start label)
  out_of_tree_prepare("${label}" ${ARGN})
  set(prefix "${WORK_DIR}/prefix")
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

# out_of_tree_run_bench(<folder>): `prefix`'s physplan-bench, run from <folder> (neither the build
# nor the source tree) on paper_a, finds it by name in the prefix's share/physplan/scenes
# (config.json records the file each scene was read from); rrt's 2 runs are in the report.
function(out_of_tree_run_bench elsewhere)
  file(MAKE_DIRECTORY "${elsewhere}")
  out_of_tree_step("run ${prefix}/bin/physplan-bench by scene name from ${elsewhere}"
                   ${CMAKE_COMMAND} -E chdir "${elsewhere}" ${CMAKE_COMMAND} -E env
                   --unset=PHYSPLAN_SCENES "${prefix}/bin/physplan-bench" --scenes paper_a
                   --planners rrt --runs 2 --time-limit 20 --workers 2 --out bench-out)
  file(READ "${elsewhere}/bench-out/config.json" config_json)
  string(JSON scene_file GET "${config_json}" scenes 0 file)
  if(NOT scene_file STREQUAL "${prefix}/share/physplan/scenes/paper_a.yaml")
    message(FATAL_ERROR "${_oot_label}: the installed physplan-bench read paper_a from "
                        "'${scene_file}', expected ${prefix}/share/physplan/scenes/paper_a.yaml")
  endif()
  out_of_tree_check_report("${elsewhere}/bench-out" rrt 2)
  message(STATUS "[${_oot_label}] the installed physplan-bench found paper_a in ${scene_file}")
endfunction()

# out_of_tree_check_report(<out folder> <planner> <runs>): <out>/results.jsonl holds <runs> runs
# of <planner> on paper_a, each planned and replayed step by step (a run whose process failed has
# no status and no steps checked), and the planner is in summary.md, runs.csv, the OMPL log
# paper_a.log, figure_time.svg, index.html and run 0's tree picture.
function(out_of_tree_check_report out planner runs)
  file(STRINGS "${out}/results.jsonl" records)
  set(mine 0)
  foreach(record IN LISTS records)
    string(JSON who GET "${record}" planner)
    string(JSON status GET "${record}" status)
    string(JSON steps_checked GET "${record}" steps_checked)
    if(status STREQUAL "" OR steps_checked LESS_EQUAL 0)
      message(FATAL_ERROR "${_oot_label}: a run in ${out} was not planned and replayed:\n"
                          "${record}")
    endif()
    if(who STREQUAL planner)
      math(EXPR mine "${mine} + 1")
    endif()
  endforeach()
  if(NOT mine EQUAL runs)
    message(FATAL_ERROR "${_oot_label}: ${out}/results.jsonl holds ${mine} runs of ${planner}; "
                        "expected ${runs}")
  endif()
  foreach(file summary.md runs.csv paper_a.log figure_time.svg index.html)
    if(NOT EXISTS "${out}/${file}")
      message(FATAL_ERROR "${_oot_label}: no ${out}/${file}")
    endif()
    file(READ "${out}/${file}" text)
    string(FIND "${text}" "${planner}" at)
    if(at LESS 0)
      message(FATAL_ERROR "${_oot_label}: ${out}/${file} does not name ${planner}")
    endif()
  endforeach()
  if(NOT EXISTS "${out}/pictures/tree_paper_a_${planner}.svg")
    message(FATAL_ERROR "${_oot_label}: no tree picture of ${planner} in ${out}/pictures")
  endif()
endfunction()

# out_of_tree_plugin(<physplan-bench> <plugin source> <run folder>): builds the plugin project
# (tests/install/plugin: the planner my-rrt and the rule my-rule) against `prefix`, and runs it
# in the given physplan-bench from <run folder>, next to rrt on paper_a under --rules
# paper,my-rule; both planners are checked in the records and the report, and every run planned
# with my-rule.
function(out_of_tree_plugin bench source elsewhere)
  set(build "${WORK_DIR}/plugin")
  out_of_tree_configure_args(args "${source}" "${build}")
  out_of_tree_step("configure the plugin" ${CMAKE_COMMAND} ${args})
  out_of_tree_step("build the plugin" ${CMAKE_COMMAND} --build "${build}" --config ${CONFIG})
  file(GLOB_RECURSE plugin "${build}/libmy_plugin.so")
  if(NOT plugin)
    message(FATAL_ERROR "${_oot_label}: the plugin built, but no libmy_plugin.so is in ${build}")
  endif()
  out_of_tree_step("run ${bench} --plugin ${plugin}: rrt and my-rrt on paper_a, 2 runs each"
                   ${CMAKE_COMMAND} -E chdir "${elsewhere}" ${CMAKE_COMMAND} -E env
                   --unset=PHYSPLAN_SCENES "${bench}" --plugin "${plugin}" --scenes paper_a
                   --planners rrt,my-rrt --rules paper,my-rule --runs 2 --time-limit 10
                   --workers 2 --out plugin-out)
  set(out "${elsewhere}/plugin-out")
  out_of_tree_check_report("${out}" my-rrt 2)
  out_of_tree_check_report("${out}" rrt 2)
  file(STRINGS "${out}/results.jsonl" with_rule REGEX "\"my-rule\":")
  list(LENGTH with_rule with_rule)
  if(NOT with_rule EQUAL 4)
    message(FATAL_ERROR "${_oot_label}: ${with_rule} of the 4 runs in ${out} planned with my-rule")
  endif()
  message(STATUS "[${_oot_label}] plugin: 2 runs of my-rrt next to 2 of rrt, under the paper's "
                 "rules and my-rule, replayed and reported")
endfunction()
