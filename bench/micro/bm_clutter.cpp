// SPDX-License-Identifier: BSD-3-Clause
// bm_clutter: what one 0.07 s propagation step costs with N movable bodies of which only a few
// move: the price of a body asleep against one awake.
//
//   ClutterStep/n:N/asleep  PushPropagator::propagate_while_valid on a clutter scene of N free
//                           12-unit cubes (physplan-scene generate: no fixed bodies, no inner
//                           walls, a 300 x 300 room, larger from N = 100 on so that the density
//                           stays that of 100 cubes in it), resting bodies asleep as in planning
//   ClutterStep/n:N/awake   the same with every body simulated at every step
//   ClutterStep/n:N/alone   asleep, on a workload in which only the robot is ever awake (it
//                           touches no cube): the same moving part at every N, so that the
//                           difference between two N is what the sleeping bodies cost
//   ClutterWrite/n:N        World::write_state alone, of the workload's start states in turn
//                           (what a planner does before each propagation)
//
// Each replays one fixed workload per N, grown like a planner's tree (a random node, a random
// control in [-10, 10] N, 10 to 50 steps, seed 7) but only of propagations in which at most 3
// movable bodies are awake at any step: 2000 propagations asleep, fewer awake (where one step
// costs about N times more); built outside the timed loop. per_step divides CPU time by the ODE
// steps computed; `awake` is the mean number of slots ODE integrates a step (the robot included)
// and `awake_max` the most, measured on the workload before timing. Part of physplan-micro:
//   physplan-micro --benchmark_filter='Clutter'
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "bm_support.hpp"
#include "physplan/physics/push_system.hpp"
#include "physplan/physics/scene_generator.hpp"

namespace pp = physplan::physics;
using physplan::Real;
using physplan::bench::Propagation;

namespace {

constexpr std::uint64_t kWorkloadSeed = 7;

const pp::Scene& clutter_scene(int n) {
  static std::map<int, pp::Scene> scenes;
  auto it = scenes.find(n);
  if (it != scenes.end()) return it->second;
  pp::ClutterSettings s;
  s.name = "bm-clutter-" + std::to_string(n);
  const double side = std::max(300.0, std::round(30.0 * std::sqrt(static_cast<double>(n))));
  s.room = {side, side};
  s.cubes = n;
  s.cube_size = {12, 12};
  s.fixed_share = 0.0;
  s.constrained_share = 0.0;
  s.walls = 0;
  s.start = {-0.4 * side, 0.4 * side};
  s.goal = {0.4 * side, -0.4 * side};
  return scenes.emplace(n, pp::parse_scene(pp::generate_clutter(s), s.name)).first->second;
}

// A planner-like workload (bm_support.hpp's grow_workload) kept to the regime measured here:
// a propagation joins it, and its end the tree, only if no step of it has more than
// max_moving movable bodies awake (the robot aside): kMaxMoving, or 0 for `alone`. Grown with
// sleeping on; the asleep and awake variants replay the same propagations.
constexpr int kMaxMoving = 3;
const std::vector<Propagation>& clutter_workload(int n, int propagations,
                                                 int max_moving = kMaxMoving) {
  static std::map<std::tuple<int, int, int>, std::vector<Propagation>> cache;
  const auto key = std::make_tuple(n, propagations, max_moving);
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  pp::PushSystem system(clutter_scene(n));
  pp::World& world = system.world();
  auto few_move = [&world, max_moving](const Propagation& p) {
    world.write_state(p.from);
    if (static_cast<int>(world.awake_slots().size()) > max_moving + 1) return false;
    for (int k = 0; k < p.steps; ++k) {
      if (world.step(p.u[0], p.u[1]) != pp::StepResult::kOk) break;
      if (static_cast<int>(world.awake_slots().size()) > max_moving + 1) return false;
    }
    return true;
  };
  return cache
      .emplace(key, physplan::bench::grow_workload(system, propagations, kWorkloadSeed, few_move))
      .first->second;
}

int propagations_for(int n, bool sleep) {
  if (sleep) return 2000;
  return std::max(10, 2000 * 5 / n);  // an awake step costs about N times one body
}

void run_step(benchmark::State& state, int n, bool sleep, int max_moving = kMaxMoving) {
  pp::Scene scene = clutter_scene(n);
  scene.world.sleep_resting_bodies = sleep;
  const std::vector<Propagation>& work =
      clutter_workload(n, propagations_for(n, sleep), max_moving);
  pp::PushSystem system(scene);
  // Untimed: how many slots ODE integrates per step on this workload.
  double awake = 0.0, awake_max = 0.0, counted = 0.0, still = 0.0;
  for (const Propagation& p : work) {
    system.world().write_state(p.from);
    for (int k = 0; k < p.computed; ++k) {
      if (system.world().step(p.u[0], p.u[1]) == pp::StepResult::kRefused) break;
      const auto a = static_cast<double>(system.world().awake_slots().size());
      for (int slot : system.world().awake_slots()) {
        const dReal* v = dBodyGetLinearVel(system.world().ode_body(slot));
        const dReal* w = dBodyGetAngularVel(system.world().ode_body(slot));
        double fastest = 0.0;
        for (int c = 0; c < 3; ++c) fastest = std::max({fastest, std::fabs(v[c]), std::fabs(w[c])});
        still += slot > 0 && fastest < 1e-3 ? 1.0 : 0.0;
      }
      awake += a;
      awake_max = std::max(awake_max, a);
      counted += 1.0;
    }
  }
  std::vector<Real> to(system.start().size());
  std::int64_t steps = 0;
  for (auto _ : state) {
    for (const Propagation& p : work) {
      const int k = system.propagator().propagate_while_valid(p.from, {p.u, 2}, p.steps, to);
      steps += k + (k < p.steps ? 1 : 0);
      benchmark::DoNotOptimize(to.data());
    }
  }
  state.counters["per_step"] = benchmark::Counter(
      static_cast<double>(steps), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["awake"] = counted > 0 ? awake / counted : 0.0;
  state.counters["awake_max"] = awake_max;
  state.counters["still_awake"] = counted > 0 ? still / counted : 0.0;
  state.counters["bodies"] = static_cast<double>(system.world().slot_count());
}

void run_write(benchmark::State& state, int n) {
  const std::vector<Propagation>& work = clutter_workload(n, propagations_for(n, true));
  pp::PushSystem system(clutter_scene(n));
  std::int64_t writes = 0;
  for (auto _ : state) {
    for (const Propagation& p : work) {
      system.world().write_state(p.from);
      benchmark::DoNotOptimize(system.world().contacts().data());
    }
    writes += static_cast<std::int64_t>(work.size());
  }
  state.counters["per_write"] = benchmark::Counter(
      static_cast<double>(writes), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

int register_all() {
  for (int n : {5, 100, 1000}) {
    const std::string name = "n:" + std::to_string(n);
    benchmark::RegisterBenchmark(("ClutterStep/" + name + "/asleep").c_str(),
                                 [n](benchmark::State& s) { run_step(s, n, true); })
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("ClutterStep/" + name + "/awake").c_str(),
                                 [n](benchmark::State& s) { run_step(s, n, false); })
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("ClutterStep/" + name + "/alone").c_str(),
                                 [n](benchmark::State& s) { run_step(s, n, true, 0); })
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("ClutterWrite/" + name).c_str(), [n](benchmark::State& s) {
      run_write(s, n);
    })->Unit(benchmark::kMillisecond);
  }
  return 0;
}

// physplan-micro links benchmark_main: register at static initialisation.
const int kRegistered = register_all();

}  // namespace
