// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The scaling report: how success and time-to-solve grow with the number of movable bodies, for
/// a benchmark over scenes that differ in it (the clutter family: clutter-10 ... clutter-200).
///   scaling table   per planner and scene, ordered by N (movable bodies: free and constrained,
///                   not the robot): runs, success with its Wilson CI, the median time over all
///                   runs (a failure counted at the limit) with its order-statistics CI; and per
///                   planner the growth from the smallest N to the largest as a log-log slope
///   figure_scaling  log-log: that median against N, one line per planner, its 95 % band
/// Shown only when the scenes make a scaling (scaling_scenes()): the paper's three have 3, 3
/// and 4 movable bodies, too close together for a slope to mean anything.
#pragma once

#include <string>
#include <vector>

#include "physplan/bench/format.hpp"
#include "physplan/bench/scene_info.hpp"
#include "physplan/bench/summary.hpp"

namespace physplan::bench {

/// One scene of a scaling: its name and its number of movable bodies (N).
struct ScalingScene {
  std::string scene;       ///< the scene's name in the summary
  int movable_bodies = 0;  ///< N
};

/// The summary's scenes ordered by their number of movable bodies, if they make a scaling: at
/// least two, every file readable, each a different number of movable bodies, at least 1, the
/// largest at least twice the smallest. Otherwise empty: no table, no figure.
std::vector<ScalingScene> scaling_scenes(const BenchmarkSummary& summary,
                                         const std::vector<SceneInfo>& scenes);

/// Per planner and N: success with its Wilson interval, the median time over all runs with its
/// interval (a run without a solution counts as the time limit).
Table scaling_table(const BenchmarkSummary& summary, const std::vector<ScalingScene>& scaling);
/// Per planner, one line: how its median time grew from the smallest N to the largest.
std::vector<std::string> scaling_lines(const BenchmarkSummary& summary,
                                       const std::vector<ScalingScene>& scaling);
/// Writes figure_scaling.svg's content to `file` (800 px wide). Throws std::runtime_error naming
/// the file if it cannot be written.
void scaling_figure(const std::string& file, const BenchmarkSummary& summary,
                    const std::vector<ScalingScene>& scaling);

}  // namespace physplan::bench
