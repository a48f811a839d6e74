// The certificate checker (certify/) on certificates built here by hand and by the
// test-side proof builder (tests/certify_testkit.hpp).
#include <gtest/gtest.h>

#include "canonical_testutil.hpp"
#include "certify_testkit.hpp"
#include "grasp/error.hpp"
#include "grasp/grasp.hpp"

#include <random>

using namespace testkit;
using grasp::certify::Result;

namespace {

// ---- The unit square under M_w, derived by hand ---------------------------------
// Centroid c = (1/2, 1/2), A = 1, J = 1/6, so rho^2 = 1/6. Along each edge the torque
// runs over [-1/(2 rho), 1/(2 rho)] = [-sqrt(6)/2, sqrt(6)/2]. Put two fingers at the
// corner (1,0) (edge 0 at s = 1, edge 1 at s = 0) and two at the opposite corner (0,1)
// (edge 2 at s = 1, edge 3 at s = 0). Their wrenches are (0, 1, a), (0, -1, a),
// (-1, 0, -a), (1, 0, -a) with a = sqrt(6)/2: a tetrahedron whose opposite edges
// A = {(0, +-1, a)} and B = {(+-1, 0, -a)} are perpendicular. The facet through A and
// (1, 0, -a) has normal (0, 2, 0) x (1, 1, -2a) = (-4a, 0, -2), so its distance from the
// origin is 2a / sqrt(16 a^2 + 4) = a / sqrt(4 a^2 + 1); by symmetry all four facets
// agree: M_w^2 = a^2 / (4 a^2 + 1) = (3/2) / 7 = 3/14. Shifting the fingers inward
// lowers |a| and the distance a / sqrt(4a^2+1) increases with a, and any assignment other
// than {0,1,2,3} has normals that do not positively span the plane, so this is the
// optimum (the grid search below agrees).
//
// The 2 x 1 rectangle, centred: the same tetrahedron with torques a on the long edges
// and -b on the short ones has facet distances a / sqrt((a+b)^2+1) and b / sqrt((a+b)^2+1);
// with b at its largest, b = 1/(2 rho), the best long-edge torque is a = b, i.e. the
// long-edge fingers at distance 1/2 from the centre line: s = 3/4 on edges 0 and 2, and
// M_w^2 = b^2 / (4 b^2 + 1) with b^2 = 3 / (a_len^2 + b_len^2) -> 3 b^2 / (a^2 + 13 b^2) = 3/17.
const json& square_certificate() {
  static const json j = build_certificate(square_mw());
  return j;
}

double grid_best(const Spec& sp, const Edges& ed) {
  const Model M(Polygon::from_vertices(sp.vertices));
  double best = -1;
  for (int sigma : {1, -1}) best = std::max(best, best_in_box(M, sp.metric, ed, sigma, Box(), 16).second);
  return best;
}

}  // namespace

TEST(CertifyDerivation, SquareMwOptimumIsSqrt3Over14) {
  const Spec sp = square_mw();
  const Polygon P = Polygon::from_vertices(sp.vertices);
  grasp::Grasp g;
  for (int j = 0; j < 4; ++j) g[j] = {sp.fingers[j].first, sp.fingers[j].second};
  const auto q = grasp::evaluate_grasp(P, g);
  ASSERT_TRUE(q.exact);
  EXPECT_EQ(q.mw_sq, Rational(3, 14));
  EXPECT_LE(grid_best(sp, {0, 1, 2, 3}), std::sqrt(3.0 / 14) + 1e-9);
  EXPECT_GE(grid_best(sp, {0, 1, 2, 3}), std::sqrt(3.0 / 14) - 1e-9);
}

TEST(CertifyDerivation, RectangleMwOptimumIsSqrt3Over17) {
  const Spec sp = rectangle_mw();
  const Polygon P = Polygon::from_vertices(sp.vertices);
  grasp::Grasp g;
  for (int j = 0; j < 4; ++j) g[j] = {sp.fingers[j].first, sp.fingers[j].second};
  const auto q = grasp::evaluate_grasp(P, g);
  ASSERT_TRUE(q.exact);
  EXPECT_EQ(q.mw_sq, Rational(3, 17));
  EXPECT_LE(grid_best(sp, {0, 1, 2, 3}), std::sqrt(3.0 / 17) + 1e-9);
}

TEST(Certify, SquareMwCertified) {
  const Result r = certify(square_certificate());
  EXPECT_TRUE(r.certified) << r.summary();
  EXPECT_EQ(r.assignments_checked, 38u);  // 19 canonical assignments x 2 patterns
  EXPECT_EQ(r.refuted_by_proof, 2u);      // {0,1,2,3} +/-: the only one whose normals span
  EXPECT_EQ(r.refuted_by_cheap_bound, 36u);
  // The exact interval, then the same in decimals rounded outward (lower end down).
  EXPECT_EQ(r.summary(),
            "CERTIFIED [11572751247/25000000000, 46391004989/100000000000) gap 1/1000\n"
            "  in decimals, rounded outward: [4.6291004987999999e-01, 4.6391004989000001e-01), gap 1.01e-03");
}

TEST(Certify, RectangleMwCertified) {
  const Result r = certify(build_certificate(rectangle_mw()));
  EXPECT_TRUE(r.certified) << r.summary();
  EXPECT_EQ(r.refuted_by_proof, 2u);
}

// ---- M_f -------------------------------------------------------------------------
// The grid search finds the square's M_f optimum 1/3 at the same corner grasp (exact
// below); the checker then needs M_f proofs (lambda leaves) for {0,1,2,3}.
Spec square_mf() {
  Spec sp = square_mw();
  sp.metric = 'f';
  sp.lo = sp.hi = Rational(1, 3);
  return sp;
}

TEST(CertifyDerivation, SquareMfOptimumIsOneThird) {
  const Spec sp = square_mf();
  grasp::Grasp g;
  for (int j = 0; j < 4; ++j) g[j] = {sp.fingers[j].first, sp.fingers[j].second};
  const auto q = grasp::evaluate_grasp(Polygon::from_vertices(sp.vertices), g);
  ASSERT_TRUE(q.exact);
  EXPECT_EQ(q.mf_exact, Rational(1, 3));
  EXPECT_LE(grid_best(sp, {0, 1, 2, 3}), 1.0 / 3 + 1e-9);
}

TEST(Certify, SquareMfCertified) {
  const Result r = certify(build_certificate(square_mf()));
  EXPECT_TRUE(r.certified) << r.summary();
  EXPECT_EQ(r.refuted_by_proof, 2u);
}

TEST(Certify, RectangleMfOptimumIsIrrational) {
  // The M_w optimum (s = 3/4, 0, 3/4, 0) has M_f = 1/4, and s = 11/16 on the long edges
  // gives 4/15; but the M_f optimum of the 2 x 1 rectangle is 2 - sqrt(3) = 0.26795 at the
  // irrational s_0 = s_2 = (3 - sqrt(3))/4 (s_1 = s_3 = 1, or mirrored): a plain grid search
  // stalls at 4/15. The checker is not fooled: no proof refutes k = 4/15 + 1/1000.
  Spec sp = rectangle_mw();
  sp.metric = 'f';
  sp.fingers[0].second = sp.fingers[2].second = Rational(11, 16);
  grasp::Grasp g;
  for (int j = 0; j < 4; ++j) g[j] = {sp.fingers[j].first, sp.fingers[j].second};
  const auto q = grasp::evaluate_grasp(Polygon::from_vertices(sp.vertices), g);
  EXPECT_EQ(q.mf_exact, Rational(4, 15));
  EXPECT_NEAR(grid_best(sp, {0, 1, 2, 3}), 2 - std::sqrt(3.0), 1e-9);
  sp.lo = sp.hi = q.mf_exact;
  Result r = certify(build_certificate(sp));
  EXPECT_EQ(r.check, "coverage") << r.summary();
  // With a gap of 1/100 > 2 - sqrt(3) - 4/15 it is certified.
  sp.epsilon = Rational(1, 100);
  r = certify(build_certificate(sp));
  EXPECT_TRUE(r.certified) << r.summary();
}

// ---- a polygon that is not rational-normal: intervals everywhere --------------------
// The square turned by 45 degrees and scaled by sqrt(2): M_w and M_f are invariant,
// so the optima are sqrt(3/14) and 1/3 again, now with edge lengths sqrt(2).
Spec diamond(char metric) {
  Spec sp = metric == 'w' ? square_mw() : square_mf();
  sp.vertices = pts({{1, 0}, {2, 1}, {1, 2}, {0, 1}});
  if (metric == 'f') sp.lo = Rational(333333333, 1000000000), sp.hi = Rational(333333334, 1000000000);
  return sp;
}

TEST(Certify, DiamondMwCertifiedWithIntervals) {
  const Spec sp = diamond('w');
  ASSERT_FALSE(Polygon::from_vertices(sp.vertices).rational_normal());
  const Result r = certify(build_certificate(sp));
  EXPECT_TRUE(r.certified) << r.summary();
  EXPECT_EQ(r.refuted_by_proof, 2u);
}

TEST(Certify, DiamondMfCertifiedWithIntervals) {
  const Result r = certify(build_certificate(diamond('f')));
  EXPECT_TRUE(r.certified) << r.summary();
}

TEST(Certify, DiamondMfExactRationalQualityIsUndecidable) {
  // M_f = 1/3 exactly, but the edge lengths are irrational: intervals never decide
  // 1/3 >= lo = 1/3. A documented limit: write lo and hi strictly around the value.
  Spec sp = diamond('f');
  sp.lo = sp.hi = Rational(1, 3);
  const Result r = certify(base_json(sp));
  EXPECT_EQ(r.check, "quality");
  EXPECT_NE(r.data.find("undecided"), std::string::npos) << r.data;
}

// ---- cheap bounds alone ----------------------------------------------------------
TEST(Certify, HighLevelNeedsNoProofs) {
  // k = 0.8 > cos 45 degrees: the force-plane bound refutes {0,1,2,3} too.
  Spec sp = square_mw();
  sp.epsilon = Rational(8, 10) - sp.hi;
  const Result r = certify(base_json(sp));
  EXPECT_TRUE(r.certified) << r.summary();
  EXPECT_EQ(r.refuted_by_cheap_bound, 38u);
  sp.metric = 'f';
  sp.lo = sp.hi = Rational(1, 3);
  sp.epsilon = Rational(2);  // the M_f force-plane bound: -k n_j must lie in conv(n's)
  EXPECT_TRUE(certify(base_json(sp)).certified);
}

TEST(CertifyCheapBounds, SquareOnlyTheFourEdgeAssignmentSurvives) {
  const Polygon P = Polygon::from_vertices(square_mw().vertices);
  for (char m : {'w', 'f'}) {
    const grasp::certify::CheapBounds cb(P, m, Rational(1, 4));
    int left = 0;
    for (const auto& ed : gt::canonical_assignments(4))
      if (!cb.refutes(ed)) {
        ++left;
        EXPECT_EQ(ed, (Edges{0, 1, 2, 3}));
      }
    EXPECT_EQ(left, 1);
  }
  EXPECT_EQ(gt::canonical_assignments(4).size(), 19u);
  EXPECT_EQ(gt::canonical_assignments(30).size(), 40020u);
}

TEST(CertifyCheapBounds, BoundsAreValidOnRandomGrasps) {
  // Whatever the cheap bound refutes at level k, no sampled grasp reaches k.
  const Polygon P = Polygon::from_vertices(pts({{0, 0}, {4, 0}, {5, 2}, {3, 4}, {1, 3}, {-1, 1}}));
  const Model M(P);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(0, 1);
  for (char m : {'w', 'f'}) {
    for (Rational k : {Rational(1, 10), Rational(1, 4), Rational(2, 5)}) {
      const grasp::certify::CheapBounds cb(P, m, k);
      for (const auto& ed : gt::canonical_assignments(P.size())) {
        if (!cb.refutes(ed)) continue;
        for (int t = 0; t < 200; ++t) {
          const S s{U(rng), U(rng), U(rng), U(rng)};
          for (int sigma : {1, -1}) ASSERT_LT(M.quality(m, ed, sigma, s), grasp::to_double(k));
        }
      }
    }
  }
}
