// SPDX-License-Identifier: BSD-3-Clause
// The point mass (lib/systems/point_mass.hpp) and RRT on it (planners/rrt.hpp), on both scenes.
//
//   PointMassPropagate/<scene>/steps:<k>   one propagate_while_valid() call of k steps, through
//                                          the Propagator interface as planners call it;
//                                          per_step is the time of one step
//   PlannerClock/steady_clock_now          one Clock::now(): Planner::step() and propagate()
//                                          read the clock 4 times an iteration for the counters
//   RrtSolve/<scene>/<nearest>             solve() from scratch, seeds 1..8, budget 50000
//                                          iterations each; iter/s over the whole solve, and the
//                                          planner's own counters (outside_prop = share of
//                                          step() time outside the propagator)
//   RrtStep/<scene>/nodes:<n>              a planner warmed to n nodes, then n/10 step() calls
//                                          timed (the tree grows by under 10 %); the goal is
//                                          moved out of reach and goal_bias = 0 so it never
//                                          stops; allocs = heap allocations per step()
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "common.hpp"
#include "heap_counter.hpp"
#include "physplan/planners/rrt.hpp"
#include "physplan/rng.hpp"
#include "physplan/systems/point_mass.hpp"

namespace {

using physplan::Real;
using physplan::point_mass::PointMassSystem;

constexpr int kPoolSize = 1024;  // (state, control) pairs, cycled (a power of two)

// Start states and controls from which `steps` steps all stay valid, so that every timed call
// does exactly `steps` steps.
struct PropagationInputs {
  std::vector<Real> states, controls;
};
PropagationInputs valid_inputs(PointMassSystem& system, int steps) {
  physplan::Rng rng(11);
  PropagationInputs in;
  std::vector<Real> x(4), u(2), to(4);
  while (in.states.size() < 4 * static_cast<std::size_t>(kPoolSize)) {
    const auto& s = system.scene();
    x = {rng.uniform(s.x_min, s.x_max), rng.uniform(s.y_min, s.y_max),
         rng.uniform(-0.5 * s.max_speed, 0.5 * s.max_speed),
         rng.uniform(-0.5 * s.max_speed, 0.5 * s.max_speed)};
    system.control_space().sample_uniform(rng, u);
    if (!system.propagator().is_valid(x)) continue;
    if (system.propagator().propagate_while_valid(x, u, steps, to) != steps) continue;
    in.states.insert(in.states.end(), x.begin(), x.end());
    in.controls.insert(in.controls.end(), u.begin(), u.end());
  }
  return in;
}

void BM_PointMassPropagate(benchmark::State& state, const std::string& scene) {
  const int steps = static_cast<int>(state.range(0));
  PointMassSystem system(physplan::point_mass::scene_by_name(scene));
  const PropagationInputs in = valid_inputs(system, steps);
  physplan::Propagator& propagator = system.propagator();  // virtual calls, as planners make them
  std::vector<Real> to(4);

  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(propagator.propagate_while_valid(
        {in.states.data() + 4 * i, 4}, {in.controls.data() + 2 * i, 2}, steps, to));
    benchmark::ClobberMemory();
    i = (i + 1) & (kPoolSize - 1);
  }
  state.SetItemsProcessed(state.iterations() * steps);
  state.counters["per_step"] = physplan::bench::time_per_item(steps);
}

void BM_SteadyClockNow(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(std::chrono::steady_clock::now());
  state.SetItemsProcessed(state.iterations());
}

// Sums of the planner's counters over several runs.
struct RunTotals {
  double iterations = 0, nodes = 0, solved = 0, runs = 0, propagate_seconds = 0, total_seconds = 0;
  void add(const physplan::PlannerResult& r) {
    iterations += static_cast<double>(r.counters.iterations);
    nodes += static_cast<double>(r.counters.tree_size);
    solved += r.solved() ? 1.0 : 0.0;
    runs += 1.0;
    propagate_seconds += r.counters.propagate_seconds;
    total_seconds += r.counters.total_seconds;
  }
};

constexpr int kSeeds = 8;
constexpr std::int64_t kSolveBudget = 50000;

void BM_RrtSolve(benchmark::State& state, const std::string& scene, physplan::NearestKind nearest) {
  PointMassSystem system(physplan::point_mass::scene_by_name(scene));
  physplan::Rrt rrt(system.problem(), {.nearest = nearest});

  RunTotals totals;
  for (auto _ : state) {
    for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
      rrt.reseed(seed);
      rrt.clear();
      const physplan::PlannerResult r = rrt.solve({.max_iterations = kSolveBudget});
      benchmark::DoNotOptimize(r.path.steps.data());
      totals.add(r);
    }
  }
  state.counters["iter/s"] = benchmark::Counter(totals.iterations, benchmark::Counter::kIsRate);
  state.counters["per_iter"] = benchmark::Counter(
      totals.iterations, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["iters"] = totals.iterations / totals.runs;  // mean per solve
  state.counters["nodes"] = totals.nodes / totals.runs;
  state.counters["solved"] = totals.solved / totals.runs;
  state.counters["outside_prop"] = 1.0 - totals.propagate_seconds / totals.total_seconds;
}

void BM_RrtStep(benchmark::State& state, const std::string& scene) {
  const std::int64_t nodes = state.range(0);
  PointMassSystem system(physplan::point_mass::scene_by_name(scene));
  // The same problem with the goal out of the room: step() never stops.
  const physplan::BallGoal unreachable({0, 1}, {100.0, 100.0}, 0.5, {0, 1}, 4);
  physplan::Problem problem = system.problem();
  problem.goal = &unreachable;
  physplan::Rrt rrt(problem, {.goal_bias = 0.0});
  for (std::int64_t i = 0; i < 20 * nodes && rrt.tree().size() < nodes; ++i) rrt.step();

  const physplan::Counters c0 = rrt.counters();
  const auto h0 = physplan::bench::heap_counts();
  for (auto _ : state) benchmark::DoNotOptimize(rrt.step());
  const auto h1 = physplan::bench::heap_counts();
  const physplan::Counters& c1 = rrt.counters();

  const auto steps = static_cast<double>(state.iterations());
  state.counters["iter/s"] = benchmark::Counter(steps, benchmark::Counter::kIsRate);
  state.counters["allocs"] = static_cast<double>(h1.allocations - h0.allocations) / steps;
  state.counters["outside_prop"] =
      1.0 - (c1.propagate_seconds - c0.propagate_seconds) / (c1.total_seconds - c0.total_seconds);
  state.counters["nodes_end"] = static_cast<double>(rrt.tree().size());
}

void register_rrt_step(const char* scene) {
  for (std::int64_t nodes : {10000, 100000}) {
    benchmark::RegisterBenchmark(("RrtStep/" + std::string(scene)).c_str(), BM_RrtStep, scene)
        ->ArgName("nodes")
        ->Arg(nodes)
        ->Iterations(nodes / 10)
        ->Unit(benchmark::kMicrosecond);
  }
}

const char* const kScenes[] = {"open_field", "narrow_passage"};

const int kRegistered = [] {
  for (const char* scene : kScenes) register_rrt_step(scene);
  for (const std::string scene : kScenes)
    benchmark::RegisterBenchmark(("PointMassPropagate/" + scene).c_str(), BM_PointMassPropagate,
                                 scene)
        ->ArgName("steps")
        ->Arg(1)
        ->Arg(10);
  benchmark::RegisterBenchmark("PlannerClock/steady_clock_now", BM_SteadyClockNow);
  for (const std::string scene : kScenes)
    for (const auto& [kind, name] : {std::pair{physplan::NearestKind::kKdTree, "kdtree"},
                                     std::pair{physplan::NearestKind::kLinear, "linear"}})
      benchmark::RegisterBenchmark(("RrtSolve/" + scene + "/" + name).c_str(), BM_RrtSolve, scene,
                                   kind)
          ->Unit(benchmark::kMillisecond);
  return 0;
}();

}  // namespace
