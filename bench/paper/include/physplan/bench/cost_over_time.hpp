// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The best cost over time (RunRecord::best_cost) across runs, for the figure and the tables: a
/// run's best cost at a time, the times summary.md reports it at, and per cell the median over
/// every run with its 95 % interval, a run without a solution yet counting as an infinite cost
/// (so the median is finite once more than half the runs have one, as "time, all runs" counts a
/// failure at the limit).
#pragma once

#include <string>
#include <vector>

#include "physplan/bench/record.hpp"
#include "physplan/metrics/summary.hpp"

namespace physplan::bench {

/// An objective's name in a table ("action", "path length") and its unit, "L" standing for the
/// scenes' length unit ("N s L"); throws std::invalid_argument for an unknown name.
struct ObjectiveInfo {
  std::string title;  ///< "action", "path length"
  std::string unit;   ///< "N s L": L is the scenes' length unit
};
/// See ObjectiveInfo.
ObjectiveInfo objective_info(const std::string& objective);

/// The run's best cost at planning time t: its last sample found at or before t; +infinity
/// when it has none by then (no solution yet, or a run that did not succeed).
double best_cost_at(const RunRecord& run, double t);
/// The costs of `runs` at t, in their order.
std::vector<double> best_costs_at(const std::vector<const RunRecord*>& runs, double t);

/// The times summary.md reports the cost at: 1, 10 and 60 s where below the time limit, and the
/// limit itself.
std::vector<double> cost_checkpoints(double time_limit);

/// The median of the runs' best costs at t with its 95 % interval (order statistics), and how
/// many runs have a solution by then.
struct CostAt {
  double t = 0.0;          ///< planning time [s]
  metrics::Median median;  ///< of the runs' best costs at t, +infinity for a run without one
  int solved = 0;          ///< runs with a solution by t
  int runs = 0;            ///< runs in all
};
/// See CostAt.
CostAt cost_at(const std::vector<const RunRecord*>& runs, double t);

/// The same at `count` times spread evenly on a log axis from `from` to `to` (both > 0), with
/// every time a sample of a run was found in that range added, in increasing order.
std::vector<CostAt> cost_curve(const std::vector<const RunRecord*>& runs, double from, double to,
                               int count);

}  // namespace physplan::bench
