// SPDX-License-Identifier: BSD-3-Clause
// The paper's metrics (metrics/include/physplan/metrics/metrics.hpp) on long re-simulated
// trajectories, against the number of propagation steps.
//
//   Metric/<metric>/steps:<n>  one evaluation of action, power, smoothness, duration,
//                              path_length, or summarise (all five) on a trajectory of n steps
//
// The trajectory is synthetic and built before the timed loop: a point mass of 1 kg pushed by a
// random force in [-10, 10] N per axis, held for 10 to 50 steps of 0.07 s (the paper scenes'
// control durations), integrated exactly; n from 1e4 to 1e6 steps (a paper-scene solution is a
// few hundred to a few thousand). items_per_second counts steps. duration is O(1); power reads
// only the ends of the segments (one every 30 steps on average: O(n / 30)); action and
// path_length take a hypot per step, smoothness a third difference per step.
#include <benchmark/benchmark.h>

#include <string>
#include <utility>
#include <vector>

#include "physplan/metrics/metrics.hpp"
#include "physplan/rng.hpp"

namespace pm = physplan::metrics;
using physplan::Real;

namespace {

constexpr Real kDt = 0.07;  // the paper scenes' propagation step [s]

pm::Trajectory make_trajectory(int steps) {
  physplan::Rng rng(41);
  pm::Trajectory t;
  t.dt = kDt;
  Real x = 0.0, y = 0.0, vx = 0.0, vy = 0.0, fx = 0.0, fy = 0.0;
  t.x.push_back(x);
  t.y.push_back(y);
  for (int k = 0, left = 0; k < steps; ++k, --left) {
    if (left == 0) {  // a new segment: a new force for 10 to 50 steps
      left = static_cast<int>(rng.uniform_int(10, 50));
      fx = rng.uniform(-10.0, 10.0);
      fy = rng.uniform(-10.0, 10.0);
      t.segment_begin.push_back(k);
    }
    x += vx * kDt + 0.5 * fx * kDt * kDt;
    y += vy * kDt + 0.5 * fy * kDt * kDt;
    vx += fx * kDt;
    vy += fy * kDt;
    t.x.push_back(x);
    t.y.push_back(y);
    t.fx.push_back(fx);
    t.fy.push_back(fy);
    t.segment.push_back(static_cast<int>(t.segment_begin.size()) - 1);
  }
  t.segment_begin.push_back(steps);
  return t;
}

const pm::Trajectory& trajectory(int steps) {
  static std::vector<std::pair<int, pm::Trajectory>> cache;
  for (const auto& [n, t] : cache)
    if (n == steps) return t;
  cache.emplace_back(steps, make_trajectory(steps));
  return cache.back().second;
}

template <typename Metric>
void BM_Metric(benchmark::State& state, Metric metric) {
  const int steps = static_cast<int>(state.range(0));
  const pm::Trajectory& t = trajectory(steps);
  for (auto _ : state) benchmark::DoNotOptimize(metric(t));
  state.SetItemsProcessed(state.iterations() * steps);
  state.SetComplexityN(steps);
  state.counters["segments"] = static_cast<double>(t.segments());
}

template <typename Metric>
void register_metric(const char* name, Metric metric, benchmark::BigO complexity) {
  benchmark::RegisterBenchmark((std::string("Metric/") + name).c_str(), BM_Metric<Metric>, metric)
      ->ArgName("steps")
      ->RangeMultiplier(10)
      ->Range(10000, 1000000)
      ->Unit(benchmark::kMicrosecond)
      ->Complexity(complexity);
}

const int kRegistered = [] {
  register_metric("action", pm::action, benchmark::oN);
  register_metric("power", pm::power, benchmark::oN);
  register_metric("smoothness", pm::smoothness, benchmark::oN);
  register_metric("duration", pm::duration, benchmark::o1);
  register_metric("path_length", pm::path_length, benchmark::oN);
  register_metric("summarise", pm::summarise, benchmark::oN);
  return 0;
}();

}  // namespace
