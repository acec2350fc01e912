// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/bench/summary_markdown.hpp"

#include <algorithm>
#include <sstream>
#include <tuple>

#include <fmt/format.h>

#include "physplan/bench/cost_over_time.hpp"
#include "physplan/bench/format.hpp"
#include "physplan/bench/palette.hpp"
#include "physplan/bench/scaling.hpp"
#include "physplan/bench/tables.hpp"

namespace physplan::bench {

namespace {

std::string tests_section(const BenchmarkSummary& s, const std::vector<RunRecord>& records,
                          const std::string& scene, const std::string& length_unit) {
  const PairwiseTests tests = pairwise_tests(s, records, scene, length_unit);
  if (tests.table.rows.empty()) return "Fewer than two planners ran here: no pairwise tests.\n";
  std::string out = pairwise_caption(tests) + "\n\n" + markdown(tests.table) + "\n";
  if (tests.readings.empty())
    out += fmt::format("No pair of planners differs at p < 0.05 on {}.\n", scene);
  for (const std::string& r : tests.readings) out += "- " + r + "\n";
  return out;
}

// The best cost over time at fixed times, and its pairwise tests.
std::string cost_section(const Config& config, const BenchmarkSummary& s,
                         const std::vector<RunRecord>& records, const std::string& scene,
                         const std::string& length_unit) {
  const ObjectiveInfo objective = objective_info(config.objective);
  std::string out = cost_caption(config.objective) + "\n\n";
  out += markdown(cost_table(s, records, scene, length_unit));
  const PairwiseTests tests = cost_tests(s, records, scene, length_unit);
  if (tests.table.rows.empty()) return out;
  out += "\n" + cost_tests_caption(tests, config.objective) + "\n\n";
  out += markdown(tests.table) + "\n";
  if (tests.readings.empty())
    out += fmt::format("No pair of planners differs at p < 0.05 on {} in best {}.\n", scene,
                       objective.title);
  for (const std::string& r : tests.readings) out += "- " + r + "\n";
  return out;
}

// The robust success of the successful runs, and its pairwise tests.
std::string robustness_section(const Config& config, const BenchmarkSummary& s,
                               const std::vector<RunRecord>& records, const std::string& scene) {
  if (config.robustness.worlds == 0) return "Not checked (`--robustness 0`).\n";
  std::string out = fmt::format(
      "Each successful run's controls replayed open-loop in {} perturbed worlds ({}; world k "
      "seeded from the run's seed and k): its robust success is the share of those worlds in "
      "which the replay reaches the goal with every rule respected.\n\n",
      config.robustness.worlds, config.robustness.perturbation.describe());
  out += markdown(robustness_table(s, scene));
  const PairwiseTests tests = robustness_tests(s, records, scene);
  if (tests.table.rows.empty()) return out;
  out += fmt::format(
      "\nTwo-sided p-values of the Mann-Whitney U test on the runs' robust success (— where a "
      "planner has no checked run). `*` p < 0.05; `**` below the Bonferroni threshold 0.05 / {} "
      "= {}.\n\n",
      tests.tests, p_value(tests.threshold));
  out += markdown(tests.table) + "\n";
  if (tests.readings.empty())
    out += fmt::format("No pair of planners differs at p < 0.05 on {} in robust success.\n", scene);
  for (const std::string& r : tests.readings) out += "- " + r + "\n";
  return out;
}

// The runs whose process died or was killed, each with its reason and last lines of stderr.
std::string unfinished_section(const std::vector<RunRecord>& records) {
  constexpr std::size_t kListed = 20;  // in full; the rest counted (runs.csv has them all)
  std::vector<const RunRecord*> unfinished;
  for (const RunRecord& r : records)
    if (!r.finished()) unfinished.push_back(&r);
  if (unfinished.empty()) return "";
  std::sort(unfinished.begin(), unfinished.end(), [](const RunRecord* a, const RunRecord* b) {
    return std::tie(a->scene, a->planner, a->run) < std::tie(b->scene, b->planner, b->run);
  });
  std::string out = fmt::format(
      "\n## Runs that did not finish\n\n{} of {} runs ended without a result: their process "
      "died (a signal, an exception, out of memory) or the runner killed it long past its time "
      "limit. Each counts as a failure, and at the time limit in *time, all runs*; the others "
      "ran on. runs.csv and results.jsonl hold every reason.\n\n",
      unfinished.size(), records.size());
  for (std::size_t i = 0; i < unfinished.size() && i < kListed; ++i) {
    const RunRecord& r = *unfinished[i];
    out += fmt::format("- {} / {} run {}: {}: {}\n", r.scene, planner_label(r.planner), r.run,
                       r.status, r.failure);
    if (!r.failure_output.empty()) {
      out += "  ```text\n";
      std::istringstream lines(r.failure_output);
      for (std::string line; std::getline(lines, line);) out += "  " + line + "\n";
      out += "  ```\n";
    }
  }
  if (unfinished.size() > kListed)
    out += fmt::format("- and {} more (runs.csv)\n", unfinished.size() - kListed);
  return out;
}

}  // namespace

std::string summary_markdown(const Config& config, const BenchmarkSummary& s,
                             const std::vector<RunRecord>& records,
                             const std::vector<SceneInfo>& scenes, const std::string& length_unit,
                             const std::vector<std::string>& animation_lines) {
  std::vector<std::string> labels;
  for (const std::string& p : s.planners) labels.push_back(planner_label(p));
  std::string out = "# physplan-bench results\n\n";
  out += fmt::format(
      "physplan {} · scenes {} · planners {} · {} runs each · time limit {} s per run · base "
      "seed {} · {} · {} runs recorded\n\n",
      config.version.empty() ? "(version unknown)" : config.version, fmt::join(s.scenes, ", "),
      fmt::join(labels, ", "), config.runs, num(config.time_limit), config.seed,
      rules_in_words(config), records.size());
  out += fmt::format(
      "A run **succeeds** when the planner reports an exact solution and its controls, replayed "
      "from the start, reach the goal with every rule respected; *exact* and *approx.* count "
      "what the planners reported. Intervals are 95 %: Wilson for success rates, Student's t for "
      "means, order statistics for medians (— with fewer than 2 values). The metrics are over "
      "successful runs; *time, all runs* counts every run, each capped at the time limit ({} s), "
      "so a failure counts as the limit. Lengths are in {}.\n",
      num(config.time_limit), length_unit == "L" ? "each scene's unit (L)" : length_unit);
  for (const SceneInfo& scene : scenes)
    if (!scene.scene && !scene.file.empty())
      out += fmt::format("\nScene {}: its file could not be read ({}): no animation for it.\n",
                         scene.name, scene.error);

  out += unfinished_section(records);

  auto section = [&](const std::string& scene, const std::string& heading, bool tests) {
    out += "\n## " + heading + "\n\n### Outcome\n\n" + markdown(outcome_table(s, scene));
    out +=
        "\n### Metrics over successful runs\n\n" + markdown(metrics_table(s, scene, length_unit));
    out += "\n### Rule rejections while planning\n\n";
    for (const std::string& line : rules_lines(s, scene)) out += "- " + line + "\n";
    if (!tests) return;
    out += "\n### Pairwise tests\n\n" + tests_section(s, records, scene, length_unit);
    out += "\n### Best cost over time\n\n" + cost_section(config, s, records, scene, length_unit);
    out +=
        "\n### Robustness in perturbed worlds\n\n" + robustness_section(config, s, records, scene);
  };
  for (const std::string& scene : s.scenes) section(scene, scene, true);
  section(kOverall, "Overall (every scene's runs pooled; pairwise tests are per scene)", false);
  const std::vector<ScalingScene> scaling = scaling_scenes(s, scenes);
  if (!scaling.empty()) {
    out +=
        "\n## Scaling with the number of movable bodies\n\nThe scenes differ in N, their number "
        "of movable bodies (free and constrained; the robot not counted). Per planner and N: "
        "success, and the median time over all runs (a failure counted at the limit); "
        "figure_scaling.svg plots the medians against N, log-log, with their 95 % bands.\n\n" +
        markdown(scaling_table(s, scaling)) + "\n";
    for (const std::string& line : scaling_lines(s, scaling)) out += "- " + line + "\n";
  }
  out += "\n## Animations\n\n";
  for (const std::string& line : animation_lines) out += "- " + line + "\n";
  if (animation_lines.empty()) out += "None written.\n";
  return out;
}

}  // namespace physplan::bench
