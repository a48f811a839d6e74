// Frictional grasps (issue 12): grasp's float and exact eps_mu paths against a qhull
// evaluator written the way GraspIt! does it (src/gws.cpp, GWS::buildHyperplanesFromWrenches:
// qhull over the primitive wrenches with the options "qhull Pp n Qx C-0.0001", force
// closure iff no facet has a positive offset, quality = min over facets of -offset; any
// qhull error exit is GraspIt!'s "0 volume, quick exit"), here with the reentrant
// libqhull_r of Debian's libqhull-dev. Before the timings, a near-boundary report (stdout):
// grasps at, just above and just below their exact minimal friction mu*, and how often
// qhull's verdict is wrong or qhull fails, and the float path's verdict, against the exact
// kernel.
//   ./build/bench/bench_friction [--benchmark_filter=eps]
#include <benchmark/benchmark.h>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <cmath>
#include <cstdio>
#include <map>
#include <random>

#include "grasp/friction.hpp"
#include "grasp/friction_optimize.hpp"
#include "polygons.hpp"

namespace {

using grasp::Finger;
using grasp::Polygon;
using grasp::Rational;

// The true primitive wrenches in doubles (as a peer would compute them).
std::vector<double> wrenches(const Polygon& P, const std::vector<Finger>& f, double mu) {
  std::vector<double> w;
  const double rho = P.rho_double(), cx = grasp::to_double(P.centroid().x), cy = grasp::to_double(P.centroid().y);
  for (const auto& c : f) {
    const grasp::Edge& e = P.edge(c.edge);
    const double s = grasp::to_double(c.s);
    const double px = grasp::to_double(e.a.x) + s * grasp::to_double(e.dx) - cx;
    const double py = grasp::to_double(e.a.y) + s * grasp::to_double(e.dy) - cy;
    for (int k = 0; k < (mu > 0 ? 2 : 1); ++k) {
      const double sg = k ? -1.0 : 1.0;
      const double fx = e.unx + sg * mu * e.uny, fy = e.uny - sg * mu * e.unx;
      w.insert(w.end(), {fx, fy, (px * fy - py * fx) / rho});
    }
  }
  return w;
}

struct QhullVerdict {
  bool failed = false, closure = false;
  double eps = 0;
};

FILE* devnull() {
  static FILE* f = std::fopen("/dev/null", "w");
  return f;
}

QhullVerdict qhull_eps(std::vector<double> w) {
  QhullVerdict v;
  qhT qh_qh;
  qhT* qh = &qh_qh;
  qh_zero(qh, devnull());
  char flags[] = "qhull Pp n Qx C-0.0001";
  const int exitcode = qh_new_qhull(qh, 3, static_cast<int>(w.size() / 3), w.data(), False, flags, nullptr, devnull());
  if (exitcode) {
    v.failed = true;  // GraspIt!: "0 volume, quick exit"
  } else {
    facetT* facet;
    int positive = 0;
    double min_offset = -1;
    FORALLfacets {
      if (facet->offset > 0) ++positive;
      if (min_offset == -1 || -facet->offset < min_offset) min_offset = -facet->offset;
    }
    v.closure = positive == 0;
    v.eps = v.closure ? min_offset : 0;
  }
  qh->NOerrexit = True;
  qh_freeqhull(qh, !qh_ALL);
  int curlong, totlong;
  qh_memfreeshort(qh, &curlong, &totlong);
  return v;
}

const Polygon& polygon(std::size_t n) {
  static std::map<std::size_t, Polygon> cache;
  auto it = cache.find(n);
  if (it == cache.end()) it = cache.emplace(n, grasp::testing::star_polygon(n, 1)).first;
  return it->second;
}

// Generic grasps: random edges and s, K fingers, that are force closure at mu = 1/2.
const std::vector<std::vector<Finger>>& generic(int K) {
  static std::map<int, std::vector<std::vector<Finger>>> cache;
  auto& g = cache[K];
  if (!g.empty()) return g;
  const Polygon& P = polygon(30);
  std::mt19937 rng(12 + K);
  while (g.size() < 64) {
    std::vector<Finger> f;
    for (int j = 0; j < K; ++j) f.push_back(Finger{rng() % P.size(), Rational(static_cast<long>(rng() % 1001), 1000)});
    if (grasp::friction_force_closure(P, f, Rational(1, 2))) g.push_back(f);
  }
  return g;
}

void BM_eps_qhull_graspit(benchmark::State& st) {
  const Polygon& P = polygon(30);
  const auto& G = generic(static_cast<int>(st.range(0)));
  std::vector<std::vector<double>> W;
  for (const auto& f : G) W.push_back(wrenches(P, f, 0.5));
  double sum = 0;
  for (auto _ : st)
    for (const auto& w : W) sum += qhull_eps(w).eps;
  st.SetItemsProcessed(static_cast<long>(st.iterations() * W.size()));
  st.counters["mean_eps"] = sum / static_cast<double>(st.iterations() * W.size());
}

void BM_eps_float(benchmark::State& st) {
  const Polygon& P = polygon(30);
  const auto& G = generic(static_cast<int>(st.range(0)));
  double sum = 0;
  for (auto _ : st)
    for (const auto& f : G) sum += grasp::friction_eps_double(P, f, 0.5);
  st.SetItemsProcessed(static_cast<long>(st.iterations() * G.size()));
  st.counters["mean_eps"] = sum / static_cast<double>(st.iterations() * G.size());
}

// The same float path with the polygon's doubles converted once (grasp::FrictionFloatPolygon),
// as the qhull column gets its wrenches built before the timing loop.
void BM_eps_float_prepared(benchmark::State& st) {
  const Polygon& P = polygon(30);
  const grasp::FrictionFloatPolygon F(P);
  const auto& G = generic(static_cast<int>(st.range(0)));
  double sum = 0;
  for (auto _ : st)
    for (const auto& f : G) sum += F.eps(f, 0.5);
  st.SetItemsProcessed(static_cast<long>(st.iterations() * G.size()));
  st.counters["mean_eps"] = sum / static_cast<double>(st.iterations() * G.size());
}

// The exact verdict with the polygon's intervals converted once (FrictionFloatPolygon::force_closure):
// the same filter and exact fallback, beside the prepared float path.
void BM_closure_exact_prepared(benchmark::State& st) {
  const Polygon& P = polygon(30);
  const grasp::FrictionFloatPolygon F(P);
  const auto& G = generic(static_cast<int>(st.range(0)));
  const Rational mu(1, 2);
  long n = 0;
  for (auto _ : st)
    for (const auto& f : G) n += F.force_closure(f, mu);
  st.SetItemsProcessed(static_cast<long>(st.iterations() * G.size()));
  st.counters["closed"] = static_cast<double>(n) / static_cast<double>(st.iterations() * G.size());
}

void BM_closure_exact(benchmark::State& st) {
  const Polygon& P = polygon(30);
  const auto& G = generic(static_cast<int>(st.range(0)));
  long n = 0;
  for (auto _ : st)
    for (const auto& f : G) n += grasp::friction_force_closure(P, f, Rational(1, 2));
  st.SetItemsProcessed(static_cast<long>(st.iterations() * G.size()));
  st.counters["closed"] = static_cast<double>(n) / static_cast<double>(st.iterations());
}

void BM_eps_exact_enclosure(benchmark::State& st) {
  const Polygon& P = polygon(30);
  const auto& G = generic(static_cast<int>(st.range(0)));
  double sum = 0;
  for (auto _ : st)
    for (const auto& f : G) sum += grasp::evaluate_friction(P, f, Rational(1, 2), 128, false).eps.mid();
  st.SetItemsProcessed(static_cast<long>(st.iterations() * G.size()));
  st.counters["mean_eps"] = sum / static_cast<double>(st.iterations() * G.size());
}

void BM_mu_star_exact(benchmark::State& st) {
  const Polygon& P = polygon(30);
  const auto& G = generic(static_cast<int>(st.range(0)));
  for (auto _ : st)
    for (const auto& f : G) benchmark::DoNotOptimize(grasp::minimal_friction(P, f).infinite);
  st.SetItemsProcessed(static_cast<long>(st.iterations() * G.size()));
}

void BM_optimize(benchmark::State& st) {
  const Polygon& P = polygon(static_cast<std::size_t>(st.range(1)));
  grasp::FrictionOptimizeOptions o;
  o.mu = Rational(1, 2);
  o.fingers = static_cast<int>(st.range(0));
  grasp::FrictionOptimizeResult r;
  for (auto _ : st) {
    r = grasp::optimize_friction(P, o);
    benchmark::ClobberMemory();
  }
  st.counters["quality"] = r.quality.eps.mid();
  st.counters["nodes"] = static_cast<double>(r.nodes);
  st.counters["leaf_boxes"] = static_cast<double>(r.leaf_boxes);
}

// optimize --objective mustar --fingers 3: the full method (args: 1) and the branch and bound
// alone (0: no two-finger start, no exact zero test) on the star n-gon.
void BM_least_friction3(benchmark::State& st) {
  const Polygon& P = polygon(static_cast<std::size_t>(st.range(1)));
  grasp::LeastFrictionOptions o;
  o.exact_zero_test = o.two_finger_start = st.range(0) != 0;
  grasp::LeastFrictionThree r;
  for (auto _ : st) {
    r = grasp::least_friction_three_fingers(P, o);
    benchmark::ClobberMemory();
  }
  st.counters["mu_star"] = r.value.approx;
  st.counters["lower_bound"] = r.lower_bound;
  st.counters["boxes"] = static_cast<double>(r.boxes);
  st.counters["capped"] = r.capped;
}

BENCHMARK(BM_eps_qhull_graspit)->Arg(2)->Arg(3)->Arg(4);
BENCHMARK(BM_eps_float)->Arg(2)->Arg(3)->Arg(4);
BENCHMARK(BM_eps_float_prepared)->Arg(2)->Arg(3)->Arg(4);
BENCHMARK(BM_closure_exact)->Arg(2)->Arg(3)->Arg(4);
BENCHMARK(BM_closure_exact_prepared)->Arg(2)->Arg(3)->Arg(4);
BENCHMARK(BM_eps_exact_enclosure)->Arg(2)->Arg(3)->Arg(4);
BENCHMARK(BM_mu_star_exact)->Arg(2)->Arg(3);
BENCHMARK(BM_least_friction3)->Args({1, 30})->Args({0, 10})->Args({0, 30})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_optimize)->Args({2, 30})->Args({3, 30})->Args({3, 10})->Unit(benchmark::kMillisecond)->UseRealTime();

// Near the boundary: grasps with a positive finite mu*, evaluated at mu = mu* (exactly:
// no closure), mu* (1 +- 1e-13, 1e-9, 1e-6) (closure with tiny eps / no closure). The mu
// used is the double nearest to the target and the exact verdict is for that double.
void near_boundary_report() {
  struct Count {
    int cases = 0, qhull_fail = 0, qhull_wrong = 0, float_wrong = 0;
  };
  std::map<std::string, Count> by;
  const Polygon& P = polygon(30);
  std::mt19937 rng(2024);
  int found = 0;
  for (int t = 0; t < 20000 && found < 300; ++t) {
    const int K = 2 + t % 2;
    std::vector<Finger> f;
    for (int j = 0; j < K; ++j) f.push_back(Finger{rng() % P.size(), Rational(static_cast<long>(rng() % 101), 100)});
    const grasp::MuStar m = grasp::minimal_friction(P, f);
    if (m.infinite || m.attained || !(m.approx > 1e-3) || m.approx > 3) continue;
    ++found;
    const std::pair<const char*, double> at[7] = {{"at mu*", 1.0},           {"mu*(1+1e-13)", 1 + 1e-13},
                                                  {"mu*(1-1e-13)", 1 - 1e-13}, {"mu*(1+1e-9)", 1 + 1e-9},
                                                  {"mu*(1-1e-9)", 1 - 1e-9},   {"mu*(1+1e-6)", 1 + 1e-6},
                                                  {"mu*(1-1e-6)", 1 - 1e-6}};
    for (const auto& [name, factor] : at) {
      const double mu = m.approx * factor;
      const bool exact = grasp::friction_force_closure(P, f, Rational(mu));
      const QhullVerdict q = qhull_eps(wrenches(P, f, mu));
      const bool fl = grasp::friction_eps_double(P, f, mu) > 0;
      Count& c = by[std::string(name) + ", K=" + std::to_string(K)];
      ++c.cases;
      c.qhull_fail += q.failed;
      c.qhull_wrong += !q.failed && q.closure != exact;
      c.float_wrong += fl != exact;
    }
  }
  std::printf("near-boundary report (star 30-gon, seed 1; mu as the double nearest the target):\n");
  std::printf("%-22s %6s %11s %12s %12s %s\n", "case", "grasps", "qhull fails", "qhull wrong", "float wrong", "exact wrong");
  for (const auto& [name, c] : by)
    std::printf("%-22s %6d %11d %12d %12d %d (reference)\n", name.c_str(), c.cases, c.qhull_fail, c.qhull_wrong,
                c.float_wrong, 0);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  near_boundary_report();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
