// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The report's tables, as data: summary.md writes them as Markdown, index.html as HTML.
///   ```text
///   outcome      per planner: runs, success with its Wilson CI, exact / approximate counts,
///                time over all runs (mean, median, CIs), the share of time outside propagation;
///   metrics      per metric and planner over successful runs: n, mean, median, CIs;
///   rules        per planner, one line: the steps each rule rejected, physics' own stops;
///   pairwise     per pair of planners: Fisher's exact test on success, Mann-Whitney U on every
///                metric, Bonferroni over the scene's tests, a one-line reading of each p < 0.05;
///   cost         the best cost at fixed times per planner (median, CI), with its pairwise tests;
///   robustness   per planner the robust success of its successful runs (mean, median, CIs),
///                with the Mann-Whitney U test per pair.
///   ```
#pragma once

#include <string>
#include <vector>

#include "physplan/bench/format.hpp"
#include "physplan/bench/summary.hpp"

namespace physplan::bench {

/// Per planner on `scene`: runs, success with its interval, exact and approximate runs, and
/// the time over all runs (mean and median with their intervals), the share of time outside
/// propagation.
Table outcome_table(const BenchmarkSummary& summary, const std::string& scene);
/// `length_unit` replaces "L" in the units ("mm").
Table metrics_table(const BenchmarkSummary& summary, const std::string& scene,
                    const std::string& length_unit);
/// Per planner on `scene`: the steps the rules checked, how many each rule rejected, and the
/// steps physics refused.
std::vector<std::string> rules_lines(const BenchmarkSummary& summary, const std::string& scene);

/// The pairwise tests of one scene: the table and its readings.
struct PairwiseTests {
  int tests = 0;                      ///< tests done (both samples non-empty)
  double threshold = 0.05;            ///< Bonferroni's: 0.05 / tests
  Table table;                        ///< empty rows: fewer than two planners ran
  std::vector<std::string> readings;  ///< "KPIECE is faster than RRT on paper_a (...)."
};
/// Every pair of planners on `scene`: Fisher's exact test on success and Mann-Whitney U on each
/// metric, against a Bonferroni threshold over the scene's tests.
PairwiseTests pairwise_tests(const BenchmarkSummary& summary, const std::vector<RunRecord>& records,
                             const std::string& scene, const std::string& length_unit);
/// What the pairwise table's marks and columns mean, for a caption.
std::string pairwise_caption(const PairwiseTests& tests);

/// The best cost over time under the summary's objective (cost_over_time.hpp), at each of
/// cost_checkpoints(): per time and planner, the runs solved by then and the median best cost
/// over every run (a run without a solution by then counted as infinite) with its 95 % CI.
Table cost_table(const BenchmarkSummary& summary, const std::vector<RunRecord>& records,
                 const std::string& scene, const std::string& length_unit);
/// Per pair of planners and checkpoint, the Mann-Whitney U test on the runs' best costs at that
/// time (infinite where a run has none yet); Bonferroni over this table's tests.
PairwiseTests cost_tests(const BenchmarkSummary& summary, const std::vector<RunRecord>& records,
                         const std::string& scene, const std::string& length_unit);
/// What cost_table() shows, and what cost_tests()' marks mean, for captions (`code` spans marked
/// as in Markdown); `objective` is Config::objective.
///@{
std::string cost_caption(const std::string& objective);
std::string cost_tests_caption(const PairwiseTests& tests, const std::string& objective);
///@}
/// Per planner on `scene`: its successful runs checked in perturbed worlds, and their robust
/// success [%] (mean with its Student's t interval cut to [0, 100], median with its interval).
Table robustness_table(const BenchmarkSummary& summary, const std::string& scene);
/// Per pair of planners, the Mann-Whitney U test on their runs' robust success; Bonferroni over
/// this table's tests.
PairwiseTests robustness_tests(const BenchmarkSummary& summary,
                               const std::vector<RunRecord>& records, const std::string& scene);

/// A cost as the tables write it: num(), "∞" for none yet.
std::string cost_text(double cost);

}  // namespace physplan::bench
