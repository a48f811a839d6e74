// The branch and bound over boundary arcs (issue 11, docs/SEARCH.md): the one search
// skeleton under every global optimizer (M_w global and paper, M_f global and complex).
//
// A node is a tuple of K arcs, finger j's edge e_j in [lo_j, hi_j] (contiguous ranges of
// edge indices), with the canonical order e_0 <= ... <= e_{K-1} and no edge more than
// `max_per_edge` times. Its bound is the union bound of a direction table: a grasp of
// quality >= level needs, for every direction d of the table, some finger whose wrench
// reaches the half-space d . w >= level * tau_d (M_w: tau_d = |d|, the ball inside the
// wrench hull; M_f: tau_d = max_v -d . w_v, every scaled adversary inside it). Per edge
// and direction one bit says whether the edge's wrench points reach it; a node whose
// fingers' arcs together miss a bit is refuted. The OR of a range of edges is one
// sparse-table lookup, so a node costs a few word operations.
//
// Single assignments that the table does not refute go through the hull bound of their
// own wrench points (the hull of the 2K segment end points, exact in floats), then the
// method's per-assignment leaf step (today's solvers). Everything here is floats for
// searching: a wrong float prune cannot produce a wrong certified answer (the
// certificate is checked independently), and the margins below keep it conservative.
#pragma once

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "grasp/assignment.hpp"
#include "optimize/fast_eval.hpp"

namespace grasp::optimizer {

// ---- nodes ---------------------------------------------------------------------------
struct ArcNode {
  std::array<std::uint32_t, 4> lo{}, hi{};
};

// Shrinks the arcs to the canonical tuples they hold (e_j >= e_{j-1}, e_j <= e_{j+1});
// false when none is left (also for a single tuple with an edge too often).
bool normalize(ArcNode& a, int k, int max_per_edge);
inline bool is_single(const ArcNode& a, int k) {
  for (int j = 0; j < k; ++j)
    if (a.lo[j] != a.hi[j]) return false;
  return true;
}

// ---- hulls of a few wrench points (floats, search only) ---------------------------------
// May decide: which triples of wrench points span a hull facet, and which points lie on
// a facet's plane, each against the rounding of its own terms (component by component, so
// that a sliver's 1e-16-thin structure is resolved wherever its doubles are: issue 10).
// A triple is skipped when its normal's rounding bound exceeds kFacetTol times its length
// (only a bound that another triple spans as well can be weakened, and it stays valid); a
// point is on the plane within kFacetTol times the size of the terms of its side value.
inline constexpr double kFacetTol = 1e-12;

// For every triple of p[0..m) spanning a plane with every point on one side:
// visit(N, h, flat), N its unit normal and h = N . p on the plane, until visit returns
// false. N is outward, except on a flat set (flat: every point on the plane, no interior),
// where it is the triple's normal as computed, of either sign. Every facet of the hull is
// spanned by some triple of its vertices, so the minimum over the planes visited is the
// minimum over the hull's facets. Used by the arc search and the frictional optimizer.
template <class Visit>
void hull_facets(const W3* p, int m, Visit&& visit) {
  for (int a = 0; a < m; ++a)
    for (int b = a + 1; b < m; ++b)
      for (int c = b + 1; c < m; ++c) {
        const W3 u{p[b][0] - p[a][0], p[b][1] - p[a][1], p[b][2] - p[a][2]};
        const W3 v{p[c][0] - p[a][0], p[c][1] - p[a][1], p[c][2] - p[a][2]};
        W3 N = crossw(u, v);
        // The terms of N's components: its rounding is a few ulps of their sum.
        const double terms = std::fabs(u[1] * v[2]) + std::fabs(u[2] * v[1]) + std::fabs(u[2] * v[0]) +
                             std::fabs(u[0] * v[2]) + std::fabs(u[0] * v[1]) + std::fabs(u[1] * v[0]);
        const double nn = std::sqrt(dot(N, N));
        if (!(nn > kFacetTol * terms)) continue;
        for (double& x : N) x /= nn;
        double h = dot(N, p[a]);
        const double ha = std::fabs(N[0] * p[a][0]) + std::fabs(N[1] * p[a][1]) + std::fabs(N[2] * p[a][2]);
        int pos = 0, neg = 0;
        for (int q = 0; q < m && !(pos && neg); ++q) {
          const double t = dot(N, p[q]) - h;
          const double tol =
              kFacetTol * (ha + std::fabs(N[0] * p[q][0]) + std::fabs(N[1] * p[q][1]) + std::fabs(N[2] * p[q][2]));
          pos += t > tol;
          neg += t < -tol;
        }
        if (pos && neg) continue;
        if (pos) {  // outward is -N
          for (double& x : N) x = -x;
          h = -h;
        }
        if (!visit(N, h, !pos && !neg)) return;
      }
}

// ---- direction masks -------------------------------------------------------------------
constexpr int kMaskWords = 8;                  // 512 directions
constexpr int kMaskBits = 64 * kMaskWords;
struct Mask {
  std::array<std::uint64_t, kMaskWords> w{};
  Mask& operator|=(const Mask& o) {
    for (int i = 0; i < kMaskWords; ++i) w[i] |= o.w[i];
    return *this;
  }
  bool full() const {
    for (auto x : w)
      if (x != ~std::uint64_t(0)) return false;
    return true;
  }
};

// `count` directions spread evenly over the unit sphere (a Fibonacci lattice); the
// searches use kMaskBits of them. certificate_direction_count(n): the table of an
// n-gon's certificate: more directions refute more single assignments (fewer, shorter
// records) but cost n * count to set up (in the writer and in the checker) and count
// entries of the header: 256 up to 40 edges, 512 up to 64, 1024 up to 128, 2048 up to 256,
// else 4096 (the checker's most; n = 300 / 500 M_w: certificates 10-11 % smaller than with
// 2048, the same times).
std::vector<W3> direction_table(std::size_t count = kMaskBits);
std::size_t certificate_direction_count(std::size_t n);

// The metric's wrench data for the arc bounds: per edge its wrench points (the
// segment end points; more for frictional contacts), and per direction of the table
// its threshold factor tau_d (<= 0: the direction is never used).
struct ArcGeometry {
  int k = 4;             // fingers
  int max_per_edge = 2;  // fingers per edge in a canonical tuple
  std::vector<std::vector<W3>> points;  // per edge
  std::vector<W3> dirs;
  std::vector<double> tau;
  // support[e * dirs.size() + i]: the largest dirs[i] . w over edge e's points (set by
  // fill_support; ArcMasks and union_bound need it): a round's mask bit is this against
  // the level, the same doubles as over every point.
  std::vector<double> support;
  std::vector<W3> adversary;  // M_f: the scaled adversaries -w_v (v = 2j + e); empty for M_w
  // The adversaries by columns (set by mf_geometry from `adversary`): points that share
  // x and y (an edge's two end wrenches) are one column with the larger and the smaller
  // z, so that max_v N . w_v is a max over columns of N0 x + N1 y + N2 z, z the larger or
  // the smaller as N2 >= 0 or < 0 (rounding is monotone: the same doubles as over every
  // point). Padded with zero columns to a multiple of kBlock. Per block, the ranges of its
  // x, y and z and the largest magnitudes (for a bound of N . w over the block, with room
  // for its rounding: a block whose bound is not above t is skipped, the same verdict).
  struct Columns {
    static constexpr std::size_t kBlock = 16;
    std::vector<double> x, y, zmax, zmin;
    std::vector<std::size_t> vmax, vmin;  // the adversary index of zmax, zmin (the first on ties)
    std::size_t count = 0;                 // columns before the padding
    std::vector<std::array<double, 9>> block;  // per block: the box of its columns' end points (complex::PointBox, grasp/mf.hpp)
  } adversary_columns;
};
// Fills G.support from G.points and G.dirs (every geometry builder calls it last).
void fill_support(ArcGeometry& G);
ArcGeometry mw_geometry(const FastPolygon& F);
ArcGeometry mf_geometry(const FastPolygon& F);

// The hull bound of a single assignment: an upper bound (float) on the quality of
// every grasp on these edges (M_w: the distance from the origin to the boundary of
// the hull of the fingers' wrench points; M_f: the largest k with every scaled
// adversary -k w_v inside that hull). single_refutes(e, level): bound < level, with
// the first facet (and adversary) that shows it.
double single_bound(const ArcGeometry& G, const std::array<std::size_t, 4>& edges);
// `hot` (optional): the normal that refuted last in this sequence of calls, tried first.
// Any direction N refutes when the points' support max_q N . p_q falls below the level
// (M_w; M_f: below level times an adversary's N . w_v, or <= 0), so the verdict is the
// hull bound's, only sooner; it is tried only where the level is not tiny against the
// points' size (kHotLevel), so that rounding stays far inside kHullMargin. A caller keeps
// one per deterministic sequence (a subtree), so verdicts do not depend on threads.
// The last kHotDirections refuting normals are kept, the newest tried first (M_w; M_f,
// whose test of a normal scans every adversary, tries the newest alone).
constexpr int kHotDirections = 4;
struct HotDirection {
  std::array<W3, kHotDirections> n{};
  int count = 0;          // normals held (the newest at n[0])
  std::size_t block = 0;  // M_f: the adversary block that refuted last
  void push(const W3& d) {
    for (int i = std::min(count, kHotDirections - 1); i > 0; --i) n[i] = n[i - 1];
    n[0] = d;
    count = std::min(count + 1, kHotDirections);
  }
  // a held normal refuted again: it moves to the front
  void touch(int i) {
    const W3 d = n[i];
    for (; i > 0; --i) n[i] = n[i - 1];
    n[0] = d;
  }
};
bool single_refutes(const ArcGeometry& G, const std::array<std::size_t, 4>& edges, double level,
                    HotDirection* hot = nullptr);
// M_f's adversary test of single_refutes: some column with N . w > t (t > 0), in doubles,
// the verdict of a scan of every column (each block's bound, with room for rounding, only
// skips blocks that cannot have one); `hot`, the block tried first, becomes the one found.
bool some_column_above(const ArcGeometry::Columns& c, const W3& N, double t, std::size_t& hot);

// The hull direction of a single assignment at level k (floats): the outward normal d
// of a facet of the hull of its wrench points that refutes k (M_w: the facet nearest
// the origin, at distance < k; M_f: the facet and adversary vertex v with k d . (-w_v)
// farthest beyond it; v = -1 for M_w). found = false when no facet refutes k.
struct HullDirection {
  bool found = false;
  W3 d{};
  long vertex = -1;
};
HullDirection hull_direction(const ArcGeometry& G, const std::array<std::size_t, 4>& edges, double k);

// An upper bound of the optimum over every tuple (min_d max_e h_e(d) / tau_d).
double union_bound(const ArcGeometry& G);

// ArcMasks::narrow scans arcs of at most this many edges (a node's cost stays bounded; a
// longer arc is left as it is, which only weakens pruning).
constexpr std::uint32_t kNarrowMaxArc = 16;

// The masks at a level, with range ORs in O(1) (a sparse table over edge indices).
class ArcMasks {
 public:
  // The bits of a level: G.support against it (G from a geometry builder: fill_support).
  ArcMasks(const ArcGeometry& G, double level);
  bool refutes(const ArcNode& a) const;
  // refutes() and the split in one pass over the arcs' masks: kRefuted, kSingle (a
  // surviving single assignment), else the finger to split: the one whose arc covers the
  // most bits no other arc covers (splitting it is the likeliest to lose one), then the
  // widest, then the lowest index.
  static constexpr int kRefuted = -1, kSingle = -2;
  // unique (optional): for a node to split, each arc's bits that no other arc covers.
  struct Unique {
    std::array<std::array<std::uint64_t, kMaskWords>, 4> w;
  };
  int classify(const ArcNode& a, Unique* unique = nullptr) const;
  // Narrows a node to split (`u` from classify): a direction that only arc j's mask
  // covers must be covered by finger j's own edge, so arc j shrinks to the span from its
  // first to its last edge whose mask holds every such direction (arcs of at most
  // kNarrowMaxArc edges are scanned). Returns false when some arc has no such edge (the
  // node holds no tuple that passes the masks), else true, `a` possibly narrowed (then
  // not normalized: the caller normalizes and classifies it again).
  bool narrow(ArcNode& a, const Unique& u) const;

 private:
  Mask range(std::uint32_t lo, std::uint32_t hi) const;
  int k_;
  std::vector<std::vector<Mask>> table_;  // table_[l][e]: OR of edges e .. e + 2^l - 1
};

// ---- the search -------------------------------------------------------------------------
// What a method's leaf step found for one assignment: a float optimum of one sign
// pattern (its value, the finger parameters, method-specific data).
struct Finding {
  double value = 0;
  Assignment a;
  int sigma = 0;
  std::array<double, 4> s{};
  std::array<int, 5> basis{};  // M_f: the final LP basis (for the exact solution)
  int ties = 0;                // M_w paper method: facets tied
  std::array<std::size_t, 4> label{};  // M_f complex method: the cell's labels
};
struct LeafCounts {
  std::size_t solves = 0;   // per-pattern problems the leaf solved or refuted
  std::size_t refuted = 0;  // of which refuted at the prune level
  double primal = 0;        // the best quality of any grasp the leaf evaluated (a hint for the next level)
  double known = 0;         // a grasp value known before the round (the search's best hint); not summed
};
// Whether a leaf should still look for hints (grasp values near the level, for the next
// round's level): not once its subtree has seen one within 1% of the level, nor when the
// round's level is itself within 1% of a known value (a jump: the hints would not be used
// if the round finishes, and the next level after one that does not is the known value).
inline bool want_hint(const LeafCounts& c, double level) { return std::max(c.primal, c.known) < 0.99 * level; }

// leaf(a, level, out, counts): append every pattern of `a` whose optimum is >= level
// (optimised), refuting the others. Must be deterministic and thread-safe.
using LeafFn = std::function<void(const Assignment&, double, std::vector<Finding>&, LeafCounts&)>;

// May decide (floats, search only): which findings count as near the best (relative)
// and are all kept for the caller's exact comparison; the default of
// ArcSearchOptions::tie (each method sets its own: kMfNearTie, kMwTargetRelative).
constexpr double kDefaultArcTie = 1e-9;

struct ArcSearchOptions {
  unsigned threads = 1;     // 0: every core
  double tie = kDefaultArcTie;  // relative: findings this close to the best are all kept
  bool progress = false;    // a refreshing stderr line after ~2 s (never in stdout)
  std::string label;        // for the progress line
  const std::atomic<bool>* cancel = nullptr;  // true: stop, arc_search throws grasp::Cancelled
  // A quality that some grasp reaches (proven exactly by the caller), or 0; asked after each
  // round: the next level goes straight below it (a round below the optimum still finds it).
  std::function<double()> known_value;
};

struct ArcSearchResult {
  double best = 0;                 // the float optimum (0 if no grasp was found)
  std::vector<Finding> near;       // findings within `tie` of the best, in search order
  std::size_t nodes = 0;           // arc nodes visited
  std::size_t singles = 0;         // single assignments reaching the hull bound
  std::size_t hull_pruned = 0;     // of which refuted by their hull bound
  std::size_t rounds = 0;          // levels tried
  LeafCounts leaf;                 // over every round
  std::size_t last_singles = 0, last_hull_pruned = 0;  // the final round's
};

// The global optimum of the leaf's objective over every canonical tuple. Runs rounds
// at decreasing levels (from the union bound down by kLevelStep) until a round finds a
// grasp at or above its level; each round is a parallel traversal of a fixed set of
// subtrees, each with its own incumbent, so the result does not depend on `threads`.
ArcSearchResult arc_search(const ArcGeometry& G, const LeafFn& leaf, const ArcSearchOptions& o);

// The local search that improves a round's best hint before the next level is chosen
// (speed only; the rounds alone prove the optimum): from `start`, of value `value`, one
// finger moved by up to 3 edges at a time, the first move whose leaf step finds a larger
// value taken, until no move improves or 512 leaf calls were made. Moves whose hull
// bound is below the current value are not tried. Deterministic.
struct PolishResult {
  double value = 0;
  std::array<std::size_t, 4> at{};
  int calls = 0;  // leaf calls made
};
PolishResult polish_hint(const ArcGeometry& G, const LeafFn& leaf, const std::array<std::size_t, 4>& start, double value,
                         LeafCounts& counts);

// Visits the single assignments the masks do not refute, depth first in the split
// rule's order (for certificates and tests).
void for_each_surviving_single(const ArcMasks& masks, const ArcGeometry& G,
                               const std::function<void(const Assignment&)>& f);

}  // namespace grasp::optimizer
