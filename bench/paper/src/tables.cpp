// SPDX-License-Identifier: BSD-3-Clause
// The report's tables: see tables.hpp.
#include "physplan/bench/tables.hpp"

#include <cmath>
#include <utility>

#include <fmt/format.h>

#include "physplan/bench/cost_over_time.hpp"
#include "physplan/bench/palette.hpp"

namespace physplan::bench {

Table outcome_table(const BenchmarkSummary& s, const std::string& scene) {
  Table t{{"planner", "runs", "success", "95 % CI", "exact", "approx.",
           fmt::format("time, all runs [s] (capped at {} s): mean", num(s.time_limit)), "95 % CI",
           "median", "95 % CI", "time outside propagation"},
          {},
          "lrrlrrrlrlr"};
  for (const std::string& planner : s.planners) {
    const CellSummary* c = s.find(scene, planner);
    if (c == nullptr) continue;
    const metrics::Statistics& time = c->stats.at(Metric::kTimeAll);
    t.rows.push_back(
        {planner_label(planner), std::to_string(c->runs),
         fmt::format("{:.0f} % ({}/{})", 100.0 * c->success.rate, c->successes, c->runs),
         fmt::format("[{:.0f} %, {:.0f} %]", 100.0 * c->success.ci.low, 100.0 * c->success.ci.high),
         std::to_string(c->exact), std::to_string(c->approximate), num(time.mean),
         time.n >= 2 ? interval(time.mean_ci) : kDash, num(time.median),
         time.n >= 2 ? interval(time.median_ci) : kDash,
         c->outside_propagation ? percent(*c->outside_propagation) : kDash});
  }
  return t;
}

Table metrics_table(const BenchmarkSummary& s, const std::string& scene,
                    const std::string& length_unit) {
  Table t{{"metric", "planner", "n", "mean", "95 % CI", "median", "95 % CI"}, {}, "llrrlrl"};
  for (const MetricInfo& info : metric_infos()) {
    if (info.metric == Metric::kTimeAll) continue;  // in the outcome table
    for (const std::string& planner : s.planners) {
      const CellSummary* c = s.find(scene, planner);
      if (c == nullptr) continue;
      const metrics::Statistics& st = c->stats.at(info.metric);
      t.rows.push_back({fmt::format("{} [{}]", info.title, with_unit(info.unit, length_unit)),
                        planner_label(planner), std::to_string(st.n),
                        st.n > 0 ? num(st.mean) : kDash, st.n >= 2 ? interval(st.mean_ci) : kDash,
                        st.n > 0 ? num(st.median) : kDash,
                        st.n >= 2 ? interval(st.median_ci) : kDash});
    }
  }
  return t;
}

std::vector<std::string> rules_lines(const BenchmarkSummary& s, const std::string& scene) {
  std::vector<std::string> lines;
  for (const std::string& planner : s.planners) {
    const CellSummary* c = s.find(scene, planner);
    if (c == nullptr) continue;
    std::string out = planner_label(planner) + ": ";
    if (c->steps_checked == 0 && c->rule_rejections.empty()) {
      out += "no rule checked a step (planned without rules)";
    } else {
      out += fmt::format("of {} steps checked,", c->steps_checked);
      bool first = true;
      for (const auto& [name, n] : c->rule_rejections) {
        out += fmt::format("{} {} rejected {}", first ? "" : ",", name,
                           c->steps_checked > 0 ? percent(static_cast<double>(n) /
                                                          static_cast<double>(c->steps_checked))
                                                : std::to_string(n));
        first = false;
      }
      if (first) out += " no rule rejected any";
    }
    std::int64_t stops = 0;
    std::string reasons;
    for (const auto& [name, n] : c->physics_stops) {
      if (n == 0) continue;
      stops += n;
      reasons += fmt::format("{}{} {}", reasons.empty() ? "" : ", ", name, n);
    }
    if (stops > 0) out += fmt::format("; physics refused {} steps ({})", stops, reasons);
    lines.push_back(out + ".");
  }
  return lines;
}

namespace {

std::string p_text(double p) { return p < 0.001 ? "< 0.001" : "= " + p_value(p); }

struct PairTest {
  bool done = false;  // both samples non-empty
  double p = 1.0;
  std::string reading;  // the one-line reading, if p < 0.05
};

// Fisher's exact test on the two cells' successes.
PairTest success_test(const CellSummary& a, const CellSummary& b, const std::string& scene) {
  PairTest t{true, metrics::fisher_exact(a.successes, a.runs, b.successes, b.runs), ""};
  const bool a_better = a.success.rate > b.success.rate;
  const CellSummary& better = a_better ? a : b;
  const CellSummary& worse = a_better ? b : a;
  t.reading = fmt::format("{} succeeds more often than {} on {} ({}/{} vs {}/{}; Fisher p {})",
                          planner_label(better.planner), planner_label(worse.planner), scene,
                          better.successes, better.runs, worse.successes, worse.runs, p_text(t.p));
  return t;
}

// The Mann-Whitney U test on one metric of the two cells' runs.
PairTest metric_test(const CellSummary& a, const CellSummary& b, const MetricInfo& info,
                     const std::vector<RunRecord>& records, const std::string& scene,
                     double time_limit, const std::string& length_unit) {
  PairTest t;
  const std::vector<double> va =
      values_of(runs_of(records, scene, a.planner), info.metric, time_limit);
  const std::vector<double> vb =
      values_of(runs_of(records, scene, b.planner), info.metric, time_limit);
  if (va.empty() || vb.empty()) return t;
  const metrics::UTest u = metrics::mann_whitney_u(va, vb);
  t.done = true;
  t.p = u.p_value;
  const bool a_lower = u.u < 0.5 * static_cast<double>(va.size() * vb.size());
  const CellSummary& lower = a_lower ? a : b;
  const CellSummary& higher = a_lower ? b : a;
  t.reading =
      fmt::format("{} {} {} on {} ({}: median {} vs {} {}; p {})", planner_label(lower.planner),
                  info.comparison, planner_label(higher.planner), scene, info.title,
                  num(lower.stats.at(info.metric).median), num(higher.stats.at(info.metric).median),
                  with_unit(info.unit, length_unit), p_text(t.p));
  return t;
}

// The Mann-Whitney U test on the two cells' best costs at time t (a run without a solution by
// then counted as infinite); not done when neither cell has a solution by then.
PairTest cost_test(const std::string& planner_a, const std::string& planner_b,
                   const std::vector<RunRecord>& records, const std::string& scene, double t,
                   const ObjectiveInfo& objective, const std::string& length_unit) {
  PairTest test;
  const auto runs_a = runs_of(records, scene, planner_a),
             runs_b = runs_of(records, scene, planner_b);
  const CostAt a = cost_at(runs_a, t), b = cost_at(runs_b, t);
  if (a.runs == 0 || b.runs == 0 || (a.solved == 0 && b.solved == 0)) return test;
  const metrics::UTest u =
      metrics::mann_whitney_u(best_costs_at(runs_a, t), best_costs_at(runs_b, t));
  test.done = true;
  test.p = u.p_value;
  const bool a_lower = u.u < 0.5 * static_cast<double>(runs_a.size() * runs_b.size());
  const auto& [lower, lower_cost] = a_lower ? std::pair{planner_a, a} : std::pair{planner_b, b};
  const auto& [higher, higher_cost] = a_lower ? std::pair{planner_b, b} : std::pair{planner_a, a};
  test.reading = fmt::format(
      "{} has the lower best {} at {} s on {} (median {} vs {} {}; solved {}/{} vs {}/{}; p {})",
      planner_label(lower), objective.title, num(t), scene, cost_text(lower_cost.median.median),
      cost_text(higher_cost.median.median), with_unit(objective.unit, length_unit),
      lower_cost.solved, lower_cost.runs, higher_cost.solved, higher_cost.runs, p_text(test.p));
  return test;
}

// The table of a scene's pairwise tests (columns: the pair, then one per test), Bonferroni's
// threshold over the tests done, and a reading of each p < 0.05.
PairwiseTests tabulate(const std::vector<std::pair<std::string, std::vector<PairTest>>>& pairs,
                       const std::vector<std::string>& columns) {
  PairwiseTests out;
  for (const auto& [name, tests] : pairs)
    for (const PairTest& t : tests) out.tests += t.done ? 1 : 0;
  out.threshold = metrics::bonferroni_threshold(0.05, out.tests);
  out.table.header = {"pair"};
  out.table.header.insert(out.table.header.end(), columns.begin(), columns.end());
  out.table.align = std::string(out.table.header.size(), 'l');
  for (const auto& [name, tests] : pairs) {
    std::vector<std::string> cells{name};
    for (const PairTest& t : tests) {
      if (!t.done) {
        cells.emplace_back(kDash);
        continue;
      }
      const char* mark = t.p < out.threshold ? " **" : t.p < 0.05 ? " *" : "";
      cells.push_back(p_value(t.p) + mark);
      if (t.p < 0.05)
        out.readings.push_back(t.reading + (t.p < out.threshold ? ", survives Bonferroni." : "."));
    }
    out.table.rows.push_back(std::move(cells));
  }
  return out;
}

using Pairs = std::vector<std::pair<std::string, std::vector<PairTest>>>;

// Every pair of planners that ran on `scene`, in the summary's order, named "A vs B", with the
// tests `tests_of(a, b)` makes of their two cells.
template <typename TestsOf>
Pairs planner_pairs(const BenchmarkSummary& s, const std::string& scene, TestsOf tests_of) {
  Pairs pairs;
  for (std::size_t i = 0; i < s.planners.size(); ++i)
    for (std::size_t j = i + 1; j < s.planners.size(); ++j) {
      const CellSummary* a = s.find(scene, s.planners[i]);
      const CellSummary* b = s.find(scene, s.planners[j]);
      if (a == nullptr || b == nullptr) continue;
      pairs.emplace_back(planner_label(a->planner) + " vs " + planner_label(b->planner),
                         tests_of(*a, *b));
    }
  return pairs;
}

}  // namespace

std::string cost_text(double cost) { return std::isfinite(cost) ? num(cost) : "∞"; }

Table cost_table(const BenchmarkSummary& s, const std::vector<RunRecord>& records,
                 const std::string& scene, const std::string& length_unit) {
  const ObjectiveInfo info = objective_info(s.objective);
  Table t{{"time [s]", "planner", "solved by then",
           fmt::format("best {} [{}]: median", info.title, with_unit(info.unit, length_unit)),
           "95 % CI"},
          {},
          "rlrrl"};
  for (double time : cost_checkpoints(s.time_limit))
    for (const std::string& planner : s.planners) {
      const std::vector<const RunRecord*> runs = runs_of(records, scene, planner);
      if (runs.empty()) continue;
      const CostAt c = cost_at(runs, time);
      t.rows.push_back(
          {num(time), planner_label(planner), fmt::format("{}/{}", c.solved, c.runs),
           cost_text(c.median.median),
           c.runs >= 2 ? "[" + cost_text(c.median.ci.low) + ", " + cost_text(c.median.ci.high) + "]"
                       : kDash});
    }
  return t;
}

PairwiseTests cost_tests(const BenchmarkSummary& s, const std::vector<RunRecord>& records,
                         const std::string& scene, const std::string& length_unit) {
  const ObjectiveInfo info = objective_info(s.objective);
  const std::vector<double> times = cost_checkpoints(s.time_limit);
  const Pairs pairs = planner_pairs(s, scene, [&](const CellSummary& a, const CellSummary& b) {
    std::vector<PairTest> tests;
    tests.reserve(times.size());
    for (double t : times)
      tests.push_back(cost_test(a.planner, b.planner, records, scene, t, info, length_unit));
    return tests;
  });
  std::vector<std::string> columns;
  columns.reserve(times.size());
  for (double t : times) columns.push_back("at " + num(t) + " s");
  return tabulate(pairs, columns);
}

Table robustness_table(const BenchmarkSummary& s, const std::string& scene) {
  Table t{{"planner", "successful runs checked", "robust success [%]: mean", "95 % CI", "median",
           "95 % CI"},
          {},
          "lrrlrl"};
  for (const std::string& planner : s.planners) {
    const CellSummary* c = s.find(scene, planner);
    if (c == nullptr) continue;
    const metrics::Statistics& st = c->stats.at(Metric::kRobustness);
    t.rows.push_back({planner_label(planner), fmt::format("{}/{}", st.n, c->successes),
                      st.n > 0 ? num(st.mean) : kDash, st.n >= 2 ? interval(st.mean_ci) : kDash,
                      st.n > 0 ? num(st.median) : kDash,
                      st.n >= 2 ? interval(st.median_ci) : kDash});
  }
  return t;
}

PairwiseTests robustness_tests(const BenchmarkSummary& s, const std::vector<RunRecord>& records,
                               const std::string& scene) {
  const Pairs pairs = planner_pairs(s, scene, [&](const CellSummary& a, const CellSummary& b) {
    return std::vector<PairTest>{
        metric_test(a, b, robustness_info(), records, scene, s.time_limit, "L")};
  });
  return tabulate(pairs, {robustness_info().title});
}

PairwiseTests pairwise_tests(const BenchmarkSummary& s, const std::vector<RunRecord>& records,
                             const std::string& scene, const std::string& length_unit) {
  const Pairs pairs = planner_pairs(s, scene, [&](const CellSummary& a, const CellSummary& b) {
    std::vector<PairTest> tests{success_test(a, b, scene)};
    for (const MetricInfo& info : metric_infos())
      tests.push_back(metric_test(a, b, info, records, scene, s.time_limit, length_unit));
    return tests;
  });
  std::vector<std::string> columns{"success"};
  for (const MetricInfo& info : metric_infos()) columns.push_back(info.title);
  return tabulate(pairs, columns);
}

std::string pairwise_caption(const PairwiseTests& t) {
  return fmt::format(
      "Two-sided p-values: success by Fisher's exact test, the metrics by the Mann-Whitney U "
      "test (exact with at most 20 values a side and no ties), metrics over successful runs, "
      "\"time, all runs\" over every run capped at the limit. `*` p < 0.05; `**` below the "
      "Bonferroni threshold 0.05 / {} = {} for this scene's {} tests.",
      t.tests, p_value(t.threshold), t.tests);
}

std::string cost_caption(const std::string& objective) {
  return fmt::format(
      "Each run's best {} (`--objective {}`) by planning time t: an optimising planner's best "
      "so far, another planner's one solution from the time it is found. The median is over "
      "every run, a run without a solution by t counted as infinite (∞): it is finite once "
      "more than half the runs have one.",
      objective_info(objective).title, objective);
}

std::string cost_tests_caption(const PairwiseTests& tests, const std::string& objective) {
  return fmt::format(
      "Two-sided p-values of the Mann-Whitney U test on the best {} at each time (every run, "
      "∞ where none yet; — where neither planner has a solution). `*` p < 0.05; `**` below "
      "the Bonferroni threshold 0.05 / {} = {}.",
      objective_info(objective).title, tests.tests, p_value(tests.threshold));
}

}  // namespace physplan::bench
