// Issue 12: frictional grasps (MATH.md §9). Hand-derived values, the frictionless
// limit against M_w, monotonicity in mu, the two-finger closed form of mu*, invariance,
// degenerate grasps and bad input.
//
// Notation (MATH.md §9): contact on edge i, E = v_{i+1} - v_i, N = (-E.y, E.x), rows
// r = (N + sigma mu E, cross(p - c, N + sigma mu E)), true wrench w = diag(1,1,1/rho) r / L.
#include <cmath>
#include <random>

#include <nlohmann/json.hpp>

#include "grasp/error.hpp"
#include "grasp/friction.hpp"
#include "grasp/generate.hpp"
#include "test_util.hpp"

namespace {

using namespace gt;
using grasp::evaluate_friction;
using grasp::FrictionQuality;
using grasp::minimal_friction;
using grasp::MuStar;

Polygon make(const std::vector<Point>& v) { return Polygon::from_vertices(v); }
std::vector<Finger> fingers(std::initializer_list<std::pair<std::size_t, Rational>> l) {
  std::vector<Finger> f;
  for (const auto& x : l) f.push_back(Finger{x.first, x.second});
  return f;
}
// The slot polygon of MATH.md §9: a 3x2 block with a 1x1 slot cut from the top.
std::vector<Point> slot() { return pts({{0, 0}, {3, 0}, {3, 2}, {2, 2}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}); }

bool fc(const Polygon& P, const std::vector<Finger>& f, const Rational& mu) {
  return grasp::friction_force_closure(P, f, mu);
}

// ---------------------------------------------------------------------------
// Unit square, contacts at the midpoints of edges 0 and 2 (the worked check of §9).
//   c = (1/2, 1/2), rho^2 = 1/6. Contact 0: p = (1/2, 0), N = (0, 1), E = (1, 0),
//   p - c = (0, -1/2): rows (+-mu, 1, cross((0,-1/2), (+-mu, 1))) = (+-mu, 1, +-mu/2).
//   Contact 1 (edge 2): p = (1/2, 1), N = (0, -1), E = (-1, 0), p - c = (0, 1/2):
//   rows (-+mu, -1, cross((0,1/2), (-+mu, -1))) = (-+mu, -1, +-mu/2).
//   The four wrenches (mu, 1, a), (-mu, 1, -a), (-mu, -1, a), (mu, -1, -a), a = mu/(2 rho),
//   sum to 0: the origin is their centroid, interior for every mu > 0. The facet
//   opposite (mu, 1, a) is x/mu + y + z/a = -1 (check the three others), at distance
//   1/sqrt(1/mu^2 + 1 + 1/a^2), and 1/a^2 = 4 rho^2 / mu^2 = 2/(3 mu^2), so
//   eps^2 = 3 mu^2 / (3 mu^2 + 5). By symmetry all four facets are at that distance.
TEST(Issue12Friction, UnitSquareMidpointsHandValues) {
  Polygon P = make(unit_square());
  const auto f = fingers({{0, q(1, 2)}, {2, q(1, 2)}});
  for (const Rational& mu : {q(1, 2), q(1), q(2), q(1, 100)}) {
    FrictionQuality Q = evaluate_friction(P, f, mu);
    ASSERT_TRUE(Q.force_closure) << mu;
    ASSERT_TRUE(Q.exact);
    const Rational expect = 3 * mu * mu / (3 * mu * mu + 5);
    EXPECT_EQ(Q.eps_sq, expect) << mu;
    EXPECT_EQ(Q.facets.size(), 4u);
    for (const auto& F : Q.facets) {
      EXPECT_EQ(F.wrenches.size(), 3u);
      EXPECT_EQ(F.distance_sq, expect);
    }
    EXPECT_LE(Q.eps.lower(), std::sqrt(expect.get_d()) + 1e-15);
    EXPECT_GE(Q.eps.upper(), std::sqrt(expect.get_d()) - 1e-15);
    EXPECT_NEAR(grasp::friction_eps_double(P, f, mu.get_d()), std::sqrt(expect.get_d()), 1e-12);
  }
  FrictionQuality Q = evaluate_friction(P, f, q(1, 2));
  EXPECT_EQ(Q.eps_sq, q(3, 23));
  ASSERT_EQ(Q.prim.rows.size(), 4u);
  EXPECT_EQ(Q.prim.rows[0], (Row{q(1, 2), q(1), q(1, 4)}));
  EXPECT_EQ(Q.prim.rows[1], (Row{q(-1, 2), q(1), q(-1, 4)}));
  EXPECT_EQ(Q.prim.rows[2], (Row{q(-1, 2), q(-1), q(1, 4)}));
  EXPECT_EQ(Q.prim.rows[3], (Row{q(1, 2), q(-1), q(-1, 4)}));
  // mu = 0: two wrenches (0, +-1, 0) do not span R^3.
  FrictionQuality Z = evaluate_friction(P, f, q(0));
  EXPECT_FALSE(Z.force_closure);
  EXPECT_EQ(Z.prim.rows.size(), 2u);
  EXPECT_EQ(Z.eps.upper(), 0.0);
  // mu* = 0 as an infimum, not attained.
  const MuStar m = minimal_friction(P, f);
  EXPECT_FALSE(m.infinite);
  EXPECT_TRUE(m.is_rational);
  EXPECT_EQ(m.value, 0);
  EXPECT_FALSE(m.attained);
  EXPECT_TRUE(fc(P, f, q(1, 1000000)));
}

// Unit square, contacts 0:1/4 at p0 = (1/4, 0) and 2:1/4 at p1 = (1,1) + 1/4 (-1, 0) = (3/4, 1).
//   d_0 = p1 - p0 = (1/2, 1): N_0 . d_0 = (0,1).(1/2,1) = 1 > 0, |E_0 . d_0| = 1/2.
//   d_1 = -d_0: N_1 . d_1 = (0,-1).(-1/2,-1) = 1 > 0, |E_1 . d_1| = |(-1,0).(-1/2,-1)| = 1/2.
//   Both squeeze; the contact line makes angle atan(1/2) with both normals: mu* = 1/2,
//   and at mu = 1/2 the line runs along a cone edge (no closure).
TEST(Issue12Friction, UnitSquareOffsetPairRationalMuStar) {
  Polygon P = make(unit_square());
  const auto f = fingers({{0, q(1, 4)}, {2, q(1, 4)}});
  const MuStar m = minimal_friction(P, f);
  ASSERT_FALSE(m.infinite);
  ASSERT_TRUE(m.is_rational);
  EXPECT_EQ(m.value, q(1, 2));
  EXPECT_FALSE(m.attained);
  EXPECT_FALSE(fc(P, f, q(1, 2)));
  EXPECT_FALSE(fc(P, f, q(499, 1000)));
  EXPECT_TRUE(fc(P, f, q(501, 1000)));
  EXPECT_FALSE(evaluate_friction(P, f, q(1, 2)).force_closure);
}

// Slot polygon, fingers 3:1/4 and 5:1/2 (MATH.md §9).
//   Edge 3 (2,2)->(2,1): E = (0,-1), N = (1,0), p0 = (2, 7/4). Edge 5 (1,1)->(1,2):
//   E = (0,1), N = (-1,0), p1 = (1, 3/2). d_0 = p1 - p0 = (-1, -1/4): N_0 . d_0 = -1 < 0,
//   |E_0 . d_0| = 1/4; d_1 = (1, 1/4): N_1 . d_1 = -1 < 0, |E_1 . d_1| = 1/4. Both negative:
//   the fingers push the slot walls apart, mu* = max(1/4, 1/4) = 1/4. On the convex hull
//   of the slot the same pair of points could only squeeze: the closure is non-convex.
TEST(Issue12Friction, SlotPolygonPushingApart) {
  Polygon P = make(slot());
  const auto f = fingers({{3, q(1, 4)}, {5, q(1, 2)}});
  EXPECT_EQ(P.point(3, q(1, 4)), pt(q(2), q(7, 4)));
  EXPECT_EQ(P.point(5, q(1, 2)), pt(q(1), q(3, 2)));
  const MuStar m = minimal_friction(P, f);
  ASSERT_FALSE(m.infinite);
  ASSERT_TRUE(m.is_rational);
  EXPECT_EQ(m.value, q(1, 4));
  EXPECT_FALSE(m.attained);
  EXPECT_FALSE(fc(P, f, q(1, 4)));
  EXPECT_TRUE(fc(P, f, q(26, 100)));
  EXPECT_FALSE(fc(P, f, q(24, 100)));
  // Fingers on the outer walls 1 (x = 3) and 7 (x = 0) at the same heights squeeze:
  //   p0 = (3, 7/4) (edge 1 (3,0)->(3,2), s = 7/8), p1 = (0, 3/2) (edge 7 (0,2)->(0,0), s = 1/4),
  //   d_0 = (-3, -1/4): N_0 = (-2, 0), N . d = 6 > 0, |E . d| = |(0,2).(-3,-1/4)| = 1/2: ratio 1/12.
  const MuStar out = minimal_friction(P, fingers({{1, q(7, 8)}, {7, q(1, 4)}}));
  ASSERT_TRUE(out.is_rational);
  EXPECT_EQ(out.value, q(1, 12));
}

// mu = 0, four fingers: conv(W) is the tetrahedron of the four unit wrenches, so
// eps_0 = M_w exactly, on the grasps of test_hand_values.cpp and random grasps.
TEST(Issue12Friction, FrictionlessFourFingersEqualsMw) {
  struct Case {
    std::vector<Point> v;
    Grasp g;
  };
  std::vector<Case> cases = {
      {unit_square(), grasp_of({{0, 1}, {1, 0}, {2, 1}, {3, 0}})},
      {unit_square(), grasp_of({{0, q(1, 2)}, {1, q(1, 2)}, {2, q(1, 2)}, {3, q(1, 2)}})},
      {unit_square(), grasp_of({{0, q(1, 4)}, {0, q(3, 4)}, {2, q(1, 4)}, {2, q(3, 4)}})},
      {rect_2x1(), grasp_of({{0, 1}, {1, 0}, {2, 1}, {3, 0}})},
      {triangle_345(), grasp_of({{0, q(1, 4)}, {0, q(3, 4)}, {1, q(1, 2)}, {2, q(1, 2)}})},
      {triangle_345(), grasp_of({{0, q(3, 4)}, {0, q(1, 4)}, {1, q(1, 2)}, {2, q(1, 2)}})},
      {hexagon_345(), grasp_of({{0, q(5, 6)}, {1, q(1, 2)}, {3, q(1, 2)}, {5, q(1, 2)}})},
      {hexagon_345(), grasp_of({{0, q(35, 48)}, {1, q(1, 2)}, {3, q(1, 2)}, {5, q(1, 2)}})},
      {quad_irrational(), grasp_of({{0, q(1, 2)}, {1, q(1, 2)}, {2, q(1, 2)}, {3, q(1, 2)}})},
  };
  std::mt19937 rng(12);
  for (const auto& shape : {unit_square(), hexagon_345(), l_shape(), quad_irrational(), slot()}) {
    std::uniform_int_distribution<std::size_t> e(0, shape.size() - 1);
    std::uniform_int_distribution<int> s(0, 16);
    for (int k = 0; k < 150; ++k) {
      Grasp g;
      for (auto& f : g) f = Finger{e(rng), q(s(rng), 16)};
      cases.push_back({shape, g});
    }
  }
  int closed = 0;
  for (const auto& c : cases) {
    Polygon P = make(c.v);
    const auto Q = grasp::evaluate_grasp(P, c.g);
    const std::vector<Finger> f(c.g.begin(), c.g.end());
    const FrictionQuality F = evaluate_friction(P, f, q(0), grasp::kDefaultPrecision, false);
    ASSERT_EQ(F.force_closure, Q.closure.force_closure);
    if (!F.force_closure) continue;
    ++closed;
    if (P.rational_normal()) {
      ASSERT_TRUE(F.exact);
      EXPECT_EQ(F.eps_sq, Q.mw_sq);
    }
    EXPECT_LE(F.eps.lower(), Q.mw.upper());
    EXPECT_GE(F.eps.upper(), Q.mw.lower());
    EXPECT_LT(F.eps.relative_width(), 1e-30);
  }
  EXPECT_GE(closed, 20);  // the comparison is not vacuous
}

std::vector<Finger> random_fingers(std::mt19937& rng, std::size_t n, std::size_t k) {
  std::uniform_int_distribution<std::size_t> e(0, n - 1);
  std::uniform_int_distribution<int> s(0, 12);
  std::vector<Finger> f;
  for (std::size_t j = 0; j < k; ++j) f.push_back(Finger{e(rng), q(s(rng), 12)});
  return f;
}

// eps_mu and force closure never decrease in mu (conv(W_mu') is inside conv(W_mu)).
TEST(Issue12Friction, EpsNonDecreasingInMu) {
  std::mt19937 rng(1212);
  const std::vector<Rational> mus = {q(0), q(1, 10), q(1, 4), q(1, 2), q(1), q(3)};
  int grew = 0;
  for (const auto& shape : {hexagon_345(), l_shape(), quad_irrational()}) {
    Polygon P = make(shape);
    for (int t = 0; t < 12; ++t) {
      const auto f = random_fingers(rng, shape.size(), 2 + t % 3);
      bool prev_fc = false;
      Rational prev_sq = 0;
      double prev_lo = 0;
      for (const auto& mu : mus) {
        const FrictionQuality Q = evaluate_friction(P, f, mu, grasp::kDefaultPrecision, false);
        EXPECT_TRUE(Q.force_closure || !prev_fc);
        if (Q.exact && prev_fc) {
          EXPECT_GE(Q.eps_sq, prev_sq);
          if (Q.eps_sq > prev_sq) ++grew;
        }
        EXPECT_GE(Q.eps.upper(), prev_lo);
        prev_fc = Q.force_closure;
        if (Q.exact) prev_sq = Q.eps_sq;
        prev_lo = Q.eps.lower();
      }
    }
  }
  EXPECT_GT(grew, 5);
}

// Two contacts: mu* = max_j |E_j . d_j| / |N_j . d_j| when both N_j . d_j have one strict
// sign, else inf (computed here from the vertices, independently of the kernel).
TEST(Issue12Friction, TwoFingerClosedForm) {
  std::mt19937 rng(77);
  int finite = 0, infinite = 0;
  for (const auto& shape : {unit_square(), hexagon_345(), l_shape(), quad_irrational(), slot()}) {
    Polygon P = make(shape);
    for (int t = 0; t < 40; ++t) {
      const auto f = random_fingers(rng, shape.size(), 2);
      Rational a[2], b[2];
      Point p[2];
      for (int j = 0; j < 2; ++j) {
        const Point& u = shape[f[j].edge];
        const Point& w = shape[(f[j].edge + 1) % shape.size()];
        p[j] = Point{u.x + f[j].s * (w.x - u.x), u.y + f[j].s * (w.y - u.y)};
      }
      for (int j = 0; j < 2; ++j) {
        const Point& u = shape[f[j].edge];
        const Point& w = shape[(f[j].edge + 1) % shape.size()];
        const Rational Ex = w.x - u.x, Ey = w.y - u.y;
        const Rational dx = p[1 - j].x - p[j].x, dy = p[1 - j].y - p[j].y;
        a[j] = -Ey * dx + Ex * dy;  // N . d
        b[j] = abs(Rational(Ex * dx + Ey * dy));
      }
      const MuStar m = minimal_friction(P, f);
      const bool closes = (sgn(a[0]) > 0 && sgn(a[1]) > 0) || (sgn(a[0]) < 0 && sgn(a[1]) < 0);
      ASSERT_EQ(m.infinite, !closes);
      if (!closes) {
        ++infinite;
        continue;
      }
      ++finite;
      const Rational expect = std::max(Rational(b[0] / abs(a[0])), Rational(b[1] / abs(a[1])));
      ASSERT_TRUE(m.is_rational);
      EXPECT_EQ(m.value, expect);
      EXPECT_FALSE(m.attained);
    }
  }
  EXPECT_GT(finite, 20);
  EXPECT_GT(infinite, 10);
}

// mu* of 3 and 4 fingers against exact closure tests just below and above it.
TEST(Issue12Friction, MuStarSeparatesClosure) {
  std::mt19937 rng(3);
  int irrational = 0, positive = 0;
  for (const auto& shape : {hexagon_345(), l_shape(), quad_irrational(), triangle_345()}) {
    Polygon P = make(shape);
    for (int t = 0; t < 25; ++t) {
      const auto f = random_fingers(rng, shape.size(), 3 + t % 2);
      const MuStar m = minimal_friction(P, f);
      if (m.infinite) {
        EXPECT_FALSE(fc(P, f, q(1000000)));
        continue;
      }
      if (m.attained) {
        EXPECT_TRUE(fc(P, f, q(0)));
        continue;
      }
      EXPECT_FALSE(fc(P, f, q(0)));
      if (m.is_rational) {
        if (m.value > 0) {
          ++positive;
          EXPECT_FALSE(fc(P, f, m.value));
          EXPECT_FALSE(fc(P, f, m.value * q(999, 1000)));
        }
        EXPECT_TRUE(fc(P, f, m.value + q(1, 1000000)));
      } else {
        ++irrational;
        ++positive;
        EXPECT_FALSE(fc(P, f, m.lo));
        EXPECT_TRUE(fc(P, f, m.hi));
        ASSERT_GE(m.polynomial.size(), 3u);  // degree 2 or 3
        ASSERT_LE(m.polynomial.size(), 4u);
        // The polynomial changes sign on the isolating interval.
        auto ev = [&](const Rational& x) {
          Rational r = 0;
          for (const auto& c : m.polynomial) r = r * x + Rational(c);
          return r;
        };
        EXPECT_LT(sgn(ev(m.lo)) * sgn(ev(m.hi)), 0);
        EXPECT_LT(m.hi - m.lo, q(1, 1000000));
      }
    }
  }
  EXPECT_GT(positive, 5);
  RecordProperty("irrational_mu_star_cases", irrational);
}

// 3-4-5 rotation, translation and scaling: force closure, eps^2 and mu* are unchanged.
TEST(Issue12Friction, InvariantUnderSimilarities) {
  auto transform = [](const std::vector<Point>& v, int kind) {
    std::vector<Point> w;
    for (const auto& p : v) {
      if (kind == 0) w.push_back(Point{(3 * p.x - 4 * p.y) / 5, (4 * p.x + 3 * p.y) / 5});
      if (kind == 1) w.push_back(Point{p.x + q(7, 3), p.y - q(11, 2)});
      if (kind == 2) w.push_back(Point{p.x * q(5, 2), p.y * q(5, 2)});
    }
    return w;
  };
  std::mt19937 rng(345);
  int closed = 0;
  for (const auto& shape : {hexagon_345(), l_shape(), slot()}) {
    Polygon P = make(shape);
    for (int t = 0; t < 8; ++t) {
      const auto f = random_fingers(rng, shape.size(), 2 + t % 3);
      const FrictionQuality A = evaluate_friction(P, f, q(1, 2));
      for (int kind = 0; kind < 3; ++kind) {
        Polygon T = make(transform(shape, kind));
        ASSERT_EQ(T.size(), P.size());
        const FrictionQuality B = evaluate_friction(T, f, q(1, 2));
        ASSERT_EQ(A.force_closure, B.force_closure);
        ASSERT_TRUE(B.exact || !B.force_closure);
        if (A.force_closure) {
          EXPECT_EQ(A.eps_sq, B.eps_sq) << kind;
          EXPECT_EQ(A.facets.size(), B.facets.size());
          ++closed;
        }
        EXPECT_EQ(A.mu_star.infinite, B.mu_star.infinite);
        EXPECT_EQ(A.mu_star.attained, B.mu_star.attained);
        EXPECT_EQ(A.mu_star.is_rational, B.mu_star.is_rational);
        if (A.mu_star.is_rational) {
          EXPECT_EQ(A.mu_star.value, B.mu_star.value);
        }
        if (!A.mu_star.infinite && !A.mu_star.is_rational) {
          EXPECT_EQ(A.mu_star.polynomial, B.mu_star.polynomial);
          EXPECT_NEAR(A.mu_star.approx, B.mu_star.approx, 1e-12);
        }
      }
    }
  }
  EXPECT_GT(closed, 5);
}

// All fingers at one point: every wrench is (f, cross(p - c, f)/rho), linear in f, so they
// span a plane: never force closure, mu* = inf.
TEST(Issue12Friction, CoincidentFingersNeverClose) {
  Polygon P = make(unit_square());
  for (const auto& f : {fingers({{0, q(1, 3)}, {0, q(1, 3)}}), fingers({{0, 1}, {1, 0}}),
                        fingers({{0, 1}, {1, 0}, {1, 0}}), fingers({{2, q(1, 2)}, {2, q(1, 2)}, {2, q(1, 2)}, {2, q(1, 2)}})}) {
    const MuStar m = minimal_friction(P, f);
    EXPECT_TRUE(m.infinite);
    EXPECT_FALSE(m.attained);
    EXPECT_FALSE(fc(P, f, q(1000)));
    EXPECT_EQ(evaluate_friction(P, f, q(5)).eps.upper(), 0.0);
  }
}

// Non-rational-normal polygon: facets decided exactly with square roots; enclosures
// narrow and an independent float evaluation inside them.
TEST(Issue12Friction, IrrationalPolygonEnclosures) {
  Polygon P = make(quad_irrational());
  std::mt19937 rng(5);
  int closed = 0;
  for (int t = 0; t < 30; ++t) {
    const auto f = random_fingers(rng, 4, 2 + t % 3);
    const FrictionQuality Q = evaluate_friction(P, f, q(3, 5), grasp::kDefaultPrecision, false);
    EXPECT_FALSE(Q.exact);
    const double d = grasp::friction_eps_double(P, f, 0.6);
    if (!Q.force_closure) {
      EXPECT_LT(d, 1e-9);
      continue;
    }
    ++closed;
    EXPECT_LT(Q.eps.relative_width(), 1e-30);
    EXPECT_NEAR(d, Q.eps.mid(), 1e-12);
  }
  EXPECT_GT(closed, 5);
}

// The float path agrees with the exact one on generic rational-normal grasps.
TEST(Issue12Friction, FloatPathMatchesExact) {
  std::mt19937 rng(9);
  for (const auto& shape : {hexagon_345(), l_shape()}) {
    Polygon P = make(shape);
    for (int t = 0; t < 30; ++t) {
      const auto f = random_fingers(rng, shape.size(), 2 + t % 5);
      const FrictionQuality Q = evaluate_friction(P, f, q(2, 5), grasp::kDefaultPrecision, false);
      const double d = grasp::friction_eps_double(P, f, 0.4);
      if (Q.force_closure)
        EXPECT_NEAR(d, std::sqrt(Q.eps_sq.get_d()), 1e-12);
      else
        EXPECT_LT(d, 1e-9);
    }
  }
}

// ---- command line ----
TEST(Issue12Friction, CliJsonSquare) {
  const std::string sq = write_temp("sq.txt", "0 0\n1 0\n1 1\n0 1\n");
  CliResult r = run_cli("eval " + shell_quote(sq) + " --friction 1/2 --finger 0:1/2 --finger 2:1/2 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["force_closure"], true);
  EXPECT_EQ(j["eps_squared_exact"], "3/23");
  EXPECT_NEAR(j["eps"].get<double>(), std::sqrt(3.0 / 23), 1e-15);
  EXPECT_EQ(j["mu_star_exact"], "0");
  EXPECT_EQ(j["mu_star"].get<double>(), 0.0);
  EXPECT_EQ(j["mu_star_attained"], false);
  EXPECT_TRUE(j["mu_star_polynomial"].is_null());
  EXPECT_EQ(j["facets"].size(), 4u);
  EXPECT_TRUE(j["eps_enclosure"].contains("lo"));
  EXPECT_TRUE(j["exactness"].contains("exact"));
  CliResult t = run_cli("eval " + shell_quote(sq) + " --friction 0.5 --finger 0:1/2 --finger 2:1/2");
  ASSERT_EQ(t.status, 0) << t.err;
  EXPECT_NE(t.out.find("force closure (exact): yes"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("exact eps_mu^2 = 3/23"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("not attained"), std::string::npos) << t.out;
  // Never closing: mu* is the string "inf".
  CliResult n = run_cli("eval " + shell_quote(sq) + " --friction 2 --finger 0:1/2 --finger 0:1/4 --json");
  ASSERT_EQ(n.status, 0) << n.err;
  auto k = nlohmann::json::parse(n.out);
  EXPECT_EQ(k["mu_star"], "inf");
  EXPECT_TRUE(k["mu_star_exact"].is_null());
  EXPECT_EQ(k["force_closure"], false);
}

TEST(Issue12Friction, CliBadInput) {
  const std::string sq = write_temp("sq.txt", "0 0\n1 0\n1 1\n0 1\n");
  auto expect_error = [&](const std::string& args, const std::string& substring) {
    CliResult r = run_cli("eval " + shell_quote(sq) + " " + args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err.rfind("grasp eval: error: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(substring), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
    EXPECT_LE(r.err.size(), 200u);
  };
  expect_error("--friction -1/2 --finger 0:1/2 --finger 2:1/2", ">= 0");
  expect_error("--friction abc --finger 0:1/2 --finger 2:1/2", "--friction");
  expect_error("--friction 1/0 --finger 0:1/2 --finger 2:1/2", "--friction");
  expect_error("--friction 1 --finger 0:1/2", "2..6");
  std::string seven;
  for (int i = 0; i < 7; ++i) seven += " --finger 0:1/" + std::to_string(i + 2);
  expect_error("--friction 1" + seven, "2..6");
}

}  // namespace

namespace {
// The filtered closure test (double intervals from the input) against the exact sign-table
// test on the GMP rows, on random grasps and on grasps exactly at their mu* (where the
// filter cannot decide and the exact path must).
TEST(Issue12Friction, FilteredClosureEqualsExact) {
  std::mt19937 rng(4242);
  int at_boundary = 0;
  for (const auto& shape : {gt::hexagon_345(), gt::l_shape(), gt::quad_irrational(), slot()}) {
    Polygon P = make(shape);
    for (int t = 0; t < 60; ++t) {
      const auto f = random_fingers(rng, shape.size(), 2 + t % 4);
      std::vector<Rational> mus = {q(0), q(1, 3), q(1)};
      const MuStar m = minimal_friction(P, f);
      if (!m.infinite && m.is_rational && m.value > 0) {
        mus.push_back(m.value);
        ++at_boundary;
      }
      for (const auto& mu : mus) {
        const bool exact = grasp::positively_spanning(grasp::primitive_wrenches(P, f, mu).rows);
        EXPECT_EQ(fc(P, f, mu), exact) << grasp::to_string(mu);
      }
    }
  }
  EXPECT_GT(at_boundary, 10);
}
}  // namespace

namespace {
// grasp draw --friction: one cone per finger, 2K primitive wrenches, the hull edges, and
// the exact verdict in the legend; bad input one line, exit 2.
TEST(Issue12Friction, DrawFrictionCones) {
  const std::string sq = gt::write_temp("sq.txt", "0 0\n1 0\n1 1\n0 1\n");
  const std::string svg = gt::temp_path("f.svg");
  gt::CliResult r = gt::run_cli("draw " + gt::shell_quote(sq) + " --friction 1/2 --finger 0:1/2 --finger 2:1/2 -o " +
                                gt::shell_quote(svg));
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string s = gt::read_file(svg);
  auto count = [&](const std::string& needle) {
    std::size_t n = 0;
    for (std::size_t p = s.find(needle); p != std::string::npos; p = s.find(needle, p + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("class=\"friction-cone\""), 2u);
  EXPECT_EQ(count("class=\"primitive-wrench\""), 4u);
  EXPECT_EQ(count("class=\"hull-edge\""), 12u);  // a tetrahedron: 4 triangles, each edge drawn twice
  EXPECT_NE(s.find("force closure (exact) yes"), std::string::npos);
  EXPECT_NE(s.find("eps^2 = 3/23 exact"), std::string::npos);
  EXPECT_NE(s.find("mu* = 0 (not attained)"), std::string::npos);
  gt::CliResult b = gt::run_cli("draw " + gt::shell_quote(sq) + " --friction 1/2 --finger 0:1/2 -o " + gt::shell_quote(svg + "x"));
  EXPECT_EQ(b.status, 2);
  EXPECT_NE(b.err.find("2..6"), std::string::npos) << b.err;
  EXPECT_EQ(b.err.find('\n'), b.err.size() - 1);
}
}  // namespace

namespace {
// Every path listed under "exactness" ("a", "a[].b") names a key of the output (as
// test_json_output.cpp requires of the other commands), for eval and optimize --friction.
void expect_paths(const nlohmann::json& out) {
  ASSERT_TRUE(out.contains("exactness"));
  int paths = 0;
  for (const char* kind : {"exact", "enclosure", "float"})
    for (const auto& p : out["exactness"][kind]) {
      ++paths;
      const std::string s = p.get<std::string>();
      const auto br = s.find("[].");
      if (br == std::string::npos) {
        EXPECT_TRUE(out.contains(s)) << s;
        continue;
      }
      const std::string arr = s.substr(0, br), key = s.substr(br + 3);
      ASSERT_TRUE(out.contains(arr) && out[arr].is_array() && !out[arr].empty()) << s;
      for (const auto& item : out[arr]) EXPECT_TRUE(item.contains(key)) << s;
    }
  EXPECT_GT(paths, 5);
}
TEST(Issue12Friction, JsonExactnessPathsExist) {
  const std::string sq = gt::write_temp("sq.txt", "0 0\n1 0\n1 1\n0 1\n");
  gt::CliResult e = gt::run_cli("eval " + gt::shell_quote(sq) + " --friction 1/3 --finger 0:1/4 --finger 1:1/2 --finger 2:1/2 --finger 3:1/2 --json");
  ASSERT_EQ(e.status, 0) << e.err;
  expect_paths(nlohmann::json::parse(e.out));
  gt::CliResult o = gt::run_cli("optimize " + gt::shell_quote(sq) + " --friction 1/3 --fingers 2 --json --quiet");
  ASSERT_EQ(o.status, 0) << o.err;
  const auto j = nlohmann::json::parse(o.out);
  expect_paths(j);
  EXPECT_EQ(j["optimum_mu_star_attained"], false);  // two fingers never close without friction
}
}  // namespace

namespace {
// Frictional exactness cases: the contact line exactly on a cone edge (mu* = mu, no closure),
// and 10^-k to either side: exactly one side closes.
TEST(Issue12Friction, FrictionExactnessCases) {
  std::vector<std::pair<std::string, Polygon>> polys;
  for (const auto& [name, v] : std::vector<std::pair<std::string, std::vector<Point>>>{
           {"hexagon_345", gt::hexagon_345()}, {"l_shape", gt::l_shape()}, {"triangle_345", gt::triangle_345()}})
    polys.emplace_back(name, make(v));
  const auto cases = grasp::make_friction_exactness_cases(polys, q(1, 2));
  ASSERT_GE(cases.size(), 14u);
  int exact = 0, float_wrong = 0;
  for (std::size_t t = 0; t < cases.size(); ++t) {
    const auto& c = cases[t];
    const Polygon P = Polygon::from_vertices(c.vertices);
    EXPECT_EQ(fc(P, c.fingers, c.mu), c.force_closure);
    float_wrong += c.float_path != c.force_closure;
    if (c.nudge_exponent == 0) {
      ++exact;
      EXPECT_FALSE(c.force_closure) << c.name;
      const MuStar m = minimal_friction(P, c.fingers);
      ASSERT_TRUE(m.is_rational);
      EXPECT_EQ(m.value, c.mu) << c.name;
      // The six nudged cases that follow: for each k, exactly one of +- closes.
      ASSERT_LE(t + 6, cases.size() - 1);
      for (int k = 0; k < 3; ++k) {
        const auto& plus = cases[t + 1 + 2 * k];
        const auto& minus = cases[t + 2 + 2 * k];
        EXPECT_NE(plus.force_closure, minus.force_closure) << plus.name << " / " << minus.name;
      }
    }
  }
  EXPECT_GE(exact, 2);
  RecordProperty("float_path_wrong", float_wrong);
}

// Three and four fingers: the last finger on a root of an affine determinant where closure
// at mu switches. The claims: no closure exactly on the boundary and mu* = mu there; each
// nudge moves the last finger only, by exactly 10^-k, and exactly one side closes.
TEST(Issue12Friction, FrictionExactnessCasesThreeFourFingers) {
  std::vector<std::pair<std::string, Polygon>> polys;
  for (const auto& [name, v] : std::vector<std::pair<std::string, std::vector<Point>>>{
           {"hexagon_345", gt::hexagon_345()}, {"l_shape", gt::l_shape()}, {"slot", slot()}})
    polys.emplace_back(name, make(v));
  for (int K : {3, 4}) {
    const auto cases = grasp::make_friction_exactness_cases(polys, q(1, 2), K);
    ASSERT_GE(cases.size(), 14u) << K;
    int exact = 0;
    for (std::size_t t = 0; t < cases.size(); ++t) {
      const auto& c = cases[t];
      ASSERT_EQ(c.fingers.size(), static_cast<std::size_t>(K));
      const Polygon P = Polygon::from_vertices(c.vertices);
      EXPECT_EQ(fc(P, c.fingers, c.mu), c.force_closure) << c.name;
      if (c.nudge_exponent != 0) continue;
      ++exact;
      EXPECT_FALSE(c.force_closure) << c.name;
      EXPECT_EQ(c.fingers.back().s, c.boundary_s);
      const MuStar m = minimal_friction(P, c.fingers);
      ASSERT_TRUE(m.is_rational) << c.name;
      EXPECT_EQ(m.value, c.mu) << c.name;
      EXPECT_TRUE(fc(P, c.fingers, c.mu + q(1, 1000000))) << c.name;  // closes just above mu
      ASSERT_LE(t + 6, cases.size() - 1);
      for (int k = 0; k < 3; ++k) {
        const auto& plus = cases[t + 1 + 2 * k];
        const auto& minus = cases[t + 2 + 2 * k];
        EXPECT_NE(plus.force_closure, minus.force_closure) << plus.name << " / " << minus.name;
        Rational d = 1;
        for (int i = 0; i < 10 * (k + 1); ++i) d /= 10;
        EXPECT_EQ(plus.fingers.back().s, c.boundary_s + d) << plus.name;
        EXPECT_EQ(minus.fingers.back().s, c.boundary_s - d) << minus.name;
        for (int j = 0; j + 1 < K; ++j) EXPECT_EQ(plus.fingers[j].s, c.fingers[j].s);
      }
    }
    EXPECT_GE(exact, 2) << K;
  }
  EXPECT_THROW(grasp::make_friction_exactness_cases(polys, q(1, 2), 5), grasp::InputError);
}

// Every shipped frictional case (K = 2, 3, 4) re-verified through the command line:
// `grasp eval CASE.json <eval_args> --json` gives the recorded exact verdict, and mu* = mu
// exactly for the cases on the boundary.
TEST(Issue12Friction, ShippedFrictionCasesVerifiedThroughEval) {
  const std::string base = std::string(GRASP_SOURCE_DIR) + "/datasets/exactness/friction/";
  std::size_t checked = 0;
  for (const std::string sub : {"", "k3/", "k4/"}) {
    std::ifstream idx(base + sub + "index.tsv");
    ASSERT_TRUE(idx.good()) << sub;
    std::string line;
    std::getline(idx, line);
    while (std::getline(idx, line)) {
      const std::string name = line.substr(0, line.find('\t'));
      const std::string file = base + sub + name + ".json";
      const auto j = nlohmann::json::parse(gt::read_file(file));
      CliResult r = run_cli("eval " + shell_quote(file) + " " + j["eval_args"].get<std::string>() + " --json");
      ASSERT_EQ(r.status, 0) << name << "\n" << r.err;
      const auto e = nlohmann::json::parse(r.out);
      EXPECT_EQ(e["force_closure"], j["expected"]["force_closure"]) << name;
      EXPECT_EQ(e["fingers"].size(), j["fingers"].size()) << name;
      if (j["construction"]["nudge"] == "0") {
        EXPECT_EQ(e["mu_star_exact"], j["mu"]) << name;
      }
      ++checked;
    }
  }
  EXPECT_GE(checked, 3 * 84u);
}

// The shipped frictional cases (datasets/exactness/friction, k3/, k4/) are what the generator makes.
TEST(Issue12Friction, ShippedFrictionExactnessCasesRegenerate) {
  for (const auto& [sub, K] : std::vector<std::pair<std::string, int>>{{"", 2}, {"k3/", 3}, {"k4/", 4}}) {
    SCOPED_TRACE(sub);
    const std::string dir = std::string(GRASP_SOURCE_DIR) + "/datasets/exactness/friction/" + sub;
    std::ifstream idx(dir + "index.tsv");
    ASSERT_TRUE(idx.good());
    std::string line;
    std::getline(idx, line);
    std::vector<std::string> names;
    std::string mu;
    while (std::getline(idx, line)) {
      std::istringstream ls(line);
      std::string cname, pname;
      std::getline(ls, cname, '\t');
      std::getline(ls, pname, '\t');
      std::getline(ls, mu, '\t');
      if (names.empty() || names.back() != pname) names.push_back(pname);
    }
    ASSERT_FALSE(names.empty());
    std::vector<std::pair<std::string, Polygon>> polys;
    for (const auto& n : names) polys.emplace_back(n, grasp::load_polygon(std::string(GRASP_SOURCE_DIR) + "/" + n));
    const auto cases = grasp::make_friction_exactness_cases(polys, grasp::parse_rational(mu), K);
    EXPECT_EQ(grasp::friction_exactness_index_tsv(cases), gt::read_file(dir + "index.tsv"));
    for (const auto& c : cases) EXPECT_EQ(grasp::friction_exactness_case_json(c), gt::read_file(dir + c.name + ".json")) << c.name;
  }
}
}  // namespace
