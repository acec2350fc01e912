# SPDX-License-Identifier: BSD-3-Clause
# physplan_add_planner_plugin(<target> SOURCES <file>...)
#
# Builds a plugin for physplan-bench: a shared library (CMake MODULE, lib<target>.so) from your
# sources, which register planners (physplan::register_planner) and rules
# (physplan::knowledge::register_rule) from a static registrar when it is loaded:
#
#   find_package(physplan REQUIRED COMPONENTS bench)
#   physplan_add_planner_plugin(my_planner SOURCES my_planner.cpp)
#   # physplan-bench --plugin build/libmy_planner.so --planners rrt,my-planner
#
# The plugin is compiled with physplan::bench's usage requirements (headers, C++20, definitions,
# those of its dependencies) but links none of physplan's libraries: they are static, and a copy
# inside the plugin would hold a planner registry of its own, which physplan-bench never reads.
# Its references to physplan stay unresolved until physplan-bench loads it; the program holds
# every physplan library whole and exports its symbols, so the loader binds them to the
# program's, its registries included (bench/paper/include/physplan/bench/plugin.hpp). Build the
# plugin with the compiler physplan was built with. Installed with physplanConfig.cmake, which
# includes it.
include_guard(GLOBAL)

function(physplan_add_planner_plugin target)
  cmake_parse_arguments(ARG "" "" "SOURCES" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "physplan_add_planner_plugin(${target}): expected SOURCES <file>...")
  endif()
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "physplan_add_planner_plugin(${target}): unknown arguments "
                        "'${ARG_UNPARSED_ARGUMENTS}'; expected SOURCES <file>...")
  endif()
  if(NOT TARGET physplan::bench)
    message(FATAL_ERROR "physplan_add_planner_plugin(${target}): physplan::bench is not there; "
                        "find_package(physplan REQUIRED COMPONENTS bench) first")
  endif()
  # The sources compile as an object library that takes physplan::bench's usage requirements;
  # the module is made of its objects alone, so none of physplan::bench's libraries is linked.
  add_library(${target}_objects OBJECT ${ARG_SOURCES})
  target_link_libraries(${target}_objects PRIVATE physplan::bench)
  set_target_properties(${target}_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
  add_library(${target} MODULE $<TARGET_OBJECTS:${target}_objects>)
  set_target_properties(${target} PROPERTIES LINKER_LANGUAGE CXX)
endfunction()
