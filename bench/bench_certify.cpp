// Certificates (issue 5): checking against optimizing, both metrics, on random star
// polygons (bench/polygons.hpp, seed 1), one core.
//   BM_Optimize{W,F}/n                 optimize(method global), no certificate
//   BM_Optimize{W,F}WithCertificate/n  the same with OptimizeOptions::certificate
//                                      (the proofs; not their JSON serialization)
//   BM_Certify{W,F}/n                  certify_text on the certificate JSON
// The certificate JSON is written by the library (grasp/result_json.hpp) once per
// polygon and metric, before the first BM_Certify iteration. Counters of BM_Certify: proofs (pairs refuted by a listed
// proof), cheap (pairs refuted by the cheap bounds), leaves, bytes (file size).
//   ./build/bench/bench_certify [--benchmark_filter=Certify]
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unistd.h>

#include "grasp/certify.hpp"
#include "grasp/optimize.hpp"
#include "grasp/result_json.hpp"
#include "polygons.hpp"

namespace {

const grasp::Polygon& polygon(std::size_t n) {
  static std::map<std::size_t, grasp::Polygon> cache;
  auto it = cache.find(n);
  if (it == cache.end()) it = cache.emplace(n, grasp::testing::star_polygon(n, 1)).first;
  return it->second;
}


// The certificate of star_polygon(n, 1) under metric m, as the library writes it.
const std::string& certificate(std::size_t n, char m) {
  static std::map<std::pair<std::size_t, char>, std::string> cache;
  const auto key = std::make_pair(n, m);
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  grasp::OptimizeOptions o;
  o.metric = m == 'w' ? grasp::Metric::W : grasp::Metric::F;
  o.certificate = true;
  const grasp::Polygon& P = polygon(n);
  const grasp::OptimizeResult r = grasp::optimize(P, o);
  std::stringstream ss;
  ss << grasp::certificate_json(P, r).dump(1) << "\n";
  return cache.emplace(key, ss.str()).first->second;
}

void optimize(benchmark::State& state, grasp::Metric metric, bool cert) {
  const grasp::Polygon& P = polygon(static_cast<std::size_t>(state.range(0)));
  grasp::OptimizeOptions o;
  o.metric = metric;
  o.method = "global";
  o.certificate = cert;
  grasp::OptimizeResult r;
  for (auto _ : state) {
    r = grasp::optimize(P, o);
    benchmark::ClobberMemory();  // (no DoNotOptimize on doubles: see bench_mw.cpp)
  }
  state.counters["quality"] = r.value;
  state.counters["assignments"] = static_cast<double>(r.assignments);
  state.counters["pruned"] = static_cast<double>(r.pruned);
  if (cert) {
    state.counters["proofs"] = static_cast<double>(r.certificates.size());
    state.counters["epsilon"] = grasp::to_double(r.cert_epsilon);
  }
}

void check(benchmark::State& state, char m) {
  const std::string& text = certificate(static_cast<std::size_t>(state.range(0)), m);
  grasp::certify::Result r;
  for (auto _ : state) {
    r = grasp::certify::certify_text(text);
    benchmark::ClobberMemory();
  }
  if (!r.certified) state.SkipWithError(("not certified: " + r.summary()).c_str());
  state.counters["proofs"] = static_cast<double>(r.refuted_by_proof);
  state.counters["cheap"] = static_cast<double>(r.refuted_by_cheap_bound);
  state.counters["pairs"] = static_cast<double>(r.assignments_checked);
  state.counters["leaves"] = static_cast<double>(r.leaves);
  state.counters["fallbacks"] = static_cast<double>(r.interval_fallbacks);
  state.counters["bytes"] = static_cast<double>(text.size());
}

void BM_OptimizeW(benchmark::State& s) { optimize(s, grasp::Metric::W, false); }
void BM_OptimizeWWithCertificate(benchmark::State& s) { optimize(s, grasp::Metric::W, true); }
void BM_CertifyW(benchmark::State& s) { check(s, 'w'); }
void BM_OptimizeF(benchmark::State& s) { optimize(s, grasp::Metric::F, false); }
void BM_OptimizeFWithCertificate(benchmark::State& s) { optimize(s, grasp::Metric::F, true); }
void BM_CertifyF(benchmark::State& s) { check(s, 'f'); }

#define OPTS ->Unit(benchmark::kMillisecond)->UseRealTime()
// Sizes whose benchmarks take more than about a minute in all are left out: M_w at
// n = 100 (the certificate at n = 60 takes ~13 s of CPU, with 49 k proofs and a 51 MB
// file; ~n^4 growth makes n = 100 several minutes), M_f at n = 60 and 100 (a
// certificate at n = 30 takes ~6-8 s and grows about as n^4).
#define W_SIZES ->Arg(6)->Arg(10)->Arg(20)->Arg(30)->Arg(60) OPTS
#define F_SIZES ->Arg(6)->Arg(10)->Arg(20)->Arg(30) OPTS
BENCHMARK(BM_OptimizeW) W_SIZES;
BENCHMARK(BM_OptimizeWWithCertificate) W_SIZES;
BENCHMARK(BM_CertifyW) W_SIZES;
BENCHMARK(BM_OptimizeF) F_SIZES;
BENCHMARK(BM_OptimizeFWithCertificate) F_SIZES;
BENCHMARK(BM_CertifyF) F_SIZES;

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
