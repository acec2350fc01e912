// SPDX-License-Identifier: BSD-3-Clause
// physplan-micro's main: Google Benchmark's own (benchmark_main), but for one refusal. Google
// Benchmark's CSV reporter aborts the program when two benchmarks report different counters
// ("All counters must be present in each run"), and physplan-micro's benchmarks each report
// their own (per_step, awake, nodes, ...): a CSV request is refused before any benchmark runs,
// with what to use instead.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <string_view>

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "--benchmark_format=csv" || arg == "--benchmark_out_format=csv") {
      std::fprintf(stderr,
                   "physplan-micro: %s: refused: Google Benchmark's CSV output needs every "
                   "benchmark to report the same counters, and these report their own; use "
                   "--benchmark_format=json (or console), or --benchmark_out=FILE "
                   "--benchmark_out_format=json, which bench/micro/figures.py reads\n",
                   argv[i]);
      return 2;
    }
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
