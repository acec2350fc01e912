physplan_add_test(test_planners SOURCES test_rrt.cpp test_contract.cpp test_contract_checks.cpp
  test_est.cpp test_kpiece.cpp test_sst.cpp
  test_close_samples.cpp syclop/test_decomposition.cpp syclop/test_lead.cpp
  syclop/test_low_level.cpp syclop/test_syclop.cpp
  LIBS physplan::planners physplan::contract physplan::metrics physplan::testing_support)
# Its own executable: it replaces the global operator new to count allocations.
physplan_add_test(test_planner_allocations SOURCES test_no_allocation.cpp LIBS physplan::planners)
# g++ 12 at -O1 (the sanitize preset) inlines the replaced operator new/delete pair and then
# reports a false "mismatched allocation": both use malloc/free.
target_compile_options(test_planner_allocations PRIVATE -Wno-mismatched-new-delete)
# Assignment 01's given part against the library's EST (its own executable: it defines the
# student's select_milestone()).
set(physplan_coursework_01 ${PROJECT_SOURCE_DIR}/tutorials/coursework/01_est_selection)
physplan_add_test(test_coursework_est SOURCES test_coursework_est.cpp
  ${physplan_coursework_01}/student_est.cpp LIBS physplan::planners)
target_include_directories(test_coursework_est PRIVATE ${physplan_coursework_01})
# Assignment 04's given part, with the teacher's iterate(), against the library's RRT.
set(physplan_coursework_04 ${PROJECT_SOURCE_DIR}/tutorials/coursework/04_through_the_door)
physplan_add_test(test_coursework_rrt SOURCES test_coursework_rrt.cpp
  ${physplan_coursework_04}/push_rrt.cpp
  ${PROJECT_SOURCE_DIR}/tutorials/coursework/teacher/04_through_the_door/iterate.cpp
  LIBS physplan::planners)
target_include_directories(test_coursework_rrt PRIVATE ${physplan_coursework_04})
