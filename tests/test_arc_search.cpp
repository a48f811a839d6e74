// Issue 11: the branch and bound over boundary arcs. Its bounds never fall below the
// quality of a grasp inside the arcs; it finds the optima that the per-assignment
// search found before it; its results do not depend on the number of threads.
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

#include "cli_util.hpp"
#include "grasp/certify.hpp"
#include "grasp/optimize.hpp"
#include "grasp/result_json.hpp"
#include "optimize/arc_search.hpp"
#include "polygons.hpp"

using namespace grasp;
using namespace grasp::optimizer;

namespace {

// A random canonical grasp: four edges, non-decreasing, none three times, with
// random s; the arcs of a random node around it.
struct Sample {
  Grasp g;
  ArcNode node;
};

Sample random_sample(std::mt19937& rng, std::size_t n) {
  std::uniform_int_distribution<std::size_t> edge(0, n - 1);
  std::uniform_int_distribution<int> num(0, 1000);
  Sample out;
  std::array<std::size_t, 4> e;
  do {
    for (auto& x : e) x = edge(rng);
    std::sort(e.begin(), e.end());
  } while (e[0] == e[2] || e[1] == e[3]);
  for (int j = 0; j < 4; ++j) {
    out.g[j] = Finger{e[j], Rational(num(rng), 1000)};
    std::uniform_int_distribution<std::size_t> lo(0, e[j]), hi(e[j], n - 1);
    out.node.lo[j] = static_cast<std::uint32_t>(lo(rng));
    out.node.hi[j] = static_cast<std::uint32_t>(hi(rng));
  }
  return out;
}

}  // namespace

TEST(Issue11ArcBounds, NeverBelowTheQualityOfAGraspInsideTheArcs) {
  std::mt19937 rng(11);
  int closures = 0;
  for (unsigned seed : {1u, 2u, 3u})
    for (std::size_t n : {8u, 13u, 21u}) {
      const Polygon P = grasp::testing::star_polygon(n, seed);
      const FastPolygon F(P);
      const ArcGeometry W = mw_geometry(F), Fg = mf_geometry(F);
      const double uw = union_bound(W), uf = union_bound(Fg);
      for (int t = 0; t < 60; ++t) {
        const Sample s = random_sample(rng, n);
        const GraspQuality q = evaluate_grasp(P, s.g);
        if (!q.closure.force_closure) continue;
        ++closures;
        const std::array<std::size_t, 4> e{s.g[0].edge, s.g[1].edge, s.g[2].edge, s.g[3].edge};
        for (const auto& [G, U, value] : {std::tuple<const ArcGeometry&, double, double>{W, uw, q.mw.lower()},
                                          std::tuple<const ArcGeometry&, double, double>{Fg, uf, q.mf.lower()}}) {
          const double below = value * (1 - 1e-9);  // floats: a relative margin far above their rounding
          EXPECT_GE(U, below);
          EXPECT_GE(single_bound(G, e), below) << "n " << n << " seed " << seed;
          EXPECT_FALSE(single_refutes(G, e, below));
          ArcNode a = s.node;
          ASSERT_TRUE(normalize(a, 4, 2));  // the grasp's own tuple is inside
          EXPECT_FALSE(ArcMasks(G, below).refutes(a)) << "n " << n << " seed " << seed;
          ArcNode single;
          for (int j = 0; j < 4; ++j) single.lo[j] = single.hi[j] = static_cast<std::uint32_t>(e[j]);
          EXPECT_FALSE(ArcMasks(G, below).refutes(single));
        }
        // the checker's traversal keeps the grasp's assignment at any level below its quality
        for (const char m : {'w', 'f'}) {
          const Rational k = (m == 'w' ? q.mw : q.mf).lower_rational() * Rational(999999, 1000000);
          std::vector<certify::Direction> table;
          for (const W3& d : direction_table())
            table.push_back({Rational(d[0] * 1.001), Rational(d[1] * 1.001), Rational(d[2] * 1.001)});
          const certify::Frontier fr(P, m, k, table);
          ASSERT_EQ(fr.invalid(), "");
          bool kept = false;
          fr.for_each_survivor([&](const std::array<std::size_t, 4>& x) {
            kept = kept || x == e;
            return !kept;
          });
          EXPECT_TRUE(kept) << "metric " << m << " n " << n;
        }
      }
    }
  EXPECT_GT(closures, 30);  // enough grasps were force closure to mean something
}

// tests/data/issue11_old_optima.tsv holds the optima of the search before issue 11
// (commit d958f73), made with that commit's build by
//   for f in datasets/default.txt datasets/shapes/*.txt datasets/paper30/*.txt; do
//     for m in w f; do grasp optimize $f --metric $m --json; done; done
// keeping quality, assignment and sign_pattern.
TEST(Issue11Regression, SameOptimaAsBefore) {
  std::ifstream in(gt::source_path("tests/data/issue11_old_optima.tsv"));
  std::string line;
  int compared = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::string file, metric, value, edges, pattern;
    std::getline(ls, file, '\t');
    std::getline(ls, metric, '\t');
    std::getline(ls, value, '\t');
    std::getline(ls, edges, '\t');
    std::getline(ls, pattern, '\t');
    SCOPED_TRACE(file + " metric " + metric);
    const Polygon P = load_polygon(gt::source_path(file));
    OptimizeOptions o;
    o.metric = metric == "w" ? Metric::W : Metric::F;
    const OptimizeResult r = optimize(P, o);
    const double old = std::stod(value);
    ASSERT_TRUE(r.found);
    EXPECT_NEAR(r.value, old, 1e-9 * old);
    Assignment a;
    std::istringstream es(edges);
    for (auto& x : a.edges) {
      std::string t;
      std::getline(es, t, ',');
      x = std::stoul(t);
    }
    if (!(a == r.assignment)) {  // a tie: the old assignment reaches the same optimum
      const AssignmentOptimum ao = optimize_assignment(P, o.metric, a, pattern == "+" ? 1 : -1);
      EXPECT_NEAR(ao.value, r.value, 1e-9 * old) << "a different assignment that is not tied";
    }
    ++compared;
  }
  EXPECT_EQ(compared, 116);
}

namespace {

// The result as JSON without the timing.
std::string without_seconds(const Polygon& P, const OptimizeResult& r) {
  auto j = to_json(P, r);
  j.erase("seconds");
  return j.dump();
}

std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

}  // namespace

TEST(Issue11Determinism, ThreadsDoNotChangeResultsOrCertificates) {
  for (const auto& [n, m] : {std::pair<std::size_t, Metric>{40, Metric::W}, {30, Metric::F}}) {
    const Polygon P = grasp::testing::star_polygon(n, 7);
    std::string first_json, first_cert;
    for (unsigned threads : {1u, 2u, 4u}) {
      SCOPED_TRACE("threads " + std::to_string(threads));
      OptimizeOptions o;
      o.metric = m;
      o.threads = threads;
      o.certificate_path = gt::temp_path("issue11-threads.cert");
      const OptimizeResult r = optimize(P, o);
      const std::string j = without_seconds(P, r), c = slurp(o.certificate_path);
      if (threads == 1) {
        first_json = j;
        first_cert = c;
        EXPECT_FALSE(c.empty());
      } else {
        EXPECT_EQ(j, first_json);
        EXPECT_EQ(c, first_cert);
      }
    }
  }
}
