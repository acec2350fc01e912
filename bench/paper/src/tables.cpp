// SPDX-License-Identifier: BSD-3-Clause
// The report's tables: see tables.hpp.
#include "physplan/bench/tables.hpp"

#include <fmt/format.h>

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

}  // namespace

PairwiseTests pairwise_tests(const BenchmarkSummary& s, const std::vector<RunRecord>& records,
                             const std::string& scene, const std::string& length_unit) {
  std::vector<std::pair<std::string, std::vector<PairTest>>> pairs;
  for (std::size_t i = 0; i < s.planners.size(); ++i)
    for (std::size_t j = i + 1; j < s.planners.size(); ++j) {
      const CellSummary* a = s.find(scene, s.planners[i]);
      const CellSummary* b = s.find(scene, s.planners[j]);
      if (a == nullptr || b == nullptr) continue;
      std::vector<PairTest> tests{success_test(*a, *b, scene)};
      for (const MetricInfo& info : metric_infos())
        tests.push_back(metric_test(*a, *b, info, records, scene, s.time_limit, length_unit));
      pairs.emplace_back(planner_label(a->planner) + " vs " + planner_label(b->planner),
                         std::move(tests));
    }
  PairwiseTests out;
  for (const auto& [name, tests] : pairs)
    for (const PairTest& t : tests) out.tests += t.done ? 1 : 0;
  out.threshold = metrics::bonferroni_threshold(0.05, out.tests);
  out.table.header = {"pair", "success"};
  out.table.align = "ll";
  for (const MetricInfo& info : metric_infos()) {
    out.table.header.push_back(info.title);
    out.table.align += 'l';
  }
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

std::string pairwise_caption(const PairwiseTests& t) {
  return fmt::format(
      "Two-sided p-values: success by Fisher's exact test, the metrics by the Mann-Whitney U "
      "test (exact with at most 20 values a side and no ties), metrics over successful runs, "
      "\"time, all runs\" over every run capped at the limit. `*` p < 0.05; `**` below the "
      "Bonferroni threshold 0.05 / {} = {} for this scene's {} tests.",
      t.tests, p_value(t.threshold), t.tests);
}

}  // namespace physplan::bench
