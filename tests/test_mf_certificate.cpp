// M_f certificates (issues 4, 11): every proof leaf re-verified here independently of
// the optimizer's code, following docs/CERTIFICATE.md literally (the affine g is
// evaluated at the 16 corners of its box from the kernel's finger rows), every
// direction record re-verified in MPFI, and every canonical assignment without a
// record must be refuted by a direction of the table (cert2_testutil.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cert2_testutil.hpp"
#include "cli_util.hpp"
#include "grasp/optimize.hpp"
#include "mf_test_polygons.hpp"
#include "optimize/mf_internal.hpp"

using namespace grasp;

namespace {

const int kOth[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};

Interval len(const Polygon& P, std::size_t e, unsigned long prec) {
  const Edge& E = P.edge(e);
  return E.rational_length ? Interval(E.len, prec) : sqrt(Interval(E.len2, prec));
}

// g at the point s: sum lambda sgn_i (det'_i(s) + k K_i(s) . r_v / L_v), in MPFI
Interval leaf_value(const Polygon& P, const Assignment& A, int sigma, const Rational& k, const cert2::json& leaf,
                    const std::array<Rational, 4>& s) {
  const unsigned long prec = 256;
  std::array<Row, 4> r;
  for (int j = 0; j < 4; ++j) r[j] = finger_row(P, Finger{A.edges[j], s[j]});
  auto cross = [](const Row& a, const Row& b) {
    return Row{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  };
  Interval g(0L, prec);
  for (const auto& w : leaf["lambda"]) {
    const int i = w["facet"].get<int>(), a = kOth[i][0], b = kOth[i][1], c = kOth[i][2];
    const std::size_t vertex = w["vertex"].get<std::size_t>();
    const Rational det = det3(r[a], r[b], r[c]);
    const Row ab = cross(r[a], r[b]), bc = cross(r[b], r[c]), ca = cross(r[c], r[a]);
    const Interval La = len(P, A.edges[a], prec), Lb = len(P, A.edges[b], prec), Lc = len(P, A.edges[c], prec);
    const Row rv = vertex_row(P, vertex);
    Interval kr(0L, prec);
    for (int q = 0; q < 3; ++q)
      kr += (Lc * Interval(ab[q], prec) + La * Interval(bc[q], prec) + Lb * Interval(ca[q], prec)) *
            Interval(rv[q], prec);
    kr /= len(P, vertex / 2, prec);
    const int sg = (i % 2) ? -sigma : sigma;
    g += Interval(Rational(sg) * cert2::q(w["weight"]), prec) * (Interval(det, prec) + Interval(k, prec) * kr);
  }
  return g;
}

// every leaf refutes level k on its box; returns the number of leaves
int check_proof(const Polygon& P, const Assignment& A, int sigma, const Rational& k, const cert2::json& n,
                std::array<Rational, 4> lo, std::array<Rational, 4> hi) {
  if (n.contains("split")) {
    const int j = n["split"]["finger"].get<int>();
    const Rational at = cert2::q(n["split"]["at"]);
    EXPECT_TRUE(lo[j] < at && at < hi[j]);
    auto h1 = hi, l2 = lo;
    h1[j] = at;
    l2[j] = at;
    return check_proof(P, A, sigma, k, n["low"], lo, h1) + check_proof(P, A, sigma, k, n["high"], l2, hi);
  }
  EXPECT_FALSE(n["lambda"].empty());
  for (const auto& w : n["lambda"]) {
    EXPECT_GE(cert2::q(w["weight"]), 0);
    EXPECT_TRUE(w["facet"].get<int>() >= 0 && w["facet"].get<int>() < 4);
    EXPECT_LT(w["vertex"].get<std::size_t>(), 2 * P.size());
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

void check_certificate(const std::string& name, const Polygon& P) {
  OptimizeOptions o;
  o.metric = Metric::F;
  o.certificate_path = gt::temp_path("mf.cert");
  const OptimizeResult r = optimize(P, o);
  ASSERT_TRUE(r.found) << name;
  ASSERT_TRUE(r.certificate.written) << name;
  ASSERT_GT(r.cert_epsilon, 0) << name;
  const Rational hi = r.quality.mf.upper_rational();
  EXPECT_LE(r.quality.mf.lower_rational(), hi);
  const Rational k = hi + r.cert_epsilon;
  if (r.has_algebraic) {
    EXPECT_LE(r.iso_hi, k) << name;  // the exact optimum lies below the refuted level
  }
  const cert2::File f = cert2::read(o.certificate_path);
  // The claimed bounds: the kernel's, widened by 2^-96 hi where the polygon is not
  // rational-normal, with epsilon narrowed by as much, so the level k stays.
  const Rational chi = cert2::q(f.header["quality"]["hi"]), clo = cert2::q(f.header["quality"]["lo"]);
  EXPECT_EQ(chi + cert2::q(f.header["epsilon"]), k) << name;
  const Rational widen = P.rational_normal() ? Rational(0) : hi / Rational(grasp::Integer(1) << 96);
  EXPECT_EQ(chi, hi + widen) << name;
  EXPECT_EQ(clo, r.quality.mf.lower_rational() - widen) << name;
  const std::string why = cert2::coverage(P, false, f, [&](const cert2::json& rec) -> std::string {
    if (rec.contains("direction")) return cert2::direction_refutes(P, false, k, rec) ? "" : "direction record";
    Assignment A;
    for (int j = 0; j < 4; ++j) A.edges[j] = rec["edges"][j].get<std::size_t>();
    check_proof(P, A, 1, k, rec["proofs"]["+"], {0, 0, 0, 0}, {1, 1, 1, 1});
    check_proof(P, A, -1, k, rec["proofs"]["-"], {0, 0, 0, 0}, {1, 1, 1, 1});
    return "";
  });
  EXPECT_EQ(why, "") << name;
  EXPECT_FALSE(f.records.empty()) << name;  // at least the optimum's own assignment survives the table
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

// Issue 11 (sixth session): the prover's double-interval facet data come from the rows'
// enclosures, no longer from the exact rationals. Each interval must enclose the rational
// that complex::facet_crosses / facet_dets compute, on polygons that are not rational-normal
// and on rational-normal ones, including assignments with a repeated edge.
TEST(MfCertificate, Issue11FacetIntervalsEncloseTheExactFacets) {
  std::mt19937 rng(1112);
  int checked = 0;
  for (const grasp::Polygon& P : {grasp::testing::star_polygon(13, 2), grasp::testing::star_polygon(40, 7),
                                  grasp::load_polygon(gt::source_path("datasets/shapes/octagon_345.txt"))}) {
    const grasp::complex::MfPolygon M = grasp::complex::make_mf_polygon(P);
    std::uniform_int_distribution<std::size_t> edge(0, P.size() - 1);
    for (int t = 0; t < 40; ++t) {
      std::array<std::size_t, 4> e;
      for (auto& x : e) x = edge(rng);
      std::sort(e.begin(), e.end());
      const grasp::Assignment A{e};
      const grasp::optimizer::FacetsDI f = grasp::optimizer::facets_di(M, A);
      double size = 0;  // the largest row entry of the four edges
      for (std::size_t x : e)
        for (double v : {M.Rd[x][0], M.Rd[x][1], M.Rd[x][2], M.len2d[x]}) size = std::max(size, std::fabs(v));
      const auto X = grasp::complex::facet_crosses(M, A);
      const auto det = grasp::complex::facet_dets(M, A);
      auto inside = [](const grasp::DI& x, const grasp::Rational& q) {
        return grasp::Rational(x.lo) <= q && q <= grasp::Rational(x.hi);
      };
      for (int i = 0; i < 4; ++i)
        for (int c = 0; c < 5; ++c) {
          EXPECT_TRUE(inside(f.det[i][c], det[i].c[c])) << "facet " << i << " coefficient " << c;
          for (int q = 0; q < 3; ++q) {
            EXPECT_TRUE(inside(f.ab[i][q][c], X[i].ab[q].c[c]));
            EXPECT_TRUE(inside(f.bc[i][q][c], X[i].bc[q].c[c]));
            EXPECT_TRUE(inside(f.ca[i][q][c], X[i].ca[q].c[c]));
            // tight: a few ulps of the products' size, not a loose bound that would send
            // every leaf to MPFI
            EXPECT_LE(f.ab[i][q][c].hi - f.ab[i][q][c].lo, 1e-14 * size * size);
          }
          ++checked;
        }
    }
  }
  EXPECT_GT(checked, 1000);
}
