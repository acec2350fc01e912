// SPDX-License-Identifier: BSD-3-Clause
// Tutorial 12: microbenchmarking a planner internal with Google Benchmark.
//
// The internal is RRT's step 2, "which tree node is nearest x_rand?", done two ways: the linear
// scan (LinearNearest) and the k-d tree (KdTreeNearest). The program first checks that both give
// the same answers, then times one query of each at four tree sizes, writes Google Benchmark's
// JSON to 12_microbenchmarking.json, and reads it back to print the speed-up.
//
// Without flags it runs briefly (--benchmark_min_time=0.01), as ctest runs it; any Google
// Benchmark flag given on the command line overrides the defaults (see README.md).
#include <benchmark/benchmark.h>

#include <array>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "physplan/nearest.hpp"
#include "physplan/rng.hpp"
#include "physplan/systems/point_mass.hpp"

namespace pm = physplan::point_mass;
using physplan::Index;
using physplan::NearestKind;
using physplan::Real;

namespace {

// [tutorial:inputs]
// Keys as RRT stores them: the point mass's metric key (x, y, 0.5 vx, 0.5 vy), drawn the way
// x_rand is drawn, uniformly from the state space's sampling box. Built once, before any timing.
constexpr int kDim = 4;
constexpr std::int64_t kQueries = 1024;  // distinct queries, cycled (a power of two)
constexpr std::array<std::int64_t, 4> kSizes = {100, 1000, 10000, 100000};  // tree nodes

std::vector<Real> sample_keys(std::int64_t count, std::uint64_t seed) {
  static pm::PointMassSystem system(pm::open_field());
  physplan::Rng rng(seed);
  std::vector<Real> keys(static_cast<std::size_t>(count * kDim));
  for (std::int64_t i = 0; i < count; ++i)
    system.state_space().sample_metric(rng, {keys.data() + i * kDim, kDim});
  return keys;
}

physplan::StateView key(const std::vector<Real>& keys, std::int64_t i) {
  return {keys.data() + i * kDim, kDim};
}

// A nearest-neighbour structure holding the first n keys, as a tree of n nodes would.
std::unique_ptr<physplan::NearestNeighbours> build(NearestKind kind, const std::vector<Real>& keys,
                                                   std::int64_t n) {
  auto nn = physplan::make_nearest(kind, kDim);
  for (std::int64_t i = 0; i < n; ++i) nn->add(key(keys, i), static_cast<Index>(i));
  return nn;
}
// [/tutorial:inputs]

// [tutorial:benchmark]
// One timed iteration is one query. Everything before the loop is set-up, not timed.
void BM_NearestQuery(benchmark::State& state, NearestKind kind) {
  const std::int64_t n = state.range(0);
  const std::vector<Real> keys = sample_keys(n, 1);
  const std::vector<Real> queries = sample_keys(kQueries, 2);
  const auto nn = build(kind, keys, n);

  std::int64_t q = 0;
  for (auto _ : state) {
    // DoNotOptimize: the result is "used", so the compiler cannot drop the call.
    benchmark::DoNotOptimize(nn->nearest(key(queries, q)));
    q = (q + 1) & (kQueries - 1);
  }
  state.SetItemsProcessed(state.iterations());  // prints items_per_second: queries a second
}

// The tree sizes, as the argument n: BM_NearestQuery/<variant>/n:100 ... /n:100000.
void sizes(benchmark::internal::Benchmark* b) {
  b->ArgName("n");
  for (const std::int64_t n : kSizes) b->Arg(n);
}

}  // namespace

// One function, two variants: BENCHMARK_CAPTURE passes the extra argument and names the variant.
BENCHMARK_CAPTURE(BM_NearestQuery, linear, NearestKind::kLinear)->Apply(sizes);
BENCHMARK_CAPTURE(BM_NearestQuery, kdtree, NearestKind::kKdTree)->Apply(sizes);
// [/tutorial:benchmark]

int main(int argc, char** argv) {
  // [tutorial:agree]
  // First make sure the two variants compute the same thing: a faster wrong answer is no
  // speed-up. Both searches are exact, so the nearest id must be the same for every query.
  const std::vector<Real> queries = sample_keys(kQueries, 2);
  for (const std::int64_t n : kSizes) {
    const std::vector<Real> keys = sample_keys(n, 1);
    const auto linear = build(NearestKind::kLinear, keys, n);
    const auto kdtree = build(NearestKind::kKdTree, keys, n);
    std::int64_t same = 0;
    for (std::int64_t q = 0; q < kQueries; ++q)
      same += linear->nearest(key(queries, q)) == kdtree->nearest(key(queries, q)) ? 1 : 0;
    std::printf("n = %6lld: linear and kdtree give the same nearest id for %lld of %lld queries\n",
                static_cast<long long>(n), static_cast<long long>(same),
                static_cast<long long>(kQueries));
  }
  // [/tutorial:agree]

  // [tutorial:main]
  // Defaults first, then the command line: a flag given twice takes its last value, so any
  // --benchmark_... flag of yours overrides these.
  const std::string json_file = "12_microbenchmarking.json";
  std::vector<std::string> defaults = {"--benchmark_min_time=0.01", "--benchmark_out=" + json_file,
                                       "--benchmark_out_format=json"};
  std::vector<char*> args = {argv[0]};
  for (std::string& d : defaults) args.push_back(d.data());
  for (int i = 1; i < argc; ++i) args.push_back(argv[i]);
  constexpr std::string_view kOut = "--benchmark_out=";
  std::string written = json_file;  // where the JSON goes: the last --benchmark_out wins
  for (const char* a : args)
    if (std::string_view(a).starts_with(kOut)) written = a + kOut.size();
  int count = static_cast<int>(args.size());
  benchmark::Initialize(&count, args.data());
  if (benchmark::ReportUnrecognizedArguments(count, args.data())) return 2;
  std::printf("\n");
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  // [/tutorial:main]

  // [tutorial:json]
  // The JSON is for tools (bench/compare.sh, bench/micro/figures.py, a notebook): "context"
  // describes the machine and the run, "benchmarks" holds one entry per benchmark (and, with
  // repetitions, per repetition and aggregate). Here we read it back for the speed-up.
  std::ifstream in(written);
  if (!in) return 1;  // Google Benchmark has said why
  const nlohmann::json results = nlohmann::json::parse(in);
  std::map<std::string, std::map<std::int64_t, Real>> cpu_ns;  // variant -> n -> ns a query
  for (const nlohmann::json& b : results["benchmarks"]) {
    // A plain run or, with --benchmark_repetitions, the median of the repetitions (it comes
    // after them, so it wins); the other aggregates (mean, stddev, cv) are skipped.
    if (b.value("run_type", "") != "iteration" && b.value("aggregate_name", "") != "median")
      continue;
    const std::string name = b["run_name"];  // "BM_NearestQuery/kdtree/n:1000"
    const std::size_t first = name.find('/'), second = name.find('/', first + 1);
    const std::string variant = name.substr(first + 1, second - first - 1);
    const std::int64_t n = std::stoll(name.substr(second + 3));  // after "/n:"
    cpu_ns[variant][n] = b["cpu_time"].get<Real>();              // in the benchmark's time_unit, ns
  }
  std::printf("\n%s: %zu linear and %zu kdtree benchmarks, on %d CPUs at %.0f MHz\n",
              written.c_str(), cpu_ns["linear"].size(), cpu_ns["kdtree"].size(),
              results["context"]["num_cpus"].get<int>(),
              results["context"]["mhz_per_cpu"].get<Real>());
  std::printf("%8s %12s %12s %10s\n", "n", "linear", "kdtree", "speed-up");
  for (const std::int64_t n : kSizes) {
    if (!cpu_ns["linear"].count(n) || !cpu_ns["kdtree"].count(n)) continue;
    std::printf("%8lld %9.0f ns %9.0f ns %9.1fx\n", static_cast<long long>(n), cpu_ns["linear"][n],
                cpu_ns["kdtree"][n], cpu_ns["linear"][n] / cpu_ns["kdtree"][n]);
  }
  // [/tutorial:json]
  return 0;
}
