// SPDX-License-Identifier: BSD-3-Clause
// bm_physics: what one 0.07 s propagation step of the push world costs, per paper scene.
//
//   PushPropagate/<scene>       physplan's propagator (FCL contacts, dWorldStep, all checks),
//                               resting bodies asleep as in planning (world.sleep_resting_bodies)
//   PushPropagateAwake/<scene>  the same with every body simulated at every step
//   PushPropagateDeadline/<scene>  PushPropagate handed a deadline that never comes: the price
//                               of the clock read before every ODE step that a planner's
//                               solve(max_seconds) costs
//   OdeFloor/<scene>            the floor: the same bodies stepped by ODE alone, with its own
//                               collider (dSpaceCollide + dWorldStep, box-plane and box-box giving
//                               up to 4 contacts per pair), no state checks, no quaternion care
//
// All replay one fixed workload per scene: 2000 propagations grown like a planner's tree
// (a random node, a random control in [-10, 10] N, 10 to 50 steps, seed 7), built outside the
// timed loop. One timed iteration is the whole workload; per_step divides its CPU time by the
// ODE steps computed (including the step that ended a propagation early). Part of
// physplan-micro:  physplan-micro --benchmark_filter='Push|OdeFloor'
#include <benchmark/benchmark.h>

#include <chrono>
#include <string>
#include <vector>

#include "bm_support.hpp"
#include "physplan/physics/push_system.hpp"

namespace pp = physplan::physics;
using physplan::Real;
using physplan::bench::OdeOnlyWorld;
using physplan::bench::paper_scene;
using physplan::bench::Propagation;
using physplan::bench::workload;

namespace {

void run_propagator(benchmark::State& state, const std::string& name, bool sleep,
                    bool deadline = false) {
  pp::Scene scene = paper_scene(name);
  scene.world.sleep_resting_bodies = sleep;
  const std::vector<Propagation>& work = workload(name);
  pp::PushSystem system(scene);
  std::vector<Real> to(system.start().size());
  const physplan::Deadline never;
  const physplan::Deadline far(physplan::Deadline::Clock::now() + std::chrono::hours(24));
  const physplan::Deadline& given = deadline ? far : never;
  std::int64_t steps = 0;
  for (auto _ : state) {
    for (const Propagation& p : work) {
      const int k =
          system.propagator().propagate_while_valid(p.from, {p.u, 2}, p.steps, to, {}, given);
      steps += k + (k < p.steps ? 1 : 0);
      benchmark::DoNotOptimize(to.data());
    }
  }
  state.counters["per_step"] = benchmark::Counter(
      static_cast<double>(steps), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["steps"] = static_cast<double>(steps) / static_cast<double>(state.iterations());
}

// The floor: ODE alone (bm_support.hpp).
void run_floor(benchmark::State& state, const std::string& name) {
  const pp::Scene scene = paper_scene(name);
  const std::vector<Propagation>& work = workload(name);
  OdeOnlyWorld w(scene);
  std::int64_t steps = 0;
  for (auto _ : state) {
    for (const Propagation& p : work) {
      w.set_state(p.from);  // the same start as the propagator
      for (int k = 0; k < p.computed; ++k) w.step(p.u[0], p.u[1]);
      steps += p.computed;
      benchmark::DoNotOptimize(dBodyGetPosition(w.robot()));
    }
  }
  state.counters["per_step"] = benchmark::Counter(
      static_cast<double>(steps), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

int register_all() {
  for (const char* name : physplan::bench::kPaperScenes) {
    const std::string n = name;
    benchmark::RegisterBenchmark(("PushPropagate/" + n).c_str(), [n](benchmark::State& s) {
      run_propagator(s, n, true);
    })->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("PushPropagateAwake/" + n).c_str(), [n](benchmark::State& s) {
      run_propagator(s, n, false);
    })->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("PushPropagateDeadline/" + n).c_str(), [n](benchmark::State& s) {
      run_propagator(s, n, true, true);
    })->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("OdeFloor/" + n).c_str(), [n](benchmark::State& s) {
      run_floor(s, n);
    })->Unit(benchmark::kMillisecond);
  }
  return 0;
}

// physplan-micro's main (main.cpp) runs what is registered: register at static initialisation.
const int kRegistered = register_all();

}  // namespace
