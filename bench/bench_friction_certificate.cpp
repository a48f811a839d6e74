// Frictional optima with certificate against without (issue 12 target: with certificate
// <= 3x plain, K = 3 on a 30-gon), and the independent check of the certificate. The
// star polygons of polygons.hpp, mu = 1/2, one thread. Not part of ctest.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "grasp/certify.hpp"
#include "grasp/friction_optimize.hpp"
#include "polygons.hpp"

namespace {

grasp::FrictionOptimizeOptions options(int K, bool certificate) {
  grasp::FrictionOptimizeOptions o;
  o.mu = grasp::Rational(1, 2);
  o.fingers = K;
  if (certificate) o.certificate_path = (std::filesystem::temp_directory_path() / "bench_friction.cert").string();
  return o;
}

// range(0) = K, range(1) = n, range(2) = with certificate (0/1)
void BM_optimize(benchmark::State& st) {
  const grasp::Polygon P = grasp::testing::star_polygon(std::size_t(st.range(1)), 1);
  const auto o = options(int(st.range(0)), st.range(2) != 0);
  grasp::FrictionOptimizeResult r;
  for (auto _ : st) r = grasp::optimize_friction(P, o);
  st.counters["quality"] = r.quality.eps.mid();
  st.counters["bytes"] = double(r.certificate.bytes);
  st.counters["tree_nodes"] = double(r.certificate.nodes);
}

void BM_certify(benchmark::State& st) {
  const grasp::Polygon P = grasp::testing::star_polygon(std::size_t(st.range(1)), 1);
  const auto o = options(int(st.range(0)), true);
  grasp::optimize_friction(P, o);
  bool ok = true;
  for (auto _ : st) ok = ok && grasp::certify::certify_file(o.certificate_path).certified;
  if (!ok) st.SkipWithError("the certificate was rejected");
  std::remove(o.certificate_path.c_str());
}

}  // namespace

BENCHMARK(BM_optimize)
    ->Args({2, 30, 0})->Args({2, 30, 1})->Args({3, 10, 0})->Args({3, 10, 1})->Args({3, 30, 0})->Args({3, 30, 1})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_certify)->Args({2, 30})->Args({3, 10})->Args({3, 30})->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
