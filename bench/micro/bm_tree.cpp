// SPDX-License-Identifier: BSD-3-Clause
// The planner's tree (lib/tree.hpp): insertion, path extraction, and memory per node, for the
// point mass (state dimension 4, key 4) and a push world (state dimension 70, key 2: the robot's
// x, y). Controls have dimension 2 in both.
//
//   TreeAdd/d<dim>/n:<n>            n nodes added to an empty tree, no reserve() (as Rrt does)
//   TreeAdd/d<dim>/reserved/n:<n>   the same after reserve(n)
//   TreePathTo/d<dim>/segments:<L>  path_to() of a node L segments below the root
//   TreeMemory/d<dim>/n:<n>         heap bytes per node of the tree and of the k-d tree's key
//                                   copies, measured with the counting allocator (one run; its
//                                   time means nothing)
#include <benchmark/benchmark.h>

#include <vector>

#include "common.hpp"
#include "heap_counter.hpp"
#include "inputs.hpp"
#include "physplan/nearest.hpp"
#include "physplan/rng.hpp"
#include "physplan/tree.hpp"

namespace {

using physplan::Index;
using physplan::Real;
using physplan::Tree;
using physplan::bench::heap_counts;
using physplan::bench::key_at;
using physplan::bench::random_keys;

constexpr int kControlDim = 2;
constexpr std::int64_t kPoolSize = 1024;  // distinct states and controls, cycled (a power of two)

// The parent of node i (i >= 1): a uniformly random earlier node, as in a random tree.
std::vector<Index> random_parents(std::int64_t n) {
  physplan::Rng rng(3);
  std::vector<Index> parents(static_cast<std::size_t>(n), physplan::kNoIndex);
  for (std::int64_t i = 1; i < n; ++i)
    parents[static_cast<std::size_t>(i)] = static_cast<Index>(rng.uniform_int(0, i - 1));
  return parents;
}

template <int kStateDim, bool kReserve>
void BM_TreeAdd(benchmark::State& state) {
  const std::int64_t n = state.range(0);
  const std::vector<Real> states = random_keys(kPoolSize, kStateDim, 1);
  const std::vector<Real> controls = random_keys(kPoolSize, kControlDim, 2);
  const std::vector<Index> parents = random_parents(n);

  std::size_t bytes_per_node = 0;
  for (auto _ : state) {
    Tree tree(kStateDim, kControlDim);
    if constexpr (kReserve) tree.reserve(static_cast<Index>(n));
    tree.add_root(key_at(states, 0, kStateDim));
    for (std::int64_t i = 1; i < n; ++i) {
      const std::int64_t p = i & (kPoolSize - 1);
      tree.add(parents[static_cast<std::size_t>(i)], key_at(states, p, kStateDim),
               key_at(controls, p, kControlDim), 1 + static_cast<int>(p % 10));
    }
    benchmark::DoNotOptimize(tree.size());
    benchmark::ClobberMemory();
    bytes_per_node = tree.bytes_per_node();
  }
  state.SetItemsProcessed(state.iterations() * n);
  state.SetBytesProcessed(state.iterations() * n * static_cast<std::int64_t>(bytes_per_node));
  state.counters["per_add"] = physplan::bench::time_per_item(static_cast<double>(n));
  state.SetComplexityN(n);
}

template <int kStateDim>
void BM_TreePathTo(benchmark::State& state) {
  const std::int64_t segments = state.range(0);
  const std::vector<Real> states = random_keys(kPoolSize, kStateDim, 1);
  const std::vector<Real> controls = random_keys(kPoolSize, kControlDim, 2);
  // A tree of 4 nodes per level: the path to the last node has `segments` segments, and its
  // nodes are spread through the arrays as in a grown tree.
  constexpr int kWidth = 4;
  Tree tree(kStateDim, kControlDim);
  tree.add_root(key_at(states, 0, kStateDim));
  for (std::int64_t i = 1; i <= segments * kWidth; ++i) {
    const std::int64_t p = i & (kPoolSize - 1);
    const Index parent = i <= kWidth ? 0 : static_cast<Index>(i - kWidth);
    tree.add(parent, key_at(states, p, kStateDim), key_at(controls, p, kControlDim), 5);
  }
  const Index leaf = tree.size() - 1;

  for (auto _ : state) {
    physplan::ControlPath path = tree.path_to(leaf, 0.1);
    benchmark::DoNotOptimize(path.states.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * segments);
  state.counters["per_segment"] = physplan::bench::time_per_item(static_cast<double>(segments));
  const auto before = heap_counts();
  {
    const physplan::ControlPath path = tree.path_to(leaf, 0.1);
    benchmark::DoNotOptimize(path.steps.data());
  }
  state.counters["allocs"] = static_cast<double>(heap_counts().allocations - before.allocations);
  state.SetComplexityN(segments);
}

// Heap bytes per node of a tree of n nodes and of the k-d tree over its keys, grown without
// reserve() as Rrt grows them, against the sizes in use (Tree::bytes_per_node, and for the
// k-d tree KdTreeNearest::bytes_in_use: its buckets' keys and ids, its nodes and their boxes).
template <int kStateDim, int kKeyDim>
void BM_TreeMemory(benchmark::State& state) {
  const std::int64_t n = state.range(0);
  const std::vector<Real> states = random_keys(kPoolSize, kStateDim, 1);
  const std::vector<Real> keys = random_keys(n, kKeyDim, 4);
  const std::vector<Real> controls = random_keys(kPoolSize, kControlDim, 2);
  const std::vector<Index> parents = random_parents(n);

  double tree_heap = 0.0, kd_heap = 0.0, declared = 0.0, kd_declared = 0.0;
  for (auto _ : state) {
    const auto h0 = heap_counts();
    Tree tree(kStateDim, kControlDim);
    tree.add_root(key_at(states, 0, kStateDim));
    for (std::int64_t i = 1; i < n; ++i) {
      const std::int64_t p = i & (kPoolSize - 1);
      tree.add(parents[static_cast<std::size_t>(i)], key_at(states, p, kStateDim),
               key_at(controls, p, kControlDim), 5);
    }
    const auto h1 = heap_counts();
    physplan::KdTreeNearest nn(kKeyDim);
    for (std::int64_t i = 0; i < n; ++i) nn.add(key_at(keys, i, kKeyDim), static_cast<Index>(i));
    const auto h2 = heap_counts();
    benchmark::DoNotOptimize(nn.size());
    tree_heap = static_cast<double>(h1.live_bytes - h0.live_bytes) / static_cast<double>(n);
    kd_heap = static_cast<double>(h2.live_bytes - h1.live_bytes) / static_cast<double>(n);
    declared = static_cast<double>(tree.bytes_per_node());
    kd_declared = static_cast<double>(nn.bytes_in_use()) / static_cast<double>(n);
  }
  const double state_bytes = sizeof(Real) * kStateDim;
  state.counters["state_B"] = state_bytes;
  state.counters["tree_B"] = declared;        // Tree::bytes_per_node()
  state.counters["tree_heap_B"] = tree_heap;  // measured, vector slack included
  state.counters["kd_B"] = kd_declared;       // KdTreeNearest::bytes_in_use() / n
  state.counters["kd_heap_B"] = kd_heap;      // measured
  state.counters["over_state_B"] = tree_heap + kd_heap - state_bytes;  // goal: <= 64
}

void path_lengths(benchmark::internal::Benchmark* b) {
  b->ArgName("segments")->RangeMultiplier(4)->Range(4, 1024);
}

// Adding n nodes and extracting a path of L segments are both linear.
const int kRegistered = [] {
  using physplan::bench::key_counts;
  using physplan::bench::register_fitted;
  register_fitted("TreeAdd/d4", BM_TreeAdd<4, false>, key_counts, benchmark::oN);
  register_fitted("TreeAdd/d70", BM_TreeAdd<70, false>, key_counts, benchmark::oN);
  register_fitted("TreeAdd/d4/reserved", BM_TreeAdd<4, true>, key_counts, benchmark::oN);
  register_fitted("TreeAdd/d70/reserved", BM_TreeAdd<70, true>, key_counts, benchmark::oN);
  register_fitted("TreePathTo/d4", BM_TreePathTo<4>, path_lengths, benchmark::oN);
  register_fitted("TreePathTo/d70", BM_TreePathTo<70>, path_lengths, benchmark::oN);
  return 0;
}();

}  // namespace

BENCHMARK_TEMPLATE(BM_TreeMemory, 4, 4)
    ->Name("TreeMemory/d4")
    ->ArgName("n")
    ->Arg(10000)
    ->Arg(100000)
    ->Iterations(1);
BENCHMARK_TEMPLATE(BM_TreeMemory, 70, 2)
    ->Name("TreeMemory/d70")
    ->ArgName("n")
    ->Arg(10000)
    ->Arg(100000)
    ->Iterations(1);
