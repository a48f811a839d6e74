// Issue 12: the eps_mu-optimal K-finger frictional grasp (grasp optimize --friction).
#include <cmath>
#include <functional>

#include <nlohmann/json.hpp>

#include "grasp/friction.hpp"
#include "grasp/friction_optimize.hpp"
#include "grasp/optimize.hpp"
#include "test_util.hpp"

namespace {

using namespace gt;

Polygon make(const std::vector<Point>& v) { return Polygon::from_vertices(v); }

grasp::FrictionOptimizeResult opt(const Polygon& P, const Rational& mu, int K) {
  grasp::FrictionOptimizeOptions o;
  o.mu = mu;
  o.fingers = K;
  return grasp::optimize_friction(P, o);
}

// The best float eps_mu over every canonical edge tuple with s on a grid of step 1/g.
double discrete_best(const Polygon& P, double mu, int K, int g) {
  const std::size_t n = P.size();
  double best = 0;
  std::vector<Finger> f(K);
  std::vector<std::size_t> e(K, 0);
  std::function<void(int, std::size_t)> edges = [&](int j, std::size_t from) {
    if (j == K) {
      std::vector<int> s(K, 0);
      for (;;) {
        for (int i = 0; i < K; ++i) f[i] = Finger{e[i], q(s[i], g)};
        best = std::max(best, grasp::friction_eps_double(P, f, mu));
        int i = 0;
        while (i < K && ++s[i] > g) s[i++] = 0;
        if (i == K) break;
      }
      return;
    }
    for (std::size_t x = from; x < n; ++x) {
      e[j] = x;
      edges(j + 1, x);
    }
  };
  edges(0, 0);
  return best;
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
