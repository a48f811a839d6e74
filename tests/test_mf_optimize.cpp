// The M_f optimizers (issue 4): global >= discrete everywhere, global == complex
// exactly, the optimum re-evaluated by the kernel, invariance under rho and the
// torque origin (MATH.md §5).
#include <gtest/gtest.h>

#include <cmath>

#include "cli_util.hpp"
#include "complex/mf_data.hpp"
#include "grasp/certify.hpp"
#include "grasp/optimize.hpp"
#include "mf_test_polygons.hpp"
#include "optimize/fast_eval.hpp"
#include "optimize/mf_internal.hpp"

using namespace grasp;

namespace {

OptimizeResult run(const Polygon& P, const std::string& method, int K = 50) {
  OptimizeOptions o;
  o.metric = Metric::F;
  o.method = method;
  o.resolution = K;
  return optimize(P, o);
}

complex::Algebraic algebraic_of(const OptimizeResult& r) {
  complex::Algebraic a;
  a.p = complex::Poly::from_integers(r.algebraic_coeffs);
  if (a.p.degree() == 1) {
    a.is_rational = true;
    a.value = -a.p.coeff(0) / a.p.coeff(1);
    a.lo = a.hi = a.value;
  } else {
    a.lo = r.iso_lo;
    a.hi = r.iso_hi;
  }
  return a;
}

}  // namespace

TEST(MfGlobal, UnitSquareOptimumIsOneThird) {
  // By hand (docs/MF.md): fingers at two diagonal corners, two per corner on the two
  // edges there: w = (0,1,-a), (-1,0,a), (0,-1,-a), (1,0,a), a = 1/(2 rho). The
  // tetrahedron's section at height z = (2u - 1) a is |x| <= u, |y| <= 1 - u, and the
  // adversary points k (+-1, 0, +-a), k (0, +-1, +-a) fit iff k <= (1 - k)/2: k = 1/3.
  const Polygon P = mftest::rational_normal_polygons()[0].poly;
  Grasp g{Finger{0, Rational(0)}, Finger{1, Rational(1)}, Finger{2, Rational(0)}, Finger{3, Rational(1)}};
  GraspQuality q = evaluate_grasp(P, g);
  ASSERT_TRUE(q.exact);
  EXPECT_EQ(q.mf_exact, Rational(1, 3));
  OptimizeResult r = run(P, "global");
  ASSERT_TRUE(r.found);
  EXPECT_EQ(r.quality.mf_exact, Rational(1, 3));
  ASSERT_TRUE(r.has_algebraic);
  EXPECT_EQ(r.algebraic_coeffs, (std::vector<Integer>{Integer(-1), Integer(3)}));
  EXPECT_LT(r.iso_lo, Rational(1, 3));
  EXPECT_GT(r.iso_hi, Rational(1, 3));
}

TEST(MfGlobal, AtLeastDiscreteOnEveryPolygon) {
  std::vector<mftest::Named> polys = mftest::dataset_polygons(30);
  for (auto& p : mftest::rational_normal_polygons()) polys.push_back(p);
  for (auto& p : mftest::star_polygons(15)) polys.push_back(p);
  for (const auto& [name, P] : polys) {
    const OptimizeResult d = run(P, "discrete", P.size() > 20 ? 20 : 50);
    const OptimizeResult g = run(P, "global");
    ASSERT_TRUE(g.found) << name;
    if (d.quality.exact && g.has_algebraic) {
      // exact: the global optimum (an algebraic number) is >= the discrete grasp's exact value
      complex::Algebraic a = algebraic_of(g);
      complex::Algebraic dv;
      dv.is_rational = true;
      dv.value = dv.lo = dv.hi = d.quality.mf_exact;
      EXPECT_GE(complex::compare(a, dv), 0) << name;
    }
    EXPECT_GE(g.quality.mf.upper(), d.quality.mf.lower() * (1 - 1e-12)) << name << " global " << g.value
                                                                        << " discrete " << d.value;
    EXPECT_EQ(g.assignments, all_assignments(P.size()).size()) << name;
  }
}

TEST(MfGlobal, ExactOptimumAgreesWithTheKernel) {
  std::vector<mftest::Named> polys = mftest::rational_normal_polygons();
  for (auto& p : mftest::dataset_polygons(30))
    if (p.poly.rational_normal()) polys.push_back(p);
  for (const auto& [name, P] : polys) {
    const OptimizeResult r = run(P, "global");
    ASSERT_TRUE(r.has_algebraic) << name;
    // isolating interval: narrower than 1e-30, sign change of the integer polynomial
    EXPECT_LT(to_double(r.iso_hi - r.iso_lo), 1e-30) << name;
    const complex::Poly p = complex::Poly::from_integers(r.algebraic_coeffs);
    EXPECT_LT(sgn(p.eval(r.iso_lo)) * sgn(p.eval(r.iso_hi)), 0) << name;
    EXPECT_EQ(complex::Sturm(p.squarefree()).count(r.iso_lo, r.iso_hi), 1) << name;
    // the reported fingers, re-evaluated exactly by the kernel, are within 2^-100 of the root
    const GraspQuality q = evaluate_grasp(P, r.fingers);
    ASSERT_TRUE(q.exact) << name;
    EXPECT_EQ(q.mf_exact, r.quality.mf_exact) << name;
    EXPECT_LE(q.mf_exact, r.iso_hi) << name;
    EXPECT_LT(to_double(r.iso_hi - q.mf_exact), 1e-29) << name;
    EXPECT_NEAR(r.value, to_double(q.mf_exact), 1e-15) << name;
  }
}

TEST(MfComplex, SameExactOptimumAsGlobal) {
  std::vector<mftest::Named> polys = mftest::rational_normal_polygons();
  for (auto& p : mftest::dataset_polygons(10))
    if (p.poly.rational_normal()) polys.push_back(p);
  for (const auto& [name, P] : polys) {
    const OptimizeResult g = run(P, "global");
    const OptimizeResult c = run(P, "complex");
    ASSERT_TRUE(g.has_algebraic && c.has_algebraic) << name;
    EXPECT_EQ(complex::compare(algebraic_of(g), algebraic_of(c)), 0) << name;
    EXPECT_EQ(c.method, "complex");
  }
}

TEST(MfComplex, SameFloatOptimumOnStarPolygons) {
  for (const auto& [name, P] : mftest::star_polygons(8)) {
    const OptimizeResult g = run(P, "global");
    const OptimizeResult c = run(P, "complex");
    EXPECT_NEAR(c.value, g.value, 1e-12 * g.value) << name;
  }
}

TEST(MfInvariance, OptimumDoesNotDependOnTheTorqueOrigin) {
  OptimizeOptions o;
  o.metric = Metric::F;
  const Point origins[] = {{Rational(7), Rational(-3)}, {Rational(-1, 3), Rational(5, 2)}};
  for (const auto& [name, P] : mftest::rational_normal_polygons()) {
    const optimizer::MfGlobalDetail base = optimizer::mf_global_detail(P, o);
    ASSERT_TRUE(base.exact) << name;
    for (const Point& c : origins) {
      const optimizer::MfGlobalDetail moved = optimizer::mf_global_detail(P, o, &c);
      ASSERT_TRUE(moved.exact) << name;
      EXPECT_EQ(complex::compare(base.optimum.param.root, moved.optimum.param.root), 0) << name;
    }
  }
  for (const auto& [name, P] : mftest::star_polygons(8)) {
    const Point c{Rational(3, 7), Rational(-2)};
    EXPECT_NEAR(optimizer::mf_global_detail(P, o, &c).result.value, optimizer::mf_global_detail(P, o).result.value,
                1e-12)
        << name;
  }
}

namespace {

// M_f and M_w of a grasp from wrenches built with torque origin o and radius rho
// (floats, test-local: the wrench of a finger at p with unit normal n is
// (n, cross(p - o, n) / rho); the adversary set is -w at the 2n vertex wrenches).
std::pair<double, double> metrics_with(const Polygon& P, const Grasp& g, double ox, double oy, double rho) {
  using optimizer::W3;
  auto wrench = [&](std::size_t e, double s) {
    const Edge& E = P.edge(e);
    const double px = to_double(E.a.x) + s * to_double(E.dx), py = to_double(E.a.y) + s * to_double(E.dy);
    return W3{E.unx, E.uny, ((px - ox) * E.uny - (py - oy) * E.unx) / rho};
  };
  std::array<W3, 4> w;
  for (int j = 0; j < 4; ++j) w[j] = wrench(g[j].edge, to_double(g[j].s));
  std::vector<W3> adv;
  for (std::size_t e = 0; e < P.size(); ++e)
    for (double s : {0.0, 1.0}) {
      W3 x = wrench(e, s);
      adv.push_back({-x[0], -x[1], -x[2]});
    }
  return {optimizer::fast_mf(w, adv), optimizer::fast_mw(w)};
}

}  // namespace

TEST(MfInvariance, RhoAndOriginChangeMwButNotMf) {
  const Polygon P = mftest::rational_normal_polygons()[2].poly;  // pentagon345
  const OptimizeResult r = run(P, "global");
  const double cx = to_double(P.centroid().x), cy = to_double(P.centroid().y), rho = P.rho_double();
  const auto [mf0, mw0] = metrics_with(P, r.fingers, cx, cy, rho);
  EXPECT_NEAR(mf0, r.value, 1e-12);
  EXPECT_NEAR(mw0, r.quality.mw_double(), 1e-12);
  const auto [mf1, mw1] = metrics_with(P, r.fingers, cx, cy, 2.5 * rho);
  const auto [mf2, mw2] = metrics_with(P, r.fingers, cx + 1.5, cy - 0.75, rho);
  EXPECT_NEAR(mf1, mf0, 1e-12);
  EXPECT_NEAR(mf2, mf0, 1e-12);
  EXPECT_GT(std::fabs(mw1 - mw0), 1e-3);
  EXPECT_GT(std::fabs(mw2 - mw0), 1e-3);
}

TEST(MfGlobal, DiscreteIsALowerBoundWithCounts) {
  // the 4 x 4 corner placements of the square already reach 1/3 (the hand grasp)
  const Polygon P = mftest::rational_normal_polygons()[0].poly;
  const OptimizeResult d = run(P, "discrete", 4);
  EXPECT_EQ(d.quality.mf_exact, Rational(1, 3));
  EXPECT_GT(d.evaluations, 0u);
  EXPECT_EQ(d.assignments, all_assignments(4).size());
}

// Found by a campaign of the eleventh session (issue 10: no silent wrong answer): on these
// four rational-normal polygons (`grasp generate --pythagorean`, seeds 19, 22, 26, 57; 354
// such polygons tried) the exact step of --method global reported a grasp of M_f 0.2798
// (seed 19) where one of 0.2966 exists (the complex method's, checked exactly below); with
// a certificate the writer could not refute the level and exited 3. Two faults: real_roots
// lost the root next to a rational root (MfPoly.Issue10RootsNextToARationalRootAreKept),
// and the exact parametric solve then took a root k <= 0, which its optimality test cannot
// vouch for (only positive roots qualify now). Now both methods find the same exact optimum.
TEST(MfGlobal, Issue10CampaignOptimumIsNotBelowAKnownGrasp) {
  const std::string dir = gt::source_path("tests/data/issue10_mf_campaign/");
  {
    const Polygon P = load_polygon(dir + "seed19_poly_005.txt");
    const Grasp better{Finger{2, Rational(0)}, Finger{10, Rational(Integer("1041633772608513"), Integer("4503599627370496"))},
                       Finger{13, Rational(0)}, Finger{14, Rational(Integer("2445137185214003"), Integer("4503599627370496"))}};
    const GraspQuality q = evaluate_grasp(P, better);
    ASSERT_TRUE(q.exact);
    EXPECT_EQ(q.mf_exact, Rational(Integer("121410329738036074353000448"), Integer("409308693237460376537220163")));
    const OptimizeResult g = run(P, "global");
    ASSERT_TRUE(g.found);
    EXPECT_GE(g.quality.mf.upper(), to_double(q.mf_exact) * (1 - OptimizeOptions{}.rel_accuracy)) << g.value;
  }
  for (const char* name : {"seed19_poly_005", "seed22_poly_004", "seed26_poly_005", "seed57_poly_004"}) {
    const Polygon P = load_polygon(dir + name + ".txt");
    OptimizeOptions o;
    o.metric = Metric::F;
    o.certificate_path = gt::temp_path(std::string(name) + ".cert");
    const OptimizeResult g = optimize(P, o);
    ASSERT_TRUE(g.found) << name;
    EXPECT_TRUE(g.certificate.written) << name;
    const certify::Result c = certify::certify_file(o.certificate_path, 1);
    EXPECT_TRUE(c.certified) << name << ": " << c.summary();
    const OptimizeResult x = run(P, "complex");
    ASSERT_TRUE(g.has_algebraic && x.has_algebraic) << name;
    EXPECT_EQ(complex::compare(algebraic_of(g), algebraic_of(x)), 0) << name;
  }
}
