// SPDX-License-Identifier: BSD-3-Clause
// Writing a state into the push world's ODE world and reading it back (physics/world.hpp), per
// paper scene: what every propagation does before its first step and after each step.
//
//   OdeState/write/<scene>       World::write_state(): per body position, canonical quaternion
//                                (re-set until ODE's normalisation leaves its bits alone),
//                                velocities, forces cleared, enabled; then the contacts at the
//                                new configuration (World::collide, FCL: see Contacts/fcl)
//   OdeState/read/<scene>        World::read_state(): 13 numbers per body copied out of ODE
//   OdeState/write_read/<scene>  both, one after the other
//
// One timed iteration is one state; the states are the 2000 start states of the scene's
// workload (bm_support.hpp), cycled. `exact` is the share of them that read back bit for bit
// as written (checked before the timed loop; the world's canonical quaternions promise 1).
#include <benchmark/benchmark.h>

#include <cstring>
#include <string>
#include <vector>

#include "bm_support.hpp"
#include "physplan/physics/world.hpp"

namespace pp = physplan::physics;
using physplan::Real;
using physplan::bench::Propagation;

namespace {

enum class Op { kWrite, kRead, kWriteRead };

// The share of the workload's start states that come back from the world exactly as written.
double exact_round_trips(pp::World& world, const std::vector<Propagation>& work) {
  std::vector<Real> back(static_cast<std::size_t>(world.state_dimension()));
  int exact = 0;
  for (const Propagation& p : work) {
    world.write_state(p.from);
    world.read_state(back);
    exact += std::memcmp(back.data(), p.from.data(), back.size() * sizeof(Real)) == 0;
  }
  return static_cast<double>(exact) / static_cast<double>(work.size());
}

void BM_OdeState(benchmark::State& state, const std::string& name, Op op) {
  const pp::Scene scene = physplan::bench::paper_scene(name);
  const std::vector<Propagation>& work = physplan::bench::workload(name);
  pp::World world(scene);
  const double exact = exact_round_trips(world, work);
  std::vector<Real> back(static_cast<std::size_t>(world.state_dimension()));

  std::size_t i = 0;
  for (auto _ : state) {
    if (op != Op::kRead) world.write_state(work[i].from);
    if (op != Op::kWrite) world.read_state(back);
    benchmark::DoNotOptimize(back.data());
    benchmark::ClobberMemory();
    if (++i == work.size()) i = 0;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["bodies"] = static_cast<double>(world.slot_count());
  state.counters["exact"] = exact;
}

const int kRegistered = [] {
  for (const char* scene : physplan::bench::kPaperScenes) {
    const std::string n = scene;
    benchmark::RegisterBenchmark(("OdeState/write/" + n).c_str(), BM_OdeState, n, Op::kWrite);
    benchmark::RegisterBenchmark(("OdeState/read/" + n).c_str(), BM_OdeState, n, Op::kRead);
    benchmark::RegisterBenchmark(("OdeState/write_read/" + n).c_str(), BM_OdeState, n,
                                 Op::kWriteRead);
  }
  return 0;
}();

}  // namespace
