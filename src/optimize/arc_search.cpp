#include "optimize/arc_search.hpp"

#include "grasp/error.hpp"
#include "grasp/mf.hpp"

#include <pthread.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <limits>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace grasp::optimizer {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// May decide: whether an edge's bit is set (it reaches the direction's half-space).
// Set a little early, so that float rounding can only weaken a refutation.
constexpr double kMaskMargin = 1e-9;
// May decide: whether a single assignment's hull bound refutes the prune level (the
// bound must fall below the level by this relative margin).
constexpr double kHullMargin = 1e-9;
// May decide (floats, search only): whether single_refutes tries the last refuting normal
// first (HotDirection): only where the level exceeds this fraction of the points' size, so
// that the rounding of the support (1e-16 of that size) stays far below kHullMargin.
constexpr double kHotLevel = 1e-4;
// The levels of the rounds: each is this fraction of the previous one.
constexpr double kLevelStep = 0.9;
// While nothing has been seen at all and the level is below kEmptyFastBelow U, the levels
// fall faster (a sliver's optimum can be 1e-20 of the bound U). Above it the normal step:
// a level far below the optimum makes the leaves slower (the frictional box search).
constexpr double kEmptyLevelStep = 0.5;
constexpr double kEmptyFastBelow = 1e-2;
// May decide: that no grasp exists (the optimizer then reports an internal error): the
// level fell below this fraction of U, near the double range's end.
constexpr double kGiveUpFraction = 1e-290;
// The next level is the best value seen (minus the tie) instead of a step down when the
// best value is at least this fraction of the step: a round there surely finishes.
constexpr double kJumpRatio = 0.95;
// Where the last two rounds visited at least kModelNodes nodes each, the jump rule uses
// their growth instead: a round at level L costs about L^-alpha nodes (alpha from the two
// rounds), and a jump to `lower` is taken when it costs at most twice a step down: a step
// that does not finish costs at least one more round at or below the step's level.
constexpr std::size_t kModelNodes = 1000;
constexpr double kJumpCostRatio = 2;
// At most this many jumps in a row: a float hint the leaves cannot confirm (a sliver's
// corner value, say) would otherwise be jumped to for ever; the frictional leaves,
// accurate to a relative 1e-7, need a few.
constexpr int kMaxJumps = 3;
// May decide (floats, search only): how far below the best value seen (relative) a jump
// puts the next level, at least: the leaves confirm a value only with a positive slack
// (an LP at exactly the optimum's level is infeasible), so a jump to the optimum itself
// would be refuted and the search would step on, far below it.
constexpr double kJumpMargin = 1e-9;
// Subtrees of the parallel traversal: the nodes at this split depth (a fixed set, so
// that the result does not depend on the number of threads).
constexpr int kSubtreeDepth = 12;
// A subtree prunes at the best value of the subtrees that precede it by a lag, the wave:
// T / kWaveDivisor of a round's T subtrees, clamped to [kMinWave, kMaxWave] (a function of
// T, so a deterministic incumbent: every thread count sees the same). Only the search's
// speed: a longer lag makes the incumbent staler, a shorter one makes threads wait for a
// large subtree before theirs (star(100), M_w, 2 threads: the last round's waits 0.3 ms of
// its 4.2 at 32, none at 96; with 96 for every T, star(30) M_w on one thread took 12 %
// longer, its few subtrees pruning without an incumbent; docs/PERFORMANCE.md, eleventh
// session).
constexpr std::size_t kWaveDivisor = 8, kMinWave = 32, kMaxWave = 96;
// A subtree whose inherited incumbent lies above the round's level prunes with masks at
// a higher level: the round's level times (1 + kRemaskGain)^m, the largest such level
// not above the incumbent's prune level, m <= kRemaskSteps (a fixed grid, so that the
// masks a subtree uses do not depend on the number of threads; at most kRemaskSteps + 1
// mask tables per round, each built once, on first use).
constexpr double kRemaskGain = 0.005;
constexpr int kRemaskSteps = 64;
// Between rounds, the best grasp seen is improved by a local search over assignments
// (one finger moved by up to kPolishReach edges, first improvement, at most kPolishCalls
// leaf calls): a better hint makes the next round's level nearer the optimum, where a
// round costs fewest nodes. Search only: the rounds alone prove the optimum.
constexpr int kPolishReach = 3;
constexpr int kPolishCalls = 512;
// How long a thread that waits for work (a helper between jobs, the calling thread for the
// helpers' last subtrees, a subtree for its wave's incumbent) spins before it blocks
// (speed only: every wait still ends on its own condition).
constexpr int kSpinMicros = 200;
// A helper between jobs spins longer: the serial steps between two rounds (the masks, the
// subtree list, the polish: up to ~0.7 ms at n = 100) outlast kSpinMicros, and a helper
// that blocked there was seen to wake up to 2 ms late, its round run on one thread.
constexpr int kIdleSpinMicros = 2000;
// A round whose previous round visited fewer nodes than this runs on the calling thread
// alone (speed only: the rounds' results do not depend on the number of threads). At
// n = 100 such rounds take under 0.15 ms, less than handing them out costs.
constexpr std::size_t kSerialRoundNodes = 600;

}  // namespace

bool normalize(ArcNode& a, int k, int max_per_edge) {
  for (int j = 1; j < k; ++j) a.lo[j] = std::max(a.lo[j], a.lo[j - 1]);
  for (int j = k - 2; j >= 0; --j) a.hi[j] = std::min(a.hi[j], a.hi[j + 1]);
  for (int j = 0; j < k; ++j)
    if (a.lo[j] > a.hi[j]) return false;
  if (!is_single(a, k)) return true;
  int run = 1;
  for (int j = 1; j < k; ++j) {
    run = a.lo[j] == a.lo[j - 1] ? run + 1 : 1;
    if (run > max_per_edge) return false;
  }
  return true;
}

std::vector<W3> direction_table(std::size_t count) {
  std::vector<W3> d(count);
  const double golden = M_PI * (3 - std::sqrt(5.0));
  for (std::size_t i = 0; i < count; ++i) {
    const double z = 1 - 2 * (i + 0.5) / count, r = std::sqrt(1 - z * z), phi = i * golden;
    d[i] = {r * std::cos(phi), r * std::sin(phi), z};
  }
  return d;
}

std::size_t certificate_direction_count(std::size_t n) {
  return n <= 40 ? 256 : n <= 64 ? 512 : n <= 128 ? 1024 : n <= 256 ? 2048 : 4096;
}

namespace {

int gather_points(const ArcGeometry& G, const std::array<std::size_t, 4>& e, W3* p) {
  int m = 0;
  for (int j = 0; j < G.k; ++j) {
    if (j > 0 && e[j] == e[j - 1]) continue;  // the same edge's points once
    for (const W3& w : G.points[e[j]]) p[m++] = w;
  }
  return m;
}

}  // namespace

void fill_support(ArcGeometry& G) {
  const std::size_t D = G.dirs.size();
  G.support.assign(G.points.size() * D, -kInf);
  for (std::size_t e = 0; e < G.points.size(); ++e)
    for (std::size_t i = 0; i < D; ++i) {
      double h = -kInf;
      for (const W3& w : G.points[e]) h = std::max(h, dot(G.dirs[i], w));
      G.support[e * D + i] = h;
    }
}

ArcGeometry mw_geometry(const FastPolygon& F) {
  ArcGeometry G;
  G.points.resize(F.n);
  for (std::size_t e = 0; e < F.n; ++e) G.points[e] = {F.wrench(e, 0), F.wrench(e, 1)};
  G.dirs = direction_table();
  G.tau.assign(G.dirs.size(), 1.0);  // unit directions: the ball of radius level
  fill_support(G);
  return G;
}

ArcGeometry mf_geometry(const FastPolygon& F) {
  ArcGeometry G;
  G.points.resize(F.n);
  for (std::size_t e = 0; e < F.n; ++e) G.points[e] = {F.wrench(e, 0), F.wrench(e, 1)};
  G.dirs = direction_table();
  G.tau.resize(G.dirs.size());
  for (std::size_t i = 0; i < G.dirs.size(); ++i) {
    double t = -kInf;
    for (const W3& q : F.adversary) t = std::max(t, dot(G.dirs[i], q));
    G.tau[i] = t;
  }
  G.adversary = F.adversary;
  auto& c = G.adversary_columns;
  for (std::size_t v = 0; v < G.adversary.size(); ++v) {
    const W3& q = G.adversary[v];
    const bool pair = v + 1 < G.adversary.size() && G.adversary[v + 1][0] == q[0] && G.adversary[v + 1][1] == q[1];
    const double z2 = pair ? G.adversary[v + 1][2] : q[2];
    c.x.push_back(q[0]);
    c.y.push_back(q[1]);
    c.zmax.push_back(std::max(q[2], z2));
    c.zmin.push_back(std::min(q[2], z2));
    c.vmax.push_back(q[2] >= z2 ? v : v + 1);
    c.vmin.push_back(q[2] <= z2 ? v : v + 1);
    v += pair;
  }
  c.count = c.x.size();
  while (c.x.size() % ArcGeometry::Columns::kBlock) {
    c.x.push_back(0);
    c.y.push_back(0);
    c.zmax.push_back(0);
    c.zmin.push_back(0);
  }
  for (std::size_t lo = 0; lo < c.x.size(); lo += ArcGeometry::Columns::kBlock) {
    complex::PointBox& b = c.block.emplace_back(complex::kEmptyBox);
    for (std::size_t j = lo; j < lo + ArcGeometry::Columns::kBlock; ++j)  // a column: its two end points
      complex::box_add(b, {c.x[j], c.y[j], c.zmin[j]}), complex::box_add(b, {c.x[j], c.y[j], c.zmax[j]});
  }
  fill_support(G);
  return G;
}

double single_bound(const ArcGeometry& G, const std::array<std::size_t, 4>& edges) {
  W3 p[32];
  const int m = gather_points(G, edges, p);
  double best = kInf;
  bool any = false;
  hull_facets(p, m, [&](const W3& N, double h, bool) {
    any = true;
    if (G.adversary.empty()) {
      best = std::min(best, std::max(h, 0.0));
    } else if (!(h > 0)) {  // the origin is not inside
      best = 0;
    } else {  // every -k w_v in the hull: k max_v (N . -w_v) <= h
      double t = -kInf;
      for (const W3& q : G.adversary) t = std::max(t, dot(N, q));
      if (t > 0) best = std::min(best, h / t);
    }
    return true;
  });
  return any ? best : 0.0;
}

// Whether some adversary column has N . w > t (ArcGeometry::Columns, padded with zero
// columns to whole blocks: t > 0 here, so a zero column is never above it), block by
// block from block `hot` on (speed only: the block that refuted last is likeliest to
// refute again); sets `hot` to the refuting block. AVX2 where the CPU has it.
__attribute__((target_clones("avx2", "default"))) bool some_column_above(const ArcGeometry::Columns& c, const W3& N,
                                                                          double t, std::size_t& hot) {
  constexpr std::size_t B = ArcGeometry::Columns::kBlock;
  const std::size_t nb = c.x.size() / B;
  if (hot >= nb) hot = 0;  // from another polygon's geometry
  const double* z = N[2] >= 0 ? c.zmax.data() : c.zmin.data();
  const double* x = c.x.data();
  const double* y = c.y.data();
  const double n0 = N[0], n1 = N[1], n2 = N[2];
  for (std::size_t b0 = 0; b0 < nb; ++b0) {
    const std::size_t b = hot + b0 < nb ? hot + b0 : hot + b0 - nb, lo = b * B;
    // the block's bound (at least every column's value as computed) not above t: no column is
    if (complex::box_bound(c.block[b], N) <= t) continue;
    int above = 0;
    for (std::size_t j = 0; j < B; ++j) above |= n0 * x[lo + j] + n1 * y[lo + j] + n2 * z[lo + j] > t;
    if (above) return hot = b, true;
  }
  return false;
}

bool single_refutes(const ArcGeometry& G, const std::array<std::size_t, 4>& edges, double level, HotDirection* hot) {
  W3 p[32];
  const int m = gather_points(G, edges, p);
  const double k = level * (1 - kHullMargin);
  thread_local std::size_t shared_block = 0;  // without `hot`: the adversary block that refuted last
  std::size_t& block = hot ? hot->block : shared_block;
  // N refutes: its support below k (M_w), or <= 0, or below k times an adversary's N . w_v
  auto refutes = [&](const W3& N, double h) {
    if (G.adversary.empty()) return h < k;
    return !(h > 0) || some_column_above(G.adversary_columns, N, h / k, block);
  };
  if (hot && hot->count > 0) {
    double size = 0;
    for (int q = 0; q < m; ++q) size = std::max(size, std::fabs(p[q][0]) + std::fabs(p[q][1]) + std::fabs(p[q][2]));
    if (k > kHotLevel * size) {
      const int tries = G.adversary.empty() ? hot->count : 1;
      for (int i = 0; i < tries; ++i) {
        double h = -std::numeric_limits<double>::infinity();
        for (int q = 0; q < m; ++q) h = std::max(h, dot(hot->n[i], p[q]));
        if (refutes(hot->n[i], h)) {
          hot->touch(i);
          return true;
        }
      }
    }
  }
  bool any = false, refuted = false;
  hull_facets(p, m, [&](const W3& N, double h, bool) {
    any = true;
    if (!refutes(N, h)) return true;
    refuted = true;
    if (hot) hot->push(N);
    return false;
  });
  return refuted || !any;
}

HullDirection hull_direction(const ArcGeometry& G, const std::array<std::size_t, 4>& edges, double k) {
  W3 p[32];
  const int m = gather_points(G, edges, p);
  HullDirection out;
  double best = 0;  // the largest relative violation
  auto facet = [&](const W3& N, double h) {
    if (G.adversary.empty()) {
      if (k - h > best * k) best = (k - h) / k, out = {true, N, -1};
      return;
    }
    if (h > 0) {
      // a violation needs t > h > 0, and (t - h) / t grows with t: the adversary of the
      // largest N . w_v (the first of its value, as the loop below finds it) decides
      const ArcGeometry::Columns& c = G.adversary_columns;
      const double* z = N[2] >= 0 ? c.zmax.data() : c.zmin.data();
      double top = -kInf;
      std::size_t at = 0;
      for (std::size_t j = 0; j < c.count; ++j) {
        const double d = N[0] * c.x[j] + N[1] * c.y[j] + N[2] * z[j];
        if (d > top) top = d, at = j;
      }
      const std::size_t v = N[2] > 0 ? c.vmax[at] : N[2] < 0 ? c.vmin[at] : std::min(c.vmax[at], c.vmin[at]);
      const double t = k * top;
      if (t - h > best * std::fabs(t)) best = (t - h) / std::fabs(t), out = {true, N, long(v)};
      return;
    }
    for (std::size_t v = 0; v < G.adversary.size(); ++v) {
      const double t = k * dot(N, G.adversary[v]);
      if (t - h > best * std::fabs(t)) best = (t - h) / std::fabs(t), out = {true, N, long(v)};
    }
  };
  hull_facets(p, m, [&](const W3& N, double h, bool flat) {
    facet(N, h);
    // a flat set (no interior: quality 0) is supported from both sides; either may refute
    if (flat) facet(W3{-N[0], -N[1], -N[2]}, -h);
    return true;
  });
  return out;
}

double union_bound(const ArcGeometry& G) {
  const std::size_t D = G.dirs.size();
  if (G.support.size() != G.points.size() * D) throw std::logic_error("union_bound: the geometry has no support table (fill_support)");
  double u = kInf;
  for (std::size_t i = 0; i < D; ++i) {
    if (!(G.tau[i] > 0)) continue;
    double h = -kInf;
    for (std::size_t e = 0; e < G.points.size(); ++e) h = std::max(h, G.support[e * D + i]);
    u = std::min(u, std::max(h, 0.0) / G.tau[i]);
  }
  return u;
}

ArcMasks::ArcMasks(const ArcGeometry& G, double level) : k_(G.k) {
  const std::size_t n = G.points.size();
  Mask unused;  // bits past the table: never a refutation
  for (std::size_t i = G.dirs.size(); i < std::size_t(kMaskBits); ++i) unused.w[i / 64] |= std::uint64_t(1) << (i % 64);
  std::vector<Mask> base(n, unused);
  const std::size_t D = G.dirs.size();
  if (G.support.size() != n * D) throw std::logic_error("ArcMasks: the geometry has no support table (fill_support)");
  std::vector<double> thr(D);  // bit i of edge e: support >= thr (every bit where tau <= 0)
  for (std::size_t i = 0; i < D; ++i) thr[i] = G.tau[i] > 0 ? level * G.tau[i] * (1 - kMaskMargin) : -kInf;
  for (std::size_t e = 0; e < n; ++e) {
    const double* h = &G.support[e * D];
    for (std::size_t i = 0; i < D; ++i) base[e].w[i / 64] |= std::uint64_t(!(h[i] < thr[i])) << (i % 64);
  }
  table_.push_back(std::move(base));
  for (std::size_t len = 2; len <= n; len *= 2) {
    const std::vector<Mask>& prev = table_.back();
    std::vector<Mask> next(n - len + 1);
    for (std::size_t e = 0; e + len <= n; ++e) {
      next[e] = prev[e];
      next[e] |= prev[e + len / 2];
    }
    table_.push_back(std::move(next));
  }
}

Mask ArcMasks::range(std::uint32_t lo, std::uint32_t hi) const {
  const std::uint32_t len = hi - lo + 1;
  const int l = 31 - __builtin_clz(len);
  Mask m = table_[l][lo];
  m |= table_[l][hi + 1 - (1u << l)];
  return m;
}

bool ArcMasks::refutes(const ArcNode& a) const {
  Mask m;
  for (int j = 0; j < k_; ++j) m |= range(a.lo[j], a.hi[j]);
  return !m.full();
}

namespace {

std::pair<ArcNode, ArcNode> split(const ArcNode& a, int j) {
  const std::uint32_t mid = a.lo[j] + (a.hi[j] - a.lo[j]) / 2;
  ArcNode low = a, high = a;
  low.hi[j] = mid;
  high.lo[j] = mid + 1;
  return {low, high};
}

ArcNode root_node(const ArcGeometry& G) {
  ArcNode r;
  for (int j = 0; j < G.k; ++j) {
    r.lo[j] = 0;
    r.hi[j] = static_cast<std::uint32_t>(G.points.size() - 1);
  }
  return r;
}

std::array<std::size_t, 4> edges_of(const ArcNode& a) {
  return {a.lo[0], a.lo[1], a.lo[2], a.lo[3]};
}

// ArcMasks::classify on the arcs' masks: arc j's mask is the OR of *p[2j] and *p[2j+1]
// (two sparse-table entries; an arc past k points twice at an empty mask). Word by
// word, with no scratch masks: most nodes are refuted by the first pass alone (the OR of
// every arc misses a bit), and only a survivor counts, per arc, the bits no other arc
// covers. AVX2 and popcnt where the CPU has them (dispatched at load time), the generic
// code elsewhere. A file-local function: clang cannot link a call from another translation
// unit to a target_clones member.
__attribute__((target_clones("arch=x86-64-v3", "popcnt", "default"))) int classify_masks(
    const std::array<const Mask*, 8>& p, int k_, const ArcNode& a, ArcMasks::Unique* u) {
  std::uint64_t every = ~std::uint64_t(0);  // the bits every word of the arcs' OR has
  for (int i = 0; i < kMaskWords; ++i)
    every &= p[0]->w[i] | p[1]->w[i] | p[2]->w[i] | p[3]->w[i] | p[4]->w[i] | p[5]->w[i] | p[6]->w[i] | p[7]->w[i];
  if (every != ~std::uint64_t(0)) return ArcMasks::kRefuted;
  if (is_single(a, k_)) return ArcMasks::kSingle;
  std::array<long, 4> unique{};
  for (int i = 0; i < kMaskWords; ++i) {
    const std::uint64_t q0 = p[0]->w[i] | p[1]->w[i], q1 = p[2]->w[i] | p[3]->w[i], q2 = p[4]->w[i] | p[5]->w[i],
                        q3 = p[6]->w[i] | p[7]->w[i];
    const std::uint64_t u0 = q0 & ~(q1 | q2 | q3), u1 = q1 & ~(q0 | q2 | q3), u2 = q2 & ~(q0 | q1 | q3),
                        u3 = q3 & ~(q0 | q1 | q2);
    unique[0] += __builtin_popcountll(u0);
    unique[1] += __builtin_popcountll(u1);
    unique[2] += __builtin_popcountll(u2);
    unique[3] += __builtin_popcountll(u3);
    if (u) u->w[0][i] = u0, u->w[1][i] = u1, u->w[2][i] = u2, u->w[3][i] = u3;
  }
  int best = -1;
  long best_score = -1;
  for (int j = 0; j < k_; ++j) {
    if (a.lo[j] == a.hi[j]) continue;
    const long score = unique[j] * (1L << 32) + (a.hi[j] - a.lo[j]);
    if (score > best_score) {
      best_score = score;
      best = j;
    }
  }
  return best;
}

const Mask kEmptyMask{};

}  // namespace

int ArcMasks::classify(const ArcNode& a, Unique* unique) const {
  std::array<const Mask*, 8> p;
  for (int j = 0; j < 4; ++j) {
    if (j >= k_) {
      p[2 * j] = p[2 * j + 1] = &kEmptyMask;
      continue;
    }
    const std::uint32_t lo = a.lo[j], hi = a.hi[j], len = hi - lo + 1;
    const int l = 31 - __builtin_clz(len);
    p[2 * j] = &table_[l][lo];
    p[2 * j + 1] = &table_[l][hi + 1 - (1u << l)];
  }
  return classify_masks(p, k_, a, unique);
}

bool ArcMasks::narrow(ArcNode& a, const Unique& u) const {
  for (int j = 0; j < k_; ++j) {
    if (a.lo[j] == a.hi[j] || a.hi[j] - a.lo[j] >= kNarrowMaxArc) continue;
    std::array<int, kMaskWords> at;  // the words where arc j has bits of its own
    int words = 0;
    for (int i = 0; i < kMaskWords; ++i)
      if (u.w[j][i]) at[words++] = i;
    if (!words) continue;
    const std::vector<Mask>& edge = table_[0];
    auto holds = [&](std::uint32_t e) {
      for (int x = 0; x < words; ++x)
        if (u.w[j][at[x]] & ~edge[e].w[at[x]]) return false;
      return true;
    };
    std::uint32_t lo = a.lo[j], hi = a.hi[j];
    while (lo <= hi && !holds(lo)) ++lo;
    if (lo > hi) return false;
    while (!holds(hi)) --hi;
    a.lo[j] = lo;
    a.hi[j] = hi;
  }
  return true;
}

namespace {

// Depth-first over one subtree; f(node) for every surviving single assignment.
template <class F>
std::size_t traverse(const ArcMasks& masks, const ArcGeometry& G, const ArcNode& top, F&& f) {
  std::size_t nodes = 0;
  std::vector<ArcNode> stack{top};
  while (!stack.empty()) {
    ArcNode a = stack.back();
    stack.pop_back();
    if (!normalize(a, G.k, G.max_per_edge)) continue;
    ++nodes;
    ArcMasks::Unique u;
    int c = masks.classify(a, &u);
    for (;;) {  // narrowed nodes are normalized and classified again, until narrowing stops
      if (c < 0) break;
      const ArcNode before = a;
      if (!masks.narrow(a, u)) c = ArcMasks::kRefuted;
      else if (a.lo == before.lo && a.hi == before.hi) break;
      else if (!normalize(a, G.k, G.max_per_edge)) c = ArcMasks::kRefuted;
      else c = masks.classify(a, &u);
    }
    if (c == ArcMasks::kRefuted) continue;
    if (c == ArcMasks::kSingle) {
      f(a);
      continue;
    }
    const auto [low, high] = split(a, c);
    stack.push_back(high);
    stack.push_back(low);
  }
  return nodes;
}

// The subtrees: the nodes of the first kSubtreeDepth split levels that survive, in
// depth-first order (single assignments reached earlier are subtrees of their own).
std::vector<ArcNode> subtrees(const ArcMasks& masks, const ArcGeometry& G) {
  std::vector<ArcNode> out;
  std::vector<std::pair<ArcNode, int>> stack{{root_node(G), 0}};
  while (!stack.empty()) {
    auto [a, d] = stack.back();
    stack.pop_back();
    if (!normalize(a, G.k, G.max_per_edge)) continue;
    const int c = masks.classify(a);
    if (c == ArcMasks::kRefuted) continue;
    if (d == kSubtreeDepth || c == ArcMasks::kSingle) {
      out.push_back(a);
      continue;
    }
    const auto [low, high] = split(a, c);
    stack.push_back({high, d + 1});
    stack.push_back({low, d + 1});
  }
  return out;
}

struct SubtreeResult {
  std::vector<Finding> findings;
  std::size_t nodes = 0, singles = 0, hull_pruned = 0;
  LeafCounts leaf;
  double best = 0;
  std::array<std::size_t, 4> hint_at{};  // the assignment of leaf.primal (the best hint)
};

}  // namespace

PolishResult polish_hint(const ArcGeometry& G, const LeafFn& leaf, const std::array<std::size_t, 4>& start, double value,
                         LeafCounts& counts) {
  const long n = static_cast<long>(G.points.size());
  PolishResult r{value, start, 0};
  for (bool improved = true; improved && r.calls < kPolishCalls;) {
    improved = false;
    for (int j = 0; j < G.k && !improved && r.calls < kPolishCalls; ++j)
      for (int d = -kPolishReach; d <= kPolishReach && !improved && r.calls < kPolishCalls; ++d) {
        if (d == 0) continue;
        std::array<std::size_t, 4> e = r.at;
        e[j] = static_cast<std::size_t>(((static_cast<long>(e[j]) + d) % n + n) % n);
        for (int x = 1; x < G.k; ++x)  // insertion sort of at most four edges
          for (int y = x; y > 0 && e[y] < e[y - 1]; --y) std::swap(e[y], e[y - 1]);
        ArcNode a;
        for (int q = 0; q < G.k; ++q) a.lo[q] = a.hi[q] = static_cast<std::uint32_t>(e[q]);
        if (e == r.at || !normalize(a, G.k, G.max_per_edge) || single_refutes(G, e, r.value)) continue;
        ++r.calls;
        std::vector<Finding> found;
        LeafCounts c;
        leaf(Assignment{e}, r.value, found, c);
        counts.solves += c.solves;
        counts.refuted += c.refuted;
        double v = c.primal;
        for (const Finding& f : found) v = std::max(v, f.value);
        if (v > r.value) {
          r.value = v;
          r.at = e;
          improved = true;
        }
      }
  }
  if (std::getenv("GRASP_DEBUG_ROUNDS"))
    std::fprintf(stderr, "polish: %zu %zu %zu %zu -> %.9g after %d calls\n", r.at[0], r.at[1], r.at[2], r.at[3], r.value,
                 r.calls);
  return r;
}

namespace {

// Spins until pred() holds or kSpinMicros have passed; returns pred(). Waking a thread
// blocked on a condition variable takes up to half a millisecond on the 2-core machine of
// docs/PERFORMANCE.md, about a tenth of a round at n = 100: a helper offered the next job
// (or a caller waiting for a helper's last subtree) within kSpinMicros picks it up at
// once. Only then do the waits block.
template <class Pred>
bool spin_until(Pred pred, int micros = kSpinMicros) {
  if (pred()) return true;
  const auto until = std::chrono::steady_clock::now() + std::chrono::microseconds(micros);
  for (;;) {
    for (int j = 0; j < 64; ++j) {
      if (pred()) return true;
#if defined(__x86_64__) || defined(__i386__)
      __builtin_ia32_pause();
#endif
    }
    if (std::chrono::steady_clock::now() > until) return pred();
  }
}

// The search's threads, started once per search. run(f) offers f to every helper;
// close() then withdraws the offer from helpers that have not picked it up yet (the
// calling thread has done all the work: a helper woken late has nothing to do, and
// waking one can take half a millisecond here) and waits for those that did;
// wait_all() waits until every helper has run f (the progress mode, where the calling
// thread only watches, calling watch() every `period` meanwhile).
class Pool {
 public:
  explicit Pool(unsigned helpers) {
    try {
      for (unsigned i = 0; i < helpers; ++i) threads_.emplace_back([this] { loop(); });
    } catch (...) {  // no thread left (--max-memory): stop those started, report it
      stop();
      throw;
    }
  }
  ~Pool() { stop(); }
  std::size_t helpers() const { return threads_.size(); }
  void run(const std::function<void()>& f) {
    {
      std::lock_guard<std::mutex> lock(mu_);
      job_ = &f;
      open_ = true;
      ran_ = 0;
      ++generation_;
    }
    cv_.notify_all();
  }
  // run(f), f on the calling thread too, then close(). If the calling thread's f throws,
  // abandon() first stops the work being handed out (so that helpers finish soon), the
  // helpers are waited for (their own errors dropped), and the error goes on.
  void share(const std::function<void()>& f, const std::function<void()>& abandon) {
    run(f);
    try {
      f();
    } catch (...) {
      abandon();
      try {
        close();
      } catch (...) {
      }
      throw;
    }
    close();
  }
  // Both rethrow, on the calling thread, the first exception a helper's job threw.
  void close() {
    {
      std::lock_guard<std::mutex> lock(mu_);
      open_ = false;
    }
    spin_until([&] { return active_.load(std::memory_order_acquire) == 0; });
    std::unique_lock<std::mutex> lock(mu_);
    done_.wait(lock, [&] { return active_ == 0; });
    rethrow(lock);
  }
  void wait_all(const std::function<void()>& watch, std::chrono::milliseconds period) {
    std::unique_lock<std::mutex> lock(mu_);
    while (!done_.wait_for(lock, period, [&] { return ran_ == threads_.size(); })) {
      lock.unlock();
      watch();
      lock.lock();
    }
    open_ = false;
    rethrow(lock);
  }

 private:
  void loop() {
    std::size_t seen = 0;
    for (;;) {
      const std::function<void()>* job;
      spin_until([&] { return quit_.load(std::memory_order_acquire) || generation_.load(std::memory_order_acquire) != seen; },
                 kIdleSpinMicros);
      {
        std::unique_lock<std::mutex> lock(mu_);
        cv_.wait(lock, [&] { return quit_ || generation_ != seen; });
        if (quit_) return;
        seen = generation_;
        if (!open_) continue;
        ++active_;
        job = job_;
      }
      std::exception_ptr error;
      try {
        (*job)();
      } catch (...) {  // out of memory, say: reported by close() on the calling thread
        error = std::current_exception();
      }
      std::lock_guard<std::mutex> lock(mu_);
      if (error && !error_) error_ = error;
      --active_;
      ++ran_;
      done_.notify_all();
    }
  }
  void rethrow(std::unique_lock<std::mutex>&) {
    if (!error_) return;
    std::exception_ptr e = error_;
    error_ = nullptr;
    std::rethrow_exception(e);
  }
  void stop() {
    {
      std::lock_guard<std::mutex> lock(mu_);
      quit_ = true;
    }
    cv_.notify_all();
    for (auto& t : threads_) t.join();
    threads_.clear();
  }
  std::vector<std::thread> threads_;
  std::mutex mu_;
  std::condition_variable cv_, done_;
  const std::function<void()>* job_ = nullptr;
  // written under mu_; atomic so that spin_until may read them without it
  std::atomic<std::size_t> generation_{0}, active_{0};
  std::size_t ran_ = 0;
  bool open_ = false;
  std::atomic<bool> quit_{false};
  std::exception_ptr error_;
};

// Idle pools are kept for the next search (fourteenth session). A new thread first runs
// 0.45 - 1.3 ms after it is started on the 2-core VM of docs/PERFORMANCE.md (once more
// than 2 ms), as long as the serial first rounds at n = 100 last: the helper then missed
// the first parallel rounds, and two threads gave 1.45x (bimodal, 8.3 or 9.0 ms). A search
// leases a cached pool with exactly its number of helpers, or starts one, and gives it
// back when it ends; idle helpers block (after kIdleSpinMicros), using no CPU. At most
// kCachedPools pools are kept. A forked child drops the parent's pools (their threads do
// not exist there) without joining them.
constexpr std::size_t kCachedPools = 4;
class PoolLease {
 public:
  explicit PoolLease(unsigned helpers) {
    std::call_once(fork_handler_, [] { pthread_atfork(&lock_cache, &unlock_cache, &forget_cache); });
    {
      std::lock_guard<std::mutex> lock(cache_mu());
      auto& c = cache();
      for (auto it = c.begin(); it != c.end(); ++it)
        if ((*it)->helpers() == helpers) {
          pool_ = std::move(*it);
          c.erase(it);
          break;
        }
    }
    if (!pool_) pool_ = std::make_unique<Pool>(helpers);
  }
  // A search that ends by an exception does not give its pool back (its helpers are
  // joined here, as before the cache): only pools of finished searches are reused.
  ~PoolLease() {
    std::unique_ptr<Pool> drop;  // joined outside the lock
    std::lock_guard<std::mutex> lock(cache_mu());
    if (std::uncaught_exceptions() == exceptions_ && cache().size() < kCachedPools) cache().push_back(std::move(pool_));
    else drop = std::move(pool_);
  }
  PoolLease(const PoolLease&) = delete;
  PoolLease& operator=(const PoolLease&) = delete;
  Pool& operator*() { return *pool_; }

 private:
  static std::mutex& cache_mu() {
    static std::mutex m;
    return m;
  }
  static std::vector<std::unique_ptr<Pool>>& cache() {
    static std::vector<std::unique_ptr<Pool>> c;
    return c;
  }
  static void lock_cache() { cache_mu().lock(); }
  static void unlock_cache() { cache_mu().unlock(); }
  static void forget_cache() {
    for (auto& p : cache()) (void)p.release();  // leaked: joining threads of the parent would hang
    cache().clear();
    cache_mu().unlock();
  }
  static inline std::once_flag fork_handler_;
  std::unique_ptr<Pool> pool_;
  const int exceptions_ = std::uncaught_exceptions();
};

class Progress {
 public:
  Progress(bool on, std::string label) : on_(on && isatty(2)), label_(std::move(label)) {}
  ~Progress() {
    if (shown_) std::fprintf(stderr, "\r\033[K");
  }
  void show(std::size_t round, double level, double upper, std::size_t done, std::size_t total, std::size_t nodes,
            double best) {
    if (!on_) return;
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    if (t < 2) return;
    std::fprintf(stderr,
                 "\r\033[K%s: round %zu (level %.6g, upper bound %.6g): %zu of %zu subtrees, %zu nodes, incumbent "
                 "%.9g, %.1f s",
                 label_.c_str(), round, level, upper, done, total, nodes, best, t);
    std::fflush(stderr);
    shown_ = true;
  }

 private:
  bool on_, shown_ = false;
  std::string label_;
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
};

}  // namespace

void for_each_surviving_single(const ArcMasks& masks, const ArcGeometry& G,
                               const std::function<void(const Assignment&)>& f) {
  traverse(masks, G, root_node(G), [&](const ArcNode& a) { f(Assignment{edges_of(a)}); });
}

namespace {
// The helper threads of a search with `threads` threads (0: every core): all but the
// calling thread, or all of them with progress, where the calling thread only watches.
unsigned search_helpers(unsigned threads, bool progress) {
  const unsigned t = threads ? threads : std::max(1u, std::thread::hardware_concurrency());
  return progress ? t : t - 1;
}
}  // namespace

ArcSearchResult arc_search(const ArcGeometry& G, const LeafFn& leaf, const ArcSearchOptions& o) {
  ArcSearchResult out;
  if (G.points.size() < 2) return out;
  Progress progress(o.progress, o.label);
  const double U = union_bound(G);
  if (!(U > 0)) return out;
  double level = U, upper = U, lower = 0;  // lower: the best grasp value seen (a hint)
  int jumps = 0;                            // jumps to `lower` in a row, this round's included
  double prev_level = 0;                    // the previous round's level and nodes (the cost model)
  std::size_t prev_nodes = 0;
  PoolLease lease(search_helpers(o.threads, o.progress));
  Pool& pool = *lease;
  for (;;) {
    ++out.rounds;
    const ArcMasks masks(G, level);
    struct MaskSlot {
      std::once_flag once;
      std::unique_ptr<ArcMasks> masks;
    };
    std::vector<MaskSlot> slots(kRemaskSteps + 1);
    auto masks_at = [&](double prune) -> const ArcMasks& {
      if (!(prune > level)) return masks;
      const int m = static_cast<int>(std::min<double>(kRemaskSteps, std::floor(std::log(prune / level) / std::log1p(kRemaskGain))));
      if (m <= 0) return masks;
      std::call_once(slots[m].once, [&] { slots[m].masks = std::make_unique<ArcMasks>(G, level * std::pow(1 + kRemaskGain, m)); });
      return *slots[m].masks;
    };
    const std::vector<ArcNode> tops = subtrees(masks, G);
    const std::size_t T = tops.size();
    std::vector<SubtreeResult> res(T);
    const std::size_t wave = std::clamp<std::size_t>(T / kWaveDivisor, kMinWave, kMaxWave);
    // Subtree t prunes at the best value of the subtrees before t - wave (or the level):
    // known when it starts, the same for every number of threads.
    std::mutex mu;
    std::condition_variable cv;
    std::vector<char> finished(T, 0);
    std::vector<double> prefix_best(T + 1, 0);  // prefix_best[m]: best of subtrees < m
    std::atomic<std::size_t> prefix{0};         // subtrees < prefix are finished (written under mu)
    std::atomic<std::size_t> next{0}, nodes{0};
    // aborted: a subtree threw (out of memory, say): the others stop, and nobody waits
    // for the subtree that will never finish
    std::atomic<bool> aborted{false};
    auto stop = [&] {
      return aborted.load(std::memory_order_relaxed) || (o.cancel && o.cancel->load(std::memory_order_relaxed));
    };
    auto work = [&] {
      for (std::size_t t; (t = next.fetch_add(1)) < T;) try {
        double inherited = 0;
        if (t >= wave && !stop()) {
          // prefix_best[m] is written before prefix passes m, and never again: once prefix
          // is seen past t - wave, no lock is needed to read it
          if (!spin_until([&] { return prefix.load(std::memory_order_acquire) > t - wave || aborted.load(); })) {
            std::unique_lock<std::mutex> lock(mu);
            cv.wait(lock, [&] { return prefix > t - wave || aborted.load(); });
          }
          if (prefix.load(std::memory_order_acquire) > t - wave) inherited = prefix_best[t - wave + 1];
        }
        SubtreeResult r;  // filled here, stored when done (neighbours in res are other threads')
        HotDirection hot;  // per subtree: its singles come in a fixed order
        if (!stop()) r.nodes = traverse(masks_at(inherited * (1 - o.tie)), G, tops[t], [&](const ArcNode& a) {
          if (stop()) return;
          ++r.singles;
          const std::array<std::size_t, 4> e = edges_of(a);
          const double p = std::max(level, std::max(inherited, r.best) * (1 - o.tie));
          if (single_refutes(G, e, p, &hot)) {
            ++r.hull_pruned;
            return;
          }
          const std::size_t before = r.findings.size();
          const double hint = r.leaf.primal;
          r.leaf.known = std::max({lower, inherited, r.best});  // hints below it are not needed
          leaf(Assignment{e}, p, r.findings, r.leaf);
          for (std::size_t q = before; q < r.findings.size(); ++q) r.best = std::max(r.best, r.findings[q].value);
          if (r.leaf.primal > hint) r.hint_at = e;
        });
        nodes.fetch_add(r.nodes, std::memory_order_relaxed);
        {
          std::lock_guard<std::mutex> lock(mu);
          res[t] = std::move(r);
          finished[t] = 1;
          for (std::size_t m = prefix.load(std::memory_order_relaxed); m < T && finished[m];) {
            prefix_best[m + 1] = std::max(prefix_best[m], res[m].best);
            prefix.store(++m, std::memory_order_release);
          }
        }
        cv.notify_all();
      } catch (...) {
        {
          std::lock_guard<std::mutex> lock(mu);
          aborted = true;
        }
        cv.notify_all();
        throw;
      }
    };
    const std::function<void()> job = work;
    if (o.progress) {
      pool.run(job);
      const auto watch = [&] {
        std::size_t done;
        {
          std::lock_guard<std::mutex> lock(mu);
          done = prefix;
        }
        progress.show(out.rounds, level, upper, done, T, out.nodes + nodes.load(), std::max(lower, prefix_best[done]));
      };
      watch();
      pool.wait_all(watch, std::chrono::milliseconds(250));  // wakes when the round ends, not on the next tick
    } else if (prev_nodes < kSerialRoundNodes) {
      work();  // a small round (the previous one was): this thread alone, no helper's wake-up
    } else {
      pool.share(job, [&] { next.store(T); });  // helpers are done with the round's data before it goes
    }
    if (stop()) throw Cancelled();

    double q = 0, hint = 0;
    std::array<std::size_t, 4> hint_at{};
    const std::size_t nodes_before = out.nodes;
    out.last_singles = out.last_hull_pruned = 0;
    for (const SubtreeResult& r : res) {
      if (r.leaf.primal > hint) hint = r.leaf.primal, hint_at = r.hint_at;
      out.nodes += r.nodes;
      out.singles += r.singles;
      out.hull_pruned += r.hull_pruned;
      out.last_singles += r.singles;
      out.last_hull_pruned += r.hull_pruned;
      out.leaf.solves += r.leaf.solves;
      out.leaf.refuted += r.leaf.refuted;
      out.leaf.primal = std::max(out.leaf.primal, r.leaf.primal);
      q = std::max(q, r.best);
    }
    const bool done = q >= level && level <= q * (1 - o.tie);
    // a better hint from the round's best grasp (when the round does not finish)
    if (!done && hint > 0 && hint >= lower) out.leaf.primal = std::max(out.leaf.primal, polish_hint(G, leaf, hint_at, hint, out.leaf).value);
    lower = std::max({lower, q, out.leaf.primal});
    progress.show(out.rounds, level, upper, T, T, out.nodes, lower);
    if (std::getenv("GRASP_DEBUG_ROUNDS"))
      std::fprintf(stderr, "round %zu level %.9g: %zu subtrees, %zu nodes, %zu singles, %zu hull-pruned, q %.9g, lower %.9g, %.3f s cpu\n",
                   out.rounds, level, T, out.nodes, out.last_singles, out.last_hull_pruned, q, lower,
                   double(std::clock()) / CLOCKS_PER_SEC);
    // Every tuple of quality >= level survived the masks and its hull bound, and reached
    // the leaf at a prune level no higher than its quality: so q >= level means q is
    // the optimum (with its near ties when level <= q (1 - tie)), and q < level means no
    // tuple reaches level.
    if (done) {
      out.best = q;
      for (SubtreeResult& r : res)
        for (Finding& f : r.findings)
          if (f.value >= q * (1 - o.tie)) out.near.push_back(std::move(f));
      return out;
    }
    if (q < level) upper = level;
    // Next: just below the best value seen when that is not far below a step down (one
    // more round then finishes), else one step down.
    const double step = level * (lower > 0 || level > U * kEmptyFastBelow ? kLevelStep : kEmptyLevelStep);
    const double jump = std::min(lower, level) * (1 - std::max(o.tie, kJumpMargin));
    // The jump must make progress: a float hint the leaves cannot confirm (a sliver's
    // corner value, say) would otherwise repeat the same level for ever (with tie 0).
    // Jumps that did not finish the search are repeated at most kMaxJumps times in a row.
    const std::size_t round_nodes = out.nodes - nodes_before;
    double ratio = kJumpRatio;
    if (prev_nodes >= kModelNodes && round_nodes > prev_nodes && prev_level > level) {
      const double alpha = std::log(double(round_nodes) / double(prev_nodes)) / std::log(prev_level / level);
      ratio = std::pow(kJumpCostRatio, -1 / alpha);
    }
    prev_level = level;
    prev_nodes = round_nodes;
    const bool take = lower >= step * ratio && jump < level && jumps < kMaxJumps;
    jumps = take ? jumps + 1 : 0;
    level = take ? jump : step;
    // A value some grasp is known to reach exactly (the frictional two-finger seeds): the
    // next round goes straight below it. A round below the optimum still finds the optimum
    // (every grasp above its level), so this costs at most that round's extra work, and it
    // skips the rounds that step down through levels whose leaves cannot decide (a sliver's
    // capped leaves).
    const double known = o.known_value ? o.known_value() : 0;
    if (known > 0 && known * (1 - std::max(o.tie, kJumpMargin)) < level) level = known * (1 - std::max(o.tie, kJumpMargin));
    if (!(level > U * kGiveUpFraction)) return out;  // nothing anywhere: no grasp at all
  }
}

}  // namespace grasp::optimizer
