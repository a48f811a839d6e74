// The exact M_w optimum (issue 13) against the float optimum, both with a certificate,
// on rational-normal random polygons of 10 to 30 vertices (grasp generate's closed walks
// on 100 Pythagorean lines, seed 1, the first polygon of exactly n vertices).
//   BM_FloatWithCertificate/n   optimize --metric w --certificate (exact_mw off, gap 1e-15)
//   BM_ExactWithCertificate/n   the same with the exact optimum (gap 2^-100)
//   BM_FloatNoCert/n, BM_ExactNoCert/n   both without a certificate (where the time goes)
// Counters: quality; degree (of M_w^2's polynomial, 0 if not derived); ratio target 2.
//   ./build/bench/bench_mw_exact [--benchmark_filter=...]
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>

#include "grasp/generate.hpp"
#include "grasp/optimize.hpp"

namespace {

namespace fs = std::filesystem;

const grasp::Polygon& polygon(int n) {
  static std::map<int, grasp::Polygon> cache;
  auto it = cache.find(n);
  if (it == cache.end()) {
    grasp::GenerateOptions g;
    g.count = 1;
    g.seed = 1;
    g.min_vertices = n;
    g.max_vertices = n;
    const auto r = grasp::generate_polygons(g);
    if (r.polygons.empty()) throw std::runtime_error("no polygon of " + std::to_string(n) + " vertices");
    it = cache.emplace(n, grasp::Polygon::from_vertices(r.polygons[0].vertices)).first;
  }
  return it->second;
}

std::string cert_path() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("grasp_bench_mw_exact_" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
  }();
  return (dir / "mw.cert").string();
}

void run(benchmark::State& state, bool exact, bool cert = true) {
  const grasp::Polygon& P = polygon(static_cast<int>(state.range(0)));
  grasp::OptimizeOptions o;
  o.metric = grasp::Metric::W;
  o.exact_mw = exact;
  o.threads = 1;
  if (cert) o.certificate_path = cert_path();
  grasp::OptimizeResult r;
  for (auto _ : state) {
    r = grasp::optimize(P, o);
    benchmark::ClobberMemory();
  }
  state.counters["quality"] = r.value;
  state.counters["degree"] = r.has_squared ? static_cast<double>(r.squared_coeffs.size() - 1) : 0;
}

void BM_FloatWithCertificate(benchmark::State& s) { run(s, false); }
void BM_ExactWithCertificate(benchmark::State& s) { run(s, true); }

#define SIZES ->Arg(10)->Arg(12)->Arg(14)->Arg(16)->Arg(20)->Arg(25)->Arg(30)->Unit(benchmark::kMillisecond)->UseRealTime()
BENCHMARK(BM_FloatWithCertificate) SIZES;
void BM_FloatNoCert(benchmark::State& s) { run(s, false, false); }
void BM_ExactNoCert(benchmark::State& s) { run(s, true, false); }
BENCHMARK(BM_FloatNoCert) SIZES;
BENCHMARK(BM_ExactNoCert) SIZES;
BENCHMARK(BM_ExactWithCertificate) SIZES;

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  std::error_code ec;
  fs::remove_all(fs::path(cert_path()).parent_path(), ec);
  return 0;
}
