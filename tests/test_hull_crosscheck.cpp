// Item 3 of issue 2: the closed forms of the kernel against an independent computation,
// the exact convex hull (CGAL::convex_hull_3 over Simple_cartesian<mpq_class>) of the four
// points q_j = r_j / L_j. This is the only test translation unit that includes CGAL.
//
// Coordinates. The wrench is w = diag(1, 1, 1/rho) q, so a hull facet plane
// a x + b y + c z + d = 0 in q-coordinates is, in wrench coordinates,
// a x + b y + c rho z_w + d = 0, at squared distance d^2 / (a^2 + b^2 + rho^2 c^2) from the
// origin. M_f is invariant under any linear map applied to the tetrahedron and the
// adversary set alike, so it is computed in q-coordinates: with the facet planes oriented
// outward (origin on the negative side, d < 0), the ray k q_v leaves the hull through
// facet (a,b,c,d) at k = -d / ((a,b,c) . q_v) when that dot product is positive; the M_f
// ratio of a facet is the smallest such k over the adversary rows q_v = -r_v / L_v, and
// M_f is the smallest over the facets.
// Rows are built here from the stored vertices with an independently computed centroid.
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/convex_hull_3.h>
#include <CGAL/gmpxx.h>

#include <functional>

#include "test_util.hpp"

namespace {

using namespace gt;
using K = CGAL::Simple_cartesian<mpq_class>;
using P3 = K::Point_3;
using Plane = K::Plane_3;
using Hull = CGAL::Polyhedron_3<K>;

struct Facet {
  int opposite;  // the finger whose point is not on the facet
  Plane plane;   // oriented: the tetrahedron lies on the negative side
};

P3 to_point(const Row& r, const Rational& L) { return P3(r[0] / L, r[1] / L, r[2] / L); }

// Hull facets of four points, or false when they are coplanar (no tetrahedron).
bool hull_facets(const std::array<P3, 4>& p, std::vector<Facet>* out) {
  out->clear();
  if (CGAL::coplanar(p[0], p[1], p[2], p[3])) return false;
  Hull h;
  CGAL::convex_hull_3(p.begin(), p.end(), h);
  EXPECT_EQ(h.size_of_vertices(), 4u);
  EXPECT_EQ(h.size_of_facets(), 4u);
  for (auto f = h.facets_begin(); f != h.facets_end(); ++f) {
    auto e = f->halfedge();
    const P3 a = e->vertex()->point(), b = e->next()->vertex()->point(), c = e->next()->next()->vertex()->point();
    EXPECT_EQ(e->next()->next()->next(), e) << "hull facet is not a triangle";
    int on = 0;
    for (int j = 0; j < 4; ++j)
      if (p[j] == a || p[j] == b || p[j] == c) on |= 1 << j;
    int opp = -1;
    for (int j = 0; j < 4; ++j)
      if (!(on & (1 << j))) opp = j;
    EXPECT_NE(opp, -1);
    Plane pl(a, b, c);
    // CGAL orients hull facets counter-clockwise seen from outside, so the positive side of
    // Plane(a, b, c) is the outside and the fourth point is strictly on the negative side.
    EXPECT_EQ(pl.oriented_side(p[opp]), CGAL::ON_NEGATIVE_SIDE);
    out->push_back({opp, pl});
  }
  return true;
}

bool origin_strictly_inside(const std::vector<Facet>& f) {
  for (const auto& x : f)
    if (x.plane.oriented_side(CGAL::ORIGIN) != CGAL::ON_NEGATIVE_SIDE) return false;
  return true;
}

Rational mw_sq_of(const Plane& p, const Rational& rho2) {
  return p.d() * p.d() / (p.a() * p.a() + p.b() * p.b() + rho2 * p.c() * p.c());
}

// Smallest exit scale of the rays k q over the adversary rows, through facet p.
bool mf_ratio_of(const Plane& p, const std::vector<P3>& adversary, Rational* out) {
  bool any = false;
  for (const auto& a : adversary) {
    Rational dot = p.a() * a.x() + p.b() * a.y() + p.c() * a.z();
    if (dot <= 0) continue;
    Rational k = -p.d() / dot;
    if (!any || k < *out) *out = k;
    any = true;
  }
  return any;
}

struct PolyData {
  std::vector<Point> v;  // stored (counter-clockwise) vertices
  Point c;
  Rational rho2;
  std::vector<Rational> L;
};

PolyData setup_of(const Polygon& P) {
  PolyData s;
  s.v = P.vertices();
  Mass m = indep_mass(s.v);
  s.c = pt(m.cx, m.cy);
  s.rho2 = m.rho2;
  for (std::size_t e = 0; e < s.v.size(); ++e) s.L.push_back(edge_len_exact(s.v, e));
  return s;
}

std::array<P3, 4> finger_points(const PolyData& s, const Grasp& g, const Point& origin,
                                const std::function<P3(const P3&)>& map) {
  std::array<P3, 4> p;
  for (int j = 0; j < 4; ++j) p[j] = map(to_point(indep_row(s.v, g[j].edge, g[j].s, origin), s.L[g[j].edge]));
  return p;
}

std::vector<P3> adversary_points(const PolyData& s, const Point& origin, const std::function<P3(const P3&)>& map) {
  std::vector<P3> a;
  for (std::size_t e = 0; e < s.v.size(); ++e)
    for (int end = 0; end < 2; ++end) {
      Row r = indep_row(s.v, e, Rational(end), origin);
      a.push_back(map(to_point(Row{-r[0], -r[1], -r[2]}, s.L[e])));
    }
  return a;
}

std::vector<std::vector<Point>> shapes() {
  std::vector<std::vector<Point>> s{unit_square(), rect_2x1(), triangle_345(), hexagon_345(), l_shape()};
  std::mt19937 rng(99);
  for (int k = 0; k < 6; ++k) s.push_back(random_rational_normal_polygon(rng));
  return s;
}

P3 identity(const P3& p) { return p; }

TEST(HullCrossCheck, IndependentMassPropertiesAgree) {
  for (const auto& v : shapes()) {
    Polygon P = Polygon::from_vertices(v);
    Mass m = indep_mass(P.vertices());
    EXPECT_EQ(P.area(), m.A);
    EXPECT_EQ(P.centroid().x, m.cx);
    EXPECT_EQ(P.centroid().y, m.cy);
    EXPECT_EQ(P.polar_moment(), m.J);
    EXPECT_EQ(P.rho2(), m.rho2);
  }
}

// Closure verdict = origin strictly inside the hull; M_w facet distances and M_f ratios of
// the kernel = the hull's, facet by facet, exactly.
TEST(HullCrossCheck, ClosureMwMfAgreeWithExactHull) {
  std::mt19937 rng(1234);
  int fc = 0, nonfc = 0, coplanar = 0;
  for (const auto& v : shapes()) {
    Polygon P = Polygon::from_vertices(v);
    ASSERT_TRUE(P.rational_normal());
    PolyData s = setup_of(P);
    const auto adv = adversary_points(s, s.c, identity);
    for (int k = 0; k < 150; ++k) {
      Grasp g = random_grasp(rng, P.size());
      auto Q = grasp::evaluate_grasp(P, g);
      std::vector<Facet> f;
      if (!hull_facets(finger_points(s, g, s.c, identity), &f)) {
        // Four coplanar points bound no volume: the origin is not strictly inside.
        EXPECT_FALSE(Q.closure.force_closure);
        ++coplanar;
        continue;
      }
      const bool inside = origin_strictly_inside(f);
      ASSERT_EQ(Q.closure.force_closure, inside);
      if (!inside) {
        ++nonfc;
        continue;
      }
      ++fc;
      ASSERT_TRUE(Q.exact);
      Rational mf_min;
      for (std::size_t i = 0; i < f.size(); ++i) {
        const int o = f[i].opposite;
        EXPECT_EQ(Q.mw_facet_sq[o], mw_sq_of(f[i].plane, s.rho2)) << "facet " << o;
        Rational r;
        ASSERT_TRUE(mf_ratio_of(f[i].plane, adv, &r));
        EXPECT_EQ(Q.mf_facet_exact[o], r) << "facet " << o;
        if (i == 0 || r < mf_min) mf_min = r;
      }
      EXPECT_EQ(Q.mf_exact, mf_min);
    }
  }
  RecordProperty("force_closure", fc);
  RecordProperty("not_force_closure", nonfc);
  RecordProperty("coplanar", coplanar);
  EXPECT_GT(fc, 50);
  EXPECT_GT(nonfc, 50);
}

// M_f does not depend on the torque origin (a shear of wrench space) nor on rho (a scaling
// of the torque axis); M_w depends on rho. Hulls are rebuilt from rows with another torque
// origin, and from points whose z is scaled by lambda = 3/7 (and sheared: z + x/2 - 2y).
//   - M_f of every such hull equals the kernel's M_f, and the closure verdict is the same.
//   - In the lambda-scaled coordinates z' = lambda z the wrench torque is z/rho = z'/(lambda rho),
//     so d^2/(a^2 + b^2 + lambda^2 rho^2 c^2) gives the kernel's M_w^2 back exactly, while the
//     unchanged rho^2 gives a different value (a different rho) for most grasps.
TEST(HullCrossCheck, MfIndependentOfTorqueOriginAndRhoWhileMwIsNot) {
  std::mt19937 rng(4321);
  const Rational lambda = q(3, 7);
  auto scale = [&](const P3& p) { return P3(p.x(), p.y(), lambda * p.z()); };
  auto shear = [&](const P3& p) { return P3(p.x(), p.y(), p.z() + p.x() / 2 - 2 * p.y()); };
  int fc = 0, mw_changed = 0;
  for (const auto& v : shapes()) {
    Polygon P = Polygon::from_vertices(v);
    PolyData s = setup_of(P);
    const Point origins[2] = {pt(0, 0), pt(q(-5, 3), q(17, 4))};
    for (int k = 0; k < 80; ++k) {
      Grasp g = random_grasp(rng, P.size());
      auto Q = grasp::evaluate_grasp(P, g);
      if (!Q.closure.force_closure) continue;
      ++fc;
      for (const Point& o : origins) {
        std::vector<Facet> f;
        ASSERT_TRUE(hull_facets(finger_points(s, g, o, identity), &f));
        ASSERT_TRUE(origin_strictly_inside(f));
        const auto adv = adversary_points(s, o, identity);
        Rational mf;
        for (std::size_t i = 0; i < f.size(); ++i) {
          Rational r;
          ASSERT_TRUE(mf_ratio_of(f[i].plane, adv, &r));
          if (i == 0 || r < mf) mf = r;
        }
        EXPECT_EQ(mf, Q.mf_exact) << "torque origin (" << o.x << ", " << o.y << ")";
      }
      for (int which = 0; which < 2; ++which) {
        std::function<P3(const P3&)> map = which == 0 ? std::function<P3(const P3&)>(scale)
                                                      : std::function<P3(const P3&)>(shear);
        std::vector<Facet> f;
        ASSERT_TRUE(hull_facets(finger_points(s, g, s.c, map), &f));
        ASSERT_TRUE(origin_strictly_inside(f));
        const auto adv = adversary_points(s, s.c, map);
        Rational mf, mw_back, mw_same;
        for (std::size_t i = 0; i < f.size(); ++i) {
          Rational r;
          ASSERT_TRUE(mf_ratio_of(f[i].plane, adv, &r));
          Rational back = mw_sq_of(f[i].plane, lambda * lambda * s.rho2), same = mw_sq_of(f[i].plane, s.rho2);
          if (i == 0 || r < mf) mf = r;
          if (i == 0 || back < mw_back) mw_back = back;
          if (i == 0 || same < mw_same) mw_same = same;
        }
        EXPECT_EQ(mf, Q.mf_exact) << (which == 0 ? "scaled torque axis" : "sheared");
        if (which == 0) {
          EXPECT_EQ(mw_back, Q.mw_sq);
          if (mw_same != Q.mw_sq) ++mw_changed;
        }
      }
    }
  }
  RecordProperty("force_closure", fc);
  RecordProperty("mw_changed", mw_changed);
  EXPECT_GT(fc, 30);
  EXPECT_GT(mw_changed, fc / 2);
}

}  // namespace
