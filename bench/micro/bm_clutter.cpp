// SPDX-License-Identifier: BSD-3-Clause
// bm_clutter: what one 0.07 s propagation step costs with N movable bodies of which only a few
// move: the price of a body asleep against one awake. What each variant compares:
//
//   ClutterStep/n:N/asleep  PushPropagator::propagate_while_valid on a clutter scene of N free
//                           12-unit cubes (physplan-scene generate: no fixed bodies, no inner
//                           walls, a 300 x 300 room, larger from N = 100 on so that the density
//                           stays that of 100 cubes in it), resting bodies asleep as in planning,
//                           on a workload grown on that scene. Planning's own case, but not the
//                           same motion at every N: the more cubes, the more of them the robot
//                           reaches, so that each step moves more of them (see `awake`); the
//                           ratio of two N mixes what sleeping bodies cost with what moving
//                           ones do
//   ClutterStep/n:N/awake   the same workload with every body simulated at every step
//   ClutterStep/n:N/alone   asleep, on a workload in which only the robot is ever awake (it
//                           touches no cube): the same moving part at every N, so that the
//                           difference between two N is what the sleeping bodies cost when
//                           nothing but the robot moves
//   ClutterStep/n:N/same_motion
//                           asleep, on the 5-cube scene (n:5's room, walls, robot and cubes,
//                           verbatim: the first bodies and slots) with N - 5 more cubes on a
//                           30-unit grid outside its walls, in an outer room, replaying n:5's
//                           workload with their start appended to every state: the same motion,
//                           up to 3 cubes moving, at every N, checked bit for bit before timing
//                           (`same_as_5` = 1: the slots awake at every step, the 5-cube patch's
//                           numbers after it and each propagation's end are those of the 5-cube
//                           scene, and the far cubes end every propagation as they began). So
//                           (t_N - t_5) / (N - 5) is what one sleeping body costs a step while up
//                           to 3 move, and t_N / t_5 how much dearer that makes a step
//   ClutterWrite/n:N        World::write_state alone, of the workload's start states in turn
//                           (what a planner does before each propagation)
//
// Each replays one fixed workload per N, grown like a planner's tree (a random node, a random
// control in [-10, 10] N, 10 to 50 steps, seed 7) but only of propagations in which at most 3
// movable bodies are awake at any step: 2000 propagations asleep, fewer awake (where one step
// costs about N times more); built outside the timed loop. per_step divides CPU time by the ODE
// steps computed; `awake` is the mean number of slots ODE integrates a step (the robot included;
// awake at 5 against alone gives the cost of a body awake) and `awake_max` the most, measured on
// the workload before timing. Part of physplan-micro:
//   physplan-micro --benchmark_filter='Clutter'
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>
#include <numeric>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "bm_support.hpp"
#include "physplan/physics/push_system.hpp"
#include "physplan/physics/scene_generator.hpp"

namespace pp = physplan::physics;
using physplan::Real;
using physplan::bench::Propagation;

namespace {

constexpr std::uint64_t kWorkloadSeed = 7;
constexpr int kPatch = 5;  // the scene `same_motion` reuses at every N: clutter_scene(5)

pp::ClutterSettings clutter_settings(int n) {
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
  return s;
}

const pp::Scene& clutter_scene(int n) {
  static std::map<int, pp::Scene> scenes;
  auto it = scenes.find(n);
  if (it != scenes.end()) return it->second;
  const pp::ClutterSettings s = clutter_settings(n);
  return scenes.emplace(n, pp::parse_scene(pp::generate_clutter(s), s.name)).first->second;
}

// The scene of `same_motion` at N: clutter_scene(5)'s text verbatim (its walled 300 x 300 room,
// robot, goal and 5 cubes: the first bodies and slots), then N - 5 free 12-unit cubes of 0.5 kg
// on a 30-unit grid outside that room's walls (the density of 100 cubes in 300 x 300), ring by
// ring from the room outwards, an outer room of four walls around them, and state bounds to
// match. The inner walls keep the 5-cube workload inside them: the cubes outside are never
// reached, and sleep from the first step on.
const pp::Scene& same_motion_scene(int n) {
  static std::map<int, pp::Scene> scenes;
  auto it = scenes.find(n);
  if (it != scenes.end()) return it->second;
  const std::string patch = pp::generate_clutter(clutter_settings(kPatch));
  const std::string bounds = "\nstate_bounds:\n  x: [-150, 150]\n  y: [-150, 150]\n";
  const std::size_t cut = patch.find("\n" + bounds);  // after the last body's line
  if (cut == std::string::npos) throw std::logic_error("bm_clutter: no state_bounds in the patch");
  std::string far;
  int placed = 0, ring = 6;  // ring k: the grid points at max(|x|, |y|) = 30 k; the room's walls
                             // end at 151, so the first ring (180) keeps 23 units from them
  for (; placed < n - kPatch; ++ring)
    for (int j = -ring; j <= ring && placed < n - kPatch; ++j)
      for (int i = -ring; i <= ring && placed < n - kPatch; ++i) {
        if (std::max(std::abs(i), std::abs(j)) != ring) continue;
        far += "  - {name: far_" + std::to_string(++placed) +
               ", shape: box, size: [12, 12, 12], pose: [" + std::to_string(30 * i) + ", " +
               std::to_string(30 * j) + ", 0], mass: 0.5, category: free}\n";
      }
  const std::string h = std::to_string(30 * ring), side = std::to_string(60 * ring);
  far += "  - {name: outer_south, shape: box, size: [" + side + ", 2, 50], pose: [0, -" + h +
         ", 0], category: fixed}\n" + "  - {name: outer_north, shape: box, size: [" + side +
         ", 2, 50], pose: [0, " + h + ", 0], category: fixed}\n" +
         "  - {name: outer_west, shape: box, size: [2, " + side + ", 50], pose: [-" + h +
         ", 0, 0], category: fixed}\n" + "  - {name: outer_east, shape: box, size: [2, " + side +
         ", 50], pose: [" + h + ", 0, 0], category: fixed}\n";
  const std::string text = patch.substr(0, cut + 1) + far + "\nstate_bounds:\n  x: [-" + h + ", " +
                           h + "]\n  y: [-" + h + ", " + h + "]\n" +
                           patch.substr(cut + 1 + bounds.size());
  const std::string name = "bm-same-motion-" + std::to_string(n);
  return scenes.emplace(n, pp::parse_scene(text, name)).first->second;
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

// clutter_workload(kPatch)'s propagations with the far cubes of same_motion_scene(n) appended to
// each start state, at their start (asleep).
const std::vector<Propagation>& same_motion_workload(int n) {
  static std::map<int, std::vector<Propagation>> cache;
  auto it = cache.find(n);
  if (it != cache.end()) return it->second;
  const std::vector<Real> start = pp::PushSystem(same_motion_scene(n)).start();
  std::vector<Propagation> work = clutter_workload(kPatch, propagations_for(kPatch, true));
  for (Propagation& p : work)
    p.from.insert(p.from.end(), start.begin() + p.from.size(), start.end());
  return cache.emplace(n, std::move(work)).first->second;
}

// Untimed, what a workload does: the slots ODE integrates per step (the robot included), and a
// digest of the first `patch` slots' part of it, bit for bit: after each step the slots awake
// and the patch's numbers, and each propagation's valid steps and end; and whether every slot
// beyond the patch ends every propagation exactly as it began.
struct Trace {
  double awake = 0.0, awake_max = 0.0, still = 0.0;  // sums, then means per step (still_awake)
  double counted = 0.0;                              // steps
  std::uint64_t digest = 14695981039346656037ULL;    // FNV-1a
  bool rest_unchanged = true;

  template <class T>
  void add(const T* data, std::size_t count) {
    const auto* bytes = reinterpret_cast<const unsigned char*>(data);
    for (std::size_t b = 0; b < count * sizeof(T); ++b)
      digest = (digest ^ bytes[b]) * 1099511628211ULL;
  }
};

Trace trace(pp::PushSystem& system, const std::vector<Propagation>& work, int patch) {
  Trace t;
  pp::World& world = system.world();
  const auto head = static_cast<std::size_t>(patch * pp::kBodyStateSize);
  std::vector<int> patch_slots(static_cast<std::size_t>(patch));
  std::iota(patch_slots.begin(), patch_slots.end(), 0);
  std::vector<Real> x(system.start().size()), to(x.size());
  auto rest_as_begun = [&](const std::vector<Real>& end, const Propagation& p) {
    return std::memcmp(end.data() + head, p.from.data() + head,
                       (end.size() - head) * sizeof(Real)) == 0;
  };
  for (const Propagation& p : work) {
    world.write_state(p.from);
    for (int k = 0; k < p.computed; ++k) {
      // The slots awake before a step are those it integrates.
      const auto a = static_cast<double>(world.awake_slots().size());
      for (int slot : world.awake_slots()) {
        const dReal* v = dBodyGetLinearVel(world.ode_body(slot));
        const dReal* w = dBodyGetAngularVel(world.ode_body(slot));
        double fastest = 0.0;
        for (int c = 0; c < 3; ++c) fastest = std::max({fastest, std::fabs(v[c]), std::fabs(w[c])});
        t.still += slot > 0 && fastest < 1e-3 ? 1.0 : 0.0;
        if (slot < patch) t.add(&slot, 1);
      }
      if (world.step(p.u[0], p.u[1]) == pp::StepResult::kRefused) break;
      world.read_slots(patch_slots, x);
      t.add(x.data(), head);
      t.awake += a;
      t.awake_max = std::max(t.awake_max, a);
      t.counted += 1.0;
    }
    world.read_state(x);
    t.rest_unchanged = t.rest_unchanged && rest_as_begun(x, p);
    const int k = system.propagator().propagate_while_valid(p.from, {p.u, 2}, p.steps, to);
    t.add(&k, 1);
    t.add(to.data(), head);
    t.rest_unchanged = t.rest_unchanged && rest_as_begun(to, p);
  }
  if (t.counted > 0) {
    t.awake /= t.counted;
    t.still /= t.counted;
  }
  return t;
}

enum class Variant { kAsleep, kAwake, kAlone, kSameMotion };

void run_step(benchmark::State& state, int n, Variant variant) {
  const bool sleep = variant != Variant::kAwake, same = variant == Variant::kSameMotion;
  pp::Scene scene = same ? same_motion_scene(n) : clutter_scene(n);
  scene.world.sleep_resting_bodies = sleep;
  const std::vector<Propagation>& work =
      same ? same_motion_workload(n)
           : clutter_workload(n, propagations_for(n, sleep),
                              variant == Variant::kAlone ? 0 : kMaxMoving);
  pp::PushSystem system(scene);
  const Trace t = trace(system, work, kPatch + 1);
  if (same) {  // the patch's motion is the 5-cube scene's, bit for bit, and the rest sleeps
    pp::PushSystem five(clutter_scene(kPatch));
    const Trace reference =
        trace(five, clutter_workload(kPatch, propagations_for(kPatch, true)), kPatch + 1);
    state.counters["same_as_5"] = t.digest == reference.digest && t.rest_unchanged ? 1.0 : 0.0;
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
  state.counters["awake"] = t.awake;
  state.counters["awake_max"] = t.awake_max;
  state.counters["still_awake"] = t.still;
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
    for (const auto& [label, variant] :
         {std::pair{"asleep", Variant::kAsleep}, std::pair{"awake", Variant::kAwake},
          std::pair{"alone", Variant::kAlone}, std::pair{"same_motion", Variant::kSameMotion}})
      benchmark::RegisterBenchmark(
          ("ClutterStep/" + name + "/" + label).c_str(),
          [n, variant = variant](benchmark::State& s) { run_step(s, n, variant); })
          ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("ClutterWrite/" + name).c_str(), [n](benchmark::State& s) {
      run_write(s, n);
    })->Unit(benchmark::kMillisecond);
  }
  return 0;
}

// physplan-micro's main (main.cpp) runs what is registered: register at static initialisation.
const int kRegistered = register_all();

}  // namespace
