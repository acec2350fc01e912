// SPDX-License-Identifier: BSD-3-Clause
// SyCLoP's discrete layer (planners/syclop/): what a lead costs, and what the free-volume
// estimate costs, against the number of regions. Grids of g x g regions, g = 4 .. 64, over the
// point mass's open field (the decomposition's work does not depend on the system; its
// validity checks do, and the point mass's are the cheapest there are).
//
//   SyclopShortestLead/grid:<g>      one Dijkstra search for the cheapest lead, from the corner
//                                    region (0, 0) to the opposite one, under estimates as a
//                                    planner leaves them mid-run (built outside the timed loop)
//   SyclopRandomLead/grid:<g>        the random lead (random depth-first search) between the same
//   SyclopFreeVolume/grid:<g>        a decomposition built from scratch, free volume measured
//                                    (g * g * 64 validity checks; per_check divides by them)
//
// Part of physplan-micro:  physplan-micro --benchmark_filter=Syclop
#include <benchmark/benchmark.h>

#include <cstdint>
#include <vector>

#include "common.hpp"
#include "physplan/planners/syclop/decomposition.hpp"
#include "physplan/planners/syclop/lead.hpp"
#include "physplan/rng.hpp"
#include "physplan/systems/point_mass.hpp"

namespace {

using physplan::Index;
using physplan::syclop::Decomposition;
using physplan::syclop::DecompositionSettings;
using physplan::syclop::LeadGraph;

constexpr std::uint64_t kEstimatesSeed = 11;
// Mid-run estimates: each region holds a tree node in this share of its coverage cells, each
// edge has been crossed into this share of its target's cells, and this many leads (random
// chains) have been followed.
constexpr double kCoveredShare = 0.3;
constexpr double kCrossedShare = 0.05;
constexpr int kLeadsFollowed = 50;

DecompositionSettings grid(std::int64_t g) {
  return {.grid_columns = static_cast<int>(g), .grid_rows = static_cast<int>(g)};
}

// Coverage, crossings and lead inclusions as a planner would have left them.
void add_mid_run_estimates(const Decomposition& d, LeadGraph& graph) {
  physplan::Rng rng(kEstimatesSeed);
  for (Index r = 0; r < d.region_count(); ++r)
    for (int cell = 0; cell < d.cells_per_region(); ++cell)
      if (rng.uniform01() < kCoveredShare) graph.add_coverage(r, cell);
  for (Index e = 0; e < d.edge_count(); ++e)
    for (int cell = 0; cell < d.cells_per_region(); ++cell)
      if (rng.uniform01() < kCrossedShare) graph.add_crossing(e, cell);
  std::vector<Index> lead;
  for (int i = 0; i < kLeadsFollowed; ++i) {
    const auto from = static_cast<Index>(rng.uniform_int(0, d.region_count() - 1));
    const auto to = static_cast<Index>(rng.uniform_int(0, d.region_count() - 1));
    graph.random_lead(from, to, rng, lead);
    graph.add_lead(lead);
  }
}

// A g x g decomposition of the open field and its lead graph under mid-run estimates, and a
// lead buffer sized for the longest lead; the searches go corner to corner.
struct MidRunGraph {
  explicit MidRunGraph(std::int64_t g)
      : system(physplan::point_mass::open_field()),
        decomposition(system.problem(), grid(g)),
        graph(decomposition),
        to(decomposition.region_count() - 1) {
    add_mid_run_estimates(decomposition, graph);
    lead.reserve(static_cast<std::size_t>(decomposition.region_count()));
  }
  physplan::point_mass::PointMassSystem system;
  Decomposition decomposition;
  LeadGraph graph;
  Index from = 0, to;
  std::vector<Index> lead;
};

void BM_SyclopShortestLead(benchmark::State& state) {
  MidRunGraph g(state.range(0));

  for (auto _ : state) {
    g.graph.shortest_lead(g.from, g.to, g.lead);
    benchmark::DoNotOptimize(g.lead.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations());  // leads per second
  state.counters["regions"] = static_cast<double>(g.decomposition.region_count());
  state.counters["lead_regions"] = static_cast<double>(g.lead.size());
  state.SetComplexityN(g.decomposition.region_count());
}

void BM_SyclopRandomLead(benchmark::State& state) {
  MidRunGraph g(state.range(0));
  physplan::Rng rng(kEstimatesSeed + 1);

  for (auto _ : state) {
    g.graph.random_lead(g.from, g.to, rng, g.lead);
    benchmark::DoNotOptimize(g.lead.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["regions"] = static_cast<double>(g.decomposition.region_count());
  state.SetComplexityN(g.decomposition.region_count());
}

void BM_SyclopFreeVolume(benchmark::State& state) {
  physplan::point_mass::PointMassSystem system(physplan::point_mass::open_field());
  const physplan::Problem problem = system.problem();
  const DecompositionSettings settings = grid(state.range(0));

  std::int64_t checks = 0;
  for (auto _ : state) {
    const Decomposition d(problem, settings);
    checks = d.free_volume_checks();
    benchmark::DoNotOptimize(d.free_volume(0));
  }
  state.SetItemsProcessed(state.iterations() * checks);  // validity checks per second
  state.counters["per_check"] = physplan::bench::time_per_item(static_cast<double>(checks));
  state.SetComplexityN(state.range(0) * state.range(0));
}

void grid_sides(benchmark::internal::Benchmark* b) {
  b->ArgName("grid")->RangeMultiplier(2)->Range(4, 64);
}

}  // namespace

BENCHMARK(BM_SyclopShortestLead)
    ->Name("SyclopShortestLead")
    ->Apply(grid_sides)
    ->Complexity(benchmark::oNLogN);
BENCHMARK(BM_SyclopRandomLead)->Name("SyclopRandomLead")->Apply(grid_sides)->Complexity();
BENCHMARK(BM_SyclopFreeVolume)
    ->Name("SyclopFreeVolume")
    ->Apply(grid_sides)
    ->Unit(benchmark::kMicrosecond)
    ->Complexity(benchmark::oN);
