// M_f optimizer and cell complex (issue 4): global M_f and complex construction
// against n, against discrete K = 50. Polygons: star_polygon(n, seed 1) (not
// rational-normal) and, for the exact path, hand-made rational-normal ones.
#include <benchmark/benchmark.h>

#include <map>

#include "grasp/mf.hpp"
#include "grasp/optimize.hpp"
#include "polygons.hpp"

using namespace grasp;

namespace {

OptimizeResult run(const Polygon& P, const std::string& method) {
  OptimizeOptions o;
  o.metric = Metric::F;
  o.method = method;
  o.resolution = 50;
  return optimize(P, o);
}

const Polygon& star(std::size_t n) {
  static std::map<std::size_t, Polygon> cache;
  auto it = cache.find(n);
  if (it == cache.end()) it = cache.emplace(n, testing::star_polygon(n, 1)).first;
  return it->second;
}

void BM_MfGlobal(benchmark::State& st) {
  const Polygon& P = star(st.range(0));
  OptimizeResult r;
  for (auto _ : st) r = run(P, "global");
  st.counters["M_f"] = r.value;
  st.counters["LPs"] = static_cast<double>(r.evaluations);
  st.counters["assignments"] = static_cast<double>(r.assignments);
}
BENCHMARK(BM_MfGlobal)->Arg(6)->Arg(10)->Arg(15)->Arg(20)->Arg(30)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MfGlobal)->Arg(50)->Arg(70)->Arg(100)->Iterations(1)->Unit(benchmark::kMillisecond);

void BM_MfDiscrete50(benchmark::State& st) {
  const Polygon& P = star(st.range(0));
  OptimizeResult r;
  for (auto _ : st) r = run(P, "discrete");
  st.counters["M_f"] = r.value;
  st.counters["evaluations"] = static_cast<double>(r.evaluations);
}
BENCHMARK(BM_MfDiscrete50)->Arg(6)->Arg(10)->Arg(15)->Arg(20)->Arg(30)->Unit(benchmark::kMillisecond);

// The complex of the optimal assignment and pattern of star(n).
void complex_bench(benchmark::State& st, bool faces) {
  const Polygon& P = star(st.range(0));
  const OptimizeResult r = run(P, "global");
  const complex::MfPolygon M = complex::make_mf_polygon(P);
  complex::ComplexOptions co;
  co.faces = faces;
  complex::CellComplex X;
  for (auto _ : st) X = complex::build_complex(M, r.assignment, r.sign_pattern, co);
  st.counters["cells"] = static_cast<double>(X.cells.size());
  st.counters["LPs"] = static_cast<double>(X.lps);
  if (faces) st.counters["faces<=3"] = static_cast<double>(X.f[0] + X.f[1] + X.f[2] + X.f[3]);
}
void BM_MfComplexCells(benchmark::State& st) { complex_bench(st, false); }
void BM_MfComplexFull(benchmark::State& st) { complex_bench(st, true); }
BENCHMARK(BM_MfComplexCells)->Arg(6)->Arg(10)->Arg(20)->Arg(30)->Arg(50)->Arg(100)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MfComplexFull)->Arg(6)->Arg(10)->Arg(20)->Arg(30)->Arg(50)->Arg(100)->Unit(benchmark::kMillisecond);

void BM_MfMethodComplex(benchmark::State& st) {
  const Polygon& P = star(st.range(0));
  OptimizeResult r;
  for (auto _ : st) r = run(P, "complex");
  st.counters["M_f"] = r.value;
}
BENCHMARK(BM_MfMethodComplex)->Arg(6)->Arg(8)->Arg(10)->Iterations(1)->Unit(benchmark::kMillisecond);

Polygon rn_hexagon() {
  std::vector<Point> v;
  for (auto [x, y] : std::vector<std::pair<int, int>>{{0, 0}, {8, 0}, {11, 4}, {8, 8}, {0, 8}, {-3, 4}})
    v.push_back(Point{Rational(x), Rational(y)});
  return Polygon::from_vertices(v);
}
Polygon rn_L() {
  std::vector<Point> v;
  for (auto [x, y] : std::vector<std::pair<int, int>>{{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 2}, {0, 2}})
    v.push_back(Point{Rational(x), Rational(y)});
  return Polygon::from_vertices(v);
}

void BM_MfGlobalExact(benchmark::State& st) {
  const Polygon P = st.range(0) == 0 ? rn_L() : rn_hexagon();
  OptimizeResult r;
  for (auto _ : st) r = run(P, "global");
  st.counters["degree"] = static_cast<double>(r.algebraic_coeffs.size() - 1);
}
BENCHMARK(BM_MfGlobalExact)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// (Certificates: bench_certify.cpp.)

}  // namespace

BENCHMARK_MAIN();
