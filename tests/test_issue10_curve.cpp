// Issue 10 (code health): the equal-ratio tracer's topology decisions and the cell
// complex's emptiness test are exact. Each test feeds data on which a float rule with
// the old tolerances (1e-7 for "same point", 1e-9 relative for a zero pivot, 1e-12 for
// an empty parameter range) decides wrongly, and checks the exact answer.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "complex/curve_steps.hpp"
#include "grasp/mf.hpp"
#include "mf_test_polygons.hpp"

using namespace grasp;
using namespace grasp::complex;
using detail::CellSystem;
using detail::constant_k_segment;
using detail::ExactPoint;
using detail::same_point;

namespace {

Algebraic rational_k(const Rational& v) {
  Algebraic a;
  a.is_rational = true;
  a.value = a.lo = a.hi = v;
  a.p = Poly({-v, Rational(1)});
  return a;
}

// the positive root of x^2 - c
Algebraic sqrt_k(long c) {
  const std::vector<Algebraic> r = real_roots(Poly({Rational(-c), Rational(0), Rational(1)}));
  EXPECT_EQ(r.size(), 2u);
  return r.back();
}

Poly cst(const Rational& v) { return Poly::constant(v); }

ExactPoint point_at(const Algebraic& k, const std::array<Poly, 4>& num, const Poly& den = Poly::constant(Rational(1))) {
  return ExactPoint{k, num, den};
}

Rational pow10(int e) {
  Rational p(1);
  for (int i = 0; i < e; ++i) p *= 10;
  return p;
}

// The box 0 <= s_j <= 1 as half-spaces.
std::vector<HalfSpace> box() {
  std::vector<HalfSpace> H;
  for (int j = 0; j < 4; ++j) {
    HalfSpace lo, hi;
    lo.f = Aff<Rational>::variable(j, Rational(1), Rational(0));
    lo.kind = HKind::BoxLower;
    hi.f = Aff<Rational>::variable(j, Rational(-1), Rational(1));
    hi.kind = HKind::BoxUpper;
    H.push_back(lo);
    H.push_back(hi);
  }
  return H;
}

HalfSpace wall(int j, const Rational& coef, const Rational& cst_term) {
  HalfSpace h;
  h.f = Aff<Rational>::variable(j, coef, cst_term);
  h.kind = HKind::Wall;
  return h;
}

// Rows of a system: row i = a_i + k b_i.
CellSystem system(const std::array<std::array<Rational, 5>, 4>& a, const std::array<std::array<Rational, 5>, 4>& b) {
  CellSystem S;
  for (int i = 0; i < 4; ++i)
    for (int c = 0; c < 5; ++c) {
      S.a[i].c[c] = a[i][c];
      S.b[i].c[c] = b[i][c];
    }
  return S;
}

const Rational h(1, 2);

}  // namespace

TEST(Issue10Curve, SamePointIsExactNotWithinAFloatTolerance) {
  const Algebraic third = rational_k(Rational(1, 3));
  const Rational d = 1 / pow10(9);  // 1e-9: the old rule (1e-7) called these one point
  EXPECT_FALSE(same_point(point_at(third, {cst(h), cst(h), cst(h), cst(h)}),
                          point_at(third, {cst(h + d), cst(h), cst(h), cst(h)})));
  // the same point written two ways (common factor): one point
  EXPECT_TRUE(same_point(point_at(third, {cst(h), cst(h), cst(h), cst(h)}),
                         point_at(third, {cst(Rational(3, 2)), cst(Rational(3, 2)), cst(Rational(3, 2)), cst(Rational(3, 2))},
                                  cst(Rational(3)))));
  // at k = sqrt(2) - 1 (the root of x^2 + 2x - 1): s_0 = k and s_0 = (1 - k^2) / 2 agree exactly
  const std::vector<Algebraic> roots = real_roots(Poly({Rational(-1), Rational(2), Rational(1)}));
  ASSERT_EQ(roots.size(), 2u);
  const Algebraic k = roots.back();
  const Poly x = Poly::x();
  EXPECT_TRUE(same_point(point_at(k, {x, cst(h), cst(h), cst(h)}),
                         point_at(k, {(cst(Rational(1)) - x * x) * Rational(1, 2), cst(h), cst(h), cst(h)})));
  // ... but not with a rational within 1e-12 of sqrt(2) - 1
  Rational approx(Integer("414213562373095"), Integer("1000000000000000"));
  approx.canonicalize();
  ASSERT_LT(std::fabs(to_double(approx) - k.to_double()), 1e-12);
  EXPECT_FALSE(same_point(point_at(k, {x, cst(h), cst(h), cst(h)}), point_at(k, {cst(approx), cst(h), cst(h), cst(h)})));
  // and not at a k within 1e-12 of it (same s): k differs exactly
  EXPECT_FALSE(same_point(point_at(k, {cst(h), cst(h), cst(h), cst(h)}),
                          point_at(rational_k(approx), {cst(h), cst(h), cst(h), cst(h)})));
  // a point whose denominator vanishes is no point: never equal
  EXPECT_FALSE(same_point(point_at(third, {cst(h), cst(h), cst(h), cst(h)}, x * Rational(3) - cst(Rational(1))),
                          point_at(third, {cst(h), cst(h), cst(h), cst(h)}, x * Rational(3) - cst(Rational(1)))));
}

namespace {

// s_0 - s_1 = 0, s_2 = 1/2, s_3 = 1/2 and (k - 1/3)(s_2 - 1/2) = 0: at k = 1/3 the
// solution set is the line s_0 = s_1 = t, s_2 = s_3 = 1/2 (rank 3, consistent).
CellSystem diagonal_system(const Rational& eps) {
  const Rational z(0), one(1), third(1, 3);
  return system({{{one, -one, z, z, z}, {z, z, one, z, -h}, {z, z, z, eps, -eps * h}, {z, z, -third, z, third * h}}},
                {{{z, z, z, z, z}, {z, z, z, z, z}, {z, z, z, z, z}, {z, z, one, z, -h}}});
}

}  // namespace

TEST(Issue10Curve, ConstantKSegmentOfLength1e14IsKept) {
  // the cell cuts the line to t in [1/2 - 1e-14, 1/2]: a real segment, which the old
  // float rule (tlo < thi - 1e-12) dropped as empty
  const Rational w = 1 / pow10(14);
  std::vector<HalfSpace> H = box();
  H.push_back(wall(0, Rational(1), -(h - w)));  // s_0 >= 1/2 - 1e-14
  H.push_back(wall(0, Rational(-1), h));        // s_0 <= 1/2
  const auto seg = constant_k_segment(diagonal_system(Rational(1)), H, rational_k(Rational(1, 3)));
  ASSERT_TRUE(seg.has_value());
  const Algebraic k = rational_k(Rational(1, 3));
  const ExactPoint lo = point_at(k, {cst(h - w), cst(h - w), cst(h), cst(h)});
  const ExactPoint hi = point_at(k, {cst(h), cst(h), cst(h), cst(h)});
  EXPECT_TRUE((same_point(seg->lo, lo) && same_point(seg->hi, hi)) || (same_point(seg->lo, hi) && same_point(seg->hi, lo)));
  EXPECT_FALSE(same_point(seg->lo, seg->hi));
  EXPECT_EQ(seg->end_lo, "wall");
  EXPECT_EQ(seg->end_hi, "wall");
  // a single point (t in [1/2, 1/2]) is not a segment
  std::vector<HalfSpace> H2 = box();
  H2.push_back(wall(0, Rational(1), -h));
  H2.push_back(wall(0, Rational(-1), h));
  EXPECT_FALSE(constant_k_segment(diagonal_system(Rational(1)), H2, rational_k(Rational(1, 3))).has_value());
  // and an empty intersection (t >= 1/2 + 1e-14, t <= 1/2) neither
  std::vector<HalfSpace> H3 = box();
  H3.push_back(wall(0, Rational(1), -(h + w)));
  H3.push_back(wall(0, Rational(-1), h));
  EXPECT_FALSE(constant_k_segment(diagonal_system(Rational(1)), H3, rational_k(Rational(1, 3))).has_value());
}

TEST(Issue10Curve, ConstantKRankIsExact) {
  // one row scaled by 1e-10: below the old float pivot threshold (1e-9 of the largest
  // entry), so the float rank was 2 and the segment was dropped; the exact rank is 3
  const auto seg = constant_k_segment(diagonal_system(1 / pow10(10)), box(), rational_k(Rational(1, 3)));
  ASSERT_TRUE(seg.has_value());
  const Algebraic k = rational_k(Rational(1, 3));
  const ExactPoint p0 = point_at(k, {cst(0), cst(0), cst(h), cst(h)});
  const ExactPoint p1 = point_at(k, {cst(1), cst(1), cst(h), cst(h)});
  EXPECT_TRUE((same_point(seg->lo, p0) && same_point(seg->hi, p1)) || (same_point(seg->lo, p1) && same_point(seg->hi, p0)));
  // the line parallel to a wall that excludes it: no segment
  std::vector<HalfSpace> H = box();
  H.push_back(wall(2, Rational(-1), h - 1 / pow10(20)));  // s_2 <= 1/2 - 1e-20
  EXPECT_FALSE(constant_k_segment(diagonal_system(Rational(1)), H, rational_k(Rational(1, 3))).has_value());
  // ... and one that holds it exactly (s_2 <= 1/2): the segment stays
  std::vector<HalfSpace> H2 = box();
  H2.push_back(wall(2, Rational(-1), h));
  EXPECT_TRUE(constant_k_segment(diagonal_system(Rational(1)), H2, rational_k(Rational(1, 3))).has_value());
  // rank 2 (the s_3 row removed too): not a line, not traced
  const Rational z(0), one(1);
  const CellSystem S2 = system({{{one, -one, z, z, z}, {z, z, one, z, -h}, {z, z, z, z, z}, {z, z, z, z, z}}},
                               {{{z, z, z, z, z}, {z, z, z, z, z}, {z, z, z, z, z}, {z, z, z, z, z}}});
  EXPECT_FALSE(constant_k_segment(S2, box(), rational_k(Rational(1, 3))).has_value());
  // k <= 0 is not part of the set
  EXPECT_FALSE(constant_k_segment(diagonal_system(Rational(1)), box(), rational_k(Rational(0))).has_value());
}

TEST(Issue10Curve, ConstantKSegmentAtAnIrrationalK) {
  // s_0 - k s_1 = 0, k s_0 - 2 s_1 = 0, s_2 = s_3 = 1/2: det = k^2 - 2, at k = sqrt 2 the
  // line s_0 = sqrt2 t, s_1 = t; the box ends it at s = 0 and at s_0 = 1, s_1 = 1/sqrt 2
  const Rational z(0), one(1);
  const CellSystem S = system({{{one, z, z, z, z}, {z, Rational(-2), z, z, z}, {z, z, one, z, -h}, {z, z, z, one, -h}}},
                              {{{z, -one, z, z, z}, {one, z, z, z, z}, {z, z, z, z, z}, {z, z, z, z, z}}});
  const Algebraic k = sqrt_k(2);
  const auto seg = constant_k_segment(S, box(), k);
  ASSERT_TRUE(seg.has_value());
  const Poly x = Poly::x();
  const ExactPoint p0 = point_at(k, {cst(0), cst(0), cst(h), cst(h)});
  const ExactPoint p1 = point_at(k, {cst(1), x * h, cst(h), cst(h)});  // 1/sqrt2 = sqrt2/2
  EXPECT_TRUE((same_point(seg->lo, p0) && same_point(seg->hi, p1)) || (same_point(seg->lo, p1) && same_point(seg->hi, p0)));
  EXPECT_NEAR(seg->k, std::sqrt(2.0), 1e-15);
  // the float picture agrees with the exact ends
  const auto& far = same_point(seg->hi, p1) ? seg->s_hi : seg->s_lo;
  EXPECT_NEAR(far[0], 1.0, 1e-15);
  EXPECT_NEAR(far[1], std::sqrt(0.5), 1e-15);
  // the other root, -sqrt 2, is not part of the set (k > 0)
  const std::vector<Algebraic> r = real_roots(Poly({Rational(-2), Rational(0), Rational(1)}));
  EXPECT_FALSE(constant_k_segment(S, box(), r.front()).has_value());
}

TEST(Issue10Curve, TopologyIsInvariantUnderASimilarity) {
  // M_f and the finger parameters are invariant under similarities (MATH.md §5): the
  // L-shape rotated by the 3-4-5 rotation, scaled by 7/3 and translated has exactly the
  // same equal-ratio set topology (its exact data differ, its decisions must not).
  const Polygon P = mftest::rational_normal_polygons()[3].poly;
  std::vector<Point> v;
  for (const Point& p : P.vertices())
    v.push_back(Point{Rational(7, 3) * (Rational(3, 5) * p.x - Rational(4, 5) * p.y) + Rational(101, 7),
                      Rational(7, 3) * (Rational(4, 5) * p.x + Rational(3, 5) * p.y) - Rational(55)});
  const Polygon Q = Polygon::from_vertices(v);
  ASSERT_EQ(Q.size(), P.size());
  for (std::size_t i = 0; i < v.size(); ++i) ASSERT_TRUE(Q.vertices()[i].x == v[i].x && Q.vertices()[i].y == v[i].y);
  const Assignment A{{0, 2, 3, 5}};
  const MfPolygon MP = make_mf_polygon(P), MQ = make_mf_polygon(Q);
  const Curve CP = trace_equal_ratio_set(MP, build_complex(MP, A, -1), 6, 0.3);
  const Curve CQ = trace_equal_ratio_set(MQ, build_complex(MQ, A, -1), 6, 0.3);
  EXPECT_EQ(CP.arcs.size(), CQ.arcs.size());
  EXPECT_EQ(CP.components, CQ.components);
  EXPECT_EQ(CP.branch_points, CQ.branch_points);
  EXPECT_EQ(CP.junctions, CQ.junctions);
  EXPECT_EQ(CP.loose_ends, CQ.loose_ends);
  EXPECT_EQ(CP.duplicate_arcs, CQ.duplicate_arcs);
  EXPECT_EQ(CP.branch_points, 1);  // the branch point at k = 1/7 (docs/MF.md §8)
  // the same k intervals, exactly (in an order that does not depend on the cells' order)
  auto sorted_arcs = [](const Curve& C) {
    std::vector<const CurveArc*> v;
    for (const auto& a : C.arcs) v.push_back(&a);
    std::sort(v.begin(), v.end(), [](const CurveArc* x, const CurveArc* y) {
      const int c = compare(x->k_lo, y->k_lo);
      return c != 0 ? c < 0 : compare(x->k_hi, y->k_hi) < 0;
    });
    return v;
  };
  const auto vp = sorted_arcs(CP), vq = sorted_arcs(CQ);
  for (std::size_t a = 0; a < vp.size() && a < vq.size(); ++a) {
    EXPECT_EQ(compare(vp[a]->k_lo, vq[a]->k_lo), 0);
    EXPECT_EQ(compare(vp[a]->k_hi, vq[a]->k_hi), 0);
  }
}

TEST(Issue10CellComplex, InteriorPointDecidesEmptinessExactly) {
  Q4 pt;
  Rational depth;
  const Rational e6 = 1 / pow10(6), e9 = 1 / pow10(9);
  // empty by a margin: refuted (by the float LP's multipliers, checked exactly)
  EXPECT_FALSE(interior_point({Aff<Rational>::variable(0, Rational(1), -(h + e6)), Aff<Rational>::variable(0, Rational(-1), h)},
                              pt, depth));
  // exactly flat (s_0 = 1/2): no interior point
  EXPECT_FALSE(interior_point({Aff<Rational>::variable(0, Rational(1), -h), Aff<Rational>::variable(0, Rational(-1), h)}, pt,
                              depth));
  // a slab 1e-9 thin: not empty, and the point returned is strictly inside, exactly
  const std::vector<Aff<Rational>> thin{Aff<Rational>::variable(0, Rational(1), -h),
                                        Aff<Rational>::variable(0, Rational(-1), h + e9)};
  ASSERT_TRUE(interior_point(thin, pt, depth));
  EXPECT_GT(depth, 0);
  for (const auto& f : thin) EXPECT_GT(f(pt), 0);
}

// Issue 10 (twelfth session): an arc end point whose k is a rational root of its
// polynomial is the rational itself, not an isolating interval around it. On paper30's
// poly_017 (the M_f optimum's assignment 1, 3, 4, 6, pattern -) one end point is
// k = 137/2551, before printed as the interval (17535/326528, 280581/5224448).
TEST(Issue10Curve, RationalEndPointsAreRecognised) {
  const Polygon P = Polygon::from_vertices(read_vertices(std::string(GRASP_SOURCE_DIR) + "/datasets/paper30/poly_017.txt"));
  const MfPolygon MP = make_mf_polygon(P);
  const Curve C = trace_equal_ratio_set(MP, build_complex(MP, Assignment{{1, 3, 4, 6}}, -1), 6, 0.3);
  int found = 0;
  for (const CurveArc& a : C.arcs)
    for (const Algebraic* k : {&a.k_lo, &a.k_hi}) {
      if (k->is_rational && k->value == Rational(137, 2551)) {
        ++found;
        EXPECT_EQ(k->p.degree(), 1);
        EXPECT_TRUE(k->lo == k->value && k->hi == k->value);
      }
      if (!k->is_rational) {  // an interval that holds a root of p and no simple rational root
        EXPECT_LT(k->lo, k->hi);
        EXPECT_NE(k->p.eval(simplest_rational(k->lo, k->hi)), 0);
      }
    }
  EXPECT_GE(found, 1);
}
