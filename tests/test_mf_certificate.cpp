// M_f certificates (issue 4): every leaf re-verified here independently of the
// optimizer's code, following docs/CERTIFICATE.md literally (the affine g is
// evaluated at the 16 corners of its box from the kernel's finger rows), and every
// assignment/pattern not listed must be refuted by the cheap bounds of docs/MF.md,
// recomputed here by a different method (pairs of normals instead of chords).
#include <gtest/gtest.h>

#include <cmath>

#include "grasp/optimize.hpp"
#include "mf_test_polygons.hpp"

using namespace grasp;

namespace {

const int kOth[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};

Interval len(const Polygon& P, std::size_t e, unsigned long prec) {
  const Edge& E = P.edge(e);
  return E.rational_length ? Interval(E.len, prec) : sqrt(Interval(E.len2, prec));
}

// g at the point s: sum lambda sgn_i (det'_i(s) + k K_i(s) . r_v / L_v), in MPFI
Interval leaf_value(const Polygon& P, const Assignment& A, int sigma, const Rational& k, const ProofNode& leaf,
                    const std::array<Rational, 4>& s) {
  const unsigned long prec = 256;
  std::array<Row, 4> r;
  for (int j = 0; j < 4; ++j) r[j] = finger_row(P, Finger{A.edges[j], s[j]});
  auto cross = [](const Row& a, const Row& b) {
    return Row{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  };
  Interval g(0L, prec);
  for (const auto& w : leaf.lambda) {
    const int i = w.facet, a = kOth[i][0], b = kOth[i][1], c = kOth[i][2];
    const Rational det = det3(r[a], r[b], r[c]);
    const Row ab = cross(r[a], r[b]), bc = cross(r[b], r[c]), ca = cross(r[c], r[a]);
    const Interval La = len(P, A.edges[a], prec), Lb = len(P, A.edges[b], prec), Lc = len(P, A.edges[c], prec);
    const Row rv = vertex_row(P, w.vertex);
    Interval kr(0L, prec);
    for (int q = 0; q < 3; ++q)
      kr += (Lc * Interval(ab[q], prec) + La * Interval(bc[q], prec) + Lb * Interval(ca[q], prec)) *
            Interval(rv[q], prec);
    kr /= len(P, w.vertex / 2, prec);
    const int sg = (i % 2) ? -sigma : sigma;
    g += Interval(Rational(sg) * w.weight, prec) * (Interval(det, prec) + Interval(k, prec) * kr);
  }
  return g;
}

// every leaf refutes level k on its box; returns the number of leaves
int check_proof(const Polygon& P, const Assignment& A, int sigma, const Rational& k, const ProofNode& n,
                std::array<Rational, 4> lo, std::array<Rational, 4> hi) {
  if (n.split_finger >= 0) {
    const int j = n.split_finger;
    EXPECT_TRUE(lo[j] < n.split_at && n.split_at < hi[j]);
    auto h1 = hi, l2 = lo;
    h1[j] = n.split_at;
    l2[j] = n.split_at;
    return check_proof(P, A, sigma, k, *n.low, lo, h1) + check_proof(P, A, sigma, k, *n.high, l2, hi);
  }
  EXPECT_FALSE(n.lambda.empty());
  for (const auto& w : n.lambda) {
    EXPECT_GE(w.weight, 0);
    EXPECT_TRUE(w.facet >= 0 && w.facet < 4);
    EXPECT_LT(w.vertex, 2 * P.size());
  }
  for (int m = 0; m < 16; ++m) {
    std::array<Rational, 4> s;
    for (int j = 0; j < 4; ++j) s[j] = ((m >> j) & 1) ? hi[j] : lo[j];
    const Interval g = leaf_value(P, A, sigma, k, n, s);
    EXPECT_TRUE(g.negative()) << "assignment " << A.edges[0] << A.edges[1] << A.edges[2] << A.edges[3] << " corner "
                              << m << " g <= " << g.upper();
  }
  return 1;
}

// cheap bounds by another method: B_F via every pair of normals hit by the ray
double cheap(const Polygon& P, const Assignment& A) {
  double bf = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < P.size(); ++j) {
    const double dx = -P.edge(j).unx, dy = -P.edge(j).uny;
    double best = 0;
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b) {
        const double ax = P.edge(A.edges[a]).unx, ay = P.edge(A.edges[a]).uny;
        const double bx = P.edge(A.edges[b]).unx, by = P.edge(A.edges[b]).uny;
        // k d = a + t (b - a): [d, a - b] (k, t)^T = a
        const double det = dx * (ay - by) - dy * (ax - bx);
        if (std::fabs(det) < 1e-15) continue;
        const double k = (ax * (ay - by) - ay * (ax - bx)) / det;
        const double t = (dx * ay - dy * ax) / det;
        if (t >= -1e-12 && t <= 1 + 1e-12 && k > best) best = k;
      }
    bf = std::min(bf, best);
  }
  double tp = -1e300, tm = -1e300, umax = -1e300, lmin = 1e300;
  for (std::size_t e = 0; e < P.size(); ++e) {
    const Edge& E = P.edge(e);
    tp = std::max(tp, E.u);
    tm = std::max(tm, -E.l);
  }
  for (std::size_t e : A.edges) {
    umax = std::max(umax, P.edge(e).u);
    lmin = std::min(lmin, P.edge(e).l);
  }
  const double bt = std::max(0.0, std::min(umax / tm, -lmin / tp));
  return std::min(bf, bt);
}

void check_certificate(const std::string& name, const Polygon& P) {
  OptimizeOptions o;
  o.metric = Metric::F;
  o.certificate = true;
  const OptimizeResult r = optimize(P, o);
  ASSERT_TRUE(r.found) << name;
  ASSERT_GT(r.cert_epsilon, 0) << name;
  const Rational hi = r.quality.mf.upper_rational();
  EXPECT_LE(r.quality.mf.lower_rational(), hi);
  const Rational k = hi + r.cert_epsilon;
  if (r.has_algebraic) {
    EXPECT_LE(r.iso_hi, k) << name;  // the exact optimum lies below the refuted level
  }
  for (const auto& n : r.notes) EXPECT_EQ(n.find("INCOMPLETE"), std::string::npos) << name << ": " << n;
  int leaves = 0;
  for (const auto& c : r.certificates) {
    EXPECT_TRUE(c.pattern == 1 || c.pattern == -1);
    leaves += check_proof(P, c.assignment, c.pattern, k, *c.proof, {0, 0, 0, 0}, {1, 1, 1, 1});
  }
  EXPECT_GT(leaves, 0) << name;
  for (const Assignment& A : all_assignments(P.size()))
    for (int sigma : {+1, -1}) {
      bool listed = false;
      for (const auto& c : r.certificates) listed = listed || (c.assignment == A && c.pattern == sigma);
      if (!listed) {
        EXPECT_LT(cheap(P, A), to_double(k) * (1 - 1e-9))
            << name << ": assignment " << A.edges[0] << "," << A.edges[1] << "," << A.edges[2] << "," << A.edges[3]
            << " pattern " << sigma << " is neither listed nor refuted by the cheap bounds";
      }
    }
}

}  // namespace

TEST(MfCertificate, RationalNormalPolygons) {
  for (const auto& [name, P] : mftest::rational_normal_polygons()) check_certificate(name, P);
}

TEST(MfCertificate, StarPolygons) {
  for (unsigned seed : {1u, 2u}) check_certificate("star7", grasp::testing::star_polygon(7, seed));
  check_certificate("star10", grasp::testing::star_polygon(10, 3));
}

TEST(MfCertificate, DatasetPolygons) {
  for (const auto& [name, P] : mftest::dataset_polygons(12)) check_certificate(name, P);
}
