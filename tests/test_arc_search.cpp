// Issue 11: the branch and bound over boundary arcs. Its bounds never fall below the
// quality of a grasp inside the arcs; it finds the optima that the per-assignment
// search found before it; its results do not depend on the number of threads.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "cli_util.hpp"
#include "grasp/certify.hpp"
#include "grasp/error.hpp"
#include "grasp/optimize.hpp"
#include "grasp/result_json.hpp"
#include "complex/glfp.hpp"
#include "complex/mf_data.hpp"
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

// Pools are kept between searches (fourteenth session, arc_search.cpp's PoolLease): a
// search on a reused pool gives the same result, and a forked child, whose copy of the
// cache names threads that do not exist there, searches and exits without hanging (it
// would hang joining them at exit if the cache were not dropped in the child).
TEST(Issue11Determinism, ReusedPoolsAndAForkedChild) {
  const Polygon P = grasp::testing::star_polygon(40, 7);
  OptimizeOptions o;
  o.metric = Metric::W;
  o.threads = 2;
  const std::string first = without_seconds(P, optimize(P, o));  // leaves its pool in the cache
  EXPECT_EQ(without_seconds(P, optimize(P, o)), first);           // on the same pool
  const std::atomic<bool> cancel{true};  // a search that ends by an exception drops its pool
  OptimizeOptions c = o;
  c.cancel = &cancel;
  EXPECT_THROW(optimize(P, c), grasp::Cancelled);
  EXPECT_EQ(without_seconds(P, optimize(P, o)), first);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const bool same = without_seconds(P, optimize(P, o)) == first;
    std::exit(same ? 0 : 1);  // static destructors run here
  }
  int status = 0;
  pid_t done = 0;
  for (int i = 0; i < 600 && (done = waitpid(pid, &status, WNOHANG)) == 0; ++i) usleep(100000);
  if (done == 0) {
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    FAIL() << "the forked child hung";
  }
  ASSERT_EQ(done, pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "the child's search differs from the parent's";
}

namespace {

// Random canonical assignments of an n-gon: non-decreasing edges, none three times.
std::vector<std::array<std::size_t, 4>> random_assignments(std::mt19937& rng, std::size_t n, int count) {
  std::uniform_int_distribution<std::size_t> edge(0, n - 1);
  std::vector<std::array<std::size_t, 4>> out;
  while (static_cast<int>(out.size()) < count) {
    std::array<std::size_t, 4> e;
    for (auto& x : e) x = edge(rng);
    std::sort(e.begin(), e.end());
    if (e[0] != e[2] && e[1] != e[3]) out.push_back(e);
  }
  return out;
}

// A synthetic leaf for the search's own tests: the value of an assignment is half its
// hull bound (so every bound of the search holds for it), reported as a finding only
// when it lies strictly above the level (as the M_f leaf's LP does) or also at it.
LeafFn half_bound_leaf(const ArcGeometry& G, bool strict) {
  return [&G, strict](const Assignment& a, double level, std::vector<Finding>& out, LeafCounts& c) {
    const double v = 0.5 * single_bound(G, a.edges);
    ++c.solves;
    c.primal = std::max(c.primal, v);
    if (strict ? v > level : v >= level) out.push_back(Finding{v, a, 1, {}});
  };
}

}  // namespace

// The adversary scan of single_refutes (by columns of an edge's two end wrenches,
// blocks of 16), and its first try of the last refuting normal (HotDirection), decide
// as the hull bound, which scans every facet and every adversary point.
TEST(Issue11ArcBounds, SingleRefutesAgreesWithTheHullBound) {
  std::mt19937 rng(1103);
  std::array<int, 2> decided{}, hot_used{};  // M_w, M_f
  for (std::size_t n : {7u, 13u, 40u, 61u}) {
    const FastPolygon F(grasp::testing::star_polygon(n, 5));
    const std::array<ArcGeometry, 2> geometries{mw_geometry(F), mf_geometry(F)};
    for (int g = 0; g < 2; ++g) {
      HotDirection hot;  // carried along, as a subtree does: the verdicts must not change
      for (const auto& e : random_assignments(rng, n, 150)) {
        const ArcGeometry& G = geometries[g];
        const double b = single_bound(G, e);
        if (!(b > 0) || !std::isfinite(b)) continue;
        ++decided[g];
        EXPECT_TRUE(single_refutes(G, e, b * (1 + 1e-6))) << "n " << n;
        EXPECT_FALSE(single_refutes(G, e, b * (1 - 1e-6))) << "n " << n;
        EXPECT_TRUE(single_refutes(G, e, b * (1 + 1e-6), &hot)) << "n " << n;
        EXPECT_FALSE(single_refutes(G, e, b * (1 - 1e-6), &hot)) << "n " << n;
        hot_used[g] += hot.count > 0;
      }
    }
  }
  EXPECT_GT(decided[0], 100);
  EXPECT_GT(decided[1], 100);
  EXPECT_GT(hot_used[0], 50);  // the hot normal was there to be tried
  EXPECT_GT(hot_used[1], 50);
}

// mf_corner_best is the largest of mf_value at the 16 corners, to the last bit.
TEST(Issue11Search, CornerHintIsTheBestCornerValue) {
  std::mt19937 rng(1104);
  int positive = 0;
  for (std::size_t n : {6u, 17u, 50u}) {
    const Polygon P = grasp::testing::star_polygon(n, 3);
    const complex::MfPolygon M = complex::make_mf_polygon(P, nullptr);
    for (const auto& e : random_assignments(rng, n, 80)) {
      const Assignment A{e};
      const complex::AssignData<double> D = complex::build_double(M, A);
      for (int sigma : {1, -1}) {
        double best = 0;
        for (int m = 0; m < 16; ++m)
          best = std::max(best, complex::mf_value(D, sigma, {double(m & 1), double(m >> 1 & 1), double(m >> 2 & 1),
                                                            double(m >> 3 & 1)}));
        EXPECT_EQ(complex::mf_corner_best(D, sigma), best) << "n " << n << " sigma " << sigma;
        positive += best > 0;
      }
    }
  }
  EXPECT_GT(positive, 20);
}

// A jump to the best value seen must leave the leaves a slack: a leaf that confirms
// only values strictly above its level (the M_f LP) finishes in as many rounds as one
// that confirms the level itself (without the margin it was refuted at the optimum's
// own level and the search stepped on, far below it). Both find the brute-force optimum.
TEST(Issue11Search, AJumpToTheOptimumFinishesWithAStrictLeaf) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const FastPolygon F(grasp::testing::star_polygon(24, seed));
    const ArcGeometry G = mw_geometry(F);
    double brute = 0;
    for (std::size_t a = 0; a < 24; ++a)
      for (std::size_t b = a; b < 24; ++b)
        for (std::size_t c = b; c < 24; ++c)
          for (std::size_t d = c; d < 24; ++d)
            if (a != c && b != d) brute = std::max(brute, 0.5 * single_bound(G, {a, b, c, d}));
    ArcSearchOptions o;
    o.tie = 0;
    const ArcSearchResult strict = arc_search(G, half_bound_leaf(G, true), o);
    const ArcSearchResult weak = arc_search(G, half_bound_leaf(G, false), o);
    EXPECT_EQ(strict.best, brute) << "seed " << seed;
    EXPECT_EQ(weak.best, brute) << "seed " << seed;
    EXPECT_EQ(strict.rounds, weak.rounds) << "seed " << seed;
  }
}

// The local search between rounds ends at a local optimum of its moves: no assignment
// one finger move (up to 3 edges) away has a larger leaf value, and it never loses value.
TEST(Issue11Search, PolishEndsAtALocalOptimum) {
  std::mt19937 rng(1105);
  for (unsigned seed : {4u, 5u}) {
    const std::size_t n = 30;
    const FastPolygon F(grasp::testing::star_polygon(n, seed));
    const ArcGeometry G = mw_geometry(F);
    const LeafFn leaf = half_bound_leaf(G, false);
    int climbed = 0;
    for (const auto& e : random_assignments(rng, n, 20)) {
      const double v0 = 0.5 * single_bound(G, e);
      LeafCounts c;
      const PolishResult r = polish_hint(G, leaf, e, v0, c);
      EXPECT_GE(r.value, v0);
      EXPECT_EQ(r.value, 0.5 * single_bound(G, r.at));
      climbed += r.value > v0;
      ASSERT_LT(r.calls, 512);  // ended by the local optimum, not the budget
      for (int j = 0; j < 4; ++j)
        for (int d = -3; d <= 3; ++d) {
          std::array<std::size_t, 4> x = r.at;
          x[j] = (x[j] + n + d) % n;
          std::sort(x.begin(), x.end());
          if (x[0] == x[2] || x[1] == x[3]) continue;
          EXPECT_LE(0.5 * single_bound(G, x), r.value) << "seed " << seed;
        }
    }
    EXPECT_GT(climbed, 5);
  }
}

// At n = 100 the last rounds have hundreds of subtrees: later ones prune with masks at
// their inherited incumbent's level, and the polish runs between rounds; the result
// must still not depend on the number of threads.
TEST(Issue11Determinism, RemaskedRoundsDoNotDependOnThreads) {
  const Polygon P = grasp::testing::star_polygon(100, 1);
  for (Metric m : {Metric::W, Metric::F}) {
    std::string first;
    for (unsigned threads : {1u, 2u, 4u}) {
      OptimizeOptions o;
      o.metric = m;
      o.threads = threads;
      const std::string j = without_seconds(P, optimize(P, o));
      if (threads == 1)
        first = j;
      else
        EXPECT_EQ(j, first) << "threads " << threads;
    }
  }
}

// With progress on (a terminal), the calling thread watches each round and refreshes
// the line every 250 ms. It used to sleep those 250 ms after every round, however short:
// an interactive run of a 100-gon took 1.8 s instead of 40 ms. It now wakes when the
// round ends: a search of a 30-gon (about ten rounds of a few milliseconds; 2 s with
// the old sleeps) with progress on must take less than two ticks, and give the same result.
TEST(Issue11Progress, WatchingDoesNotDelayRounds) {
  const FastPolygon F(grasp::testing::star_polygon(30, 3));
  const ArcGeometry G = mw_geometry(F);
  ArcSearchOptions o;
  o.tie = 0;
  o.threads = 2;
  const ArcSearchResult plain = arc_search(G, half_bound_leaf(G, false), o);
  o.progress = true;
  const auto t0 = std::chrono::steady_clock::now();
  const ArcSearchResult watched = arc_search(G, half_bound_leaf(G, false), o);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(watched.best, plain.best);
  EXPECT_EQ(watched.nodes, plain.nodes);
  ASSERT_GE(watched.rounds, 4u);
  EXPECT_LT(seconds, 0.5) << watched.rounds << " rounds";
}

// hull_direction's M_f record (issue 11: where the facet's h > 0 it takes the adversary
// of the largest N . w_v, by columns, instead of scanning every adversary): the same
// largest relative violation as the scan of every (facet, adversary) pair.
TEST(Issue11ArcBounds, HullDirectionFindsTheLargestViolation) {
  std::mt19937 rng(1108);
  int found = 0;
  for (std::size_t n : {9u, 31u, 64u}) {
    const FastPolygon F(grasp::testing::star_polygon(n, 6));
    const ArcGeometry G = mf_geometry(F);
    for (const auto& e : random_assignments(rng, n, 120)) {
      const double b = single_bound(G, e);
      if (!(b > 0) || !std::isfinite(b)) continue;
      const double k = b * 1.01;  // refuted: some facet and adversary violate
      double best = 0, chosen = -1;
      W3 p[32];
      int m = 0;
      for (int j = 0; j < 4; ++j) {
        if (j > 0 && e[j] == e[j - 1]) continue;
        for (const W3& w : G.points[e[j]]) p[m++] = w;
      }
      const HullDirection h = hull_direction(G, e, k);
      hull_facets(p, m, [&](const W3& N, double hh, bool flat) {
        for (int side = 0; side < (flat ? 2 : 1); ++side) {
          const W3 M = side ? W3{-N[0], -N[1], -N[2]} : N;
          const double hs = side ? -hh : hh;
          for (std::size_t v = 0; v < G.adversary.size(); ++v) {
            const double t = k * dot(M, G.adversary[v]);
            if (t - hs > best * std::fabs(t)) best = (t - hs) / std::fabs(t);
            if (h.found && M == h.d && long(v) == h.vertex) chosen = (t - hs) / std::fabs(t);
          }
        }
        return true;
      });
      ASSERT_EQ(h.found, best > 0) << "n " << n;
      if (!h.found) continue;
      ++found;
      EXPECT_NEAR(chosen, best, 1e-14 * best) << "n " << n;
    }
  }
  EXPECT_GT(found, 100);
}

// A leaf that throws (out of memory under --max-memory, say) ends the search with its
// error on the calling thread, whichever thread it ran on: no std::terminate from a helper,
// no wait for a subtree that never finishes, no helper left on a round's freed data.
TEST(Issue11Search, ALeafThatThrowsEndsTheSearchWithItsError) {
  const FastPolygon F(grasp::testing::star_polygon(40, 4));
  const ArcGeometry G = mw_geometry(F);
  const LeafFn good = half_bound_leaf(G, false);
  for (unsigned threads : {1u, 2u, 4u})
    for (int when : {1, 7, 40}) {
      std::atomic<int> calls{0};
      const LeafFn leaf = [&](const Assignment& a, double level, std::vector<Finding>& out, LeafCounts& c) {
        if (++calls == when) throw std::runtime_error("leaf failed");
        good(a, level, out, c);
      };
      ArcSearchOptions o;
      o.threads = threads;
      EXPECT_THROW(arc_search(G, leaf, o), std::runtime_error) << "threads " << threads << " call " << when;
    }
}

// ArcMasks::narrow (issue 11, sixth session) keeps every tuple of the node that passes the
// masks: a direction only one arc covers must be covered by that finger's own edge. On
// random nodes of short arcs it narrows some and refutes some (the test is not vacuous).
TEST(Issue11ArcBounds, NarrowKeepsEveryTupleThatPassesTheMasks) {
  std::mt19937 rng(1109);
  int narrowed = 0, refuted = 0, kept = 0;
  for (std::size_t n : {20u, 45u}) {
    const FastPolygon F(grasp::testing::star_polygon(n, 4));
    for (const ArcGeometry& G : {mw_geometry(F), mf_geometry(F)}) {
      for (double fraction : {0.5, 0.7}) {
        const ArcMasks masks(G, union_bound(G) * fraction);
        std::uniform_int_distribution<std::uint32_t> start(0, static_cast<std::uint32_t>(n - 1)), width(0, 5);
        for (int t = 0; t < 400; ++t) {
          ArcNode a;
          for (int j = 0; j < 4; ++j) {
            a.lo[j] = start(rng);
            a.hi[j] = std::min<std::uint32_t>(static_cast<std::uint32_t>(n - 1), a.lo[j] + width(rng));
          }
          std::sort(a.lo.begin(), a.lo.end());
          std::sort(a.hi.begin(), a.hi.end());
          if (!normalize(a, G.k, G.max_per_edge)) continue;
          ArcMasks::Unique u;
          if (masks.classify(a, &u) < 0) continue;  // refuted or single: narrow is not asked
          std::vector<std::array<std::uint32_t, 4>> pass;  // the node's tuples that pass the masks
          for (std::uint32_t e0 = a.lo[0]; e0 <= a.hi[0]; ++e0)
            for (std::uint32_t e1 = std::max(e0, a.lo[1]); e1 <= a.hi[1]; ++e1)
              for (std::uint32_t e2 = std::max(e1, a.lo[2]); e2 <= a.hi[2]; ++e2)
                for (std::uint32_t e3 = std::max(e2, a.lo[3]); e3 <= a.hi[3]; ++e3) {
                  ArcNode s;
                  s.lo = s.hi = {e0, e1, e2, e3};
                  if (normalize(s, G.k, G.max_per_edge) && masks.classify(s) == ArcMasks::kSingle)
                    pass.push_back({e0, e1, e2, e3});
                }
          ArcNode b = a;
          if (!masks.narrow(b, u)) {
            ++refuted;
            EXPECT_TRUE(pass.empty()) << "n " << n << ": a node with " << pass.size() << " passing tuples refuted";
            continue;
          }
          if (b.lo != a.lo || b.hi != a.hi) ++narrowed;
          for (const auto& e : pass) {
            ++kept;
            for (int j = 0; j < 4; ++j)
              EXPECT_TRUE(b.lo[j] <= e[j] && e[j] <= b.hi[j]) << "n " << n << " finger " << j << " edge " << e[j];
          }
        }
      }
    }
  }
  EXPECT_GT(narrowed, 50);
  EXPECT_GT(refuted, 20);
  EXPECT_GT(kept, 100);
}

// level_feasible builds the rows it needs on demand and finds each facet's most violated
// row through K_i(s) . w_v, with a rounding slack (sixth session). It must decide, stop
// at and report exactly what the scan of every prebuilt row did: the old algorithm,
// written out here over level_rows and facet_scales (which read build_double's Kw).
namespace {
complex::LevelTest level_feasible_full_scan(const complex::AssignData<double>& D, int sigma, double k,
                                            const complex::S4& hint) {
  using complex::LpResult;
  using complex::LpStatus;
  using complex::SmallLp;
  const std::array<double, 4> lo{0, 0, 0, 0}, hi{1, 1, 1, 1};
  auto near = [](const complex::S4& s) { return std::array<int, 4>{s[0] >= 0.5, s[1] >= 0.5, s[2] >= 0.5, s[3] >= 0.5}; };
  auto clamp = [](complex::S4 s) {
    for (auto& v : s) v = std::min(1.0, std::max(0.0, v));
    return s;
  };
  const double margin = 1e-12;  // glfp.cpp's kLevelMargin
  complex::LevelTest t;
  std::vector<complex::Aff<double>> rows, sub;
  complex::level_rows(D, sigma, k, complex::facet_scales(D, sigma, hint), rows);
  const std::size_t nv = D.Kw[0].size();
  if (nv > 16) {
    std::vector<char> in(rows.size(), 0);
    auto add_min_rows = [&](const complex::S4& s) {
      bool added = false;
      for (int i = 0; i < 4; ++i) {
        std::size_t arg = 0;
        double mn = std::numeric_limits<double>::infinity();
        for (std::size_t v = 0; v < nv; ++v)
          if (const double f = rows[i * nv + v](s); f < mn) mn = f, arg = i * nv + v;
        if (!in[arg] && mn <= margin) in[arg] = 1, sub.push_back(rows[arg]), added = true;
      }
      return added;
    };
    add_min_rows(hint);
    for (int i = 0; i < 4; ++i) {
      bool any = false;
      for (std::size_t v = 0; v < nv; ++v) any = any || in[i * nv + v];
      if (!any) in[i * nv] = 1, sub.push_back(rows[i * nv]);
    }
    complex::S4 corner = hint;
    for (int round = 0; round < 40; ++round) {
      LpResult<double> lp = SmallLp<double>::solve(sub, lo, hi, near(corner), nullptr, true, margin);
      if (lp.status == LpStatus::Optimal && lp.z <= margin) {
        t.z = lp.z, t.s = lp.s, t.feasible = false;
        return t;
      }
      if (lp.status != LpStatus::Optimal && lp.status != LpStatus::StoppedAbove) break;
      const complex::S4 s = clamp(lp.s);
      if (!add_min_rows(s)) {
        double mn = std::numeric_limits<double>::infinity();
        for (const auto& r : rows) mn = std::min(mn, r(s));
        if (mn > margin) {
          t.z = mn, t.s = s, t.feasible = true;
          return t;
        }
        break;
      }
      corner = s;
    }
  }
  const LpResult<double> lp = SmallLp<double>::solve(rows, lo, hi, near(hint), nullptr, true, margin);
  t.z = lp.z;
  t.s = clamp(lp.s);
  t.feasible = (lp.status == LpStatus::StoppedAbove || lp.status == LpStatus::Optimal) && lp.z > margin;
  return t;
}
}  // namespace

TEST(Issue11Search, LevelTestWithRowsOnDemandIsTheFullScan) {
  std::mt19937 rng(1110);
  std::array<int, 2> verdicts{};  // refuted, feasible
  for (std::size_t n : {6u, 9u, 30u, 77u, 200u}) {  // 2n <= 16 rows per facet and more (blocks of 16 since the fifteenth session)
    const Polygon P = grasp::testing::star_polygon(n, 8);
    const complex::MfPolygon M = complex::make_mf_polygon(P, nullptr);
    for (const auto& e : random_assignments(rng, n, 60)) {
      const Assignment A{e};
      const complex::AssignData<double> D = complex::build_double(M, A);
      complex::AssignData<double> lean;
      complex::build_double(M, A, lean, false);  // no Kw: level_feasible must not read it
      for (auto& f : lean.Kw) std::fill(f.begin(), f.end(), complex::Aff<double>::constant(std::nan("")));
      for (int sigma : {1, -1})
        for (double k : {0.0, 0.05, 0.2, 0.3, 0.45}) {
          const complex::S4 hint{0.5, 0.5, 0.5, 0.5};
          const complex::LevelTest a = complex::level_feasible(lean, M, sigma, k, hint);
          const complex::LevelTest b = level_feasible_full_scan(D, sigma, k, hint);
          ASSERT_EQ(a.feasible, b.feasible) << "n " << n << " k " << k;
          if (n > 8) {  // the row-generation path: the same point and value to the bit
            EXPECT_EQ(a.s, b.s) << "n " << n << " k " << k;
            EXPECT_EQ(a.z, b.z) << "n " << n << " k " << k;
          }
          ++verdicts[a.feasible];
        }
    }
  }
  EXPECT_GT(verdicts[0], 200);
  EXPECT_GT(verdicts[1], 200);
}

// Eighth session: a round's masks read each edge's support in every table direction from
// a table built once per search (fill_support). The table holds exactly the largest
// d . w over the edge's points; a geometry without it is refused, not searched with
// missing bits.
TEST(Issue11ArcBounds, SupportTableIsEachEdgesLargestDotProduct) {
  const Polygon P = grasp::testing::star_polygon(17, 5);
  const FastPolygon F(P);
  for (const ArcGeometry& G : {mw_geometry(F), mf_geometry(F)}) {
    const std::size_t D = G.dirs.size();
    ASSERT_EQ(G.support.size(), G.points.size() * D);
    for (std::size_t e = 0; e < G.points.size(); ++e)
      for (std::size_t i = 0; i < D; i += 7) {
        double h = -std::numeric_limits<double>::infinity();
        for (const W3& w : G.points[e]) h = std::max(h, dot(G.dirs[i], w));
        EXPECT_EQ(G.support[e * D + i], h) << "edge " << e << " direction " << i;
      }
    ArcGeometry bare = G;
    bare.support.clear();
    EXPECT_THROW(ArcMasks(bare, union_bound(G) / 2), std::logic_error);
    EXPECT_THROW(union_bound(bare), std::logic_error);
  }
}

// Fifteenth session: each adversary block's bound (with room for rounding) only skips
// blocks without a column above t. The verdict is a scan's, to the last bit: at t equal to
// the largest column value (strictly above: none), one ulp below it (one), and around it.
TEST(Issue11ArcBounds, AdversaryBlockBoundsKeepTheScansVerdict) {
  std::mt19937_64 rng(15);
  std::normal_distribution<double> g(0, 1);
  int checked = 0, skipped_blocks_possible = 0;
  for (std::size_t n : {5u, 16u, 40u, 97u, 200u}) {
    const FastPolygon F(grasp::testing::star_polygon(n, 7));
    const ArcGeometry G = mf_geometry(F);
    const ArcGeometry::Columns& c = G.adversary_columns;
    ASSERT_EQ(c.block.size() * ArcGeometry::Columns::kBlock, c.x.size());
    std::size_t hot = 0;
    for (int t = 0; t < 400; ++t) {
      W3 N{g(rng), g(rng), g(rng)};
      if (t % 4 == 1) N[2] *= 1e-9;  // nearly horizontal normals, and tiny or huge ones
      if (t % 4 == 2) N = {N[0] * 1e-150, N[1] * 1e-150, N[2] * 1e-150};
      if (t % 4 == 3) N = {N[0] * 1e150, N[1] * 1e150, N[2]};
      const double* z = N[2] >= 0 ? c.zmax.data() : c.zmin.data();
      double top = -std::numeric_limits<double>::infinity();
      for (std::size_t j = 0; j < c.x.size(); ++j) top = std::max(top, N[0] * c.x[j] + N[1] * c.y[j] + N[2] * z[j]);
      if (!(top > 0)) continue;
      for (const double at : {top, std::nextafter(top, 0.0), std::nextafter(top, std::numeric_limits<double>::infinity()), top * (1 - 1e-12), top * 0.5, top * 0.999}) {
        bool scan = false;
        for (std::size_t j = 0; j < c.x.size(); ++j) scan = scan || N[0] * c.x[j] + N[1] * c.y[j] + N[2] * z[j] > at;
        hot = rng() % (c.block.size() + 1);  // any block first (past the end: from 0)
        EXPECT_EQ(some_column_above(c, N, at, hot), scan) << "n " << n << " t " << at << " top " << top;
        ++checked;
      }
      skipped_blocks_possible += c.block.size() > 1;
    }
  }
  EXPECT_GT(checked, 5000);
  EXPECT_GT(skipped_blocks_possible, 1000);
  // Blocks of one column repeated: the bound is the column's own value, to the bit, so a
  // bound without its room (or with room of the wrong sign) would skip at t one ulp below.
  for (int t = 0; t < 2000; ++t) {
    ArcGeometry::Columns c;
    for (int b = 0; b < 2; ++b) {
      const double x = g(rng), y = g(rng), z0 = g(rng), z1 = z0 + std::fabs(g(rng));
      for (std::size_t j = 0; j < ArcGeometry::Columns::kBlock; ++j) c.x.push_back(x), c.y.push_back(y), c.zmin.push_back(z0), c.zmax.push_back(z1);
      c.block.push_back({x, x, y, y, z0, z1, std::fabs(x), std::fabs(y), std::max(std::fabs(z0), std::fabs(z1))});
    }
    c.count = c.x.size();
    const W3 N{g(rng), g(rng), g(rng)};
    const double* z = N[2] >= 0 ? c.zmax.data() : c.zmin.data();
    const double top = std::max(N[0] * c.x[0] + N[1] * c.y[0] + N[2] * z[0], N[0] * c.x[16] + N[1] * c.y[16] + N[2] * z[16]);
    if (!(top > 0)) continue;
    std::size_t hot = t % 2;
    EXPECT_TRUE(some_column_above(c, N, std::nextafter(top, 0.0), hot)) << top;
    EXPECT_FALSE(some_column_above(c, N, top, hot)) << top;
    ++checked;
  }
  EXPECT_GT(checked, 5800);
}

// Fifteenth session: level_feasible's scans compute u . w block by block and leave out a
// block only when its bound (with room for rounding) is below the best so far less the
// margin. Against computing every value: the same largest value to the bit, the same
// values where computed, and every value of a block left out below best - margin; with
// the largest point repeated in other blocks (they must be computed) and margins of 0.
TEST(Issue11Search, BlockValuesLeaveOutOnlyBlocksBelowTheCut) {
  std::mt19937_64 rng(16);
  std::normal_distribution<double> g(0, 1);
  int left_out = 0, ties = 0;
  for (int t = 0; t < 3000; ++t) {
    const std::size_t n = 1 + rng() % 120;
    std::vector<std::array<double, 3>> w(n);
    for (auto& x : w) x = {g(rng), g(rng), g(rng) * (t % 3 ? 1 : 1e-9)};
    const std::size_t B = complex::MfPolygon::kWdBlock;
    if (t % 7 == 0)  // whole blocks of one point: a block's bound is then its value, to the bit
      for (std::size_t v = 0; v < n; ++v) w[v] = w[v / B * B];
    const std::array<double, 3> u{g(rng), g(rng), t % 5 ? g(rng) : 0.0};
    std::vector<double> ref(n);
    double top = -std::numeric_limits<double>::infinity();
    std::size_t at = 0;
    for (std::size_t v = 0; v < n; ++v) {
      ref[v] = u[0] * w[v][0] + u[1] * w[v][1] + u[2] * w[v][2];
      if (ref[v] > top) top = ref[v], at = v;
    }
    if (t % 2 && t % 7 == 0)  // whole blocks of the largest point
      for (std::size_t b = rng() % 3; b * B < n; b += 1 + rng() % 3)
        for (std::size_t v = b * B; v < std::min(n, b * B + B); ++v) w[v] = w[at], ref[v] = top, ++ties;
    else if (t % 2)  // the largest point again, in other blocks
      for (std::size_t v = 0; v < n; v += 1 + rng() % 40) w[v] = w[at], ref[v] = top, ++ties;
    const double margin = t % 4 == 0 ? 0.0 : std::fabs(top) * std::pow(10.0, -double(rng() % 14));
    std::vector<double> val;
    std::vector<char> done;
    const double best = complex::block_values(u, w, complex::wd_block_bounds(w), margin, val, done);
    ASSERT_EQ(best, *std::max_element(ref.begin(), ref.end())) << t;
    for (std::size_t v = 0; v < n; ++v) {
      if (done[v / complex::MfPolygon::kWdBlock]) {
        EXPECT_EQ(val[v], ref[v]) << t << " " << v;
      } else {
        EXPECT_LT(ref[v], best - margin) << t << " " << v;
        ++left_out;
      }
    }
  }
  EXPECT_GT(left_out, 20000);  // (blocks were left out)
  EXPECT_GT(ties, 1000);
}
