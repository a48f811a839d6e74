// Issue 12: the eps_mu-optimal K-finger frictional grasp (grasp optimize --friction).
#include <cmath>
#include <functional>

#include <nlohmann/json.hpp>

#include "grasp/friction.hpp"
#include "grasp/friction_optimize.hpp"
#include "grasp/optimize.hpp"
#include "friction_testutil.hpp"
#include "test_util.hpp"

namespace {

using namespace gt;

Polygon make(const std::vector<Point>& v) { return Polygon::from_vertices(v); }
std::vector<Point> slot() { return pts({{0, 0}, {3, 0}, {3, 2}, {2, 2}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}); }

grasp::FrictionOptimizeResult opt(const Polygon& P, const Rational& mu, int K) {
  grasp::FrictionOptimizeOptions o;
  o.mu = mu;
  o.fingers = K;
  return grasp::optimize_friction(P, o);
}

TEST(Issue12Friction, OptimumAtLeastDenseDiscrete) {
  for (const auto& shape : {hexagon_345(), l_shape(), triangle_345()}) {
    Polygon P = make(shape);
    for (int K : {2, 3}) {
      const auto r = opt(P, q(1, 2), K);
      ASSERT_TRUE(r.found);
      ASSERT_TRUE(r.quality.force_closure);
      const double d = discrete_best(P, 0.5, K, K == 2 ? 16 : 6);
      ASSERT_GT(d, 0);
      EXPECT_GE(r.quality.eps.upper(), d * (1 - 1e-12)) << "K = " << K;
      // The reported rational fingers are at least as good as the search value (the snap to
      // simpler rationals never loses), and close to it.
      EXPECT_GE(r.quality.eps.upper(), r.float_value * (1 - 1e-12));
      EXPECT_NEAR(r.quality.eps.mid(), r.float_value, 1e-6 * r.float_value);
      EXPECT_LT(r.leaf_boxes, 100000u);
      // The search's float upper bound is above the grasp it reports and above every
      // discrete grasp.
      EXPECT_GE(r.upper_bound, r.quality.eps.mid() * (1 - 1e-12));
      EXPECT_GE(r.upper_bound, d * (1 - 1e-12));
      if (P.rational_normal()) {
        EXPECT_TRUE(r.quality.exact);
      }
    }
  }
}

// Frictionless with four fingers the frictional optimum is the M_w optimum.
TEST(Issue12Friction, FrictionlessFourFingerOptimumIsMw) {
  for (const auto& shape : {hexagon_345(), l_shape(), unit_square()}) {
    Polygon P = make(shape);
    const auto r = opt(P, q(0), 4);
    grasp::OptimizeOptions o;
    o.metric = grasp::Metric::W;
    const auto w = grasp::optimize(P, o);
    ASSERT_TRUE(r.found);
    // The M_w optimum is certified: the frictional search cannot exceed it, and reaches it
    // within its documented relative tolerance.
    EXPECT_LE(r.quality.eps.lower(), w.value * (1 + 1e-9));
    EXPECT_GE(r.quality.eps.upper(), w.value * (1 - r.rel_tolerance));
  }
}

// More friction or one more finger never makes the optimum worse (a third finger may
// sit on the second: the same hull).
TEST(Issue12Friction, OptimumMonotoneInMuAndFingers) {
  Polygon P = make(hexagon_345());
  const double a = opt(P, q(1, 5), 2).quality.eps.mid(), b = opt(P, q(1), 2).quality.eps.mid();
  const double c = opt(P, q(1, 5), 3).quality.eps.mid();
  EXPECT_GE(b, a * (1 - 1e-9));
  EXPECT_GE(c, a * (1 - 1e-9));
  EXPECT_GT(a, 0);
}

// Frictionless with fewer than four fingers nothing can close: answered at once.
TEST(Issue12Friction, FrictionlessFewFingersNoGrasp) {
  Polygon P = make(hexagon_345());
  for (int K : {2, 3}) {
    const auto r = opt(P, q(0), K);
    EXPECT_FALSE(r.found);
    EXPECT_LT(r.seconds, 1.0);
  }
}

TEST(Issue12Friction, OptimizeCliJsonAndBadInput) {
  const std::string sq = write_temp("sq.txt", "0 0\n1 0\n1 1\n0 1\n");
  CliResult r = run_cli("optimize " + shell_quote(sq) + " --friction 1/2 --fingers 2 --json --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["fingers"].size(), 2u);
  EXPECT_GT(j["quality"].get<double>(), 0);
  EXPECT_EQ(j["force_closure"], true);
  EXPECT_TRUE(j["fingers"][0].contains("point"));
  auto expect_error = [&](const std::string& args, const std::string& sub) {
    CliResult e = run_cli("optimize " + shell_quote(sq) + " " + args);
    EXPECT_EQ(e.status, 2) << args << "\n" << e.err;
    EXPECT_EQ(e.err.rfind("grasp optimize: error: ", 0), 0u) << e.err;
    EXPECT_NE(e.err.find(sub), std::string::npos) << e.err;
    EXPECT_EQ(e.err.find('\n'), e.err.size() - 1) << e.err;
  };
  expect_error("--friction 1/2 --fingers 5", "2..4");
  expect_error("--friction 1/2 --fingers 1", "2..4");
  expect_error("--friction 1/2 --fingers 4 --objective mustar", "--fingers 2 or 3");
  expect_error("--friction -1 --fingers 3", ">= 0");
  expect_error("--friction x --fingers 3", "--friction");
  expect_error("--fingers 3", "need --friction");
}

}  // namespace

namespace {
using grasp::least_friction_two_fingers;

// Triangle (0,0),(4,0),(0,3): n_0 = (0,1), n_1 = (-3,-4)/5, n_2 = (1,0). Pair (0,1): the
// targets n_0 and -n_1 = (3,4)/5 make cos(gamma) = 4/5, so tan(gamma/2) = (1 - 4/5)/(3/5) =
// 1/3, along the bisector (1,3), which joins edge 0 to edge 1 (from (x,0), x < 4). Pair
// (1,2): cos = 3/5, tan = 1/2; pair (0,2): 90 degrees, tan = 1. Least: 1/3.
TEST(Issue12Friction, LeastFrictionTriangleHand) {
  Polygon P = make(triangle_345());
  const auto lf = least_friction_two_fingers(P);
  ASSERT_TRUE(lf.found);
  ASSERT_TRUE(lf.value.is_rational);
  EXPECT_EQ(lf.value.value, q(1, 3));
  EXPECT_TRUE(lf.squeeze);
  ASSERT_TRUE(lf.fingers_exact);
  const auto m = grasp::minimal_friction(P, lf.fingers);
  ASSERT_TRUE(m.is_rational);
  EXPECT_EQ(m.value, q(1, 3));  // the grasp reported reaches the infimum
}

// Opposite parallel edges (square, slot): 0. The least-friction value is never above any
// grasp's mu* (a grid of grasps), and the reported grasp reaches it (exact fingers) or is
// just above it (irrational slope).
TEST(Issue12Friction, LeastFrictionAgainstGrid) {
  for (const auto& shape : {unit_square(), slot(), hexagon_345(), l_shape(), quad_irrational(), triangle_345()}) {
    Polygon P = make(shape);
    const auto lf = least_friction_two_fingers(P);
    ASSERT_TRUE(lf.found);
    const auto own = grasp::minimal_friction(P, lf.fingers);
    ASSERT_FALSE(own.infinite);
    if (lf.fingers_exact) {
      ASSERT_TRUE(lf.value.is_rational);
      ASSERT_TRUE(own.is_rational);
      EXPECT_EQ(own.value, lf.value.value);
    } else {
      EXPECT_GE(own.approx, lf.value.approx * (1 - 1e-12));
      EXPECT_NEAR(own.approx, lf.value.approx, 1e-6);
    }
    const int g = 8;
    for (std::size_t i = 0; i < shape.size(); ++i)
      for (std::size_t j = i + 1; j < shape.size(); ++j)
        for (int a = 0; a <= g; ++a)
          for (int b = 0; b <= g; ++b) {
            const auto m = grasp::minimal_friction(P, {Finger{i, q(a, g)}, Finger{j, q(b, g)}});
            if (m.infinite) continue;
            if (lf.value.is_rational && m.is_rational) {
              EXPECT_LE(lf.value.value, m.value);
            } else {
              EXPECT_LE(lf.value.approx, m.approx * (1 + 1e-12) + 1e-15);
            }
          }
  }
  EXPECT_EQ(least_friction_two_fingers(make(unit_square())).value.value, 0);
  EXPECT_EQ(least_friction_two_fingers(make(slot())).value.value, 0);
}

TEST(Issue12Friction, LeastFrictionIrrationalAndCli) {
  Polygon P = make(quad_irrational());
  const auto lf = least_friction_two_fingers(P);
  ASSERT_TRUE(lf.found);
  if (!lf.value.is_rational) {
    ASSERT_EQ(lf.value.polynomial.size(), 3u);
    auto ev = [&](const Rational& x) {
      Rational r = 0;
      for (const auto& c : lf.value.polynomial) r = r * x + Rational(c);
      return r;
    };
    EXPECT_LT(sgn(ev(lf.value.lo)) * sgn(ev(lf.value.hi)), 0);
  }
  const std::string tri = write_temp("tri.txt", "0 0\n4 0\n0 3\n");
  CliResult r = run_cli("optimize " + shell_quote(tri) + " --objective mustar --fingers 2 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["mu_star_exact"], "1/3");
  EXPECT_EQ(j["closure_at_infimum"], false);
  EXPECT_EQ(j["fingers_mu_star_exact"], "1/3");
  CliResult k4 = run_cli("optimize " + shell_quote(tri) + " --objective mustar --fingers 4");
  EXPECT_EQ(k4.status, 2);  // --fingers 3 is Issue12Mustar3.*
}
}  // namespace
