// Certified optima at scale (issues 5 and 11): plain optimization, optimization with
// a certificate, and checking it, both metrics, on random star polygons
// (bench/polygons.hpp, seed 1), side by side in one run.
//   BM_Optimize{W,F}/n/threads             optimize(method global), no certificate
//   BM_Optimize{W,F}WithCertificate/n/t    the same, writing the certificate (format 2)
//   BM_Certify{W,F}/n/threads              certify_file on that certificate
// Counters: quality; nodes (arc nodes of the search); for certificates bytes (file
// size), survivors, direction and proof records; for certify the nodes it traversed.
//   ./build/bench/bench_certify [--benchmark_filter=...] [--benchmark_repetitions=3]
// The certificates go to a temporary directory, removed at exit.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <string>

#include "grasp/certify.hpp"
#include "grasp/optimize.hpp"
#include "polygons.hpp"

namespace {

namespace fs = std::filesystem;

const grasp::Polygon& polygon(std::size_t n) {
  static std::map<std::size_t, grasp::Polygon> cache;
  auto it = cache.find(n);
  if (it == cache.end()) it = cache.emplace(n, grasp::testing::star_polygon(n, 1)).first;
  return it->second;
}

const fs::path& work_dir() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("grasp_bench_certify_" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

std::string cert_path(std::size_t n, grasp::Metric m) {
  return (work_dir() / ("star" + std::to_string(n) + grasp::metric_name(m) + ".cert")).string();
}

void optimize(benchmark::State& state, grasp::Metric metric, bool cert) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  const grasp::Polygon& P = polygon(n);
  grasp::OptimizeOptions o;
  o.metric = metric;
  o.threads = static_cast<unsigned>(state.range(1));
  if (cert) o.certificate_path = cert_path(n, metric);
  grasp::OptimizeResult r;
  for (auto _ : state) {
    r = grasp::optimize(P, o);
    benchmark::ClobberMemory();  // (no DoNotOptimize on doubles: see bench_mw.cpp)
  }
  state.counters["quality"] = r.value;
  state.counters["nodes"] = static_cast<double>(r.nodes);
  if (cert) {
    state.counters["bytes"] = static_cast<double>(r.certificate.bytes);
    state.counters["survivors"] = static_cast<double>(r.certificate.survivors);
    state.counters["directions"] = static_cast<double>(r.certificate.direction_records);
    state.counters["proofs"] = static_cast<double>(r.certificate.proof_records);
  }
}

void check(benchmark::State& state, grasp::Metric metric) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  const std::string path = cert_path(n, metric);
  if (!fs::exists(path)) {  // written by the WithCertificate benchmark, or here
    grasp::OptimizeOptions o;
    o.metric = metric;
    o.certificate_path = path;
    grasp::optimize(polygon(n), o);
  }
  grasp::certify::Result r;
  for (auto _ : state) {
    r = grasp::certify::certify_file(path, static_cast<unsigned>(state.range(1)));
    benchmark::ClobberMemory();
  }
  if (!r.certified) state.SkipWithError(("not certified: " + r.summary()).c_str());
  state.counters["nodes"] = static_cast<double>(r.nodes);
  state.counters["survivors"] = static_cast<double>(r.assignments_checked);
  state.counters["fallbacks"] = static_cast<double>(r.interval_fallbacks);
  state.counters["bytes"] = static_cast<double>(fs::file_size(path));
}

void BM_OptimizeW(benchmark::State& s) { optimize(s, grasp::Metric::W, false); }
void BM_OptimizeWWithCertificate(benchmark::State& s) { optimize(s, grasp::Metric::W, true); }
void BM_CertifyW(benchmark::State& s) { check(s, grasp::Metric::W); }
void BM_OptimizeF(benchmark::State& s) { optimize(s, grasp::Metric::F, false); }
void BM_OptimizeFWithCertificate(benchmark::State& s) { optimize(s, grasp::Metric::F, true); }
void BM_CertifyF(benchmark::State& s) { check(s, grasp::Metric::F); }

#define SIZES                                                                                                   \
  ->ArgsProduct({{30, 60, 100, 200}, {1}})->Args({100, 2})->Args({200, 2})->Unit(benchmark::kMillisecond) \
      ->UseRealTime()
BENCHMARK(BM_OptimizeW) SIZES;
BENCHMARK(BM_OptimizeWWithCertificate) SIZES;
BENCHMARK(BM_CertifyW) SIZES;
BENCHMARK(BM_OptimizeF) SIZES;
BENCHMARK(BM_OptimizeFWithCertificate) SIZES;
BENCHMARK(BM_CertifyF) SIZES;

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::error_code ec;
  fs::remove_all(work_dir(), ec);
  return 0;
}
