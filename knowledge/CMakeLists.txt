# SPDX-License-Identifier: BSD-3-Clause
# knowledge: rule-based manipulation constraints (physplan::knowledge). Depends on lib and physics.
physplan_add_module(knowledge SOURCES
  src/abstract_knowledge.cpp
  src/instantiated_knowledge.cpp
  src/rule_set.cpp
  src/rules.cpp
  src/rule_registry.cpp
  src/robustness.cpp
  PUBLIC_DEPS physplan_core physplan_physics
)
