# SPDX-License-Identifier: BSD-3-Clause
# lib: the minimal control-space API (physplan::core). Depends on nothing of ours.
physplan_add_module(core SOURCES
  src/control_path.cpp
  src/control_space.cpp
  src/cost.cpp
  src/goal.cpp
  src/grid.cpp
  src/nearest.cpp
  src/planner.cpp
  src/problem.cpp
  src/projection.cpp
  src/replay.cpp
  src/state_space.cpp
  src/svg.cpp
  src/tree.cpp
  src/systems/point_mass.cpp
)
