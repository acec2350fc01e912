// SPDX-License-Identifier: BSD-3-Clause
// The report's figures: see figures.hpp. Sections: bar figures (time, success, the metrics),
// the time distribution, success over time, best cost over time, write_figures.
#include "physplan/bench/figures.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>

#include <fmt/format.h>

#include "physplan/bench/chart.hpp"
#include "physplan/bench/format.hpp"
#include "physplan/bench/palette.hpp"
#include "physplan/bench/run_figures.hpp"

namespace physplan::bench {

namespace {

namespace fs = std::filesystem;

constexpr double kHeadroom = 0.15;  // of a linear axis's range, above the highest bar

// --- Bar figures ------------------------------------------------------------------------------

struct Bar {
  std::optional<double> value;  // empty: no bar
  metrics::Interval ci;
  bool has_ci = false;
  std::string note;  // "no success", "no runs"
};
using Bars = std::map<std::pair<std::string, std::string>, Bar>;  // (group, planner)

struct BarFigure {
  std::string title;
  Axis y;
  std::optional<double> reference;  // a dashed line: the time limit
  std::string reference_label;
  std::vector<std::string> notes;  // under the legend
  bool value_labels = false;       // each bar's value written above it
};

void draw_bars(const std::string& file, const BarFigure& f, const std::vector<std::string>& groups,
               const std::vector<std::string>& planners, const Bars& bars) {
  Chart chart(kFigureWidth, kFigureHeight, f.title);
  Svg& svg = chart.svg();
  Plot plot(svg, kFigurePlot, Axis::categories_of(groups), f.y);
  plot.draw_axes();
  const bool log = f.y.kind == Axis::Kind::kLog;
  const double base = plot.y(log ? f.y.low : 0.0);
  auto y_of = [&](double v) { return plot.y(std::max(v, f.y.low)); };  // cut at the axis
  for (std::size_t g = 0; g < groups.size(); ++g)
    for (std::size_t i = 0; i < planners.size(); ++i) {
      const auto it = bars.find({groups[g], planners[i]});
      if (it == bars.end()) continue;
      const Bar& bar = it->second;
      const auto [left, slot] = category_slot(g, i, planners.size());
      const double x0 = plot.x(left + 0.075 * slot), x1 = plot.x(left + 0.925 * slot);
      const double centre = 0.5 * (x0 + x1);
      double top = base;
      if (bar.value) {
        svg.rect(x0, base, x1, y_of(*bar.value),
                 fmt::format(
                     R"(fill="{}" class="bar" data-group="{}" data-planner="{}" data-value="{}")",
                     xml_escape(planner_colour(planners[i])), xml_escape(groups[g]),
                     xml_escape(planners[i]), exact_number(*bar.value)));
        top = std::max(top, y_of(*bar.value));
        if (bar.has_ci && bar.ci.high > bar.ci.low) {
          const double cap = 0.18 * (x1 - x0), lo = y_of(bar.ci.low), hi = y_of(bar.ci.high);
          svg.line(centre, lo, centre, hi, R"(stroke="#222" stroke-width="1.2" class="error-bar")");
          svg.line(centre - cap, lo, centre + cap, lo, R"(stroke="#222" stroke-width="1.2")");
          svg.line(centre - cap, hi, centre + cap, hi, R"(stroke="#222" stroke-width="1.2")");
          top = std::max(top, hi);
        }
      }
      std::string above = bar.note;
      if (f.value_labels && bar.value) above = num(*bar.value) + (above.empty() ? "" : " " + above);
      if (!above.empty())
        svg.text(centre + 4.0, top + 5.0, above, 10,
                 R"(fill="#555" class="note" )" + upwards(svg, centre + 4.0, top + 5.0));
    }
  if (f.reference) plot.reference_y(*f.reference, f.reference_label);
  std::vector<std::string> notes = f.notes;
  notes.insert(notes.begin(), "error bars: 95 % CI,");
  notes.insert(notes.begin() + 1, "cut at the axis");
  chart.legend(kLegendX, kFigurePlot.top, planner_legend(planners), notes);
  chart.save(file);
}

// The bars of one figure: success rate (metric empty) or a metric's mean, per group x planner.
Bars bars_of(const BenchmarkSummary& s, const std::vector<std::string>& groups,
             std::optional<Metric> metric) {
  Bars bars;
  for (const std::string& group : groups)
    for (const std::string& planner : s.planners) {
      const CellSummary* c = s.find(group, planner);
      Bar bar;
      if (c == nullptr) {
        bar.note = "no runs";
      } else if (!metric) {
        bar.value = 100.0 * c->success.rate;
        bar.ci = {100.0 * c->success.ci.low, 100.0 * c->success.ci.high};
        bar.has_ci = true;
        if (c->successes == 0) {
          bar.value.reset();
          bar.note = "no success";
        }
      } else {
        const metrics::Statistics& st = c->stats.at(*metric);
        if (st.n > 0) {
          bar.value = st.mean;
          bar.ci = st.mean_ci;
          bar.has_ci = st.n >= 2;
        }
        if (c->successes == 0) bar.note = "no success";
        if (*metric != Metric::kTimeAll && c->successes == 0) bar.value.reset();
      }
      bars[{group, planner}] = bar;
    }
  return bars;
}

void time_figure(const std::string& file, const BenchmarkSummary& s,
                 const std::vector<RunRecord>& records, const std::vector<std::string>& groups) {
  const Bars bars = bars_of(s, groups, Metric::kTimeAll);
  double lo = s.time_limit, hi = 0.0;
  for (const auto& [key, bar] : bars) {
    if (!bar.value || *bar.value <= 0.0) continue;
    lo = std::min(lo, *bar.value);
    hi = std::max({hi, *bar.value, bar.has_ci ? bar.ci.high : 0.0});
  }
  if (hi <= 0.0) hi = s.time_limit;
  BarFigure f{"Planning time: mean over all runs, a failure counted at the limit",
              Axis::log(std::min(lo, hi), hi, "planning time [s], log scale"),
              std::nullopt,
              fmt::format("time limit {} s", num(s.time_limit)),
              {},
              true};
  double slowest = 0.0;
  for (const RunRecord& r : records) slowest = std::max(slowest, r.time);
  if (limit_matters(records, slowest, s.time_limit)) {
    f.y = Axis::log(std::min(lo, hi), std::max(hi, s.time_limit), f.y.title);
    f.reference = s.time_limit;
  } else {
    f.notes.push_back(f.reference_label + ":");
    f.notes.push_back("no run came near it");
  }
  draw_bars(file, f, groups, s.planners, bars);
}

void metric_figure(const std::string& file, const BenchmarkSummary& s,
                   const std::vector<std::string>& groups, std::optional<Metric> metric,
                   const std::string& title, const std::string& length_unit) {
  const Bars bars = bars_of(s, groups, metric);
  // The axis starts at 0 (below it only for negative means): an interval reaching below zero,
  // which the t interval of a few positive values may, is cut at the axis.
  double lo = 0.0, hi = 0.0;
  for (const auto& [key, bar] : bars) {
    if (!bar.value) continue;
    lo = std::min(lo, *bar.value);
    hi = std::max({hi, *bar.value, bar.has_ci ? bar.ci.high : *bar.value});
  }
  const std::string axis = metric ? metric_info(*metric).title + " [" +
                                        with_unit(metric_info(*metric).unit, length_unit) + "]"
                                  : std::string("success rate [%]");
  const Axis y =
      metric ? Axis::linear(lo, hi, axis, kHeadroom) : Axis::linear(0.0, 100.0, axis, 0.0, 100.0);
  draw_bars(file, BarFigure{title, y, std::nullopt, "", {}, false}, groups, s.planners, bars);
}

// The robust success per group and planner: the mean over the checked runs with its interval
// (cut at 0 and 100 % by summarise_cell), on a fixed 0..100 % axis.
void robustness_figure(const std::string& file, const BenchmarkSummary& s,
                       const std::vector<std::string>& groups) {
  Bars bars = bars_of(s, groups, Metric::kRobustness);
  for (auto& [key, bar] : bars) {
    const CellSummary* c = s.find(key.first, key.second);
    if (c != nullptr && c->successes > 0 && c->stats.at(Metric::kRobustness).n == 0)
      bar.note = "not checked";
  }
  const BarFigure f{
      "Robust success: share of perturbed worlds a plan still solves",
      Axis::linear(0.0, 100.0, "robust success [%], mean over successful runs", 0.0, 100.0),
      std::nullopt,
      "",
      {"each bar: the runs'", "mean share"},
      true};
  draw_bars(file, f, groups, s.planners, bars);
}

}  // namespace

const std::vector<FigureInfo>& figure_infos() {
  static const std::vector<FigureInfo> kFigures{
      {"time",
       "Mean planning time per scene and overall (a failure counted at the limit), log "
       "axis, 95 % CIs: the paper's Fig. 4."},
      {"time_distribution",
       "Every run's planning time: boxes (quartiles, median) over the runs, "
       "failures hollow at the limit, log axis."},
      {"success_over_time", "The share of runs solved by time t, per scene and overall."},
      {"cost_over_time",
       "Best cost (the --objective) against time per scene: the median over every run, a run "
       "without a solution yet counted as infinite, with its 95 % CI; log time axis."},
      {"success", "Success rate with its 95 % Wilson interval: the paper's Fig. 5."},
      {"action", "Mean action over successful runs, 95 % CIs: the paper's Fig. 6."},
      {"power", "Mean power over successful runs, 95 % CIs: the paper's Fig. 7."},
      {"smoothness", "Mean smoothness over successful runs, 95 % CIs: the paper's Fig. 8."},
      {"robustness",
       "Robust success: the mean share of perturbed worlds (masses, friction, start poses; "
       "config.json) in which a successful run's controls, replayed open-loop, still reach the "
       "goal with every rule respected, 95 % CIs."},
      {"scaling",
       "Median time over all runs against the number of movable bodies, log-log, 95 % bands "
       "(only for scenes that differ in it: scaling.hpp)."},
  };
  return kFigures;
}

std::vector<std::string> write_figures(const BenchmarkSummary& s,
                                       const std::vector<RunRecord>& records,
                                       const std::string& out_dir, const std::string& length_unit) {
  std::vector<std::string> groups = s.scenes;
  groups.push_back(kOverall);
  auto path = [&](const std::string& key) {
    return (fs::path(out_dir) / ("figure_" + key + ".svg")).string();
  };
  std::vector<std::string> files;
  time_figure(files.emplace_back(path("time")), s, records, groups);
  time_distribution_figure(files.emplace_back(path("time_distribution")), s, records);
  success_over_time_figure(files.emplace_back(path("success_over_time")), s, records);
  cost_over_time_figure(files.emplace_back(path("cost_over_time")), s, records, length_unit);
  metric_figure(files.emplace_back(path("success")), s, groups, std::nullopt, "Success rate",
                length_unit);
  metric_figure(files.emplace_back(path("action")), s, groups, Metric::kAction,
                "Action (mean over successful runs)", length_unit);
  metric_figure(files.emplace_back(path("power")), s, groups, Metric::kPower,
                "Power (mean over successful runs)", length_unit);
  metric_figure(files.emplace_back(path("smoothness")), s, groups, Metric::kSmoothness,
                "Smoothness (mean over successful runs)", length_unit);
  robustness_figure(files.emplace_back(path("robustness")), s, groups);
  return files;
}

}  // namespace physplan::bench
