physplan_add_test(test_planners SOURCES test_rrt.cpp test_contract.cpp test_contract_checks.cpp
  test_est.cpp test_kpiece.cpp test_sst.cpp
  test_close_samples.cpp syclop/test_decomposition.cpp syclop/test_lead.cpp
  syclop/test_low_level.cpp syclop/test_syclop.cpp
  LIBS physplan::planners physplan::contract physplan::metrics)
# Its own executable: it replaces the global operator new to count allocations.
physplan_add_test(test_planner_allocations SOURCES test_no_allocation.cpp LIBS physplan::planners)
# g++ 12 at -O1 (the sanitize preset) inlines the replaced operator new/delete pair and then
# reports a false "mismatched allocation": both use malloc/free.
target_compile_options(test_planner_allocations PRIVATE -Wno-mismatched-new-delete)
