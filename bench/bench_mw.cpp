// M_w optimizers (issue 3): discrete (K = 25, 50), paper and global on random star
// polygons with 6 to 100 vertices (bench/polygons.hpp, seed 1), one core. Counters:
// quality (the M_w found), assignments, pruned (by the cheap bounds), evaluations.
//   ./build/bench/bench_mw [--benchmark_filter=global]
#include <benchmark/benchmark.h>

#include <map>

#include "grasp/optimize.hpp"
#include "polygons.hpp"

namespace {

const grasp::Polygon& polygon(std::size_t n) {
  static std::map<std::size_t, grasp::Polygon> cache;
  auto it = cache.find(n);
  if (it == cache.end()) it = cache.emplace(n, grasp::testing::star_polygon(n, 1)).first;
  return it->second;
}

void run(benchmark::State& state, const std::string& method, int K) {
  const grasp::Polygon& P = polygon(static_cast<std::size_t>(state.range(0)));
  grasp::OptimizeOptions o;
  o.metric = grasp::Metric::W;
  o.method = method;
  o.resolution = K;
  grasp::OptimizeResult r;
  for (auto _ : state) {
    r = grasp::optimize(P, o);
    // (DoNotOptimize(r.value) would pass the double through a "+r" asm operand,
    // which this library version corrupts; the call has side effects anyway.)
    benchmark::ClobberMemory();
  }
  state.counters["quality"] = r.value;
  state.counters["type"] = r.type;
  state.counters["assignments"] = static_cast<double>(r.assignments);
  state.counters["pruned"] = static_cast<double>(r.pruned);
  state.counters["evaluations"] = static_cast<double>(r.evaluations);
}

void BM_discrete25(benchmark::State& s) { run(s, "discrete", 25); }
void BM_discrete50(benchmark::State& s) { run(s, "discrete", 50); }
void BM_paper(benchmark::State& s) { run(s, "paper", 50); }
void BM_global(benchmark::State& s) { run(s, "global", 50); }

#define SIZES ->Arg(6)->Arg(10)->Arg(20)->Arg(30)->Arg(60)->Arg(100)->Unit(benchmark::kMillisecond)->UseRealTime()
BENCHMARK(BM_discrete25) SIZES;
BENCHMARK(BM_discrete50) SIZES;
BENCHMARK(BM_paper) SIZES;
BENCHMARK(BM_global) SIZES;

}  // namespace

BENCHMARK_MAIN();
