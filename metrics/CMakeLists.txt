# SPDX-License-Identifier: BSD-3-Clause
# metrics: the paper's evaluation criteria and the statistics over runs (physplan::metrics).
# Depends on lib only.
physplan_add_module(metrics SOURCES
  src/metrics.cpp
  src/summary.cpp
  src/trajectory.cpp
  PUBLIC_DEPS physplan_core
)
