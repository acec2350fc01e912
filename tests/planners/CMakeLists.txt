physplan_add_test(test_planners SOURCES test_rrt.cpp test_contract.cpp LIBS physplan::planners)
