#include "optimize/arc_search.hpp"

#include "grasp/error.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <limits>
#include <mutex>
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
// At most this many jumps in a row: a float hint the leaves cannot confirm (a sliver's
// corner value, say) would otherwise be jumped to for ever; the frictional leaves,
// accurate to a relative 1e-7, need a few.
constexpr int kMaxJumps = 3;
// Subtrees of the parallel traversal: the nodes at this split depth (a fixed set, so
// that the result does not depend on the number of threads).
constexpr int kSubtreeDepth = 12;
// A subtree prunes at the best value of the subtrees that precede it by this many (a
// deterministic incumbent: every thread count sees the same).
constexpr std::size_t kWave = 32;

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

std::size_t certificate_direction_count(std::size_t n) { return n <= 64 ? 512 : n <= 128 ? 1024 : 2048; }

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

ArcGeometry mw_geometry(const FastPolygon& F) {
  ArcGeometry G;
  G.points.resize(F.n);
  for (std::size_t e = 0; e < F.n; ++e) G.points[e] = {F.wrench(e, 0), F.wrench(e, 1)};
  G.dirs = direction_table();
  G.tau.assign(G.dirs.size(), 1.0);  // unit directions: the ball of radius level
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

bool single_refutes(const ArcGeometry& G, const std::array<std::size_t, 4>& edges, double level) {
  W3 p[32];
  const int m = gather_points(G, edges, p);
  const double k = level * (1 - kHullMargin);
  thread_local std::size_t hot = 0;  // the adversary that refuted last: tried first (speed only)
  bool any = false, refuted = false;
  hull_facets(p, m, [&](const W3& N, double h, bool) {
    any = true;
    if (G.adversary.empty()) return !(refuted = h < k);
    if (!(h > 0)) return !(refuted = true);
    const std::size_t na = G.adversary.size(), start = hot < na ? hot : 0;
    const double hk = h / k;
    for (std::size_t v = start; v < na; ++v)
      if (dot(N, G.adversary[v]) > hk) return hot = v, !(refuted = true);
    for (std::size_t v = 0; v < start; ++v)
      if (dot(N, G.adversary[v]) > hk) return hot = v, !(refuted = true);
    return true;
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
  double u = kInf;
  for (std::size_t i = 0; i < G.dirs.size(); ++i) {
    if (!(G.tau[i] > 0)) continue;
    double h = -kInf;
    for (const auto& pts : G.points)
      for (const W3& w : pts) h = std::max(h, dot(G.dirs[i], w));
    u = std::min(u, std::max(h, 0.0) / G.tau[i]);
  }
  return u;
}

ArcMasks::ArcMasks(const ArcGeometry& G, double level) : k_(G.k) {
  const std::size_t n = G.points.size();
  Mask unused;  // bits past the table: never a refutation
  for (std::size_t i = G.dirs.size(); i < std::size_t(kMaskBits); ++i) unused.w[i / 64] |= std::uint64_t(1) << (i % 64);
  std::vector<Mask> base(n, unused);
  for (std::size_t e = 0; e < n; ++e)
    for (std::size_t i = 0; i < G.dirs.size(); ++i) {
      bool reach = !(G.tau[i] > 0);
      const double thr = level * G.tau[i] * (1 - kMaskMargin);
      for (const W3& w : G.points[e]) reach = reach || dot(G.dirs[i], w) >= thr;
      if (reach) base[e].w[i / 64] |= std::uint64_t(1) << (i % 64);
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

// ArcMasks::classify on the arcs' masks q[0..k_-1]. popcnt where the CPU has it
// (dispatched at load time), the generic code elsewhere. A file-local function: clang
// cannot link a call from another translation unit to a target_clones member.
__attribute__((target_clones("popcnt", "default"))) int classify_masks(const std::array<Mask, 4>& q, int k_,
                                                                       const ArcNode& a) {
  constexpr int kRefuted = ArcMasks::kRefuted, kSingle = ArcMasks::kSingle;
  // pre[j]: OR of q[0..j-1]; suf[j]: OR of q[j+1..k-1] (only for a node that survives:
  // most are refuted by pre[k] alone)
  std::array<Mask, 5> pre, suf;
  for (int j = 0; j < k_; ++j) {
    pre[j + 1] = pre[j];
    pre[j + 1] |= q[j];
  }
  if (!pre[k_].full()) return kRefuted;
  if (is_single(a, k_)) return kSingle;
  for (int j = k_ - 1; j >= 0; --j) {
    suf[j] = suf[j + 1];
    suf[j] |= q[j];
  }
  int best = -1;
  long best_score = -1;
  for (int j = 0; j < k_; ++j) {
    if (a.lo[j] == a.hi[j]) continue;
    long unique = 0;
    for (int i = 0; i < kMaskWords; ++i) unique += __builtin_popcountll(q[j].w[i] & ~(pre[j].w[i] | suf[j + 1].w[i]));
    const long score = unique * (1L << 32) + (a.hi[j] - a.lo[j]);
    if (score > best_score) {
      best_score = score;
      best = j;
    }
  }
  return best;
}

}  // namespace

int ArcMasks::classify(const ArcNode& a) const {
  std::array<Mask, 4> q;
  for (int j = 0; j < k_; ++j) q[j] = range(a.lo[j], a.hi[j]);
  return classify_masks(q, k_, a);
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
    const int c = masks.classify(a);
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

ArcSearchResult arc_search(const ArcGeometry& G, const LeafFn& leaf, const ArcSearchOptions& o) {
  ArcSearchResult out;
  if (G.points.size() < 2) return out;
  const unsigned threads = o.threads ? o.threads : std::max(1u, std::thread::hardware_concurrency());
  Progress progress(o.progress, o.label);
  const double U = union_bound(G);
  if (!(U > 0)) return out;
  double level = U, upper = U, lower = 0;  // lower: the best grasp value seen (a hint)
  int jumps = 0;                            // jumps to `lower` in a row, this round's included
  for (;;) {
    ++out.rounds;
    const ArcMasks masks(G, level);
    const std::vector<ArcNode> tops = subtrees(masks, G);
    const std::size_t T = tops.size();
    std::vector<SubtreeResult> res(T);
    // Subtree t prunes at the best value of the subtrees before t - kWave (or the level):
    // known when it starts, the same for every number of threads.
    std::mutex mu;
    std::condition_variable cv;
    std::vector<char> finished(T, 0);
    std::vector<double> prefix_best(T + 1, 0);  // prefix_best[m]: best of subtrees < m
    std::size_t prefix = 0;                     // subtrees < prefix are finished
    std::atomic<std::size_t> next{0}, nodes{0};
    auto stop = [&] { return o.cancel && o.cancel->load(std::memory_order_relaxed); };
    auto work = [&] {
      for (std::size_t t; (t = next.fetch_add(1)) < T;) {
        double inherited = 0;
        if (t >= kWave && !stop()) {
          std::unique_lock<std::mutex> lock(mu);
          cv.wait(lock, [&] { return prefix > t - kWave; });
          inherited = prefix_best[t - kWave + 1];
        }
        SubtreeResult& r = res[t];
        if (!stop()) r.nodes = traverse(masks, G, tops[t], [&](const ArcNode& a) {
          if (stop()) return;
          ++r.singles;
          const std::array<std::size_t, 4> e = edges_of(a);
          const double p = std::max(level, std::max(inherited, r.best) * (1 - o.tie));
          if (single_refutes(G, e, p)) {
            ++r.hull_pruned;
            return;
          }
          const std::size_t before = r.findings.size();
          leaf(Assignment{e}, p, r.findings, r.leaf);
          for (std::size_t q = before; q < r.findings.size(); ++q) r.best = std::max(r.best, r.findings[q].value);
        });
        nodes += r.nodes;
        std::lock_guard<std::mutex> lock(mu);
        finished[t] = 1;
        while (prefix < T && finished[prefix]) {
          prefix_best[prefix + 1] = std::max(prefix_best[prefix], res[prefix].best);
          ++prefix;
        }
        cv.notify_all();
      }
    };
    std::vector<std::thread> pool;
    const unsigned helpers = o.progress ? threads : threads - 1;  // with progress this thread only watches
    for (unsigned i = 0; i < helpers && i < T; ++i) pool.emplace_back(work);
    if (o.progress) {
      for (;;) {
        std::size_t done, best;
        {
          std::lock_guard<std::mutex> lock(mu);
          done = prefix;
        }
        (void)best;
        if (done >= T) break;
        progress.show(out.rounds, level, upper, done, T, out.nodes + nodes.load(), std::max(lower, prefix_best[done]));
        std::this_thread::sleep_for(std::chrono::milliseconds(250));
      }
    } else {
      work();
    }
    for (auto& th : pool) th.join();
    if (stop()) throw Cancelled();

    double q = 0;
    out.last_singles = out.last_hull_pruned = 0;
    for (const SubtreeResult& r : res) {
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
    if (q >= level && level <= q * (1 - o.tie)) {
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
    const double jump = std::min(lower, level) * (1 - o.tie);
    // The jump must make progress: a float hint the leaves cannot confirm (a sliver's
    // corner value, say) would otherwise repeat the same level for ever (with tie 0).
    // Jumps that did not finish the search are repeated at most kMaxJumps times in a row.
    const bool take = lower >= step * kJumpRatio && jump < level && jumps < kMaxJumps;
    jumps = take ? jumps + 1 : 0;
    level = take ? jump : step;
    if (!(level > U * kGiveUpFraction)) return out;  // nothing anywhere: no grasp at all
  }
}

}  // namespace grasp::optimizer
