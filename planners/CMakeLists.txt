# SPDX-License-Identifier: BSD-3-Clause
# planners: the planning algorithms (physplan::planners). Depends on lib only.
physplan_add_module(planners SOURCES
  src/registry.cpp
  src/rrt.cpp
  PUBLIC_DEPS physplan_core
)
