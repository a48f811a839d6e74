// M_w optimizers (issue 3): discrete, paper and global, against each other, against
// analytic optima, under exact similarity transforms and relabellings, and by type.
#include <gtest/gtest.h>

#include <cmath>

#include "mw_test_util.hpp"
#include "optimize/mw_problem.hpp"
#include "polygons.hpp"
#include "test_util.hpp"

using namespace grasp;
using namespace grasp::mwtest;

namespace {

// Accuracy claimed by --method global (OptimizeOptions::rel_accuracy).
constexpr double kAcc = 1e-12;

// global >= paper >= discrete - 1e-12 and global >= discrete, and every reported
// quality is the kernel's own evaluation of the reported exact fingers.
void check_ordering(const Polygon& P, bool with_paper) {
  const OptimizeResult g = run(P, "global");
  const OptimizeResult d25 = run(P, "discrete", 25), d50 = run(P, "discrete", 50);
  ASSERT_TRUE(g.found);
  ASSERT_TRUE(d50.found);
  std::vector<const OptimizeResult*> all{&g, &d25, &d50};
  OptimizeResult p;
  if (with_paper) {
    p = run(P, "paper");
    ASSERT_TRUE(p.found);
    all.push_back(&p);
    EXPECT_LE(p.quality.mw.lower(), g.quality.mw.upper() * (1 + kAcc)) << "paper above global";
    EXPECT_GE(p.quality.mw.upper(), d50.quality.mw.lower() - 1e-12) << "paper below discrete K=50";
    EXPECT_GE(p.quality.mw.upper(), d25.quality.mw.lower() - 1e-12) << "paper below discrete K=25";
  }
  EXPECT_GE(g.quality.mw.upper(), d50.quality.mw.lower()) << "global below discrete K=50";
  EXPECT_GE(g.quality.mw.upper(), d25.quality.mw.lower()) << "global below discrete K=25";
  for (const OptimizeResult* r : all) {
    SCOPED_TRACE(r->method);
    const GraspQuality q = evaluate_grasp(P, r->fingers);
    ASSERT_TRUE(q.closure.force_closure);
    // Issue 10: against the independent long-double evaluation of test_util.hpp (the
    // result's own quality is evaluate_grasp's: comparing the two compared it with itself).
    const gt::FloatQuality fq = gt::float_quality(P.vertices(), r->fingers);
    EXPECT_TRUE(fq.fc);
    EXPECT_NEAR(static_cast<double>(fq.mw), r->value, 1e-12 * r->value);
    EXPECT_GE(r->value, q.mw.lower());
    EXPECT_LE(r->value, q.mw.upper());
    if (q.exact) {
      EXPECT_EQ(q.mw_sq, r->quality.mw_sq);
    }
    EXPECT_EQ(r->assignments, all_assignments(P.size()).size());
    EXPECT_GE(r->type, 1);
    EXPECT_LE(r->type, 4);
  }
}

}  // namespace

TEST(MwOptimize, OrderingOnEveryDatasetFile) {
  const auto files = dataset_files();
  ASSERT_FALSE(files.empty());
  for (const std::string& f : files) {
    SCOPED_TRACE(f);
    const Polygon P = load_polygon(f);
    // The paper method costs about 1 ms per surviving assignment and pattern;
    // keep it to polygons of up to 40 vertices.
    check_ordering(P, P.size() <= 40);
  }
}

TEST(MwOptimize, OrderingOnStarPolygons) {
  for (std::size_t n : {4, 5, 6, 7, 8, 10, 12})
    for (unsigned seed : {1u, 2u, 3u}) {
      SCOPED_TRACE("n=" + std::to_string(n) + " seed=" + std::to_string(seed));
      check_ordering(grasp::testing::star_polygon(n, seed), true);
    }
}

// Square and rectangles. Let the rectangle be [-w, w] x [-h, h] about its centroid,
// w >= h, so rho^2 = (w^2 + h^2) / 3. Only one finger per edge positively spans the
// force plane (any three of the four axis normals leave the origin on the boundary).
// With t = torques, the wrenches are A = (0, 1, a) (bottom), B = (-1, 0, b) (right),
// C = (0, -1, c) (top), D = (1, 0, d) (left), |a|, |c| <= w/rho, |b|, |d| <= h/rho =: beta.
// The rotation by pi maps the rectangle onto itself, grasps of this assignment onto
// grasps of it (fingers 0<->2, 1<->3, an even permutation, and (x, y, tau) ->
// (-x, -y, tau) in wrench space, determinant 1: the sign pattern is kept), so by
// the convexity of the superlevel sets (MATH.md §6) the average of a grasp and its
// image is at least as good: some optimum has c = a, d = b. Then the tetrahedron
// has the edge BD at height b over the x axis and AC at height a over the y axis;
// its facets are (b - a) y + tau = b, -(b - a) y + tau = b, (b - a) x + tau = a,
// -(b - a) x + tau = a, so for b > 0 > a (the other sign is symmetric)
//   M_w = min(b, -a) / sqrt((b - a)^2 + 1),
// maximal at -a = b = beta: M* = beta / sqrt(4 beta^2 + 1), i.e.
//   M*^2 = h^2 / (4 h^2 + rho^2) = 3 h^2 / (w^2 + 13 h^2) = 3 B^2 / (A^2 + 13 B^2)
// for sides A >= B; attained (-a = beta <= w / rho) with the long-edge fingers at
// distance h from the centre line and the short-edge fingers at vertices. Square:
// 3/14.
TEST(MwOptimize, AnalyticSquareAndRectangles) {
  struct Case {
    const char* file;
    long A, B;
    bool at_origin_ccw;
  };
  for (const Case& c : {Case{"square.txt", 1, 1, true}, Case{"rectangle_2x1.txt", 2, 1, true},
                        Case{"rectangle_3x1.txt", 3, 1, true}, Case{"rectangle_5x2.txt", 5, 2, false}}) {
    SCOPED_TRACE(c.file);
    const Polygon P = load_polygon(shape(c.file));
    const Rational expected(3 * c.B * c.B, c.A * c.A + 13 * c.B * c.B);
    const OptimizeResult g = run(P, "global");
    ASSERT_TRUE(g.quality.exact);
    EXPECT_LE(g.quality.mw_sq, expected);  // never above the optimum, exactly
    EXPECT_GE(to_double(g.quality.mw_sq), to_double(expected) * (1 - 2 * kAcc));
    EXPECT_NEAR(g.value, std::sqrt(to_double(expected)), kAcc * g.value);
    EXPECT_EQ(g.type, 4);  // all four facets at distance M* in the derivation
    const OptimizeResult p = run(P, "paper");
    EXPECT_NEAR(p.value, std::sqrt(to_double(expected)), kAcc * p.value);
    if (c.at_origin_ccw) {
      // The derived optimal grasp, exactly: s = (A - B) / (2A) on the long edges,
      // the far vertices (s = 1) of the short edges.
      const Rational s(c.A - c.B, 2 * c.A);
      const Grasp G{Finger{0, s}, Finger{1, Rational(1)}, Finger{2, s}, Finger{3, Rational(1)}};
      const GraspQuality q = evaluate_grasp(P, G);
      ASSERT_TRUE(q.closure.force_closure);
      EXPECT_EQ(q.mw_sq, expected);
      for (int i = 0; i < 4; ++i) EXPECT_EQ(q.mw_facet_sq[i], expected);
    }
  }
}

// Triangles: four fingers on three edges put two on one edge e. Every facet holding
// both of them is vertical, and the force-plane bound of MATH.md §7 applies: M_w is at
// most the distance from the origin to the boundary of the triangle of the three
// normals, min over its sides of cos(theta / 2) with theta = pi - phi the angle
// between the normals of two edges meeting at an interior angle phi, i.e.
// M_w <= sin(phi_min / 2), M_w^2 <= (1 - cos phi_min) / 2. (Exactly 1/10, 1/26 and
// 1/5 for the 3-4-5, 5-12-13 and 6-5-5 triangles.) The test checks that the
// optimizers attain it.
TEST(MwOptimize, AnalyticTriangles) {
  for (const char* f : {"triangle_345.txt", "triangle_5_12_13.txt", "triangle_isosceles_556.txt"}) {
    SCOPED_TRACE(f);
    const Polygon P = load_polygon(shape(f));
    ASSERT_TRUE(P.rational_normal());
    Rational cos_min = -1;  // cos of the smallest angle is the largest cosine
    const auto& v = P.vertices();
    for (std::size_t i = 0; i < 3; ++i) {
      const Point &a = v[(i + 2) % 3], &b = v[i], &c = v[(i + 1) % 3];
      const Rational ux = a.x - b.x, uy = a.y - b.y, wx = c.x - b.x, wy = c.y - b.y;
      Rational lu, lw;
      ASSERT_TRUE(rational_sqrt(ux * ux + uy * uy, &lu));
      ASSERT_TRUE(rational_sqrt(wx * wx + wy * wy, &lw));
      const Rational cs = (ux * wx + uy * wy) / (lu * lw);
      if (cs > cos_min) cos_min = cs;
    }
    const Rational expected = (1 - cos_min) / 2;
    for (const char* m : {"global", "paper"}) {
      SCOPED_TRACE(m);
      const OptimizeResult r = run(P, m);
      ASSERT_TRUE(r.quality.exact);
      EXPECT_LE(r.quality.mw_sq, expected);
      EXPECT_GE(to_double(r.quality.mw_sq), to_double(expected) * (1 - 2 * kAcc));
      EXPECT_TRUE(repeated_edge(r.assignment));
    }
  }
}

TEST(MwOptimize, InvariantUnderExactSimilarity) {
  std::vector<Polygon> polys;
  for (const char* f : {"l_shape.txt", "u_shape.txt", "nonconvex_7.txt", "star_5.txt", "triangle_345.txt"})
    polys.push_back(load_polygon(shape(f)));
  polys.push_back(grasp::testing::star_polygon(8, 3));
  polys.push_back(grasp::testing::star_polygon(12, 4));
  for (const Polygon& P : polys) {
    const Polygon Q = similar(P, Rational(7, 3), Rational(5, 2), Rational(-1, 3));
    EXPECT_EQ(Q.rational_normal(), P.rational_normal());
    const double a = run(P, "global").value, b = run(Q, "global").value;
    // each value within kAcc (relative) of the same optimum
    EXPECT_NEAR(a, b, 2 * kAcc * a);
    const double pa = run(P, "paper").value, pb = run(Q, "paper").value;
    EXPECT_NEAR(pa, pb, 2 * kAcc * pa);
  }
}

TEST(MwOptimize, InvariantUnderRelabellingAndOrientation) {
  std::vector<Polygon> polys;
  for (const char* f : {"l_shape.txt", "nonconvex_7.txt", "triangle_5_12_13.txt"})
    polys.push_back(load_polygon(shape(f)));
  polys.push_back(grasp::testing::star_polygon(9, 5));
  for (const Polygon& P : polys) {
    const double a = run(P, "global").value;
    for (std::size_t shift : {std::size_t(1), std::size_t(2), P.size() - 1})
      for (bool rev : {false, true}) {
        const Polygon Q = relabelled(P, shift, rev);
        EXPECT_EQ(Q.reversed(), rev);
        EXPECT_NEAR(run(Q, "global").value, a, 2 * kAcc * a) << "shift " << shift << " reversed " << rev;
      }
  }
}

// A hexagon whose optimum puts two fingers on one edge: both optimizers agree, and
// every assignment with four distinct edges has an upper bound (the cheap bounds or a
// Lagrangian bound of MATH.md §7, valid for any multipliers) below the optimum.
TEST(MwOptimize, OptimumWithTwoFingersOnOneEdge) {
  const Polygon P = grasp::testing::star_polygon(6, 10);
  const OptimizeResult g = run(P, "global"), p = run(P, "paper");
  ASSERT_TRUE(repeated_edge(g.assignment));
  EXPECT_TRUE(repeated_edge(p.assignment));
  EXPECT_NEAR(p.value, g.value, 2 * kAcc * g.value);
  int same = -1;
  for (int j = 0; j + 1 < 4; ++j)
    if (g.fingers[j].edge == g.fingers[j + 1].edge) same = j;
  ASSERT_GE(same, 0);
  EXPECT_NE(g.fingers[same].s, g.fingers[same + 1].s);
  const optimizer::FastPolygon F(P);
  for (const Assignment& a : all_assignments(P.size())) {
    if (repeated_edge(a)) continue;
    if (optimizer::mw::cheap_bound(F, a) < g.value) continue;
    for (int sigma : {1, -1}) {
      const optimizer::mw::Problem pr = optimizer::mw::make_problem(F, a, sigma);
      optimizer::mw::SolveOptions so;
      const optimizer::mw::SolveResult res = optimizer::mw::solve(pr, optimizer::mw::Box{}, so);
      optimizer::mw::Aff A, B;
      optimizer::mw::dual_affine(pr, res.dual, A, B);
      EXPECT_LT(optimizer::mw::dual_upper_bound(A, B, optimizer::mw::Box{}), g.value * (1 - 1e-6));
    }
  }
}

// The paper's type: the number of facets at the optimal distance (the most over all
// optimal grasps). Polygons with a unique, well separated optimum of each type the
// search meets: types 2, 3 and 4 (rectangles: 4 by the derivation above). Type 1 was
// not met in several thousand random polygons, as the paper expected (docs/MW.md).
TEST(MwOptimize, TypesOfUniqueOptima) {
  struct Case {
    std::string name;
    Polygon P;
    int type;
  };
  std::vector<Case> cases;
  cases.push_back({"star(10,2)", grasp::testing::star_polygon(10, 2), 2});
  cases.push_back({"star(30,2)", grasp::testing::star_polygon(30, 2), 2});
  cases.push_back({"star(6,1)", grasp::testing::star_polygon(6, 1), 3});
  cases.push_back({"u_shape", load_polygon(shape("u_shape.txt")), 3});
  cases.push_back({"nonconvex_7", load_polygon(shape("nonconvex_7.txt")), 3});
  cases.push_back({"l_shape", load_polygon(shape("l_shape.txt")), 4});
  cases.push_back({"star_5", load_polygon(shape("star_5.txt")), 4});
  cases.push_back({"rectangle_3x1", load_polygon(shape("rectangle_3x1.txt")), 4});
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    for (const char* m : {"global", "paper"}) {
      SCOPED_TRACE(m);
      const OptimizeResult r = run(c.P, m);
      EXPECT_EQ(r.type, c.type);
      EXPECT_EQ(static_cast<int>(r.active_facets.size()), c.type);
      // the kernel's facet distances of the reported grasp: `type` of them tied,
      // the others clearly farther
      std::vector<double> f;
      for (int i = 0; i < 4; ++i) f.push_back(r.quality.mw_facet[i].mid());
      std::sort(f.begin(), f.end());
      for (int i = 0; i < 4; ++i) {
        if (i < c.type)
          EXPECT_LE(f[i], f[0] * (1 + 1e-9));
        else
          EXPECT_GT(f[i], f[0] * (1 + 1e-6));
      }
    }
  }
}

// Discrete candidates on a rational-normal polygon are exact: the unit square with
// K = 8 has points every 1/2 of arc length, so every s is 0, 1/2 or 1; its vertices
// are candidates, so it finds the exact optimum 3/14. Elsewhere s is a multiple of 2^-32.
TEST(MwOptimize, DiscreteCandidatePositions) {
  {
    const OptimizeResult r = run(load_polygon(shape("square.txt")), "discrete", 8);
    for (const Finger& f : r.fingers) EXPECT_TRUE(f.s == 0 || f.s == Rational(1, 2) || f.s == 1) << to_string(f.s);
    EXPECT_EQ(r.quality.mw_sq, Rational(3, 14));
  }
  {
    // 2 x 1 rectangle, K = 6: points every unit: s in {0, 1/2, 1} on the long edges,
    // {0, 1} on the short ones; the optimum's s = 1/4 is not a candidate.
    const Polygon P = load_polygon(shape("rectangle_2x1.txt"));
    const OptimizeResult r = run(P, "discrete", 6);
    for (const Finger& f : r.fingers) {
      if (P.edge(f.edge).len == 2)
        EXPECT_TRUE(f.s == 0 || f.s == Rational(1, 2) || f.s == 1) << to_string(f.s);
      else
        EXPECT_TRUE(f.s == 0 || f.s == 1) << to_string(f.s);
    }
    EXPECT_LT(r.quality.mw_sq, Rational(3, 17));
  }
  {
    const Polygon P = load_polygon(shape("star_5.txt"));
    ASSERT_FALSE(P.rational_normal());
    const OptimizeResult r = run(P, "discrete", 25);
    for (const Finger& f : r.fingers) {
      const Rational q = f.s * Rational(Integer(1) << 32);
      EXPECT_EQ(q.get_den(), 1) << to_string(f.s);
    }
  }
}

TEST(MwOptimize, GlobalCountsAndResolutionMonotone) {
  const Polygon P = grasp::testing::star_polygon(20, 7);
  const OptimizeResult g = run(P, "global");
  EXPECT_EQ(g.assignments, all_assignments(20).size());
  EXPECT_GT(g.pruned, 0u);
  EXPECT_LT(g.pruned, g.assignments);
  EXPECT_GT(g.evaluations, 0u);
  EXPECT_GT(g.seconds, 0.0);
  for (int K : {10, 25, 50, 100}) EXPECT_GE(g.quality.mw.upper(), run(P, "discrete", K).quality.mw.lower()) << K;
}

// The discrete method's inner loop (facet of fingers 0-2 hoisted, early exit once a
// facet is not farther than the best) finds what plain fast_mw over every placement
// finds. Candidates rebuilt here from the definition (rational-normal polygons: exact
// arc lengths).
TEST(MwOptimize, DiscreteEqualsBruteForceFastEval) {
  for (const char* f : {"l_shape.txt", "u_shape.txt", "triangle_345.txt"})
    for (int K : {7, 12}) {
      SCOPED_TRACE(std::string(f) + " K=" + std::to_string(K));
      const Polygon P = load_polygon(shape(f));
      ASSERT_TRUE(P.rational_normal());
      const std::size_t n = P.size();
      Rational per = 0;
      std::vector<Rational> start(n);
      for (std::size_t j = 0; j < n; ++j) {
        start[j] = per;
        per += P.edge(j).len;
      }
      std::vector<std::vector<Rational>> cand(n, std::vector<Rational>{Rational(0), Rational(1)});
      for (int k = 0; k < K; ++k) {
        const Rational arc = per * k / K;
        for (std::size_t j = 0; j < n; ++j)
          if (arc >= start[j] && arc < start[j] + P.edge(j).len) cand[j].push_back((arc - start[j]) / P.edge(j).len);
      }
      const optimizer::FastPolygon F(P);
      double best = 0;
      for (const Assignment& a : all_assignments(n)) {
        const auto &c0 = cand[a.edges[0]], &c1 = cand[a.edges[1]], &c2 = cand[a.edges[2]], &c3 = cand[a.edges[3]];
        for (const Rational& s0 : c0)
          for (const Rational& s1 : c1)
            for (const Rational& s2 : c2)
              for (const Rational& s3 : c3) {
                const std::array<optimizer::W3, 4> w{F.wrench(a.edges[0], to_double(s0)), F.wrench(a.edges[1], to_double(s1)),
                                                  F.wrench(a.edges[2], to_double(s2)), F.wrench(a.edges[3], to_double(s3))};
                best = std::max(best, optimizer::fast_mw(w));
              }
      }
      const OptimizeResult r = run(P, "discrete", K);
      EXPECT_NEAR(r.value, best, 1e-12 * best);
    }
}

// Issue 10 (the sweep of thin polygons): where two fingers of one edge meet, the facets
// through both have no plane (N = 0 and det = 0). Their value is 0, not 0/0 or +-inf: an
// infinite quality there made the certificate's proof search report a "better grasp" and
// then hand the non-finite point to the high-precision polish (GMP's mpf_set_d raised
// SIGFPE).
TEST(MwOptimize, Issue10CoincidentFingersHaveQualityZero) {
  const Polygon P = Polygon::from_vertices({gt::pt(0, 0), gt::pt(4, 0), gt::pt(4, 3), gt::pt(0, 3)});
  const optimizer::FastPolygon F(P);
  const Assignment a{{0, 0, 2, 2}};
  const optimizer::mw::Vec4 s{0.5, 0.5, 0.5, 0.5};
  for (int sigma : {1, -1}) {
    const optimizer::mw::Problem p = optimizer::mw::make_problem(F, a, sigma);
    for (int i = 0; i < 4; ++i) {
      EXPECT_EQ(optimizer::mw::facet_norm(p, i, s), 0.0) << i;
      EXPECT_EQ(optimizer::mw::facet_value(p, i, s), 0.0) << i;
    }
    EXPECT_EQ(optimizer::mw::quality(p, s), 0.0);
  }
}
