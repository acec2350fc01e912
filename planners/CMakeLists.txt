# SPDX-License-Identifier: BSD-3-Clause
# planners: the planning algorithms (physplan::planners). Depends on lib only.
physplan_add_module(planners SOURCES
  src/close_samples.cpp
  src/est.cpp
  src/est_density.cpp
  src/kpiece.cpp
  src/kpiece_cells.cpp
  src/registry.cpp
  src/rrt.cpp
  src/sst.cpp
  src/syclop/decomposition.cpp
  src/syclop/lead.cpp
  src/syclop/low_level.cpp
  src/syclop/syclop.cpp
  PUBLIC_DEPS physplan_core
)
