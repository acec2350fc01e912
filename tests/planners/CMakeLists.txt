physplan_add_test(test_planners SOURCES test_rrt.cpp test_contract.cpp test_est.cpp test_kpiece.cpp test_syclop.cpp LIBS physplan::planners)
