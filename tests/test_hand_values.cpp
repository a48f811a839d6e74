// Item 1 of issue 2: values derived by hand (derivations in the comments), compared
// exactly with the kernel. Notation as in MATH.md and grasp.hpp:
//   d = v_{i+1} - v_i, N = (-d.y, d.x) (inward for a CCW polygon), L = |d|,
//   moment M(s) = cross(p - c, N). For this N, cross(w, N) = w.x d.x + w.y d.y, so
//   M(s) = (p - c) . d = m0 + s L^2 with m0 = (v_i - c) . d  (handy by hand).
//   Rows r = (N, M); "q-coordinates" q = r / L = (n, M / L). The wrench is
//   w = diag(1, 1, 1/rho) q, so a plane a x + b y + g z = h in q-coordinates has
//   wrench-space squared distance h^2 / (a^2 + b^2 + rho^2 g^2) (substitute z = rho w_z).
//   M_f is computed in q-coordinates directly (rho cancels, MATH.md §4) with the
//   adversary set Q = { -q_v } over the 2n vertex rows q_v.
#include <cmath>
#include <cstdint>
#include <mpfr.h>
#include <random>

#include "polygons.hpp"
#include "test_util.hpp"

namespace {

using namespace gt;
using grasp::Sign;

Polygon make(const std::vector<Point>& v) { return Polygon::from_vertices(v); }

void expect_signs(const grasp::ClosureVerdict& v, std::array<int, 4> s) {
  for (int i = 0; i < 4; ++i) EXPECT_EQ(grasp::to_int(v.signs[i]), s[i]) << "sign " << i;
}

// Float torque bounds: l = m0 / (L rho), u = l + L / rho, with rho from the hand value
// of rho^2 (not from the kernel).
void expect_edge_floats(const grasp::Edge& e, double m0, double L, double rho2) {
  const double rho = std::sqrt(rho2);
  EXPECT_NEAR(e.L, L, 1e-12 * L);
  EXPECT_NEAR(e.l, m0 / (L * rho), 1e-12);
  EXPECT_NEAR(e.u, m0 / (L * rho) + L / rho, 1e-12);
}

// ---------------------------------------------------------------------------
// Unit square (0,0),(1,0),(1,1),(0,1).
//   A = 1 (shoelace: 1*1 - 0 + ... = 2, halved). c = (1/2, 1/2) by symmetry.
//   J_c = integral of x^2 + y^2 over [-1/2,1/2]^2 = 2 * (1/12) = 1/6; rho^2 = J/A = 1/6.
//   Edges: e0 d=(1,0) N=(0,1); e1 d=(0,1) N=(-1,0); e2 d=(-1,0) N=(0,-1); e3 d=(0,-1) N=(1,0).
//   All L = 1 and m0 = (v_i - c) . d = -1/2 (e.g. e0: (-1/2,-1/2).(1,0)), so
//   M(s) = s - 1/2, l = -1/(2 rho) = -sqrt(6)/2, u = +sqrt(6)/2.
TEST(HandValues, UnitSquareMassPropertiesAndEdges) {
  Polygon P = make(unit_square());
  EXPECT_EQ(P.size(), 4u);
  EXPECT_FALSE(P.reversed());
  EXPECT_TRUE(P.warnings().empty());
  EXPECT_EQ(P.area(), 1);
  EXPECT_EQ(P.centroid().x, q(1, 2));
  EXPECT_EQ(P.centroid().y, q(1, 2));
  EXPECT_EQ(P.polar_moment(), q(1, 6));
  EXPECT_EQ(P.rho2(), q(1, 6));
  EXPECT_TRUE(P.rational_normal());
  // The rho enclosure brackets sqrt(1/6): lo^2 <= 1/6 <= hi^2 exactly, and it is narrow.
  const grasp::Interval rho = P.rho(128);
  EXPECT_LE(rho.lower_rational() * rho.lower_rational(), q(1, 6));
  EXPECT_GE(rho.upper_rational() * rho.upper_rational(), q(1, 6));
  EXPECT_LT(rho.relative_width(), 1e-35);
  EXPECT_NEAR(P.rho_double(), 0.408248290463863, 1e-15);
  const long N[4][2] = {{0, 1}, {-1, 0}, {0, -1}, {1, 0}};
  for (std::size_t i = 0; i < 4; ++i) {
    const auto& e = P.edge(i);
    EXPECT_EQ(e.nx, N[i][0]) << i;
    EXPECT_EQ(e.ny, N[i][1]) << i;
    EXPECT_EQ(e.len2, 1) << i;
    EXPECT_TRUE(e.rational_length);
    EXPECT_EQ(e.len, 1) << i;
    EXPECT_EQ(e.m0, q(-1, 2)) << i;
    EXPECT_DOUBLE_EQ(e.unx, double(N[i][0]));
    EXPECT_DOUBLE_EQ(e.uny, double(N[i][1]));
    expect_edge_floats(e, -0.5, 1, 1.0 / 6);
    EXPECT_NEAR(e.l, -std::sqrt(6.0) / 2, 1e-12);
  }
}

// Grasp 0:1, 1:0, 2:1, 3:0: two fingers at the corner (1,0) (on e0 and e1) and two at
// (0,1) (on e2 and e3). Rows (N, M = s - 1/2):
//   r0 = (0,1,1/2), r1 = (-1,0,-1/2), r2 = (0,-1,1/2), r3 = (1,0,-1/2).
// det'_0 = det(r1,r2,r3) = -1*((-1)(-1/2) - (1/2)(0)) + (-1/2)*(0*0 - (-1)(1)) = -1/2 - 1/2 = -1
// det'_1 = det(r0,r2,r3) = -1*(0*(-1/2) - (1/2)(1)) + (1/2)*(0*0 - (-1)(1)) = 1/2 + 1/2 = 1
// det'_2 = det(r0,r1,r3) = -1*((-1)(-1/2) - (-1/2)(1)) + (1/2)*((-1)0 - 0*1) = -1
// det'_3 = det(r0,r1,r2) = -1*((-1)(1/2) - 0) + (1/2)*((-1)(-1) - 0) = 1
// (-1)^i det'_i = (-1,-1,-1,-1): force closure, sigma = -1.
// (Check: sum (-1)^i det'_i r_i = -(r0+r1+r2+r3) = 0.)
// Facets in q-coordinates (L = 1, q = r):
//   facet 0 through r1, r2, r3: (r3-r1) x (r2-r1) = (2,0,0) x (1,-1,1) = (0,-2,-2), so the
//     plane is y + z = -1/2; origin side -(y+z) < 1/2. Wrench distance^2 =
//     (1/2)^2 / (1 + rho^2) = (1/4)/(7/6) = 3/14.
//   facet 1 through r0, r2, r3: points with x=0, z=1/2 and (1,0,-1/2): plane x + z = 1/2,
//     distance^2 = (1/4)/(1 + 1/6) = 3/14.
//   The grasp is symmetric under the half-turn (fingers 0<->2, 1<->3) and the diagonal
//   mirror (0<->3, 1<->2), both isometries of wrench space: all four facets give 3/14.
//   So M_w^2 = 3/14.
// M_f: vertex rows are (N_j, -1/2) and (N_j, +1/2) for the four axis normals, so
//   Q = {(+-1,0,+-1/2), (0,+-1,+-1/2)}. Facet 0: k * max_Q(-(y+z)) <= 1/2 with the max
//   3/2 at (0,-1,-1/2): ratio 1/3. Facet 1: max_Q(x+z) = 3/2: ratio 1/3. By the symmetry
//   all four are 1/3: M_f = 1/3.
TEST(HandValues, UnitSquareCornerGrasp) {
  Polygon P = make(unit_square());
  Grasp g = grasp_of({{0, 1}, {1, 0}, {2, 1}, {3, 0}});
  auto v = grasp::force_closure(P, g);
  EXPECT_TRUE(v.force_closure);
  EXPECT_EQ(v.sigma, -1);
  expect_signs(v, {-1, -1, -1, -1});
  auto Q = grasp::evaluate_grasp(P, g);
  EXPECT_EQ(Q.det[0], -1);
  EXPECT_EQ(Q.det[1], 1);
  EXPECT_EQ(Q.det[2], -1);
  EXPECT_EQ(Q.det[3], 1);
  ASSERT_TRUE(Q.exact);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(Q.mw_facet_sq[i], q(3, 14)) << i;
    EXPECT_EQ(Q.mf_facet_exact[i], q(1, 3)) << i;
  }
  EXPECT_EQ(Q.mw_sq, q(3, 14));
  EXPECT_EQ(Q.mf_exact, q(1, 3));
  EXPECT_TRUE(Q.mf.contains(q(1, 3)));
  EXPECT_TRUE(Q.mw.lower() <= std::sqrt(3.0 / 14) && std::sqrt(3.0 / 14) <= Q.mw.upper());
  EXPECT_NEAR(Q.mw_double(), std::sqrt(3.0 / 14), 1e-15);
  // Points: (1,0), (1,0), (0,1), (0,1).
  EXPECT_EQ(Q.points[0], pt(1, 0));
  EXPECT_EQ(Q.points[1], pt(1, 0));
  EXPECT_EQ(Q.points[2], pt(0, 1));
  EXPECT_EQ(Q.points[3], pt(0, 1));
}

// Fingers at the four edge midpoints: M = 0 for all, the rows (N, 0) all lie in the
// plane z = 0, every 3x3 determinant is 0: not force closure, signs 0000, M = 0.
TEST(HandValues, UnitSquareMidpointsAreNotForceClosure) {
  Polygon P = make(unit_square());
  Grasp g = grasp_of({{0, q(1, 2)}, {1, q(1, 2)}, {2, q(1, 2)}, {3, q(1, 2)}});
  auto Q = grasp::evaluate_grasp(P, g);
  EXPECT_FALSE(Q.closure.force_closure);
  EXPECT_EQ(Q.closure.sigma, 0);
  expect_signs(Q.closure, {0, 0, 0, 0});
  EXPECT_EQ(Q.mw_double(), 0.0);
  EXPECT_EQ(Q.mf_double(), 0.0);
  EXPECT_FALSE(Q.exact);
}

// Two fingers on the bottom edge and two on the top edge: every normal is (0, +-1), so
// the rows (0, +-1, M) have first column 0 and every 3x3 determinant vanishes: signs 0000.
// Three fingers on e0 at s = 0, 1/2, 1 and one on e2: rows (0,1,-1/2), (0,1,0),
// (0,1,1/2), (0,-1,M) all with x = 0: all determinants 0 again.
// Fingers 0:1/2, 1:1/2, 2:1/2, 3:0 : rows (0,1,0), (-1,0,0), (0,-1,0), (1,0,-1/2).
//   det'_0 = det(r1,r2,r3) = -1*((-1)(-1/2) - 0*0) - 0 + 0 = -1/2
//   det'_1 = det(r0,r2,r3) = 0 - 1*(0*(-1/2) - 0*1) + 0 = 0
//   det'_2 = det(r0,r1,r3) = 0 - 1*((-1)(-1/2) - 0*1) + 0 = -1/2
//   det'_3 = det(r0,r1,r2) = 0 (three rows with z = 0)
//   (-1)^i det' = (-1/2, 0, -1/2, 0): signs (-, 0, -, 0), not force closure.
TEST(HandValues, UnitSquareDegenerateSignPatterns) {
  Polygon P = make(unit_square());
  auto v1 = grasp::force_closure(P, grasp_of({{0, q(1, 4)}, {0, q(3, 4)}, {2, q(1, 4)}, {2, q(3, 4)}}));
  EXPECT_FALSE(v1.force_closure);
  expect_signs(v1, {0, 0, 0, 0});
  auto v2 = grasp::force_closure(P, grasp_of({{0, 0}, {0, q(1, 2)}, {0, 1}, {2, q(1, 3)}}));
  EXPECT_FALSE(v2.force_closure);
  expect_signs(v2, {0, 0, 0, 0});
  auto v3 = grasp::force_closure(P, grasp_of({{0, q(1, 2)}, {1, q(1, 2)}, {2, q(1, 2)}, {3, 0}}));
  EXPECT_FALSE(v3.force_closure);
  EXPECT_EQ(v3.sigma, 0);
  expect_signs(v3, {-1, 0, -1, 0});
}

// ---------------------------------------------------------------------------
// Rectangle (0,0),(2,0),(2,1),(0,1).
//   A = 2, c = (1, 1/2). J_c = int_{-1}^{1} int_{-1/2}^{1/2} x^2 + y^2 = (2/3)*1 + 2*(1/12) = 5/6.
//   rho^2 = (5/6)/2 = 5/12.
//   e0 d=(2,0) N=(0,2) L=2, m0 = (-1,-1/2).(2,0) = -2;   e1 d=(0,1) N=(-1,0) L=1, m0 = (1,-1/2).(0,1) = -1/2;
//   e2 d=(-2,0) N=(0,-2) L=2, m0 = (1,1/2).(-2,0) = -2; e3 d=(0,-1) N=(1,0) L=1, m0 = (-1,1/2).(0,-1) = -1/2.
// Grasp 0:1, 1:0, 2:1, 3:0 (corners (2,0) and (0,1) again):
//   r0 = (0,2,-2+4) = (0,2,2), r1 = (-1,0,-1/2), r2 = (0,-2,2), r3 = (1,0,-1/2).
//   det'_0 = det(r1,r2,r3) = -1*((-2)(-1/2) - 2*0) + (-1/2)*(0*0 - (-2)(1)) = -1 - 1 = -2
//   det'_1 = det(r0,r2,r3) = -2*(0*(-1/2) - 2*1) + 2*(0*0 - (-2)(1)) = 4 + 4 = 8
//   det'_2 = det(r0,r1,r3) = -2*((-1)(-1/2) - (-1/2)(1)) + 2*(0 - 0) = -2
//   det'_3 = det(r0,r1,r2) = -2*((-1)(2) - 0) + 2*((-1)(-2) - 0) = 4 + 4 = 8
//   (-1)^i det' = (-2,-8,-2,-8): force closure, sigma = -1. (Check: -2r0 - 8r1 - 2r2 - 8r3 = 0.)
//   q-coordinates: q0 = (0,1,1), q1 = (-1,0,-1/2), q2 = (0,-1,1), q3 = (1,0,-1/2).
//   facet 0 (q1,q2,q3): q1, q3 share y=0, z=-1/2, so the plane is a y + g z = h with
//     -g/2 = h and -a + g = h: 3y + 2z = -1. dist^2 = 1/(9 + 4 rho^2) = 1/(9 + 5/3) = 3/32.
//   facet 1 (q0,q2,q3): q0, q2 share x=0, z=1: a x + g z = h, g = h, a - g/2 = h: 3x + 2z = 2.
//     dist^2 = 4/(32/3) = 3/8.
//   facet 2 (q0,q1,q3): 3y - 2z = 1 (q0: 3 - 2 = 1), dist^2 = 3/32.
//   facet 3 (q0,q1,q2): -3x + 2z = 2 (q1: 3 - 1 = 2), dist^2 = 3/8.
//   M_w^2 = 3/32.
//   Vertex q-rows: e0 (0,1,-1), (0,1,1); e1 (-1,0,-1/2), (-1,0,1/2); e2 (0,-1,-1), (0,-1,1);
//   e3 (1,0,-1/2), (1,0,1/2). Q = negatives.
//   facet 0: max_Q(-3y - 2z) = 5 at -(0,1,1) (vertex v = 2*0+1 = 1): ratio 1/5.
//   facet 1: max_Q(3x + 2z) = 4 at (1,0,1/2) = -(e1 at s=0) (v = 2): ratio 2/4 = 1/2.
//   facet 2: max_Q(3y - 2z) = 5 at (0,1,-1) = -(e2 at s=1) (v = 5): ratio 1/5.
//   facet 3: max_Q(-3x + 2z) = 4 at (-1,0,1/2) = -(e3 at s=0) (v = 6): ratio 1/2.
//   M_f = 1/5.
TEST(HandValues, Rectangle2x1) {
  Polygon P = make(rect_2x1());
  EXPECT_EQ(P.area(), 2);
  EXPECT_EQ(P.centroid().x, 1);
  EXPECT_EQ(P.centroid().y, q(1, 2));
  EXPECT_EQ(P.polar_moment(), q(5, 6));
  EXPECT_EQ(P.rho2(), q(5, 12));
  EXPECT_TRUE(P.rational_normal());
  const long N[4][2] = {{0, 2}, {-1, 0}, {0, -2}, {1, 0}};
  const long L[4] = {2, 1, 2, 1};
  const Rational m0[4] = {-2, q(-1, 2), -2, q(-1, 2)};
  for (std::size_t i = 0; i < 4; ++i) {
    const auto& e = P.edge(i);
    EXPECT_EQ(e.nx, N[i][0]);
    EXPECT_EQ(e.ny, N[i][1]);
    EXPECT_EQ(e.len, L[i]);
    EXPECT_EQ(e.len2, L[i] * L[i]);
    EXPECT_EQ(e.m0, m0[i]);
    EXPECT_DOUBLE_EQ(e.unx, double(N[i][0]) / L[i]);
    EXPECT_DOUBLE_EQ(e.uny, double(N[i][1]) / L[i]);
    expect_edge_floats(e, m0[i].get_d(), double(L[i]), 5.0 / 12);
  }
  Grasp g = grasp_of({{0, 1}, {1, 0}, {2, 1}, {3, 0}});
  auto Q = grasp::evaluate_grasp(P, g);
  ASSERT_TRUE(Q.closure.force_closure);
  EXPECT_EQ(Q.closure.sigma, -1);
  expect_signs(Q.closure, {-1, -1, -1, -1});
  const long det[4] = {-2, 8, -2, 8};
  const Rational mw[4] = {q(3, 32), q(3, 8), q(3, 32), q(3, 8)};
  const Rational mf[4] = {q(1, 5), q(1, 2), q(1, 5), q(1, 2)};
  const std::size_t vtx[4] = {1, 2, 5, 6};
  ASSERT_TRUE(Q.exact);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(Q.det[i], det[i]) << i;
    EXPECT_EQ(Q.mw_facet_sq[i], mw[i]) << i;
    EXPECT_EQ(Q.mf_facet_exact[i], mf[i]) << i;
    EXPECT_EQ(Q.mf_vertex[i], vtx[i]) << i;
  }
  EXPECT_EQ(Q.mw_sq, q(3, 32));
  EXPECT_EQ(Q.mf_exact, q(1, 5));
  EXPECT_TRUE(Q.mf.contains(q(1, 5)));
  EXPECT_NEAR(Q.mw_double(), std::sqrt(3.0 / 32), 1e-15);
}

// 4x2 rectangle: the 2x1 one scaled by 2. A = 8, c = (2,1), J_c = A (w^2 + h^2)/12 =
// 8 * 20/12 = 40/3, rho^2 = 5/3 (= 4 * 5/12). The same grasp has the same M_w^2 = 3/32 and
// M_f = 1/5 (both are scale invariant: see test_invariants), dets scale by 2^4 = 16
// (rows scale by diag(2,2,4)): (-32, 128, -32, 128).
TEST(HandValues, Rectangle4x2) {
  Polygon P = make(pts({{0, 0}, {4, 0}, {4, 2}, {0, 2}}));
  EXPECT_EQ(P.area(), 8);
  EXPECT_EQ(P.centroid().x, 2);
  EXPECT_EQ(P.centroid().y, 1);
  EXPECT_EQ(P.polar_moment(), q(40, 3));
  EXPECT_EQ(P.rho2(), q(5, 3));
  auto Q = grasp::evaluate_grasp(P, grasp_of({{0, 1}, {1, 0}, {2, 1}, {3, 0}}));
  ASSERT_TRUE(Q.exact);
  const long det[4] = {-32, 128, -32, 128};
  for (int i = 0; i < 4; ++i) EXPECT_EQ(Q.det[i], det[i]);
  EXPECT_EQ(Q.mw_sq, q(3, 32));
  EXPECT_EQ(Q.mf_exact, q(1, 5));
}

// ---------------------------------------------------------------------------
// Right triangle (0,0),(4,0),(0,3) (legs 4 and 3, hypotenuse 5).
//   A = 6, c = ((0+4+0)/3, (0+0+3)/3) = (4/3, 1).
//   J_c = I_x + I_y about the centroid = b h^3/36 + h b^3/36 = 4*27/36 + 3*64/36 = 300/36 = 25/3
//   (equivalently A (a^2+b^2+c^2)/36 = 6*50/36). rho^2 = (25/3)/6 = 25/18.
//   e0 d=(4,0) N=(0,4) L=4,   m0 = (-4/3,-1).(4,0) = -16/3;
//   e1 d=(-4,3) N=(-3,-4) L=5, m0 = (8/3,-1).(-4,3) = -32/3 - 3 = -41/3;
//   e2 d=(0,-3) N=(3,0) L=3,   m0 = (-4/3,2).(0,-3) = -6.
// Grasp 0:1/4 (1,0), 0:3/4 (3,0), 1:1/2 (2,3/2), 2:1/2 (0,3/2):
//   r0 = (0,4,-16/3+4) = (0,4,-4/3), r1 = (0,4,-16/3+12) = (0,4,20/3),
//   r2 = (-3,-4,-41/3+25/2) = (-3,-4,-7/6), r3 = (3,0,-6+9/2) = (3,0,-3/2).
//   det'_0 = det(r1,r2,r3) = -4*((-3)(-3/2) - (-7/6)(3)) + (20/3)*((-3)0 - (-4)3) = -32 + 80 = 48
//   det'_1 = det(r0,r2,r3) = -4*(8) + (-4/3)*(12) = -48
//   det'_2 = det(r0,r1,r3) = -4*(0 - (20/3)3) + (-4/3)*(0 - 4*3) = 80 + 16 = 96
//   det'_3 = det(r0,r1,r2) = -4*(0 - (20/3)(-3)) + (-4/3)*(0 - 4(-3)) = -80 - 16 = -96
//   (-1)^i det' = (48,48,96,96): force closure, sigma = +1.
//   (Check: 48 r0 + 48 r1 + 96 r2 + 96 r3 = 0 componentwise.)
//   q-coordinates: q0 = (0,1,-1/3), q1 = (0,1,5/3), q2 = (-3/5,-4/5,-7/30), q3 = (1,0,-1/2).
//   facet 0 (q1,q2,q3): (q2-q1) x (q3-q1) = (-3/5,-9/5,-19/10) x (1,-1,-13/6) = (2,-16/5,12/5)
//     ~ (5,-8,6); 5x - 8y + 6z = 2 (q3: 5 - 3 = 2). dist^2 = 4/(25+64+36*25/18) = 4/139.
//   facet 1 (q0,q2,q3): (q2-q0) x (q3-q0) = (-3/5,-9/5,1/10) x (1,-1,-1/6) = (2/5,0,12/5)
//     ~ (1,0,6); x + 6z = -2 (q3: 1 - 3). dist^2 = 4/(1 + 36*25/18) = 4/51.
//   facet 2 (q0,q1,q3): q0, q1 share x=0,y=1: x + y = 1, dist^2 = 1/2.
//   facet 3 (q0,q1,q2): a x + y = 1 with -3a/5 - 4/5 = 1: -3x + y = 1, dist^2 = 1/10.
//   M_w^2 = min = 4/139.
//   Vertex q-rows (M/L at s = 0 and 1): e0 (0,1,-4/3), (0,1,8/3); e1 (-3/5,-4/5,-41/15),
//   (-3/5,-4/5,34/15); e2 (1,0,-2), (1,0,1). Q = negatives:
//   a0 (0,-1,4/3) a1 (0,-1,-8/3) a2 (3/5,4/5,41/15) a3 (3/5,4/5,-34/15) a4 (-1,0,2) a5 (-1,0,-1).
//   facet 0, sgn +: 5x-8y+6z over a0..a5 = 16, -8, 13, -17, 7, -11: max 16 (v=0), ratio 2/16 = 1/8.
//   facet 1, sgn -: -x-6z = -8, 16, -17, 13, -11, 7: max 16 (v=1), ratio 1/8.
//   facet 2: x+y = -1, -1, 7/5, 7/5, -1, -1: ratio 1/(7/5) = 5/7.
//   facet 3: -3x+y = -1, -1, -1, -1, 3, 3: ratio 1/3.
//   M_f = 1/8.
TEST(HandValues, RightTriangle345) {
  Polygon P = make(triangle_345());
  EXPECT_EQ(P.area(), 6);
  EXPECT_EQ(P.centroid().x, q(4, 3));
  EXPECT_EQ(P.centroid().y, 1);
  EXPECT_EQ(P.polar_moment(), q(25, 3));
  EXPECT_EQ(P.rho2(), q(25, 18));
  EXPECT_TRUE(P.rational_normal());
  const long N[3][2] = {{0, 4}, {-3, -4}, {3, 0}};
  const long L[3] = {4, 5, 3};
  const Rational m0[3] = {q(-16, 3), q(-41, 3), -6};
  for (std::size_t i = 0; i < 3; ++i) {
    const auto& e = P.edge(i);
    EXPECT_EQ(e.nx, N[i][0]);
    EXPECT_EQ(e.ny, N[i][1]);
    EXPECT_EQ(e.len, L[i]);
    EXPECT_EQ(e.len2, L[i] * L[i]);
    EXPECT_EQ(e.m0, m0[i]);
    EXPECT_DOUBLE_EQ(e.unx, double(N[i][0]) / L[i]);
    EXPECT_DOUBLE_EQ(e.uny, double(N[i][1]) / L[i]);
    expect_edge_floats(e, m0[i].get_d(), double(L[i]), 25.0 / 18);
  }
  // l1 = -41/(15 rho), u1 = 34/(15 rho) with rho = 5/sqrt(18).
  EXPECT_NEAR(P.edge(1).u, 34.0 / 15 / (5 / std::sqrt(18.0)), 1e-12);

  Grasp g = grasp_of({{0, q(1, 4)}, {0, q(3, 4)}, {1, q(1, 2)}, {2, q(1, 2)}});
  auto Q = grasp::evaluate_grasp(P, g);
  EXPECT_EQ(Q.points[2], pt(2, q(3, 2)));
  ASSERT_TRUE(Q.closure.force_closure);
  EXPECT_EQ(Q.closure.sigma, 1);
  expect_signs(Q.closure, {1, 1, 1, 1});
  const long det[4] = {48, -48, 96, -96};
  const Rational mw[4] = {q(4, 139), q(4, 51), q(1, 2), q(1, 10)};
  const Rational mf[4] = {q(1, 8), q(1, 8), q(5, 7), q(1, 3)};
  ASSERT_TRUE(Q.exact);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(Q.det[i], det[i]) << i;
    EXPECT_EQ(Q.mw_facet_sq[i], mw[i]) << i;
    EXPECT_EQ(Q.mf_facet_exact[i], mf[i]) << i;
  }
  EXPECT_EQ(Q.mf_vertex[0], 0u);
  EXPECT_EQ(Q.mf_vertex[1], 1u);
  EXPECT_EQ(Q.mw_sq, q(4, 139));
  EXPECT_EQ(Q.mf_exact, q(1, 8));
  EXPECT_NEAR(Q.mw_double(), std::sqrt(4.0 / 139), 1e-15);
  EXPECT_TRUE(Q.mf.contains(q(1, 8)));

  // Swapping fingers 0 and 1 (an odd permutation) keeps the set of wrenches, so it is
  // still force closure, but each (-1)^i D_i changes sign: sigma = -1, same M values.
  Grasp h = grasp_of({{0, q(3, 4)}, {0, q(1, 4)}, {1, q(1, 2)}, {2, q(1, 2)}});
  auto R = grasp::evaluate_grasp(P, h);
  ASSERT_TRUE(R.closure.force_closure);
  EXPECT_EQ(R.closure.sigma, -1);
  EXPECT_EQ(R.mw_sq, q(4, 139));
  EXPECT_EQ(R.mf_exact, q(1, 8));
}

// ---------------------------------------------------------------------------
// Hexagon (0,0),(6,0),(9,4),(9,7),(5,10),(0,10): edges (6,0),(3,4),(0,3),(-4,3),(-5,0),(0,-10),
// lengths 6,5,3,5,5,10 (axis and 3-4-5 directions).
//   It is the rectangle [0,9]x[0,10] minus T1 = (6,0),(9,0),(9,4) and T2 = (9,7),(9,10),(5,10),
//   two 3-4-5 right triangles of area 6 each. A = 90 - 12 = 78 (shoelace: 0+24+27+55+50+0 = 156).
//   First moments: rectangle 90*(9/2,5) = (405,450); T1 6*(8,4/3) = (48,8); T2 6*(23/3,9) = (46,54).
//   c = (405-48-46, 450-8-54)/78 = (311/78, 388/78) = (311/78, 194/39).
//   J about the origin: rectangle 10*9^3/3 + 9*10^3/3 = 2430 + 3000 = 5430;
//   T1: 25/3 (J_c of a 3-4-5 triangle: 6*50/36) + 6*|(8,4/3)|^2 = 25/3 + 384 + 32/3 = 403;
//   T2: 25/3 + 6*((23/3)^2 + 81) = 25/3 + 2516/3 = 847.  J_O = 5430 - 403 - 847 = 4180.
//   J_c = J_O - A|c|^2 = 4180 - (311^2 + 388^2)/78 = (326040 - 247265)/78 = 78775/78.
//   rho^2 = J_c / A = 78775/6084.
//   Unnormalised inward normals N = (-d.y, d.x): (0,6),(-4,3),(-3,0),(-3,-4),(0,-5),(10,0).
//   m0 = (v_i - c).d: e0 (-311/78)*6 = -311/13; e1 (157/78)*3 + (-194/39)*4 = -1081/78;
//   e2 (4-194/39)*3 = -38/13; e3 (391/78)(-4) + (79/39)(3) = -545/39; e4 (79/78)(-5) = -395/78;
//   e5 (196/39)(-10) = -1960/39.
TEST(HandValues, Hexagon345MassPropertiesAndEdges) {
  Polygon P = make(hexagon_345());
  EXPECT_EQ(P.area(), 78);
  EXPECT_EQ(P.centroid().x, q(311, 78));
  EXPECT_EQ(P.centroid().y, q(194, 39));
  EXPECT_EQ(P.polar_moment(), q(78775, 78));
  EXPECT_EQ(P.rho2(), q(78775, 6084));
  EXPECT_TRUE(P.rational_normal());
  const long N[6][2] = {{0, 6}, {-4, 3}, {-3, 0}, {-3, -4}, {0, -5}, {10, 0}};
  const long L[6] = {6, 5, 3, 5, 5, 10};
  const Rational m0[6] = {q(-311, 13), q(-1081, 78), q(-38, 13), q(-545, 39), q(-395, 78), q(-1960, 39)};
  for (std::size_t i = 0; i < 6; ++i) {
    const auto& e = P.edge(i);
    EXPECT_EQ(e.nx, N[i][0]) << i;
    EXPECT_EQ(e.ny, N[i][1]) << i;
    EXPECT_TRUE(e.rational_length) << i;
    EXPECT_EQ(e.len, L[i]) << i;
    EXPECT_EQ(e.m0, m0[i]) << i;
    EXPECT_DOUBLE_EQ(e.unx, double(N[i][0]) / L[i]);
    EXPECT_DOUBLE_EQ(e.uny, double(N[i][1]) / L[i]);
    expect_edge_floats(e, m0[i].get_d(), double(L[i]), 78775.0 / 6084);
  }
}

// Hexagon grasps. Force closure and M_f do not depend on the torque origin (changing it is
// a shear of wrench space with determinant 1, MATH.md §5), so derive them with the origin
// (0,0): the q-row of a finger is (n, p . u) with u = d/L the unit edge direction.
// Fingers e0 at s (p = (6s,0)), e1 at 1/2 (p = (15/2,2)), e3 at 1/2 (p = (7,17/2)), e5 at 1/2
// (p = (0,5)); times 10: Q0 = (0,10,60s), Q1 = (-8,6,61), Q2 = (-6,-8,-5), Q3 = (10,0,-50).
//   det(Q1,Q2,Q3) = -8*400 - 6*350 + 61*80 = -420 (independent of s)
//   det(Q0,Q2,Q3) = -10*350 + 60s*80 = -3500 + 4800 s
//   det(Q0,Q1,Q3) = -10*(400-610) + 60s*(-60) = 2100 - 3600 s
//   det(Q0,Q1,Q2) = -10*(40+366) + 60s*100 = -4060 + 6000 s
// (-1)^i det: (-420, 3500-4800s, 2100-3600s, 4060-6000s). All positive is impossible (-420);
// all negative needs s > 35/48, s > 7/12 and s > 203/300: force closure iff s > 35/48.
// s = 1/2: (-420, 1100, 300, 1060): not force closure, signs (-,+,+,+).
// s = 5/6: (-420, -500, -900, -940): force closure, sigma = -1.
// (Check at s = 5/6: -420 Q0 - 500 Q1 - 900 Q2 - 940 Q3 = 0.)
// The kernel's det'_i are dets of the unscaled rows r = L q in centroid coordinates; the
// shear to the centroid has determinant 1, so det'_i = (prod of the three L) det(Q..)/1000:
// det'_0 = 5*5*10*(-420)/1000 = -105, det'_1 = 6*5*10*500/1000 = 150,
// det'_2 = 6*5*10*(-900)/1000 = -270, det'_3 = 6*5*5*940/1000 = 141.
// M_f at s = 5/6, facet planes in q-coordinates (normal = sum of cyclic cross products):
//   facet 0: (193,-161,40).x = -7; facet 1: (125,-115,24).x = 5;
//   facet 2: (17,-23,4).x = -3;    facet 3: (209,-253,60).x = 47.
//   Adversary set (negated vertex q-rows, origin (0,0)), v = 0..11:
//   (0,-1,0) (0,-1,-6) (4/5,-3/5,-18/5) (4/5,-3/5,-43/5) (1,0,-4) (1,0,-7)
//   (3/5,4/5,3) (3/5,4/5,-2) (0,1,5) (0,1,0) (-1,0,10) (-1,0,0).
//   facet 0, sgn -: -193x+161y-40z = -161,79,-107,93,-33,87,-107,93,-39,161,-207,193: max 193
//     (v = 11): ratio 7/193.
//   facet 1, sgn +: 125x-115y+24z = 115,-29,82.6,-37.4,29,-43,55,-65,5,-115,115,-125: max 115
//     (v = 0 and v = 10): ratio 5/115 = 1/23.
//   facet 2, sgn -: -17x+23y-4z = -23,1,-13,7,-1,11,-3.8,16.2,3,23,-23,17: max 23 (v = 9): 3/23.
//   facet 3, sgn +: 209x-253y+60z = 253,-107,103,-197,-31,-211,103,-197,47,-253,391,-209: max 391
//     (v = 10): 47/391.
//   M_f = 7/193.
// M_w needs the centroid: with z_O = z_c + c.x y - c.y x, the plane a x + b y + g z_O = h is
//   (a - g c.y) x + (b + g c.x) y + g z_c = h, dist^2 = h^2/((a - g c.y)^2 + (b + g c.x)^2 + rho^2 g^2).
//   facet 0: a' = 193 - 40*388/78 = -233/39, b' = -161 + 40*311/78 = -59/39,
//     dist^2 = 49 / ((233^2 + 59^2)/1521 + 1600*78775/6084) = 49*1521/31567770 = 637/269810.
//   facet 1: a' = 73/13, b' = -251/13: 25*1521/(614970 + 11343600) = 65/20442.
//   facet 2: a' = -113/39, b' = -275/39: 9*1521/(88394 + 315100) = 351/10346.
//   facet 3: a' = -1163/13, b' = -179/13: 2209*1521/(12461490 + 70897500) = 28717/712470.
//   M_w^2 = 637/269810 (facet 0).
TEST(HandValues, Hexagon345Grasps) {
  Polygon P = make(hexagon_345());
  auto v = grasp::force_closure(P, grasp_of({{0, q(1, 2)}, {1, q(1, 2)}, {3, q(1, 2)}, {5, q(1, 2)}}));
  EXPECT_FALSE(v.force_closure);
  EXPECT_EQ(v.sigma, 0);
  expect_signs(v, {-1, 1, 1, 1});

  Grasp g = grasp_of({{0, q(5, 6)}, {1, q(1, 2)}, {3, q(1, 2)}, {5, q(1, 2)}});
  auto Q = grasp::evaluate_grasp(P, g);
  ASSERT_TRUE(Q.closure.force_closure);
  EXPECT_EQ(Q.closure.sigma, -1);
  expect_signs(Q.closure, {-1, -1, -1, -1});
  const long det[4] = {-105, 150, -270, 141};
  const Rational mw[4] = {q(637, 269810), q(65, 20442), q(351, 10346), q(28717, 712470)};
  const Rational mf[4] = {q(7, 193), q(1, 23), q(3, 23), q(47, 391)};
  ASSERT_TRUE(Q.exact);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(Q.det[i], det[i]) << i;
    EXPECT_EQ(Q.mw_facet_sq[i], mw[i]) << i;
    EXPECT_EQ(Q.mf_facet_exact[i], mf[i]) << i;
  }
  EXPECT_EQ(Q.mf_vertex[0], 11u);
  EXPECT_EQ(Q.mf_vertex[2], 9u);
  EXPECT_EQ(Q.mf_vertex[3], 10u);
  EXPECT_EQ(Q.mw_sq, q(637, 269810));
  EXPECT_EQ(Q.mf_exact, q(7, 193));
  EXPECT_TRUE(Q.mf.contains(q(7, 193)));

  // Boundary of the closure region on this family: s = 35/48 makes det(Q0,Q2,Q3) = 0
  // exactly (facet 1 passes through the origin): not force closure, signs (-,0,-,-)
  // since 2100 - 3600*35/48 = -525 < 0 and 4060 - 6000*35/48 = -315 < 0.
  auto b = grasp::force_closure(P, grasp_of({{0, q(35, 48)}, {1, q(1, 2)}, {3, q(1, 2)}, {5, q(1, 2)}}));
  EXPECT_FALSE(b.force_closure);
  expect_signs(b, {-1, 0, -1, -1});
}

// A non-rational-normal polygon. Quadrilateral (0,0),(3,0),(4,2),(1,3): edges (3,0), (1,2),
// (-3,1), (-1,-3), lengths 3, sqrt5, sqrt10, sqrt10. A = (0 + 6 + 10 + 0)/2 = 8.
// Midpoint grasp, rows with the origin (0,0) (closure is origin independent, and the shear
// to the centroid has determinant 1, so the kernel's det' are the same numbers):
//   e0 p=(3/2,0): (0,3,9/2); e1 p=(7/2,1): (-2,1,11/2); e2 p=(5/2,5/2): (-1,-3,-5);
//   e3 p=(1/2,3/2): (3,-1,-5).
//   det'_0 = -2*(15-5) - (5+15) + (11/2)*10 = 15;  det'_1 = -3*20 + (9/2)*10 = -15;
//   det'_2 = -3*(10-33/2) + (9/2)(-1) = 15;       det'_3 = -3*(10+11/2) + (9/2)*7 = -15.
//   (-1)^i det' = (15,15,15,15): force closure, sigma = +1 (and r0+r1+r2+r3 = 0).
TEST(HandValues, IrrationalQuad) {
  Polygon P = make(quad_irrational());
  EXPECT_EQ(P.area(), 8);
  EXPECT_FALSE(P.rational_normal());
  EXPECT_TRUE(P.edge(0).rational_length);
  EXPECT_FALSE(P.edge(1).rational_length);
  EXPECT_EQ(P.edge(1).len2, 5);
  EXPECT_EQ(P.edge(2).len2, 10);
  EXPECT_NEAR(P.edge(1).L, std::sqrt(5.0), 1e-14);
  EXPECT_NEAR(P.edge(1).unx, -2 / std::sqrt(5.0), 1e-15);
  EXPECT_NEAR(P.edge(1).uny, 1 / std::sqrt(5.0), 1e-15);
  auto Q = grasp::evaluate_grasp(P, grasp_of({{0, q(1, 2)}, {1, q(1, 2)}, {2, q(1, 2)}, {3, q(1, 2)}}));
  EXPECT_FALSE(Q.exact);
  ASSERT_TRUE(Q.closure.force_closure);
  EXPECT_EQ(Q.closure.sigma, 1);
  const long det[4] = {15, -15, 15, -15};
  for (int i = 0; i < 4; ++i) EXPECT_EQ(Q.det[i], det[i]) << i;
  EXPECT_LT(Q.mw.relative_width(), 1e-30);
  EXPECT_LT(Q.mf.relative_width(), 1e-30);
  // An independent float computation (long double) of both metrics lies in the enclosures
  // up to its own rounding.
  auto f = float_quality(quad_irrational(), Q.fingers);
  EXPECT_NEAR(f.mw, Q.mw.mid(), 1e-12);
  EXPECT_NEAR(f.mf, Q.mf.mid(), 1e-12);
  EXPECT_LE(Q.mw.lower(), f.mw + 1e-12);
  EXPECT_GE(Q.mw.upper(), f.mw - 1e-12);
}

}  // namespace

// to_double's fast path (numerator and denominator of at most 53 bits: one IEEE
// division) gives MPFR's correctly rounded double, to the last bit (issue 11).
TEST(Issue11Number, ToDoubleIsCorrectlyRounded) {
  std::mt19937_64 rng(1106);
  auto mpfr_double = [](const grasp::Rational& q) {
    mpfr_t f;
    mpfr_init2(f, 53);
    mpfr_set_q(f, q.get_mpq_t(), MPFR_RNDN);
    const double d = mpfr_get_d(f, MPFR_RNDN);
    mpfr_clear(f);
    return d;
  };
  int checked = 0;
  for (int bits : {1, 10, 30, 52, 53, 54, 60}) {
    for (int t = 0; t < 400; ++t) {
      const std::uint64_t mask = bits >= 64 ? ~0ull : (1ull << bits) - 1;
      grasp::Integer num(std::to_string(rng() & mask)), den(std::to_string((rng() & mask) | 1));
      if (t % 2) num = -num;
      grasp::Rational q(num, den);
      q.canonicalize();
      EXPECT_EQ(grasp::to_double(q), mpfr_double(q)) << q.get_str();
      ++checked;
    }
  }
  EXPECT_EQ(grasp::to_double(grasp::Rational(0)), 0.0);
  EXPECT_EQ(grasp::to_double(grasp::Rational(grasp::Integer(1), grasp::Integer("9007199254740993"))), mpfr_double(grasp::Rational(grasp::Integer(1), grasp::Integer("9007199254740993"))));
  EXPECT_EQ(checked, 2800);
}

// evaluate_grasp skips, from 64 bits on, the vertices whose double value (with a
// certified error bound) lies below another's: the M_f maximum and its vertex must be
// those of the full loop, which runs below 64 bits. Both enclosures of each facet's
// M_f must overlap, and the maximising vertex must be the same (issue 11).
TEST(Issue11Number, FilteredMfMaximumIsTheFullOne) {
  std::mt19937 rng(1107);
  int closures = 0;
  for (std::size_t n : {12u, 40u, 90u}) {
    const grasp::Polygon P = grasp::testing::star_polygon(n, 2);
    ASSERT_FALSE(P.rational_normal());
    std::uniform_int_distribution<std::size_t> edge(0, n - 1);
    std::uniform_int_distribution<int> num(0, 64);
    const int target = closures + 120;
    for (int t = 0; t < 3000 && closures < target; ++t) {
      grasp::Grasp g;
      for (auto& f : g) f = grasp::Finger{edge(rng), grasp::Rational(num(rng), 64)};
      const grasp::GraspQuality filtered = grasp::evaluate_grasp(P, g, 128), full = grasp::evaluate_grasp(P, g, 63);
      if (!filtered.closure.force_closure) continue;
      ++closures;
      for (int i = 0; i < 4; ++i) {
        EXPECT_LE(filtered.mf_facet[i].lower(), full.mf_facet[i].upper()) << "n " << n << " facet " << i;
        EXPECT_GE(filtered.mf_facet[i].upper(), full.mf_facet[i].lower()) << "n " << n << " facet " << i;
        EXPECT_EQ(filtered.mf_vertex[i], full.mf_vertex[i]) << "n " << n << " facet " << i;
      }
    }
  }
  EXPECT_GT(closures, 300);
}
