// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The benchmark's report: everything physplan-bench writes into its output folder once the runs
/// are done (or merged), from the run records alone. One file per output:
///
///   ```text
///   summary.md          summary_markdown.hpp: per scene and overall, per planner: success rate,
///                       metrics with 95 % CIs, rule rejections, pairwise tests (tables.hpp);
///                       the same text goes to the terminal.
///   runs.csv            runs_csv.hpp: one row per run.
///   <scene>.log         ompl_log.hpp: an OMPL benchmark log (Planner Arena's database).
///   figure_*.svg        figures.hpp: time (log axis), its distribution, success over time,
///                       success, action, power, smoothness.
///   animation_<scene>_<planner>.svg  pictures.hpp: the first successful run, animated.
///   index.html          page.hpp: one page with the tables, every figure and picture.
///   index.md            the folder's files, one line each.
///   ```
///
/// The numbers come from summary.hpp (statistics in physplan::metrics), the planners' colours
/// and names from palette.hpp, the scene drawing from physics' scene_svg.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "physplan/bench/ompl_log.hpp"
#include "physplan/bench/record.hpp"
#include "physplan/bench/summary.hpp"

namespace physplan::bench {

/// What write_report() needs besides the records: the OMPL logs' options, and whether to
/// animate.
struct ReportOptions : OmplLogOptions {  // started_at, host, planner_settings: the OMPL logs'
  bool animations = true;  ///< re-simulate one run per scene x planner (needs the scene files)
};

/// Runs that did not finish (status kCrashed or kKilled: their process died, or was killed far
/// past its time limit) are listed in summary.md with their reason and last lines of stderr, are
/// in runs.csv and the OMPL logs with their reason, and count as failures (at the time limit in
/// "time, all runs").
///
/// Writes every file above into config.out_dir (created if missing). Scene files that cannot be
/// read, or that changed since the runs (their content hash), only cost their animations and
/// units (summary.md says so). Every file is attempted; then std::runtime_error names those that
/// could not be written (or the folder, if it cannot be created).
void write_report(const Config& config, const std::vector<RunRecord>& records);
/// The same, and the summary's tables printed to `terminal`.
void write_report(const Config& config, const std::vector<RunRecord>& records,
                  std::ostream& terminal, const ReportOptions& options = {});

}  // namespace physplan::bench
