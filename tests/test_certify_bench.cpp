// Check time on random star-shaped n-gons (not rational-normal), with honest proofs
// for every assignment the cheap bounds leave, at k about 5% above the best grasp the
// float search finds. n = 10 always; n = 20, 30 when GRASP_CERTIFY_BENCH=1 (slow to
// build: the proof builder is a float search plus an LP per box). Certificates are
// written to GRASP_CERTIFY_BENCH_DIR when set, to time `grasp certify` on them.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <random>

#include "certify_testkit.hpp"
#include "grasp/grasp.hpp"

using namespace testkit;

namespace {

std::vector<Point> star_polygon(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3), radius(0.6, 1.0);
  std::vector<Point> v;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * (i + jitter(rng)) / n, r = radius(rng);
    v.push_back({Rational(long(std::lround(1000 * r * std::cos(a))), 1000),
                 Rational(long(std::lround(1000 * r * std::sin(a))), 1000)});
  }
  return Polygon::from_vertices(v).vertices();
}

struct Bench {
  std::size_t n, proofs, leaves;
  double build_s, check_s;
  bool certified;
};

Bench bench(int n, char metric, unsigned seed) {
  Spec sp;
  sp.vertices = star_polygon(n, seed);
  sp.metric = metric;
  const Polygon P = Polygon::from_vertices(sp.vertices);
  const Model M(P);
  const auto t0 = std::chrono::steady_clock::now();
  // The best grasp the float search finds, over the assignments whose normals span.
  const grasp::certify::CheapBounds spanning(P, metric, Rational(1, 1000000));
  double best = -1;
  Edges be{};
  S bs{};
  for (const Edges& ed : grasp::certify::canonical_assignments(P.size())) {
    if (spanning.refutes(ed)) continue;
    for (int sigma : {1, -1}) {
      const auto [s, q] = best_in_box(M, metric, ed, sigma, Box(), 2);
      if (q > best) best = q, be = ed, bs = s;
    }
  }
  grasp::Grasp g;
  for (int j = 0; j < 4; ++j) {
    sp.fingers[j] = {be[j], dyadic(bs[j], 20)};
    g[j] = {be[j], sp.fingers[j].second};
  }
  const auto q = grasp::evaluate_grasp(P, g);
  const grasp::Interval& val = metric == 'w' ? q.mw : q.mf;
  sp.lo = val.lower_rational();
  sp.hi = val.upper_rational();
  json cert;
  for (double gap = 0.05;; gap *= 2) {
    sp.epsilon = dyadic(gap * grasp::to_double(sp.hi), 30);
    int missing = 0;
    cert = build_certificate(sp, &missing);
    if (!missing) break;
  }
  const double build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (const char* dir = std::getenv("GRASP_CERTIFY_BENCH_DIR"))
    std::ofstream(std::string(dir) + "/random" + std::to_string(n) + metric + ".certificate.json") << cert.dump();
  const auto r = certify(cert);
  return {P.size(), r.refuted_by_proof, r.leaves, build_s, r.seconds, r.certified};
}

void run(int n) {
  for (char metric : {'w', 'f'}) {
    const Bench b = bench(n, metric, 1000 + n);
    EXPECT_TRUE(b.certified);
    std::printf("%zu-gon M_%c: %zu proofs (%zu leaves): built in %.2f s, checked in %.3f s\n", b.n, metric, b.proofs,
                b.leaves, b.build_s, b.check_s);
  }
}

}  // namespace

TEST(CertifyBench, RandomTenGon) { run(10); }

TEST(CertifyBench, RandomTwentyAndThirtyGons) {
  if (!std::getenv("GRASP_CERTIFY_BENCH")) GTEST_SKIP() << "set GRASP_CERTIFY_BENCH=1";
  run(20);
  run(30);
}
