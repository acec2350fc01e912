# SPDX-License-Identifier: BSD-3-Clause
# contract: the planner contract as a library (physplan::contract), installed with physplan so
# that coursework graders built against an installed copy run the very checks the project's own
# test (tests/planners/test_contract.cpp) runs. No GoogleTest here: each property is a function
# returning a PropertyResult. physplan-grade runs them for a registered planner.
find_package(nlohmann_json REQUIRED)

physplan_add_module(contract SOURCES
  src/contract.cpp
  src/grading.cpp
  PUBLIC_DEPS physplan_planners
  PRIVATE_DEPS nlohmann_json::nlohmann_json
)
target_compile_definitions(physplan_contract PRIVATE
  PHYSPLAN_CONTRACT_VERSION="${PROJECT_VERSION}")

add_executable(physplan-grade grade_main.cpp)
target_link_libraries(physplan-grade PRIVATE physplan::contract)
physplan_set_warnings(physplan-grade)
install(TARGETS physplan-grade RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# coursework.skeletons_build_and_are_graded_not_done: installs this build tree into a scratch
# prefix, builds each assignment skeleton of tutorials/coursework against it and checks that its
# grader says "not yet done" (the skeletons' TODOs are what the students write); then grades each
# reference solution of tutorials/coursework/teacher with the assignment's grader and the
# teacher's: done (and the skeleton, with the teacher's: not yet done).
if(NOT PHYSPLAN_BUILD_TESTS)
  return()
endif()
set(physplan_skeletons ${PROJECT_SOURCE_DIR}/tutorials/coursework/01_est_selection
                       ${PROJECT_SOURCE_DIR}/tutorials/coursework/03_new_planner)
set(physplan_references "")
if(TARGET physplan_knowledge)  # assignments 02 and 04 need physics and knowledge
  list(INSERT physplan_skeletons 1 ${PROJECT_SOURCE_DIR}/tutorials/coursework/02_write_a_rule)
  list(APPEND physplan_skeletons ${PROJECT_SOURCE_DIR}/tutorials/coursework/04_through_the_door)
  # <assignment>|<its teacher folder>|<the file the student hands in>: the reference must pass.
  list(APPEND physplan_references
       "${PROJECT_SOURCE_DIR}/tutorials/coursework/04_through_the_door|${PROJECT_SOURCE_DIR}/tutorials/coursework/teacher/04_through_the_door|iterate.cpp")
endif()
add_test(NAME coursework.skeletons_build_and_are_graded_not_done
  COMMAND ${CMAKE_COMMAND} ${physplan_out_of_tree_args}
          "-DSKELETONS=${physplan_skeletons}"
          "-DREFERENCES=${physplan_references}"
          -DSCENE_DIR=${PROJECT_SOURCE_DIR}/bench/scenes
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/coursework-work
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_coursework.cmake)
set_tests_properties(coursework.skeletons_build_and_are_graded_not_done PROPERTIES
  LABELS install
  TIMEOUT 1200)
