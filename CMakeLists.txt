# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.25)
project(physplan VERSION 0.1.0 LANGUAGES CXX)

# ---------------------------------------------------------------------------
# Options. CMakePresets.json names the usual combinations (release, debug, sanitize).
option(PHYSPLAN_BUILD_TESTS "Build the GoogleTest suite and register it with ctest" ON)
option(PHYSPLAN_BUILD_BENCH "Build the Google Benchmark executables in bench/" ON)
option(PHYSPLAN_BUILD_TUTORIALS "Build the tutorials (run by ctest)" ON)
# CI (which sets CI=true) builds with warnings as errors; so does the `ci` preset.
if("$ENV{CI}" STREQUAL "true")
  set(physplan_default_werror ON)
else()
  set(physplan_default_werror OFF)
endif()
option(PHYSPLAN_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" ${physplan_default_werror})
option(PHYSPLAN_FUZZ "Build the libFuzzer targets (clang++; the fuzz preset)" OFF)
option(PHYSPLAN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
include(cmake/PhysplanWarnings.cmake)   # physplan_set_warnings(target)
include(cmake/PhysplanModule.cmake)     # physplan_add_module(name SOURCES ...), physplan_add_fuzzer

if(PHYSPLAN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---------------------------------------------------------------------------
# The modules, in dependency order: nothing below points back up.
#   lib (physplan::core)  <-  planners (physplan::planners)
#   lib  <-  physics (physplan::physics: ODE, FCL, yaml-cpp)  <-  knowledge (physplan::knowledge)
#   lib  <-  metrics (physplan::metrics)
#   all of the above  <-  bench, tutorials, tests
# ctest must be on before the first add_subdirectory that registers tests (bench/tools does):
# a directory added before enable_testing() gets no CTestTestfile, and its tests silently vanish.
if(PHYSPLAN_BUILD_TESTS OR PHYSPLAN_BUILD_TUTORIALS)
  enable_testing()
endif()
# What a test that installs this build tree and builds against it as a user would passes to its
# script (tests/install/out_of_tree.cmake): tests/install and tests/contract.
set(physplan_out_of_tree_args
    -DPHYSPLAN_BINARY_DIR=${PROJECT_BINARY_DIR} -DCONFIG=$<CONFIG>
    "-DGENERATOR=${CMAKE_GENERATOR}" "-DCXX_COMPILER=${CMAKE_CXX_COMPILER}"
    "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}")

add_subdirectory(lib)
add_subdirectory(planners)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/physics/CMakeLists.txt)
  add_subdirectory(physics)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/knowledge/CMakeLists.txt)
  add_subdirectory(knowledge)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/metrics/CMakeLists.txt)
  add_subdirectory(metrics)
endif()

# The planner contract (physplan::contract): the properties every planner must have, as a
# library, so that tests/planners and coursework graders built against an installed physplan run
# the same checks. It lives with the tests it serves but is a module like the others.
add_subdirectory(tests/contract)

# physplan::physplan brings in every module that exists.
add_library(physplan INTERFACE)
add_library(physplan::physplan ALIAS physplan)
target_link_libraries(physplan INTERFACE physplan_core physplan_planners)
foreach(module physics knowledge metrics contract)
  if(TARGET physplan_${module})
    target_link_libraries(physplan INTERFACE physplan_${module})
  endif()
endforeach()

# bench before tests and tutorials: tests/bench tests physplan-bench's library.
add_subdirectory(bench)

if(PHYSPLAN_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(PHYSPLAN_BUILD_TUTORIALS)
  add_subdirectory(tutorials)
endif()
include(cmake/PhysplanInstall.cmake)
include(cmake/PhysplanDocs.cmake)      # the `docs` target: the API reference (Doxygen)
