// SPDX-License-Identifier: BSD-3-Clause
// The scaling report: see scaling.hpp. Sections: the scenes, the table and its lines, the figure.
#include "physplan/bench/scaling.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include <fmt/format.h>

#include "physplan/bench/chart.hpp"
#include "physplan/bench/palette.hpp"
#include "physplan/bench/run_figures.hpp"

namespace physplan::bench {

namespace {

constexpr int kMinSpread = 2;  // the largest N at least this many times the smallest

const metrics::Statistics* time_of(const BenchmarkSummary& s, const std::string& scene,
                                   const std::string& planner) {
  const CellSummary* c = s.find(scene, planner);
  if (c == nullptr || c->stats.at(Metric::kTimeAll).n == 0) return nullptr;
  return &c->stats.at(Metric::kTimeAll);
}

}  // namespace

// --- The scenes -------------------------------------------------------------------------------

std::vector<ScalingScene> scaling_scenes(const BenchmarkSummary& summary,
                                         const std::vector<SceneInfo>& scenes) {
  std::vector<ScalingScene> out;
  std::set<int> counts;
  for (const std::string& name : summary.scenes) {
    const SceneInfo* info = find_scene(scenes, name);
    if (info == nullptr || !info->scene) return {};
    const auto n =
        static_cast<int>(std::count_if(info->scene->bodies.begin(), info->scene->bodies.end(),
                                       [](const auto& b) { return b.movable(); }));
    if (n < 1 || !counts.insert(n).second) return {};
    out.push_back({name, n});
  }
  if (out.size() < 2 || *counts.rbegin() < kMinSpread * *counts.begin()) return {};
  std::sort(out.begin(), out.end(), [](const ScalingScene& a, const ScalingScene& b) {
    return a.movable_bodies < b.movable_bodies;
  });
  return out;
}

// --- The table and its lines ------------------------------------------------------------------

Table scaling_table(const BenchmarkSummary& s, const std::vector<ScalingScene>& scaling) {
  Table t{{"planner", "N movable bodies", "scene", "runs", "success", "95 % CI",
           fmt::format("median time, all runs [s] (capped at {} s)", num(s.time_limit)), "95 % CI"},
          {},
          "lrlrrlrl"};
  for (const std::string& planner : s.planners)
    for (const ScalingScene& point : scaling) {
      const CellSummary* c = s.find(point.scene, planner);
      if (c == nullptr) continue;
      const metrics::Statistics& time = c->stats.at(Metric::kTimeAll);
      t.rows.push_back(
          {planner_label(planner), std::to_string(point.movable_bodies), point.scene,
           std::to_string(c->runs),
           fmt::format("{:.0f} % ({}/{})", 100.0 * c->success.rate, c->successes, c->runs),
           fmt::format("[{:.0f} %, {:.0f} %]", 100.0 * c->success.ci.low,
                       100.0 * c->success.ci.high),
           time.n > 0 ? num(time.median) : kDash, time.n >= 2 ? interval(time.median_ci) : kDash});
    }
  return t;
}

std::vector<std::string> scaling_lines(const BenchmarkSummary& s,
                                       const std::vector<ScalingScene>& scaling) {
  std::vector<std::string> lines;
  const ScalingScene &first = scaling.front(), &last = scaling.back();
  for (const std::string& planner : s.planners) {
    const metrics::Statistics* lo = time_of(s, first.scene, planner);
    const metrics::Statistics* hi = time_of(s, last.scene, planner);
    const CellSummary* c = s.find(kOverall, planner);
    if (lo == nullptr || hi == nullptr || lo->median <= 0.0 || hi->median <= 0.0) {
      lines.push_back(fmt::format("{}: no median time at both N = {} and N = {}",
                                  planner_label(planner), first.movable_bodies,
                                  last.movable_bodies));
      continue;
    }
    const double slope = std::log(hi->median / lo->median) /
                         std::log(static_cast<double>(last.movable_bodies) / first.movable_bodies);
    lines.push_back(fmt::format(
        "{}: the median time went from {} s at N = {} to {} s at N = {}, a log-log slope of {:.2f} "
        "(1: in proportion to N; below 1: sub-linear){}",
        planner_label(planner), num(lo->median), first.movable_bodies, num(hi->median),
        last.movable_bodies, slope,
        c != nullptr && c->successes < c->runs
            ? "; some runs failed and count at the limit, so times near it are lower bounds"
            : ""));
  }
  return lines;
}

// --- The figure -------------------------------------------------------------------------------

void scaling_figure(const std::string& file, const BenchmarkSummary& s,
                    const std::vector<ScalingScene>& scaling) {
  Chart chart(kFigureWidth, kFigureHeight,
              "Time to solve against the number of movable bodies (median over all runs)");
  Svg& svg = chart.svg();
  // The axes: every median and interval end in view, and the limit when a run failed.
  double lo = s.time_limit, hi = 0.0;
  bool failures = false;
  for (const std::string& planner : s.planners)
    for (const ScalingScene& point : scaling) {
      const metrics::Statistics* t = time_of(s, point.scene, planner);
      if (t == nullptr) continue;
      for (double v : {t->median, t->median_ci.low, t->median_ci.high})
        if (v > 0.0) {
          lo = std::min(lo, v);
          hi = std::max(hi, v);
        }
      const CellSummary* c = s.find(point.scene, planner);
      failures = failures || c->successes < c->runs;
    }
  if (hi <= 0.0) hi = s.time_limit;
  if (failures) hi = std::max(hi, s.time_limit);
  const Axis x = Axis::log(scaling.front().movable_bodies, scaling.back().movable_bodies,
                           "movable bodies N, log scale");
  const Axis y = Axis::log(std::min(lo, hi), hi, "median time, all runs [s], log scale");
  Plot plot(svg, kFigurePlot, x, y);
  plot.draw_axes();
  auto y_of = [&](double v) { return plot.y(std::clamp(v, y.low, y.high)); };
  double guide_time = 0.0;  // the lowest median at the smallest N: where the guide starts
  for (const std::string& planner : s.planners) {
    std::vector<std::pair<Real, Real>> medians, band_low, band_high;
    for (const ScalingScene& point : scaling) {
      const metrics::Statistics* t = time_of(s, point.scene, planner);
      if (t == nullptr) continue;
      const double px = plot.x(point.movable_bodies);
      medians.emplace_back(px, y_of(t->median));
      band_low.emplace_back(px, y_of(t->median_ci.low));
      band_high.emplace_back(px, y_of(t->median_ci.high));
      if (point.movable_bodies == scaling.front().movable_bodies && t->median > 0.0)
        guide_time = guide_time > 0.0 ? std::min(guide_time, t->median) : t->median;
    }
    if (medians.empty()) continue;
    const std::string colour = xml_escape(planner_colour(planner));
    if (medians.size() >= 2) {  // the 95 % band: the lows left to right, the highs back
      std::vector<std::pair<Real, Real>> band = band_low;
      band.insert(band.end(), band_high.rbegin(), band_high.rend());
      svg.polygon(band, fmt::format(R"(fill="{}" fill-opacity="0.15" stroke="none" class="band" )"
                                    R"(data-planner="{}")",
                                    colour, xml_escape(planner)));
      svg.polyline(medians, fmt::format(R"(stroke="{}" stroke-width="2" class="median-line" )"
                                        R"(data-planner="{}")",
                                        colour, xml_escape(planner)));
    }
    for (const auto& [px, py] : medians)
      svg.circle(px, py, 3.5,
                 fmt::format(R"(fill="{}" class="median" data-planner="{}")", colour,
                             xml_escape(planner)));
  }
  // A guide: time in proportion to N from the lowest median at the smallest N, up to the top.
  if (guide_time > 0.0) {
    const double n0 = scaling.front().movable_bodies;
    const double n1 = std::min<double>(scaling.back().movable_bodies, n0 * y.high / guide_time);
    svg.line(plot.x(n0), y_of(guide_time), plot.x(n1), y_of(guide_time * n1 / n0),
             R"(stroke="#888" stroke-width="1.2" stroke-dasharray="5,4" class="linear-guide")");
  }
  if (failures) plot.reference_y(s.time_limit, fmt::format("time limit {} s", num(s.time_limit)));
  chart.legend(kLegendX, kFigurePlot.top, planner_legend(s.planners),
               {"dots: median time", "over all runs, a", "failure at the limit;",
                "band: its 95 % CI;", "dashed grey: time", "in proportion to N"});
  chart.save(file);
}

}  // namespace physplan::bench
