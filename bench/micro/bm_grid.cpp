// SPDX-License-Identifier: BSD-3-Clause
// The grid over a projection (lib/grid.hpp), as EST and KPIECE use it: which cell does a new
// state fall in (locate + find), and adding a cell (a new one updates its neighbours' counts).
// Grids of dimension 2 (a position projection) and 4 (kMaxGridDimension), n occupied cells
// filling a cube of cells; cell size 0.5.
//
//   GridLocateFind/d<dim>/cells:<n>   locate() a projected point, then find() its cell (a hit)
//   GridAdd/new/d<dim>/cells:<n>      n distinct cells added to an empty grid, in random order
//   GridAdd/existing/d<dim>/cells:<n> add() of a cell that is already there (the usual case)
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "common.hpp"
#include "inputs.hpp"
#include "physplan/grid.hpp"
#include "physplan/rng.hpp"

namespace {

using physplan::CellCoord;
using physplan::Grid;
using physplan::Real;

constexpr Real kCellSize = 0.5;
constexpr std::int64_t kPoolSize = 4096;  // distinct queries, cycled (a power of two)

// The first n cells, in lexicographic order, of the smallest cube of cells that holds n.
struct CellCube {
  std::vector<CellCoord> coords;
  std::int32_t side = 1;
};
CellCube cell_cube(std::int64_t n, int dim) {
  CellCube cube;
  cube.side =
      static_cast<std::int32_t>(std::ceil(std::pow(static_cast<double>(n), 1.0 / dim) - 1e-9));
  for (std::int64_t i = 0; i < n; ++i) {
    CellCoord c{};
    std::int64_t rest = i;
    for (int a = 0; a < dim; ++a) {
      c[static_cast<std::size_t>(a)] = static_cast<std::int32_t>(rest % cube.side);
      rest /= cube.side;
    }
    cube.coords.push_back(c);
  }
  return cube;
}

Grid make_grid(int dim) {
  return Grid(std::vector<Real>(static_cast<std::size_t>(dim), kCellSize));
}

// A grid holding every cell of the cube.
Grid filled_grid(const CellCube& cube, int dim) {
  Grid grid = make_grid(dim);
  for (const CellCoord& c : cube.coords) grid.add(c);
  return grid;
}

template <int kDim>
void BM_GridLocateFind(benchmark::State& state) {
  const std::int64_t n = state.range(0);
  const CellCube cube = cell_cube(n, kDim);
  const Grid grid = filled_grid(cube, kDim);
  // Points in occupied cells: a random occupied cell, a random offset inside it.
  physplan::Rng rng(5);
  std::vector<Real> points(static_cast<std::size_t>(kPoolSize * kDim));
  for (std::int64_t i = 0; i < kPoolSize; ++i) {
    const CellCoord& c = cube.coords[static_cast<std::size_t>(rng.uniform_int(0, n - 1))];
    for (int a = 0; a < kDim; ++a)
      points[static_cast<std::size_t>(i * kDim + a)] =
          (c[static_cast<std::size_t>(a)] + rng.uniform(0.0, 1.0)) * kCellSize;
  }

  std::int64_t q = 0;
  for (auto _ : state) {
    const CellCoord c = grid.locate(physplan::bench::key_at(points, q, kDim));
    benchmark::DoNotOptimize(grid.find(c));
    q = (q + 1) & (kPoolSize - 1);
  }
  state.SetItemsProcessed(state.iterations());
  state.SetComplexityN(n);
}

template <int kDim>
void BM_GridAddNew(benchmark::State& state) {
  const std::int64_t n = state.range(0);
  CellCube cube = cell_cube(n, kDim);
  physplan::Rng rng(6);
  for (std::size_t i = cube.coords.size(); i > 1; --i)  // Fisher-Yates, with our own generator
    std::swap(cube.coords[i - 1], cube.coords[static_cast<std::size_t>(
                                      rng.uniform_int(0, static_cast<std::int64_t>(i) - 1))]);

  for (auto _ : state) {
    Grid grid = make_grid(kDim);
    for (const CellCoord& c : cube.coords) benchmark::DoNotOptimize(grid.add(c));
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * n);
  state.counters["per_add"] = physplan::bench::time_per_item(static_cast<double>(n));
  state.SetComplexityN(n);
}

template <int kDim>
void BM_GridAddExisting(benchmark::State& state) {
  const std::int64_t n = state.range(0);
  const CellCube cube = cell_cube(n, kDim);
  Grid grid = filled_grid(cube, kDim);
  physplan::Rng rng(7);
  std::vector<CellCoord> queries;
  for (std::int64_t i = 0; i < kPoolSize; ++i)
    queries.push_back(cube.coords[static_cast<std::size_t>(rng.uniform_int(0, n - 1))]);

  std::size_t q = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(grid.add(queries[q]));
    q = (q + 1) & static_cast<std::size_t>(kPoolSize - 1);
  }
  state.SetItemsProcessed(state.iterations());
  state.SetComplexityN(n);
}

void cell_counts(benchmark::internal::Benchmark* b) {
  b->ArgName("cells")->RangeMultiplier(8)->Range(1 << 6, 1 << 18);
}

// Find and add are constant-time; adding n new cells is linear.
const int kRegistered = [] {
  using physplan::bench::register_fitted;
  register_fitted("GridLocateFind/d2", BM_GridLocateFind<2>, cell_counts, benchmark::o1);
  register_fitted("GridLocateFind/d4", BM_GridLocateFind<4>, cell_counts, benchmark::o1);
  register_fitted("GridAdd/new/d2", BM_GridAddNew<2>, cell_counts, benchmark::oN);
  register_fitted("GridAdd/new/d4", BM_GridAddNew<4>, cell_counts, benchmark::oN);
  register_fitted("GridAdd/existing/d2", BM_GridAddExisting<2>, cell_counts, benchmark::o1);
  register_fitted("GridAdd/existing/d4", BM_GridAddExisting<4>, cell_counts, benchmark::o1);
  return 0;
}();

}  // namespace
