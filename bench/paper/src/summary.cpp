// SPDX-License-Identifier: BSD-3-Clause
// The report's numbers: see summary.hpp.
#include "physplan/bench/summary.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>

namespace physplan::bench {

// --- Metrics ----------------------------------------------------------------------------------

const std::vector<MetricInfo>& metric_infos() {
  static const std::vector<MetricInfo> kInfos{
      {Metric::kTimeAll, "time_all", "time, all runs", "s", "is faster than"},
      {Metric::kTime, "time", "planning time", "s", "is faster than"},
      {Metric::kAction, "action", "action", "N s L", "needs less action than"},
      {Metric::kPower, "power", "power", "N L/s", "needs less power than"},
      {Metric::kSmoothness, "smoothness", "smoothness", "L²/s⁵", "is smoother than"},
      {Metric::kDuration, "duration", "duration", "s", "gives shorter trajectories than"},
      {Metric::kPathLength, "path_length", "path length", "L", "gives shorter paths than"},
  };
  return kInfos;
}

const MetricInfo& robustness_info() {
  static const MetricInfo kInfo{Metric::kRobustness, "robustness", "robust success", "%",
                                "is less robust than"};
  return kInfo;
}

const MetricInfo& metric_info(Metric metric) {
  if (metric == Metric::kRobustness) return robustness_info();
  for (const MetricInfo& info : metric_infos())
    if (info.metric == metric) return info;
  throw std::logic_error("metric_info: unknown metric");
}

std::optional<double> metric_value(const RunRecord& run, Metric metric, double time_limit) {
  switch (metric) {
    case Metric::kTimeAll:  // a run that did not finish counts as one that ran out of time
      return run.finished() ? std::min(run.time, time_limit) : time_limit;
    case Metric::kTime: return run.time;
    case Metric::kAction: return run.action;
    case Metric::kPower: return run.power;
    case Metric::kSmoothness: return run.smoothness;
    case Metric::kDuration: return run.duration;
    case Metric::kPathLength: return run.path_length;
    case Metric::kRobustness:
      if (!run.robust_success) return std::nullopt;
      return 100.0 * *run.robust_success;
  }
  return std::nullopt;
}

// --- Summarise ----------------------------------------------------------------------------------

using Runs = std::vector<const RunRecord*>;

std::vector<double> values_of(const Runs& runs, Metric metric, double time_limit) {
  std::vector<double> values;
  for (const RunRecord* r : runs) {
    if (metric != Metric::kTimeAll && !r->success) continue;  // metrics: successful runs only
    if (const auto v = metric_value(*r, metric, time_limit)) values.push_back(*v);
  }
  return values;
}

Runs runs_of(const std::vector<RunRecord>& records, const std::string& scene,
             const std::string& planner) {
  Runs runs;
  for (const RunRecord& r : records)
    if ((scene == kOverall || r.scene == scene) && r.planner == planner) runs.push_back(&r);
  return runs;
}

std::vector<std::string> counter_names(const std::vector<RunRecord>& records,
                                       std::map<std::string, std::int64_t> RunRecord::*counter) {
  std::set<std::string> names;
  for (const RunRecord& r : records)
    for (const auto& entry : r.*counter) names.insert(entry.first);
  return {names.begin(), names.end()};
}

std::string counter_text(const std::map<std::string, std::int64_t>& counter,
                         const std::string& name) {
  const auto it = counter.find(name);
  return std::to_string(it == counter.end() ? 0 : it->second);
}

namespace {

CellSummary summarise_cell(const std::string& scene, const std::string& planner, const Runs& runs,
                           double time_limit) {
  CellSummary c;
  c.scene = scene;
  c.planner = planner;
  c.runs = static_cast<int>(runs.size());
  double planning = 0.0, outside = 0.0;
  for (const RunRecord* r : runs) {
    if (r->success) {
      ++c.successes;
      if (c.first_success < 0 || r->run < c.first_success) c.first_success = r->run;
    }
    if (r->status == "exact") ++c.exact;
    if (r->status == "approximate") ++c.approximate;
    planning += r->propagate_seconds + r->other_seconds;
    outside += r->other_seconds;
    c.steps_checked += r->steps_checked;
    for (const auto& [name, n] : r->rule_rejections) c.rule_rejections[name] += n;
    for (const auto& [name, n] : r->physics_stops) c.physics_stops[name] += n;
  }
  if (scene == kOverall) c.first_success = -1;  // run indices repeat across scenes
  c.success = metrics::success_rate(c.successes, c.runs);
  for (const MetricInfo& info : metric_infos())
    c.stats[info.metric] = metrics::describe(values_of(runs, info.metric, time_limit));
  // A share's t interval may pass 0 or 100 %: cut here, once, for the table and the figure.
  metrics::Statistics& robust = c.stats[Metric::kRobustness] =
      metrics::describe(values_of(runs, Metric::kRobustness, time_limit));
  robust.mean_ci = {std::max(robust.mean_ci.low, 0.0), std::min(robust.mean_ci.high, 100.0)};
  if (planning > 0.0) c.outside_propagation = outside / planning;
  return c;
}

void append_unique(std::vector<std::string>& list, const std::string& name) {
  if (std::find(list.begin(), list.end(), name) == list.end()) list.push_back(name);
}

}  // namespace

const CellSummary* BenchmarkSummary::find(const std::string& scene,
                                          const std::string& planner) const {
  for (const CellSummary& c : cells)
    if (c.scene == scene && c.planner == planner) return &c;
  return nullptr;
}

BenchmarkSummary summarise(const Config& config, const std::vector<RunRecord>& records) {
  BenchmarkSummary s;
  s.time_limit = config.time_limit;
  s.objective = config.objective;
  // The config's order, then any other name of the records; names without a record left out.
  auto recorded = [&](auto member, const std::string& name) {
    return std::any_of(records.begin(), records.end(),
                       [&](const RunRecord& r) { return r.*member == name; });
  };
  for (const SceneRef& scene : config.scenes)
    if (recorded(&RunRecord::scene, scene.name)) append_unique(s.scenes, scene.name);
  for (const std::string& planner : config.planners)
    if (recorded(&RunRecord::planner, planner)) append_unique(s.planners, planner);
  for (const RunRecord& r : records) {
    append_unique(s.scenes, r.scene);
    append_unique(s.planners, r.planner);
  }
  for (const std::string& scene : s.scenes)
    for (const std::string& planner : s.planners) {
      const Runs runs = runs_of(records, scene, planner);
      if (!runs.empty()) s.cells.push_back(summarise_cell(scene, planner, runs, s.time_limit));
    }
  for (const std::string& planner : s.planners) {
    const Runs runs = runs_of(records, kOverall, planner);
    if (!runs.empty()) s.cells.push_back(summarise_cell(kOverall, planner, runs, s.time_limit));
  }
  return s;
}

}  // namespace physplan::bench
