// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The report's figures (SVG, 800 px wide), drawn with the chart component (chart.hpp):
///   ```text
///   figure_time.svg              the paper's Fig. 4: mean planning time per planner, grouped by
///                                scene and overall, a failure counted at the limit; log axis,
///                                95 % CIs, the time limit drawn when a run came near it
///   figure_time_distribution.svg every run's planning time per scene and planner: a box (the
///                                quartiles, the median, whiskers to the extremes) over the
///                                runs as dots (failures hollow, at the limit); log axis
///   figure_success_over_time.svg per scene and overall, the share of runs solved by time t,
///                                one step line per planner; log time axis up to the limit
///   figure_cost_over_time.svg    per scene, the median best cost (the --objective) over the runs
///                                against time with its 95 % CI as a band; log time axis
///   figure_{success,action,power,smoothness}.svg  the paper's Figs. 5-8: bars with 95 % CIs
///   figure_robustness.svg        the mean robust success of successful runs (the share of
///                                perturbed worlds their plans still solve), 95 % CIs, 0..100 %
///   figure_scaling.svg           median time against the number of movable bodies: written by
///                                the report with scaling.hpp, only for scenes that differ in it
///   ```
#pragma once

#include <string>
#include <vector>

#include "physplan/bench/record.hpp"
#include "physplan/bench/summary.hpp"

namespace physplan::bench {

/// The figures in the report's order: file name (`figure_<key>.svg`) and a one-line caption.
struct FigureInfo {
  std::string key;      ///< the file is `figure_<key>.svg`
  std::string caption;  ///< one line
};
/// Every figure write_figures() writes, in the report's order.
const std::vector<FigureInfo>& figure_infos();

/// Writes every figure above into `out_dir`; returns the files written. `length_unit` replaces
/// "L" in the axis titles ("mm"). Throws std::runtime_error naming a file it cannot write.
std::vector<std::string> write_figures(const BenchmarkSummary& summary,
                                       const std::vector<RunRecord>& records,
                                       const std::string& out_dir,
                                       const std::string& length_unit = "L");

}  // namespace physplan::bench
