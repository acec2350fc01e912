# SPDX-License-Identifier: BSD-3-Clause
# The test suite: GoogleTest executables, discovered by ctest. tests/ mirrors the modules.
find_package(GTest REQUIRED)
include(GoogleTest)

# physplan_add_test(<name> SOURCES ... LIBS ...): one GoogleTest executable, its tests discovered.
function(physplan_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gmock GTest::gtest_main)
  physplan_set_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

add_subdirectory(support)
add_subdirectory(lib)
add_subdirectory(planners)
add_subdirectory(metrics)
add_subdirectory(install)
add_subdirectory(docs)

# physics ----------------------------------------------------------------------------------
if(TARGET physplan_physics)
  add_subdirectory(physics)
endif()
# end physics ------------------------------------------------------------------------------

if(TARGET physplan_knowledge)
  add_subdirectory(knowledge)
endif()

if(TARGET physplan_bench)
  add_subdirectory(bench)
endif()
