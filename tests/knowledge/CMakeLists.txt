# SPDX-License-Identifier: BSD-3-Clause
physplan_add_test(test_knowledge SOURCES test_rules.cpp test_planning_with_rules.cpp
  test_rule_registry.cpp
  test_robustness.cpp
  LIBS physplan::knowledge physplan::planners physplan::testing_support)
target_compile_definitions(test_knowledge PRIVATE
  PHYSPLAN_SCENE_DIR="${PROJECT_SOURCE_DIR}/bench/scenes")
