# SPDX-License-Identifier: BSD-3-Clause
physplan_add_test(test_lib
  SOURCES test_rng.cpp test_spaces.cpp test_nearest.cpp test_tree_grid.cpp test_point_mass.cpp
          test_planner.cpp test_svg.cpp test_named_registry.cpp
  LIBS physplan::core physplan::testing_support)
