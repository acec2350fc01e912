// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The numbers of a benchmark's report, from its run records: per scene x planner (and per
/// planner over every scene) the success rate and the statistics of every metric. Every output
/// of the report (summary.md, the page, the figures) reads them from here.
///
/// What "success" means: the planner reported an exact solution and its controls, replayed from
/// the start, reach the goal with every rule respected (RunRecord::success). Metrics are taken
/// over successful runs; "time, all runs" over every run, a failed run counted at the time limit
/// (each run's time capped at the limit), which is what the paper's Fig. 4 averages.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "physplan/bench/record.hpp"
#include "physplan/metrics/summary.hpp"

namespace physplan::bench {

/// The metrics of the tables; time_all counts a failed run at the time limit. kRobustness, the
/// robust success fraction in percent, has a section of its own (robustness_info()).
enum class Metric {
  kTimeAll,
  kTime,
  kAction,
  kPower,
  kSmoothness,
  kDuration,
  kPathLength,
  kRobustness
};

/// How a metric is named, titled and compared in the report.
struct MetricInfo {
  Metric metric;           ///< the metric described
  std::string key;         ///< "time_all", "time", "action", ... (file and column names)
  std::string title;       ///< "time, all runs", "planning time", "action", ...
  std::string unit;        ///< "L" stands for the scenes' length unit, e.g. "N s L"
  std::string comparison;  ///< how "lower" reads: "is faster than", "needs less action than"
};
/// Every metric of the tables, in table order. Lower is better for each.
const std::vector<MetricInfo>& metric_infos();
/// The robust success fraction [%] of successful runs (RunRecord::robust_success): higher is
/// better, so its comparison reads "is less robust than".
const MetricInfo& robustness_info();
/// The MetricInfo of one metric (robustness_info() for kRobustness).
const MetricInfo& metric_info(Metric metric);
/// The metric's value in a run (time_all is capped at `time_limit`); empty when not recorded.
std::optional<double> metric_value(const RunRecord& run, Metric metric, double time_limit);

inline const std::string kOverall = "overall";  ///< the scene name of the pooled cells

/// The runs of one cell: the records of `planner` on `scene` (every scene for kOverall).
std::vector<const RunRecord*> runs_of(const std::vector<RunRecord>& records,
                                      const std::string& scene, const std::string& planner);
/// A metric's values over those runs: every run for time_all, the successful ones otherwise.
std::vector<double> values_of(const std::vector<const RunRecord*>& runs, Metric metric,
                              double time_limit);

/// The names of a counter (RunRecord::rule_rejections or physics_stops) any record has, sorted;
/// and one record's count of a name as text ("0" when it has none).
///@{
std::vector<std::string> counter_names(const std::vector<RunRecord>& records,
                                       std::map<std::string, std::int64_t> RunRecord::*counter);
std::string counter_text(const std::map<std::string, std::int64_t>& counter,
                         const std::string& name);
///@}

/// One scene x planner (or one planner over every scene: scene == kOverall).
struct CellSummary {
  std::string scene;    ///< or kOverall
  std::string planner;  ///< registry name
  /// Runs, successes (RunRecord::success), and runs whose status was exact or approximate.
  ///@{
  int runs = 0, successes = 0, exact = 0, approximate = 0;
  ///@}
  metrics::Rate success;  ///< successes / runs, Wilson 95 % CI
  /// time_all over all runs, the others over successful runs (kRobustness: its mean_ci cut to
  /// [0, 100] %)
  std::map<Metric, metrics::Statistics> stats;
  std::optional<double> outside_propagation;  ///< share of planning time not propagating
  std::int64_t steps_checked = 0;             ///< steps the rules checked
  ///@{
  std::map<std::string, std::int64_t> rule_rejections, physics_stops;  ///< summed over runs
  ///@}
  int first_success = -1;  ///< lowest run index that succeeded, or -1
};

/// Every cell of a benchmark's records, and the orders the report shows them in.
struct BenchmarkSummary {
  std::vector<std::string> scenes;    ///< those with records: the config's order, then others
  std::vector<std::string> planners;  ///< likewise
  std::vector<CellSummary> cells;     ///< every scene x planner with runs, then the overall ones
  double time_limit = 0.0;            ///< the configuration's, per run [s]
  std::string objective;              ///< of the runs' best cost over time (Config::objective)
  /// The cell, or null if it has no runs.
  const CellSummary* find(const std::string& scene, const std::string& planner) const;
};

/// Statistics of the records, grouped (Config gives the orders and the time limit).
BenchmarkSummary summarise(const Config& config, const std::vector<RunRecord>& records);

}  // namespace physplan::bench
