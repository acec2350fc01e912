// SPDX-License-Identifier: BSD-3-Clause
// The best cost over time across runs: see cost_over_time.hpp.
#include "physplan/bench/cost_over_time.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "physplan/cost.hpp"

namespace physplan::bench {

ObjectiveInfo objective_info(const std::string& objective) {
  switch (parse_objective(objective, "objective")) {
    case Objective::kDuration: return {"duration", "s"};
    case Objective::kPathLength: return {"path length", "L"};
    case Objective::kAction: return {"action", "N s L"};
    case Objective::kSmoothness: return {"smoothness", "L²/s⁵"};
    case Objective::kWork: return {"work", "N L"};
  }
  return {objective, ""};
}

double best_cost_at(const RunRecord& run, double t) {
  double cost = std::numeric_limits<double>::infinity();
  for (const RunRecord::CostSample& s : run.best_cost)
    if (s.seconds <= t) cost = std::min(cost, s.cost);
  return cost;
}

std::vector<double> best_costs_at(const std::vector<const RunRecord*>& runs, double t) {
  std::vector<double> costs;
  costs.reserve(runs.size());
  for (const RunRecord* r : runs) costs.push_back(best_cost_at(*r, t));
  return costs;
}

std::vector<double> cost_checkpoints(double time_limit) {
  std::vector<double> times;
  for (double t : {1.0, 10.0, 60.0})
    if (t < time_limit) times.push_back(t);
  times.push_back(time_limit);
  return times;
}

CostAt cost_at(const std::vector<const RunRecord*>& runs, double t) {
  CostAt c;
  c.t = t;
  c.runs = static_cast<int>(runs.size());
  if (runs.empty()) return c;
  const std::vector<double> costs = best_costs_at(runs, t);
  c.solved = static_cast<int>(
      std::count_if(costs.begin(), costs.end(), [](double v) { return std::isfinite(v); }));
  c.median = metrics::median_with_infinities(costs);
  return c;
}

std::vector<CostAt> cost_curve(const std::vector<const RunRecord*>& runs, double from, double to,
                               int count) {
  std::vector<double> times;
  times.reserve(static_cast<std::size_t>(std::max(count, 0)));
  for (int i = 0; i < count; ++i)
    times.push_back(from *
                    std::pow(to / from, count > 1 ? static_cast<double>(i) / (count - 1) : 1.0));
  for (const RunRecord* r : runs)
    for (const RunRecord::CostSample& s : r->best_cost)
      if (s.seconds >= from && s.seconds <= to) times.push_back(s.seconds);
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  std::vector<CostAt> curve;
  curve.reserve(times.size());
  for (double t : times) curve.push_back(cost_at(runs, t));
  return curve;
}

}  // namespace physplan::bench
