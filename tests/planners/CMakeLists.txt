physplan_add_test(test_planners SOURCES test_rrt.cpp LIBS physplan::planners)
