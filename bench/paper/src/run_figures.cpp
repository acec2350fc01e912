// SPDX-License-Identifier: BSD-3-Clause
// The figures of every run: see run_figures.hpp. Sections: the time distribution, success over
// time.
#include "physplan/bench/run_figures.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "physplan/bench/cost_over_time.hpp"
#include "physplan/bench/format.hpp"
#include "physplan/bench/palette.hpp"

namespace physplan::bench {

namespace {

constexpr double kGolden = 0.6180339887498949;  // spreads the dots of a strip evenly
constexpr double kPanelGap = 70.0;              // between two panels of success over time

// The positive times of `runs` (capped at the limit) and of their successes.
std::pair<double, double> time_range(const std::vector<RunRecord>& records, double time_limit) {
  double lo = time_limit, hi = 0.0;
  for (const RunRecord& r : records) {
    const double t = *metric_value(r, Metric::kTimeAll, time_limit);  // unfinished: the limit
    if (t <= 0.0) continue;
    lo = std::min(lo, t);
    hi = std::max(hi, t);
  }
  return {std::min(lo, hi > 0.0 ? hi : time_limit), hi > 0.0 ? hi : time_limit};
}

std::string colour_of(const std::string& planner) { return xml_escape(planner_colour(planner)); }

// Panels in two columns, each 190 px high, under the title: the figure's height, and the area
// of panel p.
struct Panels {
  static constexpr std::size_t kColumns = 2;
  static constexpr double kPanelHeight = 190.0, kTopMargin = 50.0, kBottomMargin = 10.0;
  std::size_t count;
  double height() const {
    const std::size_t rows = (count + kColumns - 1) / kColumns;
    return kTopMargin + static_cast<double>(rows) * kPanelHeight + kBottomMargin;
  }
  double legend_top() const { return height() - kTopMargin - 18.0; }
  Area area(std::size_t p) const {
    const double width = (kFigurePlot.right - kFigurePlot.left + kPanelGap) / kColumns;
    const double left = kFigurePlot.left + static_cast<double>(p % kColumns) * width;
    const std::size_t row = p / kColumns;
    const double top = height() - kTopMargin - static_cast<double>(row) * kPanelHeight;
    return {left, top - kPanelHeight + 55.0, left + width - kPanelGap, top - 18.0};
  }
};

}  // namespace

bool limit_matters(const std::vector<RunRecord>& records, double slowest, double time_limit) {
  constexpr double kNearLimit = 0.1;  // within a decade
  return slowest >= kNearLimit * time_limit ||
         std::any_of(records.begin(), records.end(), [](const RunRecord& r) { return !r.success; });
}

std::vector<LegendEntry> planner_legend(const std::vector<std::string>& planners) {
  std::vector<LegendEntry> entries;
  entries.reserve(planners.size());
  for (const std::string& p : planners) entries.push_back({planner_label(p), planner_colour(p)});
  return entries;
}

// --- The time distribution --------------------------------------------------------------------

void time_distribution_figure(const std::string& file, const BenchmarkSummary& s,
                              const std::vector<RunRecord>& records) {
  Chart chart(kFigureWidth, kFigureHeight, "Planning time of every run, per scene and planner");
  Svg& svg = chart.svg();
  const auto [lo, hi] = time_range(records, s.time_limit);
  const bool failures =
      std::any_of(records.begin(), records.end(), [](const RunRecord& r) { return !r.success; });
  const bool show_limit = limit_matters(records, hi, s.time_limit);
  Plot plot(svg, kFigurePlot, Axis::categories_of(s.scenes),
            Axis::log(lo, show_limit ? s.time_limit : hi, "planning time [s], log scale"));
  plot.draw_axes();
  for (std::size_t g = 0; g < s.scenes.size(); ++g)
    for (std::size_t i = 0; i < s.planners.size(); ++i) {
      const std::vector<const RunRecord*> runs = runs_of(records, s.scenes[g], s.planners[i]);
      if (runs.empty()) continue;
      const std::vector<double> times = values_of(runs, Metric::kTimeAll, s.time_limit);
      const auto [left, slot] = category_slot(g, i, s.planners.size());
      const double x0 = plot.x(left + 0.15 * slot), x1 = plot.x(left + 0.85 * slot);
      const double centre = 0.5 * (x0 + x1);
      const std::string colour = colour_of(s.planners[i]);
      // The box: quartiles, the median, whiskers to the extremes.
      const double q1 = plot.y(metrics::quantile(times, 0.25));
      const double q3 = plot.y(metrics::quantile(times, 0.75));
      const double median = plot.y(metrics::quantile(times, 0.5));
      const double low = plot.y(*std::min_element(times.begin(), times.end()));
      const double high = plot.y(*std::max_element(times.begin(), times.end()));
      const std::string edge = fmt::format(R"(stroke="{}" stroke-width="1.2")", colour);
      svg.line(centre, low, centre, q1, edge);
      svg.line(centre, q3, centre, high, edge);
      svg.line(centre - 0.25 * (x1 - x0), low, centre + 0.25 * (x1 - x0), low, edge);
      svg.line(centre - 0.25 * (x1 - x0), high, centre + 0.25 * (x1 - x0), high, edge);
      svg.rect(x0, q1, x1, q3,
               fmt::format(R"(fill="{}" fill-opacity="0.18" {} class="box" data-group="{}" )"
                           R"(data-planner="{}" data-runs="{}")",
                           colour, edge, xml_escape(s.scenes[g]), xml_escape(s.planners[i]),
                           runs.size()));
      svg.line(x0, median, x1, median, fmt::format(R"(stroke="{}" stroke-width="2.5")", colour));
      // The runs: dots spread across the box, failures hollow.
      for (std::size_t k = 0; k < runs.size(); ++k) {
        const double spread = std::fmod(static_cast<double>(k) * kGolden, 1.0) - 0.5;
        const double x = centre + 0.6 * spread * (x1 - x0);
        const double y = plot.y(times[k]);
        svg.circle(x, y, 2.2,
                   runs[k]->success
                       ? fmt::format(R"(fill="{}" fill-opacity="0.8" class="run")", colour)
                       : R"(fill="white" stroke="#b22" stroke-width="1.2" class="run failed")");
      }
    }
  if (show_limit) plot.reference_y(s.time_limit, fmt::format("time limit {} s", num(s.time_limit)));
  chart.legend(kLegendX, kFigurePlot.top, planner_legend(s.planners),
               {"box: quartiles, median;", "whiskers: fastest, slowest;", "dots: every run",
                failures ? "hollow: failed (at the limit)" : "every run succeeded",
                fmt::format("time limit {} s", num(s.time_limit))});
  chart.save(file);
}

// --- Success over time ------------------------------------------------------------------------

void success_over_time_figure(const std::string& file, const BenchmarkSummary& s,
                              const std::vector<RunRecord>& records) {
  std::vector<std::string> panels = s.scenes;
  panels.push_back(kOverall);
  const Panels layout{panels.size()};
  Chart chart(kFigureWidth, layout.height(),
              "Success against time: the share of runs solved by time t");
  Svg& svg = chart.svg();
  // Every panel spans the same times: from the fastest success's decade to the limit, or to
  // the slowest run's decade when every run succeeded well before the limit.
  double fastest = s.time_limit, slowest = 0.0;
  for (const RunRecord& r : records)
    if (r.success && r.time > 0.0) {
      fastest = std::min(fastest, r.time);
      slowest = std::max(slowest, r.time);
    }
  const bool to_limit = limit_matters(records, slowest, s.time_limit);
  const double end = to_limit ? s.time_limit : slowest;
  const Axis x =
      Axis::log(fastest < end ? fastest : 0.01 * end, end, "time [s], log scale", !to_limit);
  for (std::size_t p = 0; p < panels.size(); ++p) {
    Plot plot(svg, layout.area(p), x, Axis::linear(0.0, 100.0, "solved [%]", 0.0, 100.0));
    plot.draw_axes(panels[p]);
    for (const std::string& planner : s.planners) {
      const std::vector<const RunRecord*> runs = runs_of(records, panels[p], planner);
      if (runs.empty()) continue;
      std::vector<double> solved;
      for (const RunRecord* r : runs)
        if (r->success) solved.push_back(std::clamp(r->time, x.low, x.high));
      std::sort(solved.begin(), solved.end());
      // A step line: flat until each success, then up by one run's share.
      std::vector<std::pair<Real, Real>> points{{plot.x(x.low), plot.y(0.0)}};
      for (std::size_t k = 0; k < solved.size(); ++k) {
        const double share = 100.0 * static_cast<double>(k) / static_cast<double>(runs.size());
        points.emplace_back(plot.x(solved[k]), plot.y(share));
        points.emplace_back(plot.x(solved[k]),
                            plot.y(share + 100.0 / static_cast<double>(runs.size())));
      }
      const double final_share =
          100.0 * static_cast<double>(solved.size()) / static_cast<double>(runs.size());
      points.emplace_back(plot.x(x.high), plot.y(final_share));
      svg.polyline(points, fmt::format(R"(stroke="{}" stroke-width="2" class="success-curve" )"
                                       R"(data-group="{}" data-planner="{}" data-final="{}")",
                                       colour_of(planner), xml_escape(panels[p]),
                                       xml_escape(planner), exact_number(final_share)));
    }
    if (to_limit) plot.reference_x(s.time_limit, "limit " + num(s.time_limit) + " s");
  }
  const std::string limit = fmt::format("time limit {} s", num(s.time_limit));
  chart.legend(kLegendX, layout.legend_top(), planner_legend(s.planners),
               {"below 100 % at the right:", "some runs failed;",
                to_limit ? limit : limit + ": every run", to_limit ? "" : "solved long before"});
  chart.save(file);
}

// --- Best cost over time ----------------------------------------------------------------------

namespace {

constexpr int kCurveTimes = 160;  // times per curve, spread on the log axis (and every sample's)

// One planner's median curve and band in a panel: step lines, held from each time to the next,
// drawn where the median is finite; the band's upper end cut at the plot's top.
void draw_cost_curve(Svg& svg, const Plot& plot, const std::vector<CostAt>& curve,
                     const std::string& planner, const std::string& scene) {
  const Axis& y = plot.y_axis();
  const auto clip = [&](double v) { return plot.y(std::min(v, y.high)); };
  for (std::size_t begin = 0; begin < curve.size();) {
    if (!std::isfinite(curve[begin].median.median)) {
      ++begin;
      continue;
    }
    std::size_t end = begin;
    while (end < curve.size() && std::isfinite(curve[end].median.median)) ++end;
    std::vector<std::pair<Real, Real>> median, upper, lower;
    for (std::size_t i = begin; i < end; ++i) {
      const double x0 = plot.x(curve[i].t);
      const double x1 = plot.x(i + 1 < curve.size() ? curve[i + 1].t : plot.x_axis().high);
      const CostAt& c = curve[i];
      median.insert(median.end(), {{x0, clip(c.median.median)}, {x1, clip(c.median.median)}});
      upper.insert(upper.end(), {{x0, clip(c.median.ci.high)}, {x1, clip(c.median.ci.high)}});
      lower.insert(lower.end(), {{x0, clip(c.median.ci.low)}, {x1, clip(c.median.ci.low)}});
    }
    upper.insert(upper.end(), lower.rbegin(), lower.rend());
    svg.polygon(upper, fmt::format(R"(fill="{}" fill-opacity="0.16" stroke="none" class="band")",
                                   colour_of(planner)));
    svg.polyline(median, fmt::format(R"(stroke="{}" stroke-width="2" class="cost-curve" )"
                                     R"(data-group="{}" data-planner="{}" data-final="{}")",
                                     colour_of(planner), xml_escape(scene), xml_escape(planner),
                                     exact_number(curve[end - 1].median.median)));
    begin = end;
  }
}

}  // namespace

void cost_over_time_figure(const std::string& file, const BenchmarkSummary& s,
                           const std::vector<RunRecord>& records, const std::string& length_unit) {
  const Panels layout{s.scenes.size()};
  const ObjectiveInfo info = objective_info(s.objective);
  Chart chart(kFigureWidth, layout.height(),
              "Best " + info.title + " against time: median over the runs, 95 % band");
  Svg& svg = chart.svg();
  // Every panel spans the same times: from the first solution's decade to the limit.
  double first = s.time_limit;
  for (const RunRecord& r : records)
    for (const RunRecord::CostSample& c : r.best_cost)
      if (c.seconds > 0.0) first = std::min(first, c.seconds);
  const Axis x = Axis::log(first < s.time_limit ? first : 0.01 * s.time_limit, s.time_limit,
                           "planning time [s], log scale", false);
  for (std::size_t p = 0; p < s.scenes.size(); ++p) {
    std::vector<std::pair<std::string, std::vector<CostAt>>> curves;
    double high = 0.0;  // the largest finite median: the axis ends above it
    for (const std::string& planner : s.planners) {
      const std::vector<const RunRecord*> runs = runs_of(records, s.scenes[p], planner);
      if (runs.empty()) continue;
      curves.emplace_back(planner, cost_curve(runs, x.low, x.high, kCurveTimes));
      for (const CostAt& c : curves.back().second)
        if (std::isfinite(c.median.median)) high = std::max(high, c.median.median);
    }
    const Axis y =
        Axis::linear(0.0, high > 0.0 ? high : 1.0,
                     "best " + info.title + " [" + with_unit(info.unit, length_unit) + "]", 0.25);
    Plot plot(svg, layout.area(p), x, y);
    plot.draw_axes(s.scenes[p]);
    for (const auto& [planner, curve] : curves)
      draw_cost_curve(svg, plot, curve, planner, s.scenes[p]);
    if (high == 0.0)
      svg.text(layout.area(p).left + 10.0, layout.area(p).top - 20.0, "no run solved by the limit",
               11, R"(fill="#555" class="note")");
  }
  chart.legend(kLegendX, layout.legend_top(), planner_legend(s.planners),
               {"line: the median best", "cost over every run,", "a run without one yet",
                "counted as infinite;", "band: its 95 % CI", "(cut at the top)",
                fmt::format("time limit {} s", num(s.time_limit))});
  chart.save(file);
}

}  // namespace physplan::bench
