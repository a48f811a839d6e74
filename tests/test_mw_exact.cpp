// Issue 13: the M_w optimum as an exact algebraic number, the certified gap of
// 1e-15 (2^-100 with an exact optimum), and the checker's algebraic claim.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "cert2_testutil.hpp"
#include "cli_util.hpp"
#include "grasp/algebraic.hpp"
#include "grasp/certify.hpp"
#include "grasp/generate.hpp"
#include "grasp/optimize.hpp"
#include "grasp/result_json.hpp"
#include "optimize/mw_exact.hpp"

using namespace grasp;
using json = nlohmann::json;

namespace {

// The optimum, with its certificate written to *cert when cert is given.
OptimizeResult mw(const std::string& rel, std::string* cert = nullptr, double gap = 0) {
  OptimizeOptions o;
  o.metric = Metric::W;
  o.exact_mw = true;
  if (cert) o.certificate_path = *cert = gt::temp_path("issue13.cert");
  o.gap = gap;
  return optimize(load_polygon(gt::source_path(rel)), o);
}

complex::Algebraic algebraic(const std::vector<Integer>& c, const Rational& lo, const Rational& hi) {
  complex::Algebraic a;
  a.p = complex::Poly::from_integers(c);
  a.lo = lo;
  a.hi = hi;
  return a;
}

// The root's claim is well formed: squarefree, one sign change, one Sturm root.
void expect_isolating(const std::vector<Integer>& c, const Rational& lo, const Rational& hi) {
  const complex::Poly p = complex::Poly::from_integers(c);
  ASSERT_GE(p.degree(), 1);
  EXPECT_EQ(complex::Poly::gcd(p, p.derivative()).degree(), 0) << "not squarefree";
  EXPECT_LT(hi - lo, Rational(1, 1) / Rational(Integer(1) << 100));
  EXPECT_LT(sgn(p.eval(lo)) * sgn(p.eval(hi)), 0);
  EXPECT_EQ(complex::Sturm(p).count(lo, hi), 1);
}

// M_w^2 = m exactly: the squared polynomial is (den x - num), M_w's is (den x^2 - num).
void expect_rational_optimum(const OptimizeResult& r, const Rational& m) {
  ASSERT_TRUE(r.has_algebraic);
  ASSERT_TRUE(r.has_squared);
  EXPECT_EQ(r.squared_coeffs, (std::vector<Integer>{-m.get_num(), m.get_den()}));
  ASSERT_TRUE(r.quality.exact);
  EXPECT_EQ(r.quality.mw_sq, m) << "the reported fingers are the exact optimal point";
  expect_isolating(r.algebraic_coeffs, r.iso_lo, r.iso_hi);
  EXPECT_TRUE(r.iso_lo * r.iso_lo < m && r.iso_hi * r.iso_hi > m);
  EXPECT_TRUE(r.algebraic_irreducible);
}

}  // namespace

// Unit square: fingers at two opposite corners, two per corner; every facet is at
// distance sqrt(3/14) (docs/MW.md; the hand computation is in test_hand_values.cpp).
TEST(Issue13Exact, UnitSquareIsThreeFourteenths) { expect_rational_optimum(mw("datasets/shapes/square.txt"), Rational(3, 14)); }

// 2 x 1 rectangle: s = 1/4 on both long edges, M_w^2 = 3/17 (docs/MW.md, rational fingers).
TEST(Issue13Exact, RectangleIsThreeSeventeenths) {
  expect_rational_optimum(mw("datasets/shapes/rectangle_2x1.txt"), Rational(3, 17));
}

// 3-4-5 triangle: the optimum has a vertical facet (two fingers on one edge), whose
// distance does not depend on the torques: the distance from the origin to the line
// through the normals (0, 1) and (-3/5, -4/5) in the force plane,
// |cross| / |difference| = (3/5) / (3 sqrt(10) / 5) = 1/sqrt(10): M_w^2 = 1/10, a
// continuum of optimal grasps (a rational one is reported).
TEST(Issue13Exact, Triangle345IsOneTenth) { expect_rational_optimum(mw("datasets/shapes/triangle_345.txt"), Rational(1, 10)); }

// Irrational optima (paper30 polygons 1 and 2): cubic M_w^2 (polygon 0's optimum is
// rational, with a 64-digit denominator). Cross-checked against
// the kernel's exact M_w^2 of the reported fingers (within 2^-100 of the root), the
// float search (1e-12) and the checker.
TEST(Issue13Exact, IrrationalOptimaOfPaper30) {
  for (const char* f : {"datasets/paper30/poly_001.txt", "datasets/paper30/poly_002.txt"}) {
    SCOPED_TRACE(f);
    const OptimizeResult r = mw(f);
    ASSERT_TRUE(r.has_algebraic && r.has_squared);
    EXPECT_GE(r.squared_coeffs.size(), 3u) << "irrational";
    expect_isolating(r.squared_coeffs, r.squared_lo, r.squared_hi);
    expect_isolating(r.algebraic_coeffs, r.iso_lo, r.iso_hi);
    ASSERT_TRUE(r.quality.exact);
    // the reported fingers' exact value is within 2^-100 of the root, and below it
    const Rational eps = Rational(1) / Rational(Integer(1) << 100);
    EXPECT_LE(r.quality.mw_sq, r.squared_hi);
    EXPECT_GE(r.quality.mw_sq, r.squared_lo - eps);
    const double root = algebraic(r.algebraic_coeffs, r.iso_lo, r.iso_hi).to_double();
    EXPECT_NEAR(root, r.value, 1e-12 * r.value);
  }
}

// Two irrational optima compared exactly with an independent derivation: M_w^2's
// minimal polynomial computed by the sympy script below from the polygon, the optimal
// fingers' edges (the ones at vertices) and the tied facets only (from MATH.md 1 and 3,
// no grasp code), run as
//   python3 mw_poly.py datasets/paper30/poly_002.txt '[[3,0],[4,null],[5,0],[7,null]]' '[1,2,3]' 0.39397737520138953
//   python3 mw_poly.py datasets/paper30/poly_003.txt '[[4,0],[5,0],[6,null],[12,null]]' '[0,2,3]' 0.38851281142823757
// (both cubics, printed lowest degree first). The script:
//   # python3 mw_poly.py POLY FINGERS ACTIVE MW   (sympy 1.14; independent of grasp's code)
//   # FINGERS: [[edge, s or null (free)], x4], ACTIVE: the tied facets (facet i = opposite
//   # finger i), MW: the float optimum (to pick the factor). From MATH.md 1 and 3 only:
//   # w' = (N, cross(p - c, N)) / L (L rational: rational-normal), facet distance^2 =
//   # det'^2 / (N'x^2 + N'y^2 + rho^2 N'z^2). Two free fingers x1, x3 and three tied facets,
//   # one on x3 only (F1), one on x1 only (F3), one on both (F2): res_x3(F1, F2) without its
//   # common factor with F3, then res_x1 with F3, factored over Q.
//   import sys, json
//   from fractions import Fraction as Fr
//   import sympy as sp
//   poly_file, fingers, active = sys.argv[1], json.loads(sys.argv[2]), json.loads(sys.argv[3])
//   V = []
//   for line in open(poly_file):
//       t = line.split('#')[0].split()
//       if len(t) == 2: V.append((Fr(t[0]), Fr(t[1])))
//   n = len(V)
//   cr = [V[i][0] * V[(i+1) % n][1] - V[(i+1) % n][0] * V[i][1] for i in range(n)]
//   A = sum(cr) / 2
//   cx = sum((V[i][0] + V[(i+1) % n][0]) * cr[i] for i in range(n)) / (6 * A)
//   cy = sum((V[i][1] + V[(i+1) % n][1]) * cr[i] for i in range(n)) / (6 * A)
//   JO = sum(cr[i] * (V[i][0]**2 + V[i][0] * V[(i+1) % n][0] + V[(i+1) % n][0]**2 + V[i][1]**2 +
//                     V[i][1] * V[(i+1) % n][1] + V[(i+1) % n][1]**2) for i in range(n)) / 12
//   rho2 = (JO - A * (cx * cx + cy * cy)) / A
//   m, R = sp.Symbol('m'), sp.Rational
//   syms, W = [], []
//   for k, (e, s) in enumerate(fingers):
//       a, b = V[e], V[(e+1) % n]
//       d = (b[0] - a[0], b[1] - a[1])
//       L = sp.sqrt(R(d[0] * d[0] + d[1] * d[1]))
//       t = sp.Symbol('s%d' % k) if s is None else R(s)
//       if s is None: syms.append(t)
//       px, py = R(a[0]) + t * R(d[0]), R(a[1]) + t * R(d[1])
//       Nx, Ny = -R(d[1]), R(d[0])
//       W.append(sp.Matrix([Nx / L, Ny / L, ((px - R(cx)) * Ny - (py - R(cy)) * Nx) / L]))
//   F = []
//   for i in active:
//       a, b, c = [W[j] for j in range(4) if j != i]
//       N = (b - a).cross(c - a)
//       F.append(sp.expand(sp.numer(sp.together(sp.Matrix.hstack(a, b, c).det()**2 -
//                                                m * (N[0]**2 + N[1]**2 + R(rho2) * N[2]**2)))))
//   x1, x3 = syms
//   F1 = [f for f in F if f.free_symbols == {x3, m}][0]
//   F3 = [f for f in F if f.free_symbols == {x1, m}][0]
//   F2 = [f for f in F if f.free_symbols == {x1, x3, m}][0]
//   R13 = sp.Poly(sp.resultant(F1, F2, x3), x1, m)
//   R13 = sp.quo(R13, sp.gcd(R13, sp.Poly(F3, x1, m)))
//   E = sp.Poly(sp.resultant(R13.as_expr(), F3, x1), m)
//   target = float(sys.argv[4])**2
//   for fac, _ in sp.factor_list(E)[1]:
//       p = sp.Poly(fac, m)
//       if p.degree() >= 1 and any(abs(complex(r) - target) < 1e-9 * target for r in p.nroots(n=50, maxsteps=500)):
//           print([str(c) for c in reversed(p.all_coeffs())])
TEST(Issue13Exact, IrrationalOptimaMatchIndependentComputerAlgebra) {
  const std::vector<std::pair<const char*, std::vector<const char*>>> cases = {
      {"datasets/paper30/poly_002.txt",
       {"-2311638581688954280978464001747482466438420142345717961136949561352688499219284763746935948",
       "19669997741986426779055232905303416785670162226266411710913193940506225808132853505026136078",
       "-34918065099068831610654156924241930161009404399399322440193145275679119184009485785636744375",
       "26678442567868803413848665222998106516617596722884820847640233487814495003899840979667968750"}},
      {"datasets/paper30/poly_003.txt",
       {"-418826224999260283436756130735170677343758805835489773515056944590886554591027018354557038269170456319611757404969984",
       "2582402909636290501009199916407413460825774533087246715964113027931935103704476497905048879234940720507343440444562112",
       "1252158837129249444947576777930856191476649991571060954312934599667915769034325430713440809766182099471391288803733312",
       "146558379234279187358067062450912926754445236603535917672430710997090298176125702419655210392554382963993795708180565"}}};
  for (const auto& [f, coeffs] : cases) {
    SCOPED_TRACE(f);
    const OptimizeResult r = mw(f);
    ASSERT_TRUE(r.has_squared);
    std::vector<Integer> want;
    for (const char* c : coeffs) want.emplace_back(c);
    EXPECT_EQ(r.squared_coeffs, want);
    EXPECT_TRUE(r.algebraic_irreducible);
    expect_isolating(r.squared_coeffs, r.squared_lo, r.squared_hi);
    EXPECT_NEAR(algebraic(r.squared_coeffs, r.squared_lo, r.squared_hi).to_double(), r.value * r.value,
                1e-12 * r.value * r.value);
  }
}

// Every rational-normal polygon of datasets/ (shapes, default and a fixed subset of
// paper30; all of paper30 runs in bench_mw): exact optimum inside the certified
// bracket, float agreement to 1e-12, certified with the algebraic claim, gap <= 1e-15.
TEST(Issue13Exact, DatasetsCertifyTheAlgebraicClaim) {
  const char* files[] = {"datasets/shapes/square.txt",         "datasets/shapes/rectangle_3x1.txt",
                         "datasets/shapes/triangle_345.txt",   "datasets/shapes/L.txt",
                         "datasets/shapes/octagon_345.txt",    "datasets/shapes/rectangle_rotated_345.txt",
                         "datasets/default.txt",               "datasets/paper30/poly_002.txt",
                         "datasets/paper30/poly_003.txt"};
  for (const char* f : files) {
    SCOPED_TRACE(f);
    const Polygon P = load_polygon(gt::source_path(f));
    if (!P.rational_normal()) continue;
    std::string path;
    const OptimizeResult r = mw(f, &path);
    ASSERT_TRUE(r.has_algebraic);
    const Rational lo = r.quality.mw.lower_rational(), K = r.quality.mw.upper_rational() + r.cert_epsilon;
    EXPECT_LE(r.cert_gap, 1e-15);
    const double root = algebraic(r.algebraic_coeffs, r.iso_lo, r.iso_hi).to_double();
    EXPECT_NEAR(root, r.value, 1e-12 * r.value);
    EXPECT_TRUE(to_double(lo) <= root + 1e-15 && root <= to_double(K) + 1e-15);
    ASSERT_TRUE(cert2::read(path).header.contains("algebraic"));
    const certify::Result c = certify::certify_file(path);
    EXPECT_TRUE(c.certified) << c.summary();
  }
}

// All of datasets/paper30 and every rational-normal polygon of datasets/shapes (the
// exact derivation is cheap enough now): an exact optimum for each, inside the
// certificate's bracket [lo, hi + epsilon], equal to the float search to 1e-12. (The
// checker runs on the subset above only, to keep the suite fast.)
TEST(Issue13Exact, EveryRationalNormalDatasetPolygon) {
  std::vector<std::string> files;
  for (int i = 0; i < 30; ++i) {
    char name[64];
    std::snprintf(name, sizeof name, "datasets/paper30/poly_%03d.txt", i);
    files.push_back(name);
  }
  for (const char* f : {"L.txt", "T.txt", "U.txt", "comb_parallel.txt", "hexagon_parallel.txt", "l_shape.txt",
                        "nonconvex_7.txt", "octagon_20_21_29.txt", "octagon_345.txt", "pentagon_general.txt",
                        "rectangle_2x1.txt", "rectangle_3x1.txt", "rectangle_5x1.txt", "rectangle_5x2.txt",
                        "rectangle_rotated_345.txt", "sliver_quad.txt", "sliver_triangle.txt",
                        "sliver_triangle_rational.txt", "square.txt", "star4_rational.txt", "star5.txt", "star_5.txt",
                        "triangle_345.txt", "triangle_5_12_13.txt", "triangle_isosceles_556.txt",
                        "triangle_scalene.txt", "u_shape.txt"})
    files.push_back(std::string("datasets/shapes/") + f);
  int exact = 0;
  for (const std::string& f : files) {
    SCOPED_TRACE(f);
    if (!load_polygon(gt::source_path(f)).rational_normal()) continue;
    std::string path;
    const OptimizeResult r = mw(f, &path);
    ASSERT_TRUE(r.has_algebraic) << r.algebraic_missing;
    ++exact;
    expect_isolating(r.squared_coeffs, r.squared_lo, r.squared_hi);
    const Rational lo = r.quality.mw.lower_rational(), K = r.quality.mw.upper_rational() + r.cert_epsilon;
    const double root = algebraic(r.algebraic_coeffs, r.iso_lo, r.iso_hi).to_double();
    EXPECT_NEAR(root, r.value, 1e-12 * r.value);
    // the root inside [lo, K], decided exactly: its isolating interval refined to 2^-400
    complex::Algebraic a = algebraic(r.algebraic_coeffs, r.iso_lo, r.iso_hi);
    a.refine(Rational(1) / Rational(Integer(1) << 400));
    EXPECT_GE(a.is_rational ? a.value : a.lo, lo);
    EXPECT_LE(a.is_rational ? a.value : a.hi, K);
  }
  EXPECT_GE(exact, 50);
}

// A polygon that is not rational-normal: no algebraic claim, but the 1e-15 gap.
TEST(Issue13Exact, NonRationalNormalGapIsAtMostOneFemto) {
  std::string path;
  const OptimizeResult r = mw("datasets/shapes/pentagon_general.txt", &path);
  EXPECT_FALSE(r.has_algebraic);
  EXPECT_GT(r.cert_gap, 0);
  EXPECT_LE(r.cert_gap, 1e-15);
  const certify::Result c = certify::certify_file(path);
  EXPECT_TRUE(c.certified) << c.summary();
}

// Optima with two fingers on one edge whose active facet passes through both: the
// facet's distance is constant (M_w^2 = 1/26 on the 5-12-13 triangle, 1/50 on poly_024),
// so the optimum is a whole region and its boxes meet the diagonal s_a = s_b, where the
// level's leaf vanishes. The proofs failed at every tight level there and the gap was
// raised to 1e-11 .. 1e-7; with the tangent at the level's own maximiser and the flat
// pair (mw_certificate.hpp, with_flat_pair) each certifies at the default gap: 2^-100
// with an exact optimum, 1e-15 otherwise. (sliver_quad also does, in ~5 s: left to the
// measurement in docs/PERFORMANCE.md.) star5 is another case: four facets tied at
// fingers on two vertices, whose KKT multipliers the polish rejected because it summed
// a zero gradient in doubles against a 1e-20 tolerance (gap 1e-11 before).
TEST(Issue13Gap, FlatPairOptimaCertifyAtTheDefaultGap) {
  for (const char* f : {"datasets/shapes/triangle_5_12_13.txt", "datasets/paper30/poly_024.txt",
                        "datasets/shapes/sliver_triangle_rational.txt", "datasets/shapes/sliver_triangle.txt",
                        "datasets/shapes/star5.txt"}) {
    SCOPED_TRACE(f);
    std::string path;
    const OptimizeResult r = mw(f, &path);
    ASSERT_TRUE(r.certificate.written);
    EXPECT_GT(r.cert_gap, 0);
    EXPECT_LE(r.cert_gap, r.has_algebraic ? 1e-29 : 1e-15);
    const certify::Result c = certify::certify_file(path);
    EXPECT_TRUE(c.certified) << c.summary();
  }
}

// A flat pair on two parallel edges (same outward normal): polygon 20 of `grasp generate
// --seed 7 --count 25 --min-vertices 3 --max-vertices 12` (M_w^2 = 256/1625, fingers on
// edges 3, 6, 7, 9). Its optimum is a region too; the pair's diagonal is tau_a = tau_b,
// not s_a = s_b, and the KKT polish's bound-multiplier test rejected its point (a
// derivative zero up to the rounding of a cross product of parallel normals was measured
// against that rounding): gap 9.8e-12 before, 2^-100 now.
TEST(Issue13Gap, ParallelEdgeFlatPairCertifiesAtTheDefaultGap) {
  GenerateOptions g;
  g.count = 25;
  g.seed = 7;
  g.min_vertices = 3;
  g.max_vertices = 12;
  const auto polys = generate_polygons(g).polygons;
  ASSERT_GT(polys.size(), 20u);
  const Polygon P = Polygon::from_vertices(polys[20].vertices);
  OptimizeOptions o;
  o.metric = Metric::W;
  o.certificate_path = gt::temp_path("issue13_parallel.cert");
  const OptimizeResult r = optimize(P, o);
  ASSERT_TRUE(r.certificate.written);
  ASSERT_TRUE(r.has_algebraic);
  EXPECT_LE(r.cert_gap, 1e-29);
  // the case it is about: two optimal fingers on distinct edges with one outward normal
  bool parallel_pair = false;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) {
      const Edge &a = P.edge(r.fingers[i].edge), &b = P.edge(r.fingers[j].edge);
      parallel_pair = parallel_pair || (r.fingers[i].edge != r.fingers[j].edge && a.nx * b.ny == a.ny * b.nx &&
                                        a.nx * b.nx + a.ny * b.ny > 0);
    }
  EXPECT_TRUE(parallel_pair);
  const certify::Result c = certify::certify_file(o.certificate_path);
  EXPECT_TRUE(c.certified) << c.summary();
}

// --gap asks for a wider gap: the certificate's epsilon follows it.
TEST(Issue13Exact, RequestedGapIsUsed) {
  std::string path;
  const OptimizeResult r = mw("datasets/shapes/square.txt", &path, 1e-8);
  EXPECT_LE(r.cert_gap, 1e-8);
  EXPECT_GE(r.cert_gap, 0.9e-8);
}

// Tampered algebraic claims are rejected by name.
TEST(Issue13Exact, TamperedAlgebraicClaimsAreRejected) {
  std::string path;
  const OptimizeResult r = mw("datasets/paper30/poly_001.txt", &path);
  ASSERT_TRUE(r.has_algebraic);
  const cert2::File good = cert2::read(path);
  {
    const certify::Result c = certify::certify_file(path);
    ASSERT_TRUE(c.certified) << c.summary();
  }
  auto verdict = [&](const std::function<void(json&)>& edit) {
    cert2::File t = good;
    edit(t.header);
    const std::string tampered = gt::temp_path("issue13-tampered.cert");
    cert2::write(tampered, t);
    return certify::certify_file(tampered);
  };
  // polynomial changed: its root moves out of the interval
  certify::Result c = verdict([](json& j) {
    Integer k(j["algebraic"]["polynomial"][0].get<std::string>());
    j["algebraic"]["polynomial"][0] = Integer(2 * k + 1).get_str();
  });
  EXPECT_FALSE(c.certified);
  EXPECT_EQ(c.check, "algebraic");
  // interval shifted off the root (by ten widths)
  c = verdict([](json& j) {
    const Rational lo = parse_rational(j["algebraic"]["isolating_interval"][0].get<std::string>());
    const Rational hi = parse_rational(j["algebraic"]["isolating_interval"][1].get<std::string>());
    const Rational w = 10 * (hi - lo);
    j["algebraic"]["isolating_interval"] = {to_string(Rational(lo + w)), to_string(Rational(hi + w))};
  });
  EXPECT_FALSE(c.certified);
  EXPECT_EQ(c.check, "algebraic");
  // interval containing two roots (M_w's polynomial is even: -root and root)
  c = verdict([](json& j) {
    const Rational hi = parse_rational(j["algebraic"]["isolating_interval"][1].get<std::string>());
    j["algebraic"]["isolating_interval"] = {to_string(Rational(-hi)), to_string(hi)};
  });
  EXPECT_FALSE(c.certified);
  EXPECT_EQ(c.check, "algebraic");
  // a squared polynomial (not squarefree)
  c = verdict([](json& j) {
    json p = j["algebraic"]["polynomial"];
    std::vector<Integer> a;
    for (const auto& x : p) a.emplace_back(x.get<std::string>());
    std::vector<Integer> sq(2 * a.size() - 1, Integer(0));
    for (std::size_t u = 0; u < a.size(); ++u)
      for (std::size_t v = 0; v < a.size(); ++v) sq[u + v] += a[u] * a[v];
    json q = json::array();
    for (const auto& x : sq) q.push_back(x.get_str());
    j["algebraic"]["polynomial"] = q;
  });
  EXPECT_FALSE(c.certified);
  EXPECT_EQ(c.check, "algebraic");
}

// ---- issue 13, second part: the derivation made cheap and on by default ----------------

namespace {
std::vector<Integer> ints(std::initializer_list<long> c) {
  std::vector<Integer> v;
  for (long x : c) v.emplace_back(x);
  return v;
}
}  // namespace

// Irreducibility by reduction mod p: proven for irreducible polynomials, never for
// reducible ones (whatever p), and not for x^4 + 1 (reducible mod every prime).
TEST(Issue13Irreducible, ModularTestIsSoundAndUseful) {
  using optimizer::mw::proven_irreducible;
  EXPECT_TRUE(proven_irreducible(ints({-2, 0, 1})));         // x^2 - 2
  EXPECT_TRUE(proven_irreducible(ints({-2, 0, 0, 1})));      // x^3 - 2
  EXPECT_TRUE(proven_irreducible(ints({-1, -1, 0, 0, 0, 1})));  // x^5 - x - 1 (Galois group S5)
  EXPECT_TRUE(proven_irreducible(ints({3, 7})));             // degree 1
  EXPECT_FALSE(proven_irreducible(ints({-1, 0, 1})));        // (x - 1)(x + 1)
  EXPECT_FALSE(proven_irreducible(ints({0, 0, 2, -3, 1})));  // x^2 (x - 1)(x - 2), not squarefree
  EXPECT_TRUE(proven_irreducible(ints({-2, 0, 1, 0})));      // x^2 - 2 with a zero leading entry
  EXPECT_FALSE(proven_irreducible(ints({-1, 1, -1, 1})));    // (x - 1)(x^2 + 1)
  EXPECT_FALSE(proven_irreducible(ints({2, 0, 3, 0, 1})));   // (x^2 + 1)(x^2 + 2)
  EXPECT_FALSE(proven_irreducible(ints({1, 0, 0, 0, 1})));   // x^4 + 1: irreducible, not provable mod p
  // a product of two cubics with 40-digit coefficients
  const complex::Poly a = complex::Poly::from_integers({Integer("1234567890123456789012345678901234567891"), Integer(5),
                                                        Integer(0), Integer(3)});
  const complex::Poly b = complex::Poly::from_integers({Integer(7), Integer("-98765432109876543210987654321"), Integer(1),
                                                        Integer(11)});
  EXPECT_FALSE(proven_irreducible((a * b).primitive_integer()));
}

// The significance filter: a true relation of small height is taken, the LLL vector
// of numbers without one (at that precision) is not.
TEST(Issue13Relations, SignificanceSeparatesRealRelations) {
  using optimizer::mw::Big;
  const unsigned prec = 1200;
  mpf_set_default_prec(prec);
  Big r2(2, prec);
  r2 = sqrt(r2);  // x^2 - 2: the relation (-2, 0, 1) on (1, x, x^2)
  std::vector<Big> pw{Big(1, prec), r2, Big(r2 * r2, prec)};
  std::vector<Integer> c = optimizer::mw::integer_relation(pw, 1000);
  ASSERT_EQ(c.size(), 3u);
  if (c[2] < 0)
    for (auto& x : c) x = -x;
  EXPECT_EQ(c, ints({-2, 0, 1}));
  EXPECT_TRUE(optimizer::mw::relation_significant(c, 1000));
  // (1, sqrt 2): no relation; LLL's vector has height about 2^(1000/2)
  std::vector<Big> two{Big(1, prec), r2};
  const std::vector<Integer> d = optimizer::mw::integer_relation(two, 1000);
  EXPECT_FALSE(optimizer::mw::relation_significant(d, 1000));
}

// The option: exact by default (docs/MW.md), --exact still accepted, --no-exact turns it
// off; without it, and on a polygon that is not rational-normal, quality_algebraic_missing
// says why.
TEST(Issue13Default, ExactByDefaultAndMissingSaysWhy) {
  EXPECT_TRUE(OptimizeOptions{}.exact_mw);
  const std::string sq = gt::shell_quote(gt::source_path("datasets/shapes/square.txt"));
  for (const std::string flag : {"", " --exact"}) {
    gt::CliResult r = gt::run_cli("optimize " + sq + " --json --quiet" + flag);
    ASSERT_EQ(r.status, 0) << r.err;
    json j = json::parse(r.out);
    ASSERT_TRUE(j.contains("quality_algebraic")) << flag;
    EXPECT_EQ(j["quality_algebraic"]["squared"]["polynomial"], json({"-3", "14"}));
    EXPECT_FALSE(j.contains("quality_algebraic_missing"));
  }
  gt::CliResult r = gt::run_cli("optimize " + sq + " --json --quiet --no-exact");
  ASSERT_EQ(r.status, 0) << r.err;
  json j = json::parse(r.out);
  EXPECT_FALSE(j.contains("quality_algebraic"));
  EXPECT_EQ(j["quality_algebraic_missing"], "turned off (--no-exact)");
  r = gt::run_cli("optimize " + gt::shell_quote(gt::source_path("datasets/shapes/pentagon_general.txt")) +
                  " --json --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  j = json::parse(r.out);
  EXPECT_EQ(j["quality_algebraic_missing"], "the polygon is not rational-normal");
  // M_f is not affected by the default
  r = gt::run_cli("optimize " + sq + " --metric f --json --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  // bad combinations: one line, exit 2
  r = gt::run_cli("optimize " + sq + " --exact --no-exact");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("exclude"), std::string::npos) << r.err;
  r = gt::run_cli("optimize " + sq + " --metric f --no-exact");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--metric w"), std::string::npos) << r.err;
  r = gt::run_cli("optimize " + sq + " --metric f --exact");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--metric w"), std::string::npos) << r.err;
}

// The bench's polygons (bench/bench_mw_exact: closed walks on 100 Pythagorean lines, seed
// 1, the first polygon of n vertices): P of degree 3 with heights 2^417..2^690 and
// fingers up to 2^1008, which need the predicted first tier and the fingers' precision
// from P's height (docs/MW.md). Each gets its exact, irreducible optimum, inside the
// float enclosure and within 1e-12 of the float search (--no-exact), and the same with
// a certificate at the root's level.
TEST(Issue13Speed, BenchPolygonsGetTheirExactOptimum) {
  for (const int n : {12, 25}) {
    SCOPED_TRACE(n);
    GenerateOptions g;
    g.count = 1;
    g.seed = 1;
    g.min_vertices = n;
    g.max_vertices = n;
    const auto gen = generate_polygons(g);
    ASSERT_EQ(gen.polygons.size(), 1u);
    const Polygon P = Polygon::from_vertices(gen.polygons[0].vertices);
    ASSERT_TRUE(P.rational_normal());
    OptimizeOptions o;
    o.metric = Metric::W;
    o.threads = 1;
    o.certificate_path = gt::temp_path("issue13_bench.cert");
    const OptimizeResult r = optimize(P, o);  // exact by default
    ASSERT_TRUE(r.has_squared) << r.algebraic_missing;
    EXPECT_EQ(r.squared_coeffs.size(), 4u) << "degree 3";
    EXPECT_TRUE(r.algebraic_irreducible);
    expect_isolating(r.squared_coeffs, r.squared_lo, r.squared_hi);
    expect_isolating(r.algebraic_coeffs, r.iso_lo, r.iso_hi);
    // the optimum is at least the reported fingers' quality (their enclosure's lower end)
    // and within 1e-25 relative of it (the fingers are within 2^-110 of the optimal point)
    const Rational lo = r.quality.mw.lower_rational(), hi = r.quality.mw.upper_rational();
    EXPECT_GE(r.iso_hi, lo);
    EXPECT_LE(r.iso_lo, hi * (1 + Rational(1, Integer(10) * Integer("1000000000000000000000000"))));
    EXPECT_TRUE(r.certificate.written);
    EXPECT_LT(r.cert_gap, 1e-29);
    OptimizeOptions f = o;
    f.exact_mw = false;
    f.certificate_path.clear();
    const OptimizeResult rf = optimize(P, f);
    EXPECT_FALSE(rf.has_squared);
    EXPECT_NEAR(to_double(r.iso_lo), rf.value, 1e-12 * rf.value);
  }
}
