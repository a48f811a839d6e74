// Item 2 of issue 2: the invariants of MATH.md §5 on many random grasps.
//
// Why each map leaves the grasp's quality unchanged, and what it does to the rows
// r = (N, M) with M = cross(p - c, N) (c the centroid, which moves with the polygon):
//  - translation by t: N unchanged, p - c unchanged: rows identical, det'_i identical.
//  - the exact rotation R = [[3,-4],[4,3]]/5: N -> R N, p - c -> R (p - c), and cross is
//    rotation invariant, so M is unchanged; rows map by diag(R, 1), determinant 1:
//    det'_i identical. Lengths are kept, so rational-normal stays rational-normal.
//  - uniform scaling by k > 0: N -> k N, M -> k^2 M, rows map by diag(k, k, k^2) with
//    determinant k^4: det'_i -> k^4 det'_i. Unit wrenches w = (n, cross(p-c, n)/rho) are
//    unchanged (cross and rho both scale by k), so M_w and M_f are unchanged.
//  - cyclic relabelling (input list starts at v_k): stored edge i is old edge i + k, so the
//    finger (e, s) becomes (e - k mod n, s); rows identical.
//  - mirror (x, y) -> (-x, y): the list becomes clockwise and is reversed by the kernel.
//    With u_i the mirrored v_i, the stored list is w_j = u_{n-1-j}; stored edge j runs from
//    u_{n-1-j} to u_{n-2-j}, i.e. old edge e = n-2-j traversed backwards, so the finger (e, s)
//    becomes (n-2-e mod n, 1-s). Inward normals mirror (N -> (-N.x, N.y)) and cross changes
//    sign (M -> -M): rows map by diag(-1, 1, -1), determinant +1, so det'_i are identical and
//    the sign pattern is kept. Wrench space is mapped by an isometry: M_w, M_f unchanged.
//  - reversed list with v_0 kept first, (v_0, v_{n-1}, ..., v_1): clockwise; reversing it
//    gives (v_1, ..., v_{n-1}, v_0): stored edge i is old edge i + 1, the finger (e, s) becomes
//    (e - 1 mod n, s); rows identical.
// For rational-normal polygons M_w^2 and M_f are rationals and must be exactly equal; for
// other polygons the two enclosures contain the same real number and must overlap.
#include <functional>

#include "test_util.hpp"

namespace {

using namespace gt;

struct Transform {
  std::string name;
  std::function<std::vector<Point>(const std::vector<Point>&)> points;
  std::function<Finger(const Finger&, std::size_t n)> finger;
  Rational det_factor;  // det'_i(transformed) = det_factor * det'_i(original)
};

std::vector<Point> map_points(const std::vector<Point>& v, const std::function<Point(const Point&)>& f) {
  std::vector<Point> r;
  for (const auto& p : v) r.push_back(f(p));
  return r;
}

Finger same(const Finger& f, std::size_t) { return f; }

std::vector<Transform> transforms() {
  std::vector<Transform> t;
  t.push_back({"translate",
               [](const std::vector<Point>& v) {
                 return map_points(v, [](const Point& p) { return pt(p.x + q(-7, 3), p.y + q(11, 2)); });
               },
               same, Rational(1)});
  t.push_back({"rotate345",
               [](const std::vector<Point>& v) {
                 return map_points(v, [](const Point& p) {
                   return pt((3 * p.x - 4 * p.y) / 5, (4 * p.x + 3 * p.y) / 5);
                 });
               },
               same, Rational(1)});
  t.push_back({"rotate345_inverse",  // rotation by minus the 3-4-5 angle
               [](const std::vector<Point>& v) {
                 return map_points(v, [](const Point& p) {
                   return pt((3 * p.x + 4 * p.y) / 5, (-4 * p.x + 3 * p.y) / 5);
                 });
               },
               same, Rational(1)});
  t.push_back({"scale7/3",
               [](const std::vector<Point>& v) {
                 return map_points(v, [](const Point& p) { return pt(p.x * q(7, 3), p.y * q(7, 3)); });
               },
               same, q(7, 3) * q(7, 3) * q(7, 3) * q(7, 3)});
  for (std::size_t k : {1, 2}) {
    t.push_back({"cyclic" + std::to_string(k),
                 [k](const std::vector<Point>& v) {
                   std::vector<Point> r;
                   for (std::size_t i = 0; i < v.size(); ++i) r.push_back(v[(i + k) % v.size()]);
                   return r;
                 },
                 [k](const Finger& f, std::size_t n) { return Finger{(f.edge + n - k % n) % n, f.s}; }, Rational(1)});
  }
  t.push_back({"mirror",
               [](const std::vector<Point>& v) {
                 return map_points(v, [](const Point& p) { return pt(-p.x, p.y); });
               },
               [](const Finger& f, std::size_t n) { return Finger{(2 * n - 2 - f.edge) % n, 1 - f.s}; },
               Rational(1)});
  t.push_back({"reverse_keep_first",
               [](const std::vector<Point>& v) {
                 std::vector<Point> r{v[0]};
                 for (std::size_t i = v.size() - 1; i >= 1; --i) r.push_back(v[i]);
                 return r;
               },
               [](const Finger& f, std::size_t n) { return Finger{(f.edge + n - 1) % n, f.s}; }, Rational(1)});
  // All at once: mirror, rotate, scale by 2, translate, and start the list at v_1. The input
  // list is m_i = T(v_{(i+1) mod n}) with T orientation reversing, so the kernel stores
  // w_j = m_{n-1-j} = T(v_{(n-j) mod n}); stored edge j runs T(v_{n-j}) -> T(v_{n-j-1}), old
  // edge e = n-1-j backwards: (e, s) -> (n-1-e, 1-s). Rows: det +1 (mirror, rotation) times
  // 2^4 (scaling): det'_i -> 16 det'_i.
  t.push_back({"composite",
               [](const std::vector<Point>& v) {
                 std::vector<Point> r;
                 const std::size_t n = v.size();
                 for (std::size_t i = 0; i < n; ++i) {
                   const Point& p = v[(i + 1) % n];
                   Rational x = -p.x, y = p.y;  // mirror
                   Rational rx = (3 * x - 4 * y) / 5, ry = (4 * x + 3 * y) / 5;
                   r.push_back(pt(2 * rx + 5, 2 * ry - q(1, 7)));
                 }
                 return r;
               },
               [](const Finger& f, std::size_t n) { return Finger{(2 * n - 1 - f.edge) % n, 1 - f.s}; },
               Rational(16)});
  return t;
}

std::vector<std::vector<Point>> rational_normal_shapes() {
  std::vector<std::vector<Point>> s{unit_square(), rect_2x1(), triangle_345(), hexagon_345(), l_shape()};
  std::mt19937 rng(20240611);
  for (int k = 0; k < 5; ++k) s.push_back(random_rational_normal_polygon(rng));
  return s;
}

// Compares a grasp on the original polygon with its image; returns whether it was force
// closure. exact: compare exact values, else enclosures.
bool compare(const Polygon& A, const Grasp& g, const Polygon& B, const Transform& t, bool exact) {
  Grasp h;
  for (int j = 0; j < 4; ++j) h[j] = t.finger(g[j], A.size());
  auto qa = grasp::evaluate_grasp(A, g);
  auto qb = grasp::evaluate_grasp(B, h);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(qb.det[i], t.det_factor * qa.det[i]) << t.name << " det " << i;
    EXPECT_EQ(qb.closure.signs[i], qa.closure.signs[i]) << t.name << " sign " << i;
  }
  EXPECT_EQ(qb.closure.force_closure, qa.closure.force_closure) << t.name;
  EXPECT_EQ(qb.closure.sigma, qa.closure.sigma) << t.name;
  if (!qa.closure.force_closure) return false;
  if (exact) {
    EXPECT_TRUE(qa.exact && qb.exact) << t.name;
    EXPECT_EQ(qb.mw_sq, qa.mw_sq) << t.name;
    EXPECT_EQ(qb.mf_exact, qa.mf_exact) << t.name;
    for (int i = 0; i < 4; ++i) {
      EXPECT_EQ(qb.mw_facet_sq[i], qa.mw_facet_sq[i]) << t.name << " facet " << i;
      EXPECT_EQ(qb.mf_facet_exact[i], qa.mf_facet_exact[i]) << t.name << " facet " << i;
    }
  } else {
    EXPECT_FALSE(qa.exact || qb.exact) << t.name;
    auto overlap = [&](const grasp::Interval& x, const grasp::Interval& y, const char* what) {
      EXPECT_LE(x.lower_rational(), y.upper_rational()) << t.name << " " << what;
      EXPECT_LE(y.lower_rational(), x.upper_rational()) << t.name << " " << what;
      EXPECT_LT(x.relative_width(), 1e-25) << t.name << " " << what;
    };
    overlap(qa.mw, qb.mw, "M_w");
    overlap(qa.mf, qb.mf, "M_f");
    for (int i = 0; i < 4; ++i) {
      overlap(qa.mw_facet[i], qb.mw_facet[i], "M_w facet");
      overlap(qa.mf_facet[i], qb.mf_facet[i], "M_f facet");
    }
  }
  return true;
}

TEST(Invariants, RationalNormalExactUnderRigidMotionsScalingRelabellingAndClockwise) {
  std::mt19937 rng(7);
  int total = 0, fc = 0;
  for (const auto& v : rational_normal_shapes()) {
    Polygon A = Polygon::from_vertices(v);
    ASSERT_TRUE(A.rational_normal());
    for (const auto& t : transforms()) {
      Polygon B = Polygon::from_vertices(t.points(v));
      ASSERT_EQ(B.size(), A.size()) << t.name;
      ASSERT_TRUE(B.rational_normal()) << t.name;
      // Mass properties: area and rho^2 scale by k^2 (k = 7/3 or 2), J by k^4.
      const Rational k2 = t.name == "scale7/3" ? q(49, 9) : (t.name == "composite" ? Rational(4) : Rational(1));
      EXPECT_EQ(B.area(), k2 * A.area()) << t.name;
      EXPECT_EQ(B.rho2(), k2 * A.rho2()) << t.name;
      EXPECT_EQ(B.polar_moment(), k2 * k2 * A.polar_moment()) << t.name;
      const bool cw = t.name == "mirror" || t.name == "reverse_keep_first" || t.name == "composite";
      EXPECT_EQ(B.reversed(), cw) << t.name;
      // Random grasps until 15 of them are force closure (at most 400 tries).
      int here = 0;
      for (int k = 0; k < 400 && here < 15; ++k) {
        Grasp g = random_grasp(rng, A.size());
        ++total;
        here += compare(A, g, B, t, true) ? 1 : 0;
      }
      EXPECT_GE(here, 5) << t.name << " on a polygon with " << A.size() << " vertices";
      fc += here;
    }
  }
  // The test is only meaningful when a fair share of the random grasps is force closure.
  RecordProperty("force_closure_grasps", fc);
  RecordProperty("grasps", total);
}

TEST(Invariants, NonRationalNormalEnclosuresOverlap) {
  std::vector<std::vector<Point>> shapes{
      quad_irrational(), pts({{0, 0}, {5, 1}, {6, 4}, {2, 6}, {-1, 3}}), pts({{0, 0}, {2, 0}, {3, 1}, {1, 2}})};
  std::mt19937 rng(11);
  int total = 0, fc = 0;
  for (const auto& v : shapes) {
    Polygon A = Polygon::from_vertices(v);
    ASSERT_FALSE(A.rational_normal());
    for (const auto& t : transforms()) {
      Polygon B = Polygon::from_vertices(t.points(v));
      ASSERT_FALSE(B.rational_normal());
      int here = 0;
      for (int k = 0; k < 400 && here < 15; ++k) {
        ++total;
        here += compare(A, random_grasp(rng, A.size()), B, t, false) ? 1 : 0;
      }
      EXPECT_GE(here, 5) << t.name << " on a polygon with " << A.size() << " vertices";
      fc += here;
    }
  }
  RecordProperty("force_closure_grasps", fc);
  RecordProperty("grasps", total);
}

// The clockwise bookkeeping itself: a plainly reversed list is stored as the original
// counter-clockwise list, input_index maps stored vertex i to input position n-1-i, and a
// warning says so. The same holds for the reversed list that keeps v_0 first (stored vertex
// i is v_{i+1}, which sits at input position n-1-i as well, with v_0 at position 0).
TEST(Invariants, ClockwiseInputIsReversedWithIndexMap) {
  for (const auto& v : rational_normal_shapes()) {
    const std::size_t n = v.size();
    std::vector<Point> rev(v.rbegin(), v.rend());
    Polygon P = Polygon::from_vertices(rev);
    EXPECT_TRUE(P.reversed());
    ASSERT_EQ(P.size(), n);
    ASSERT_EQ(P.warnings().size(), 1u);
    EXPECT_NE(P.warnings()[0].find("clockwise"), std::string::npos);
    for (std::size_t i = 0; i < n; ++i) {
      EXPECT_EQ(P.vertices()[i], v[i]);
      EXPECT_EQ(P.input_index()[i], n - 1 - i);
    }
    std::vector<Point> rev1{v[0]};
    for (std::size_t i = n - 1; i >= 1; --i) rev1.push_back(v[i]);
    Polygon R = Polygon::from_vertices(rev1);
    EXPECT_TRUE(R.reversed());
    for (std::size_t i = 0; i < n; ++i) {
      EXPECT_EQ(R.vertices()[i], v[(i + 1) % n]);
      EXPECT_EQ(R.input_index()[i], n - 1 - i);
    }
    Polygon C = Polygon::from_vertices(v);
    EXPECT_FALSE(C.reversed());
    EXPECT_TRUE(C.warnings().empty());
    for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(C.input_index()[i], i);
  }
}

// The permutation of the fingers: an odd permutation (a swap) changes sigma, an even one
// (a 3-cycle) keeps it; both keep the verdict and the metrics. Derivation: det'_i is the
// determinant of the other three rows in increasing order; permuting the fingers by pi
// permutes the facets the same way and multiplies each (-1)^i det'_i by sgn(pi).
TEST(Invariants, FingerPermutations) {
  std::mt19937 rng(5);
  int fc = 0;
  for (const auto& v : rational_normal_shapes()) {
    Polygon P = Polygon::from_vertices(v);
    for (int k = 0; k < 40; ++k) {
      Grasp g = random_grasp(rng, P.size());
      Grasp swap = g, cyc = g;
      std::swap(swap[0], swap[3]);
      cyc[0] = g[1];
      cyc[1] = g[2];
      cyc[2] = g[0];
      auto a = grasp::evaluate_grasp(P, g), b = grasp::evaluate_grasp(P, swap), c = grasp::evaluate_grasp(P, cyc);
      EXPECT_EQ(a.closure.force_closure, b.closure.force_closure);
      EXPECT_EQ(a.closure.force_closure, c.closure.force_closure);
      if (!a.closure.force_closure) continue;
      ++fc;
      EXPECT_EQ(b.closure.sigma, -a.closure.sigma);
      EXPECT_EQ(c.closure.sigma, a.closure.sigma);
      EXPECT_EQ(a.mw_sq, b.mw_sq);
      EXPECT_EQ(a.mw_sq, c.mw_sq);
      EXPECT_EQ(a.mf_exact, b.mf_exact);
      EXPECT_EQ(a.mf_exact, c.mf_exact);
    }
  }
  EXPECT_GT(fc, 10);
}

// The exact values agree with an independent long-double evaluation (test_util.hpp) on
// random grasps, and the enclosures contain the exact values.
TEST(Invariants, ExactValuesMatchIndependentFloatEvaluation) {
  std::mt19937 rng(3);
  int fc = 0;
  for (const auto& v : rational_normal_shapes()) {
    Polygon P = Polygon::from_vertices(v);
    for (int k = 0; k < 60; ++k) {
      Grasp g = random_grasp(rng, P.size());
      auto Q = grasp::evaluate_grasp(P, g);
      auto f = float_quality(v, g);
      // The float verdict may legitimately differ only when a determinant is (nearly) 0.
      if (!Q.closure.force_closure) continue;
      ++fc;
      EXPECT_TRUE(Q.mf.contains(Q.mf_exact));
      EXPECT_LE(Q.mw.lower_rational() * Q.mw.lower_rational(), Q.mw_sq);
      EXPECT_GE(Q.mw.upper_rational() * Q.mw.upper_rational(), Q.mw_sq);
      if (!f.fc) continue;
      EXPECT_NEAR(double(f.mw), std::sqrt(Q.mw_sq.get_d()), 1e-9);
      EXPECT_NEAR(double(f.mf), Q.mf_exact.get_d(), 1e-9);
    }
  }
  EXPECT_GT(fc, 20);
}

}  // namespace
