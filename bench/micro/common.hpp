// SPDX-License-Identifier: BSD-3-Clause
// What the micro-benchmarks share besides their inputs (inputs.hpp): how one fitted to a
// complexity is registered (its name, its function, the sizes it runs at, the complexity), the
// sizes of the nearest-neighbour and tree benchmarks, and the counter of the time per item.
#pragma once

#include <cstdint>
#include <string>

#include <benchmark/benchmark.h>

namespace physplan::bench {

// The number of keys or nodes: Range(1 << 10, 1 << 17) with multiplier 4, plus 10k and 100k so
// that those figures can be read directly; in increasing order so the output reads top to bottom.
inline void key_counts(benchmark::internal::Benchmark* b) {
  b->ArgName("n");
  for (std::int64_t n : {1 << 10, 1 << 12, 10000, 1 << 14, 1 << 16, 100000, 1 << 17}) b->Arg(n);
}

// Registers `fn` as `name`, run at the sizes `sizes` sets and fitted to `complexity`.
inline void register_fitted(const std::string& name, void (*fn)(benchmark::State&),
                            void (*sizes)(benchmark::internal::Benchmark*),
                            benchmark::BigO complexity) {
  benchmark::RegisterBenchmark(name.c_str(), fn)->Apply(sizes)->Complexity(complexity);
}

// A counter of the time one of the `items` an iteration processes takes (steps, insertions,
// checks): seconds per item in the output.
inline benchmark::Counter time_per_item(double items) {
  return benchmark::Counter(
      items, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

}  // namespace physplan::bench
