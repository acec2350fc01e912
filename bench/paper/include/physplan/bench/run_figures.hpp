// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The figures drawn from every run rather than from the summary's means (figures.hpp lists all
/// figures): the distribution of planning time, success against time, best cost against time.
#pragma once

#include <string>
#include <vector>

#include "physplan/bench/chart.hpp"
#include "physplan/bench/record.hpp"
#include "physplan/bench/summary.hpp"

namespace physplan::bench {

/// The layout every figure shares: 800 x 420 px, the plot left, the legend right of it.
///@{
inline constexpr double kFigureWidth = 800.0, kFigureHeight = 420.0;
///@}
inline constexpr Area kFigurePlot{80.0, 56.0, 630.0, 370.0};  ///< left, bottom, right, top
inline constexpr double kLegendX = 648.0;                     ///< the legend's left edge
/// Whether the time limit belongs on a time axis: a run failed (it counts as the limit), or
/// `slowest` came within a decade of it.
bool limit_matters(const std::vector<RunRecord>& records, double slowest, double time_limit);
/// The planners in the legend, in their colours and names.
std::vector<LegendEntry> planner_legend(const std::vector<std::string>& planners);

/// figure_time_distribution.svg: per scene and planner, a box over every run's time (capped at
/// the limit; failures hollow), log axis.
void time_distribution_figure(const std::string& file, const BenchmarkSummary& summary,
                              const std::vector<RunRecord>& records);
/// figure_success_over_time.svg: per scene and overall, the share of runs solved by time t.
void success_over_time_figure(const std::string& file, const BenchmarkSummary& summary,
                              const std::vector<RunRecord>& records);
/// figure_cost_over_time.svg: per scene, each planner's median best cost under the summary's
/// objective against time over every run (cost_over_time.hpp), with its 95 % CI as a band; log time
/// axis up to the limit. `length_unit` replaces "L" in the axis title.
void cost_over_time_figure(const std::string& file, const BenchmarkSummary& summary,
                           const std::vector<RunRecord>& records, const std::string& length_unit);

}  // namespace physplan::bench
