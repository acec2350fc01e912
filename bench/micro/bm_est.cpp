// SPDX-License-Identifier: BSD-3-Clause
// EST's milestone selection (planners/include/physplan/planners/est_density.hpp, step 1 of
// est.hpp): the density-weighted draw (a cell from the Fenwick tree of the weights W(c), then a
// milestone uniformly in it) and the update after adding a milestone, against the number of
// milestones.
//
//   EstSelect/grid<C>/milestones:<n>  one select() among n milestones (two draws from the
//                                     planner's generator included)
//   EstAdd/grid<C>/milestones:<n>     n add() into an empty estimate, as a tree grows from its
//                                     root; per_add is the amortised cost of one (new cells, the
//                                     Fenwick tree's appends and the reweighing of the 2k cells
//                                     around each milestone included)
//
// Milestones are projected points uniform in the unit square, on a C x C grid: C = 20 is the
// planners' default (at most 400 cells, so the draw stops growing once they are all occupied),
// C = 1000 lets the cells grow with n (about 0.63 n cells at n = 1M). Built before the timed loop.
#include <benchmark/benchmark.h>

#include <vector>

#include "common.hpp"
#include "inputs.hpp"
#include "physplan/planners/est_density.hpp"
#include "physplan/rng.hpp"

namespace {

using physplan::EstDensity;
using physplan::Index;
using physplan::Real;
using physplan::bench::key_at;

constexpr int kDim = 2;  // the projection: the robot's (x, y)

std::vector<Real> unit_square_points(std::int64_t n) {
  physplan::Rng rng(21);
  std::vector<Real> points(static_cast<std::size_t>(n * kDim));
  for (Real& p : points) p = rng.uniform01();
  return points;
}

EstDensity make_density(int cells_per_axis) {
  return EstDensity(std::vector<Real>(kDim, 1.0 / cells_per_axis));
}

void BM_EstSelect(benchmark::State& state, int cells_per_axis) {
  const std::int64_t n = state.range(0);
  const std::vector<Real> points = unit_square_points(n);
  EstDensity density = make_density(cells_per_axis);
  for (std::int64_t i = 0; i < n; ++i) density.add(static_cast<Index>(i), key_at(points, i, kDim));
  physplan::Rng rng(22);

  for (auto _ : state) benchmark::DoNotOptimize(density.select(rng));
  state.SetItemsProcessed(state.iterations());
  state.SetComplexityN(n);
  state.counters["cells"] = static_cast<double>(density.grid().size());
}

void BM_EstAdd(benchmark::State& state, int cells_per_axis) {
  const std::int64_t n = state.range(0);
  const std::vector<Real> points = unit_square_points(n);

  Index cells = 0;
  for (auto _ : state) {
    EstDensity density = make_density(cells_per_axis);
    for (std::int64_t i = 0; i < n; ++i)
      benchmark::DoNotOptimize(density.add(static_cast<Index>(i), key_at(points, i, kDim)));
    benchmark::ClobberMemory();
    cells = density.grid().size();
  }
  state.SetItemsProcessed(state.iterations() * n);
  state.counters["per_add"] = physplan::bench::time_per_item(static_cast<double>(n));
  state.counters["cells"] = static_cast<double>(cells);
  state.SetComplexityN(n);
}

void milestone_counts(benchmark::internal::Benchmark* b) {
  b->ArgName("milestones")->RangeMultiplier(8)->Range(1 << 10, 1 << 20);
}

}  // namespace

BENCHMARK_CAPTURE(BM_EstSelect, grid20, 20)
    ->Name("EstSelect/grid20")
    ->Apply(milestone_counts)
    ->Complexity(benchmark::o1);
BENCHMARK_CAPTURE(BM_EstSelect, grid1000, 1000)
    ->Name("EstSelect/grid1000")
    ->Apply(milestone_counts)
    ->Complexity(benchmark::oLogN);
BENCHMARK_CAPTURE(BM_EstAdd, grid20, 20)
    ->Name("EstAdd/grid20")
    ->Apply(milestone_counts)
    ->Unit(benchmark::kMicrosecond)
    ->Complexity(benchmark::oN);
BENCHMARK_CAPTURE(BM_EstAdd, grid1000, 1000)
    ->Name("EstAdd/grid1000")
    ->Apply(milestone_counts)
    ->Unit(benchmark::kMicrosecond)
    ->Complexity(benchmark::oN);
