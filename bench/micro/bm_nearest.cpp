// SPDX-License-Identifier: BSD-3-Clause
// Nearest-neighbour query and insertion: LinearNearest (the O(n) reference) against
// KdTreeNearest (one bucket k-d tree, rebalanced by partial rebuilding), over tree sizes from 1k to
// 131k keys, for keys of dimension 2 (the push world's robot x, y) and 4 (the point mass).
//
//   NearestQuery/<kind>/d<dim>/n:<n>   one query against n keys (x_rand in RRT's step 2)
//   NearestQueryOutside/kdtree/d<dim>/n:<n>  the same with the keys in a quarter of the box
//                                      and the queries in all of it (RRT's usual case)
//   NearestInsert/<kind>/d<dim>/n:<n>  n insertions into an empty structure (a tree growing
//                                      from its root); per_insert is the amortised cost of one,
//                                      allocs the heap allocations per insertion
//
// Keys are uniform in the sampling box (inputs.hpp), built before the timed loop. The _BigO
// rows fit the times against n: O(n) for the scan, O(log n) a query for the k-d tree.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "common.hpp"
#include "heap_counter.hpp"
#include "inputs.hpp"
#include "physplan/nearest.hpp"

namespace {

using physplan::Index;
using physplan::NearestKind;
using physplan::Real;
using physplan::bench::key_at;
using physplan::bench::random_keys;

constexpr std::int64_t kQueryCount = 4096;  // distinct queries, cycled (a power of two)

// A structure of kind kKind holding the first n keys of `keys`, key i under id i.
template <NearestKind kKind, int kDim>
std::unique_ptr<physplan::NearestNeighbours> filled(const std::vector<Real>& keys, std::int64_t n) {
  auto nn = physplan::make_nearest(kKind, kDim);
  for (std::int64_t i = 0; i < n; ++i) nn->add(key_at(keys, i, kDim), static_cast<Index>(i));
  return nn;
}

// One nearest() a timed iteration, against the n keys of `keys`, the queries cycled.
template <NearestKind kKind, int kDim>
void time_queries(benchmark::State& state, const std::vector<Real>& keys) {
  const std::int64_t n = state.range(0);
  const std::vector<Real> queries = random_keys(kQueryCount, kDim, 2);
  const auto nn = filled<kKind, kDim>(keys, n);

  std::int64_t q = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(nn->nearest(key_at(queries, q, kDim)));
    q = (q + 1) & (kQueryCount - 1);
  }
  state.SetItemsProcessed(state.iterations());
  state.SetComplexityN(n);
}

template <NearestKind kKind, int kDim>
void BM_NearestQuery(benchmark::State& state) {
  time_queries<kKind, kDim>(state, random_keys(state.range(0), kDim, 1));
}

// RRT's usual query: the tree covers part of the sampling box (here its keys' positions fill
// the quarter [0, 5) x [0, 5) of [0, 10) x [0, 10)) and x_rand falls anywhere in the box, so
// three queries in four lie outside the keys' hull, where pruning is hardest.
template <NearestKind kKind, int kDim>
void BM_NearestQueryOutside(benchmark::State& state) {
  std::vector<Real> keys = random_keys(state.range(0), kDim, 1);
  for (std::size_t i = 0; i < keys.size(); ++i)
    if (static_cast<int>(i % kDim) < 2) keys[i] *= 0.5;
  time_queries<kKind, kDim>(state, keys);
}

template <NearestKind kKind, int kDim>
void BM_NearestInsert(benchmark::State& state) {
  const std::int64_t n = state.range(0);
  const std::vector<Real> keys = random_keys(n, kDim, 1);

  for (auto _ : state) {
    const auto nn = filled<kKind, kDim>(keys, n);
    benchmark::DoNotOptimize(nn->size());
    benchmark::ClobberMemory();
  }
  // Allocations per insertion, counted on one more build outside the timed loop.
  const auto before = physplan::bench::heap_counts();
  { const auto nn = filled<kKind, kDim>(keys, n); }
  state.counters["allocs"] =
      static_cast<double>(physplan::bench::heap_counts().allocations - before.allocations) /
      static_cast<double>(n);
  state.SetItemsProcessed(state.iterations() * n);
  state.counters["per_insert"] = physplan::bench::time_per_item(static_cast<double>(n));
  state.SetComplexityN(n);
}

// Query, query from outside the keys' hull (the k-d tree only) and insert, for one structure and
// key dimension, each fitted to the structure's complexity: a scan is linear in n, the k-d tree
// logarithmic per query (n log n to build).
template <NearestKind kKind, int kDim>
void register_structure(const char* kind) {
  using physplan::bench::key_counts;
  using physplan::bench::register_fitted;
  const bool kd = kKind == NearestKind::kKdTree;
  const std::string at = std::string("/") + kind + "/d" + std::to_string(kDim);
  register_fitted("NearestQuery" + at, BM_NearestQuery<kKind, kDim>, key_counts,
                  kd ? benchmark::oLogN : benchmark::oN);
  if (kd)
    register_fitted("NearestQueryOutside" + at, BM_NearestQueryOutside<kKind, kDim>, key_counts,
                    benchmark::oLogN);
  register_fitted("NearestInsert" + at, BM_NearestInsert<kKind, kDim>, key_counts,
                  kd ? benchmark::oNLogN : benchmark::oN);
}

const int kRegistered = [] {
  register_structure<NearestKind::kLinear, 2>("linear");
  register_structure<NearestKind::kKdTree, 2>("kdtree");
  register_structure<NearestKind::kLinear, 4>("linear");
  register_structure<NearestKind::kKdTree, 4>("kdtree");
  return 0;
}();

}  // namespace
