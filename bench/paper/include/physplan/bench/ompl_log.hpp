// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// `<scene>.log`: an OMPL benchmark log of one scene, which OMPL's ompl_benchmark_statistics reads
/// into the Planner Arena database. Per scene: a header, the experiment properties, then per
/// planner `control_<Name>` with its common properties and one line per run, OMPL's own run
/// properties first (time, solved, status, ...), then physplan's (metrics, counters), then the
/// progress properties: each run's best cost over time (time, best cost, iterations).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "physplan/bench/record.hpp"

namespace physplan::bench {

/// What an OMPL log records besides the runs.
struct OmplLogOptions {
  std::string started_at;  ///< when the benchmark started, "YYYY-MM-DD HH:MM:SS"; empty: now
  std::string host;        ///< empty: this machine's name
  /// Each planner's settings as given to make_planner (written as the common properties, beside
  /// the scene's goal bias, control bounds and steps, and the time limit).
  std::map<std::string, std::map<std::string, std::string>> planner_settings;
};

/// The log of one scene: the records of other scenes are ignored. Throws std::runtime_error
/// naming the file if it cannot be written.
void write_ompl_log(const Config& config, const std::string& scene,
                    const std::vector<RunRecord>& records, const std::string& file,
                    const OmplLogOptions& options = {});

}  // namespace physplan::bench
