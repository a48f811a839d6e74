// The checker accepts honest proofs built test-side (tests/certify_testkit.hpp) for
// every assignment the cheap bounds leave, at k about 5% above the best grasp the float
// search finds, on a random star-shaped 10-gon (not rational-normal), both metrics.
// Timing belongs to bench/bench_certify.cpp, not here.
#include <gtest/gtest.h>

#include <random>

#include "canonical_testutil.hpp"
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

grasp::certify::Result build_and_check(int n, char metric, unsigned seed) {
  Spec sp;
  sp.vertices = star_polygon(n, seed);
  sp.metric = metric;
  const Polygon P = Polygon::from_vertices(sp.vertices);
  const Model M(P);
  // The best grasp the float search finds, over the assignments whose normals span.
  const grasp::certify::CheapBounds spanning(P, metric, Rational(1, 1000000));
  double best = -1;
  Edges be{};
  S bs{};
  for (const Edges& ed : gt::canonical_assignments(P.size())) {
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
  return certify(cert);
}

}  // namespace

TEST(CertifyBuiltProofs, RandomTenGon) {
  for (char metric : {'w', 'f'}) {
    const auto r = build_and_check(10, metric, 1010);
    EXPECT_TRUE(r.certified) << "M_" << metric << ": " << r.summary();
    // every (assignment, pattern) pair is examined, and some need their listed proof
    EXPECT_EQ(r.assignments_checked, 2 * gt::canonical_assignments(10).size());
    EXPECT_GT(r.refuted_by_proof, 0u);
  }
}
