// The global optimum of eps_mu over K-finger frictional grasps (issue 12, docs/FRICTION.md),
// on the arc search skeleton (docs/SEARCH.md).
//
// Node bound: a finger on edge e with friction mu has the two primitive wrenches
// w_sigma(s) = (f_sigma, cross(p(s) - c, f_sigma) / rho), f_sigma = n + sigma mu t, affine in
// s. Over s in [a, b] each lies on the segment between its values at a and b, so for every
// grasp with fingers in given arcs / s-boxes conv(W) lies inside the hull of those end
// points, and eps_mu (the distance from the origin to the boundary of conv(W)) is at most
// that hull's. The arc search uses 4 points per edge (2 when mu = 0); the leaf is a
// best-first branch and bound over the box [0,1]^K of finger parameters with the same
// bound on sub-boxes and the float eps_mu at box centres as incumbents.
//
// Floats throughout the search; the reported grasp (rational fingers) is evaluated exactly
// by the kernel (grasp/friction.hpp). With a certificate path, the search's frontier is
// written as a split tree whose leaves carry refuting directions (format
// grasp-friction-certificate-1, docs/CERTIFICATE.md), checked independently by certify/.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <queue>
#include <sstream>

#include <nlohmann/json.hpp>

#include "grasp/algebraic.hpp"
#include "grasp/certify.hpp"
#include "grasp/error.hpp"
#include "grasp/friction.hpp"
#include "grasp/friction_optimize.hpp"
#include "grasp/output.hpp"
#include "optimize/arc_search.hpp"
#include "optimize/internal.hpp"

namespace grasp {

namespace {

using optimizer::W3;
constexpr double kInf = std::numeric_limits<double>::infinity();
// May decide (floats, search only): the leaf stops refining an assignment when its best
// box bound is within this relative distance of its incumbent. The bound is first order
// in the box width, so near a smooth optimum the work grows like tol^(-1/2) per direction:
// 1e-7 keeps it in the thousands of boxes. The optimum found is then polished by a local
// pattern search (a lower value only: it cannot overstate the optimum).
constexpr double kLeafRelTol = 1e-7;
// May decide: boxes narrower than this (in s) are not split further (their bound is
// taken as final; it stays a valid upper bound).
constexpr double kMinBoxWidth = 1e-12;
// Work limit per assignment and level (boxes); reaching it is reported in the notes.
constexpr std::size_t kMaxLeafBoxes = 50000;
// Snap a finger parameter to the simplest rational within this distance when that does
// not lower the float quality (readable optima such as 1/2; a search choice only).
constexpr double kSnap = 1e-9;
// May decide (floats, certificate tree shape only): the split's tie-break: a coordinate's
// score (the larger bound of its halves) is lowered by this weight times its box width
// times the level, so that of nearly equal scores the wider coordinate is split.
constexpr double kSplitWidthWeight = 1e-3;
// May decide: which unfinished assignments (their level within this relative distance of
// the optimum) raise the reported float upper bound.
constexpr double kLeftoverRelative = 1e-9;
// The local pattern search's first and last step (in s; a lower value only).
constexpr double kPolishFirstStep = 1e-3, kPolishLastStep = 1e-12;

// Per edge: the primitive forces and the torque of each as an affine function of s.
struct FEdge {
  int sides = 2;
  std::array<double, 2> fx{}, fy{}, t0{}, t1{};
};

std::vector<FEdge> friction_edges(const Polygon& P, double mu) {
  std::vector<FEdge> out;
  const double rho = P.rho_double();
  const double cx = to_double(P.centroid().x), cy = to_double(P.centroid().y);
  for (const Edge& e : P.edges()) {
    FEdge f;
    f.sides = mu > 0 ? 2 : 1;
    const double tx = e.uny, ty = -e.unx;  // E / L
    const double ax = to_double(e.a.x) - cx, ay = to_double(e.a.y) - cy, Ex = to_double(e.dx), Ey = to_double(e.dy);
    for (int k = 0; k < f.sides; ++k) {
      const double sg = k == 0 ? 1.0 : -1.0;
      f.fx[k] = e.unx + sg * mu * tx;
      f.fy[k] = e.uny + sg * mu * ty;
      f.t0[k] = (ax * f.fy[k] - ay * f.fx[k]) / rho;
      f.t1[k] = (Ex * f.fy[k] - Ey * f.fx[k]) / rho;
    }
    out.push_back(f);
  }
  return out;
}

// The distance from the origin to the boundary of conv(p[0..m)), 0 if the origin is
// not interior (floats). Every facet is spanned by a triple of points.
double hull_depth(const W3* p, int m) {
  double best = kInf;
  bool any = false;
  optimizer::hull_facets(p, m, [&](const W3&, double h, bool flat) {
    if (flat) {  // every point on one plane: a flat hull, no interior
      best = 0;
      return false;
    }
    any = true;
    best = std::min(best, h);
    return best > 0;
  });
  return any ? std::max(best, 0.0) : 0.0;
}

struct Leaf {
  const std::vector<FEdge>& E;
  int K;
  // Points of the fingers at the box corners lo / hi (both when lo != hi).
  double bound(const std::size_t* edges, const double* lo, const double* hi) const {
    W3 p[16];
    int m = 0;
    for (int j = 0; j < K; ++j) {
      const FEdge& f = E[edges[j]];
      for (int k = 0; k < f.sides; ++k) {
        p[m++] = {f.fx[k], f.fy[k], f.t0[k] + lo[j] * f.t1[k]};
        if (hi[j] != lo[j]) p[m++] = {f.fx[k], f.fy[k], f.t0[k] + hi[j] * f.t1[k]};
      }
    }
    return hull_depth(p, m);
  }
  double value(const std::size_t* edges, const double* s) const { return bound(edges, s, s); }
};

struct Box {
  std::array<double, 4> lo{}, hi{};
  double ub = 0;
  bool operator<(const Box& o) const { return ub < o.ub; }
};

// ---- the certificate (docs/CERTIFICATE.md, "Frictional certificates") --------------
// May decide (floats, certificate writing only): a leaf's direction is written only when
// every wrench of the node lies below the claimed hi by this relative margin in floats
// (the checker then tests exactly against k = hi + epsilon > hi); too strict a margin
// only makes the tree deeper, too loose one a certificate the checker rejects.
constexpr double kCertMargin = 1e-8;
// Claimed upper bounds tried, relative to the search's float upper bound: the first
// level at which the tree closes within the box budget is written.
constexpr double kCertLevels[] = {1e-7, 1e-5, 1e-3};
constexpr std::size_t kCertBoxes = 200000;  // box budget of one single assignment per level
constexpr int kCertDigits = 12;             // decimals of a written direction
// A written direction is lengthened by this before rounding to kCertDigits (decides
// nothing: the checker tests every rounded direction exactly).
constexpr double kCertDirectionGrow = 1e-10;
// The certificate's lo is the enclosure's lower end lowered by this (relative), so that
// it is strictly below the exact value; its epsilon is this fraction of the claimed hi.
constexpr double kCertLoMargin = 1e-12, kCertEpsilonRelative = 1e-12;

// The best single direction for a point set: over the planes through three points with
// every point on one side (both sides for a flat set), the least max_p u . p (floats).
std::pair<double, W3> best_direction(const W3* p, int m) {
  std::pair<double, W3> best{kInf, W3{}};
  auto consider = [&](const W3& u) {
    double mx = -kInf;
    for (int q = 0; q < m; ++q) mx = std::max(mx, optimizer::dot(u, p[q]));
    if (mx < best.first) best = {mx, u};
  };
  optimizer::hull_facets(p, m, [&](const W3& N, double, bool flat) {
    consider(N);
    if (flat) consider({-N[0], -N[1], -N[2]});
    return true;
  });
  return best;
}

// The split tree in the checker's order (a node, then its low and high halves), written
// to `out`; false when a single assignment exceeds the box budget at this level.
struct CertWriter {
  const std::vector<FEdge>& E;
  const optimizer::ArcGeometry& G;
  int K;
  double thr;  // float level every wrench of a leaf must stay below
  std::ostream& out;
  optimizer::ArcMasks masks{G, thr};
  std::vector<W3> dirs;                      // the table rounded as written
  std::vector<std::string> dir_text;
  std::vector<std::vector<double>> reach;    // per edge and direction: max d . w over the edge's points
  std::size_t nodes = 0, leaves = 0;

  CertWriter(const std::vector<FEdge>& e, const optimizer::ArcGeometry& g, int k, double t, std::ostream& o)
      : E(e), G(g), K(k), thr(t), out(o) {
    for (const W3& u : G.dirs) {
      std::string text;
      if (rounded(u, &dirs.emplace_back(), &text)) dir_text.push_back(text);
      else dirs.pop_back();
    }
    reach.assign(G.points.size(), std::vector<double>(dirs.size(), -kInf));
    for (std::size_t e = 0; e < G.points.size(); ++e)
      for (std::size_t i = 0; i < dirs.size(); ++i)
        for (const W3& w : G.points[e]) reach[e][i] = std::max(reach[e][i], optimizer::dot(dirs[i], w));
  }
  // u lengthened so that d . d >= 1 holds exactly, rounded to kCertDigits decimals, or
  // (exact) the doubles themselves: a sliver's direction has components of 1e-20 and less,
  // which decimals round away (issue 10).
  static bool rounded(const W3& u, W3* d, std::string* text, bool exact = false) {
    std::array<Rational, 3> q;
    *text = "{\"direction\":[";
    for (int c = 0; c < 3; ++c) {
      std::string t;
      if (exact) {
        q[c] = Rational(u[c] * (1 + kCertDirectionGrow));
        t = q[c].get_str();
      } else {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.*f", kCertDigits, u[c] * (1 + kCertDirectionGrow));
        q[c] = parse_rational(buf);
        t = buf;
      }
      (*d)[c] = to_double(q[c]);
      *text += (c ? ",\"" : "\"") + t + "\"";
    }
    *text += "]}";
    return q[0] * q[0] + q[1] * q[1] + q[2] * q[2] >= 1;
  }
  void split_line(int j, const Rational& at) {
    out << "{\"split\":" << j << ",\"at\":\"" << at.get_str() << "\"}\n";
    ++nodes;
  }
  // The canonical tuples of an arc node (as the checker narrows them); false: no line.
  bool narrow(optimizer::ArcNode& a) const {
    bool single = true;
    for (int j = 1; j < K; ++j) a.lo[j] = std::max(a.lo[j], a.lo[j - 1]);
    for (int j = K - 2; j >= 0; --j) a.hi[j] = std::min(a.hi[j], a.hi[j + 1]);
    for (int j = 0; j < K; ++j) {
      if (a.lo[j] > a.hi[j]) return false;
      single = single && a.lo[j] == a.hi[j];
    }
    return !(single && a.lo[0] == a.lo[K - 1]);
  }
  bool arc(optimizer::ArcNode a) {
    if (!narrow(a)) return true;
    const int c = masks.classify(a);
    if (c == optimizer::ArcMasks::kRefuted)
      for (std::size_t i = 0; i < dirs.size(); ++i) {
        double mx = -kInf;
        for (int j = 0; j < K && mx < thr; ++j)
          for (std::uint32_t e = a.lo[j]; e <= a.hi[j] && mx < thr; ++e) mx = std::max(mx, reach[e][i]);
        if (mx < thr) {
          out << dir_text[i] << "\n";
          ++nodes, ++leaves;
          return true;
        }
      }
    if (c == optimizer::ArcMasks::kSingle || optimizer::is_single(a, K)) {
      Box b;
      for (int j = 0; j < K; ++j) b.lo[j] = 0, b.hi[j] = 1;
      std::size_t budget = kCertBoxes;
      std::array<std::size_t, 4> e{};
      for (int j = 0; j < K; ++j) e[j] = a.lo[j];
      return box(e, b, budget);
    }
    int j = c >= 0 ? c : 0;
    while (a.lo[j] == a.hi[j]) ++j;
    const std::uint32_t mid = a.lo[j] + (a.hi[j] - a.lo[j]) / 2;
    split_line(j, Rational(mid));
    optimizer::ArcNode low = a, high = a;
    low.hi[j] = mid;
    high.lo[j] = mid + 1;
    return arc(low) && arc(high);
  }
  std::pair<double, W3> box_bound(const std::array<std::size_t, 4>& e, const Box& b) const {
    W3 p[16];
    int m = 0;
    for (int j = 0; j < K; ++j) {
      const FEdge& f = E[e[j]];
      for (int k = 0; k < f.sides; ++k)
        for (double s : {b.lo[j], b.hi[j]}) p[m++] = {f.fx[k], f.fy[k], f.t0[k] + s * f.t1[k]};
    }
    return best_direction(p, m);
  }
  bool box(const std::array<std::size_t, 4>& e, const Box& b, std::size_t& budget) {
    const auto [v, u] = box_bound(e, b);
    for (const bool exact : {false, true}) {
      if (!(v < thr)) break;
      W3 d;
      std::string text;
      if (rounded(u, &d, &text, exact)) {
        double mx = -kInf;
        for (int j = 0; j < K; ++j)
          for (int k = 0; k < E[e[j]].sides; ++k)
            for (double s : {b.lo[j], b.hi[j]})
              mx = std::max(mx, d[0] * E[e[j]].fx[k] + d[1] * E[e[j]].fy[k] + d[2] * (E[e[j]].t0[k] + s * E[e[j]].t1[k]));
        if (mx < thr) {
          out << text << "\n";
          ++nodes, ++leaves;
          return true;
        }
      }
    }
    if (budget-- == 0) return false;
    // split the parameter whose halves have the lowest larger bound (as the search's leaf)
    int w = -1;
    double score = kInf;
    for (int j = 0; j < K; ++j) {
      if (b.hi[j] - b.lo[j] < kMinBoxWidth) continue;
      Box lo = b, hi = b;
      lo.hi[j] = hi.lo[j] = 0.5 * (b.lo[j] + b.hi[j]);
      const double sc = std::max(box_bound(e, lo).first, box_bound(e, hi).first) - kSplitWidthWeight * (b.hi[j] - b.lo[j]) * v;
      if (sc < score) score = sc, w = j;
    }
    if (w < 0) return false;
    Box lo = b, hi = b;
    lo.hi[w] = hi.lo[w] = 0.5 * (b.lo[w] + b.hi[w]);
    split_line(w, Rational(lo.hi[w]));
    return box(e, lo, budget) && box(e, hi, budget);
  }
};

// Writes the certificate of the grasp `fingers` (exact quality q) at the first level of
// kCertLevels that closes; the file appears whole or not at all.
FrictionCertificate write_friction_certificate(const std::string& path, const Polygon& P, const Rational& mu,
                                               const std::vector<Finger>& fingers, const FrictionQuality& q,
                                               double upper, const std::vector<FEdge>& E,
                                               const optimizer::ArcGeometry& G) {
  FrictionCertificate c;
  c.lo = Rational(q.eps.lower() * (1 - kCertLoMargin));  // strictly below the exact value
  const std::string tmp = path + ".tmp~";
  for (double rel : kCertLevels) {
    ++c.attempts;
    const double hi_d = upper * (1 + rel);
    const Rational hi(hi_d), eps(hi_d * kCertEpsilonRelative);
    nlohmann::ordered_json fj = nlohmann::ordered_json::array();
    for (const Finger& f : fingers) fj.push_back({{"edge", f.edge}, {"s", exact_json(f.s)}});
    const nlohmann::ordered_json header{{"format", "grasp-friction-certificate-1"}, {"vertices", polygon_json(P)},
                                        {"metric", "friction"}, {"friction", exact_json(mu)}, {"fingers", fj},
                                        {"quality", {{"lo", exact_json(c.lo)}, {"hi", exact_json(hi)}}},
                                        {"epsilon", exact_json(eps)}};
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw InputError(ErrorCode::FileNotFound, "cannot write '" + echo(path) + "'");
    f << header.dump() << "\n";
    CertWriter w(E, G, int(fingers.size()), hi_d * (1 - kCertMargin), f);
    optimizer::ArcNode root;
    for (std::size_t j = 0; j < fingers.size(); ++j) root.lo[j] = 0, root.hi[j] = std::uint32_t(P.size() - 1);
    const bool ok = w.arc(root);
    if (ok) f << "{\"end\":" << w.nodes << "}\n";
    f.flush();
    c.bytes = std::size_t(f.tellp());
    f.close();
    if (!ok) continue;
    if (!f || std::rename(tmp.c_str(), path.c_str()) != 0) {
      std::remove(tmp.c_str());
      throw InputError(ErrorCode::FileNotFound, "cannot write '" + echo(path) + "'");
    }
    c.written = true;
    c.k = hi + eps;
    c.nodes = w.nodes;
    c.leaves = w.leaves;
    return c;
  }
  std::remove(tmp.c_str());
  return c;
}

}  // namespace

FrictionOptimizeResult optimizer::optimize_friction_on(const Polygon& P, const FrictionOptimizeOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  if (o.fingers < 2 || o.fingers > 4)
    throw InputError(ErrorCode::BadOption, "--fingers must lie in 2..4, got " + std::to_string(o.fingers));
  if (sgn(o.mu) < 0) throw InputError(ErrorCode::BadOption, "--friction must be >= 0");
  FrictionOptimizeResult r;
  const int K = o.fingers;
  if (sgn(o.mu) == 0 && K < 4) {  // K < 4 wrenches never positively span R^3: nothing to search
    r.found = false;
    r.notes.push_back("without friction " + std::to_string(K) +
                      " fingers give fewer than 4 wrenches, which never positively span R^3: no force-closure grasp");
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
  }
  const double mu = to_double(o.mu);
  const std::vector<FEdge> E = friction_edges(P, mu);
  const Leaf L{E, K};

  optimizer::ArcGeometry G;
  G.k = K;
  G.max_per_edge = K - 1;  // K fingers on one edge: every force has n . f = 1 > 0, never closure
  G.points.resize(P.size());
  for (std::size_t e = 0; e < P.size(); ++e)
    for (int k = 0; k < E[e].sides; ++k) {
      G.points[e].push_back({E[e].fx[k], E[e].fy[k], E[e].t0[k]});
      G.points[e].push_back({E[e].fx[k], E[e].fy[k], E[e].t0[k] + E[e].t1[k]});
    }
  G.dirs = optimizer::direction_table();
  G.tau.assign(G.dirs.size(), 1.0);  // the ball of radius level inside the hull
  optimizer::fill_support(G);

  // Two fingers on a thin polygon close only in a band of parameters as narrow as the
  // polygon is thin (the contact line must stay inside both cones), which a box search of
  // [0,1]^2 does not find (issue 10: 5 minutes and no grasp on a 1e-8 sliver). Where a leaf
  // reaches its box cap without an incumbent at the level, its edge pair's least-friction
  // grasp (exact, least_friction_two_fingers(P, i, j)) is tried: if it closes at mu, its exact
  // eps_mu is the leaf's incumbent and a hint for the level, and its exact fingers are kept.
  struct Seed {
    bool closes = false;
    std::vector<Finger> fingers;
    double value = 0;  // the exact eps_mu, as a double
  };
  std::mutex seed_mu;
  std::map<std::array<std::size_t, 2>, Seed> seeds;
  double seed_best = 0;  // the largest closing seed's value (under seed_mu)
  const auto seed_of = [&](const Assignment& a) {
    const std::array<std::size_t, 2> key{a.edges[0], a.edges[1]};
    {
      const std::lock_guard<std::mutex> lock(seed_mu);
      const auto it = seeds.find(key);
      if (it != seeds.end()) return it->second;
    }
    Seed sd;
    const LeastFriction lf = least_friction_two_fingers(P, key[0], key[1]);
    if (lf.found) {  // the kernel's exact verdict and eps_mu
      const FrictionQuality q = evaluate_friction(P, lf.fingers, o.mu, o.precision, false);
      sd.closes = q.force_closure;
      sd.fingers = lf.fingers;
      sd.value = q.eps_double();
    }
    const std::lock_guard<std::mutex> lock(seed_mu);
    if (sd.closes) seed_best = std::max(seed_best, sd.value);
    return seeds.emplace(key, sd).first->second;
  };
  std::atomic<std::size_t> boxes{0}, capped{0}, seeded{0};
  // Bounds of what a leaf left unrefined (a box too narrow to split, or the rest of its queue
  // at the box cap), with the prune level of the call: the final round's calls are those
  // with level <= the optimum found, and their leftovers bound the optimum from above.
  std::mutex left_mu;
  std::vector<std::pair<double, double>> leftovers;
  // The second pass (below): a point's float eps_mu at or above the prune level counts only
  // as its exact value (0 without closure). On a sliver's nearly flat wrench hulls the float
  // value skips near-degenerate planes and can lie far above the exact one (issue 10: 3.5e-17
  // for an optimum of 6.5e-18), so the rounds would end on a grasp that does not close.
  bool exact_incumbents = false;
  const auto exact_value = [&](const Assignment& a, const std::array<double, 4>& s) {
    std::vector<Finger> f;
    for (int j = 0; j < K; ++j) f.push_back(Finger{a.edges[j], Rational(std::min(1.0, std::max(0.0, s[j])))});
    return evaluate_friction(P, f, o.mu, o.precision, false).eps_double();
  };
  const optimizer::LeafFn leaf = [&](const Assignment& a, double level, std::vector<optimizer::Finding>& out,
                                     optimizer::LeafCounts& c) {
    ++c.solves;
    const std::size_t* e = a.edges.data();
    Box root;
    for (int j = 0; j < K; ++j) root.lo[j] = 0, root.hi[j] = 1;
    root.ub = L.bound(e, root.lo.data(), root.hi.data());
    std::array<double, 4> best_s{};
    double inc = 0;
    auto consider = [&](const std::array<double, 4>& s) {
      double v = L.value(e, s.data());
      if (exact_incumbents && v > inc && v >= level) v = exact_value(a, s);
      if (v > inc) inc = v, best_s = s;
    };
    auto try_point = [&](const Box& b) {
      std::array<double, 4> s{};
      for (int j = 0; j < K; ++j) s[j] = 0.5 * (b.lo[j] + b.hi[j]);
      consider(s);
    };
    try_point(root);
    for (int m = 0; m < (1 << K); ++m) {  // the corners (optima often have fingers at vertices)
      std::array<double, 4> s{};
      for (int j = 0; j < K; ++j) s[j] = (m >> j) & 1;
      consider(s);
    }
    c.primal = std::max(c.primal, inc);
    std::priority_queue<Box> q;
    if (root.ub >= level) q.push(root);
    std::size_t n = 0;
    double leftover = 0;
    while (!q.empty()) {
      const Box b = q.top();
      if (b.ub < std::max(level, inc) || b.ub <= inc * (1 + kLeafRelTol)) break;
      q.pop();
      // Strong branching: split the parameter whose halves have the lowest larger bound
      // (on a plateau of optima, splitting a free finger does not lower the bound).
      int w = -1;
      double score = kInf;
      std::array<Box, 2> best_kids;
      for (int j = 0; j < K; ++j) {
        if (b.hi[j] - b.lo[j] < kMinBoxWidth) continue;
        std::array<Box, 2> kids{b, b};
        const double mid = 0.5 * (b.lo[j] + b.hi[j]);
        kids[0].hi[j] = mid;
        kids[1].lo[j] = mid;
        for (auto& ch : kids) ch.ub = std::min(b.ub, L.bound(e, ch.lo.data(), ch.hi.data()));
        const double sc = std::max(kids[0].ub, kids[1].ub) - 1e-3 * (b.hi[j] - b.lo[j]) * b.ub;  // ties: the wider
        if (sc < score) score = sc, w = j, best_kids = kids;
      }
      if (w < 0) {  // final: its bound stays as stated
        leftover = std::max(leftover, b.ub);
        continue;
      }
      if (++n > kMaxLeafBoxes) {
        ++capped;
        leftover = std::max({leftover, b.ub, q.empty() ? 0.0 : q.top().ub});
        break;
      }
      for (const Box& ch : best_kids) {
        try_point(ch);
        if (ch.ub >= std::max(level, inc)) q.push(ch);
      }
    }
    boxes += n;
    if (K == 2 && n > kMaxLeafBoxes && inc < level && sgn(o.mu) > 0) {
      const Seed sd = seed_of(a);
      if (sd.closes && sd.value > inc) {
        c.primal = std::max(c.primal, sd.value);
        if (sd.value >= level) {
          inc = sd.value;
          for (int j = 0; j < K; ++j) best_s[j] = to_double(sd.fingers[j].s);
          ++seeded;
        }
      }
    }
    if (leftover > 0) {
      std::lock_guard<std::mutex> lock(left_mu);
      leftovers.push_back({level, leftover});
    }
    c.primal = std::max(c.primal, inc);
    if (inc < level) {
      ++c.refuted;
      return;
    }
    optimizer::Finding f;
    f.value = inc;
    f.a = a;
    f.s = best_s;
    out.push_back(f);
  };
  optimizer::ArcSearchOptions ao;
  ao.threads = o.threads;
  ao.progress = o.progress;
  ao.label = "grasp optimize --friction";
  ao.cancel = o.cancel;
  ao.known_value = [&] {
    const std::lock_guard<std::mutex> lock(seed_mu);
    return seed_best;
  };
  for (int pass = 0;; ++pass) {
    const optimizer::ArcSearchResult S = optimizer::arc_search(G, leaf, ao);
    r.nodes = S.nodes;
    r.rounds = S.rounds;
    r.singles = S.singles;
    r.leaf_boxes = boxes.load();
    r.float_value = S.best;
    r.upper_bound = S.best * (1 + kLeafRelTol);
    for (const auto& [lv, ub] : leftovers)
      if (lv <= S.best * (1 + kLeftoverRelative)) r.upper_bound = std::max(r.upper_bound, ub);
    r.rel_tolerance = kLeafRelTol;
    const optimizer::Finding* best = nullptr;
    for (const auto& f : S.near)
      if (!best || f.value > best->value) best = &f;
    if (!best && K == 2) {
      // Two fingers: whether any grasp closes at mu is decided exactly by the least friction
      // over all two-finger grasps (an infimum, never attained as closure): none closes when
      // mu <= it. Otherwise its grasp closes where mu exceeds that grasp's own mu*.
      const LeastFriction lf = least_friction_two_fingers(P);
      const MuStar& m = lf.value;
      if (!lf.found || (m.is_rational ? o.mu <= m.value : o.mu <= m.lo)) {
        r.found = false;
        r.notes.push_back("exact: every two-finger grasp needs friction above " +
                          (lf.found ? (m.is_rational ? to_string(m.value) : std::to_string(m.approx)) : std::string("any mu")) +
                          " (the least friction over all two-finger grasps), and mu = " + to_string(o.mu) + " is not above it");
        r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        return r;
      }
      FrictionQuality q = evaluate_friction(P, lf.fingers, o.mu, o.precision, true);
      if (q.force_closure) {
        r.fingers = lf.fingers;
        r.quality = std::move(q);
        r.found = true;
        r.notes.push_back("the float search found no grasp; the least-friction grasp (exact) closes at this mu and is "
                          "reported, not proven optimal");
        r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        return r;
      }
    }
    if (!best) {
      r.found = false;
      r.notes.push_back("no force-closure grasp found");
      r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      return r;
    }
    // Polish: coordinate pattern search on the float eps_mu (steps 1e-3 down to 1e-12); not
    // in the second pass, whose incumbents are exact because the float values are not.
    std::array<double, 4> s = best->s;
    if (!exact_incumbents) {
      double v = L.value(best->a.edges.data(), s.data());
      for (double step = kPolishFirstStep; step >= kPolishLastStep; step *= 0.5) {
        bool improved = true;
        while (improved) {
          improved = false;
          for (int j = 0; j < K; ++j)
            for (double dir : {1.0, -1.0}) {
              std::array<double, 4> t = s;
              t[j] = std::min(1.0, std::max(0.0, t[j] + dir * step));
              const double vt = L.value(best->a.edges.data(), t.data());
              if (vt > v) v = vt, s = t, improved = true;
            }
        }
      }
    }
    // Rational fingers: the float parameters exactly, or a simpler rational nearby when
    // that is no worse in floats.
    const double v0 = L.value(best->a.edges.data(), s.data());
    std::vector<Finger> fingers;
    for (int j = 0; j < K; ++j) {
      const double x = std::min(1.0, std::max(0.0, s[j]));
      Rational exact(x);
      const Rational simple = complex::simplest_rational(Rational(std::max(0.0, x - kSnap)), Rational(std::min(1.0, x + kSnap)));
      std::array<double, 4> t = s;
      t[j] = to_double(simple);
      if (L.value(best->a.edges.data(), t.data()) >= v0) {
        s = t;
        exact = simple;
      }
      fingers.push_back(Finger{best->a.edges[j], exact});
    }
    r.fingers = fingers;
    r.quality = evaluate_friction(P, fingers, o.mu, o.precision, true);
    r.found = r.quality.force_closure;
    if (!r.found && K > 2 && pass == 0) {  // the float values misled the rounds: search again
      exact_incumbents = true;
      leftovers.clear();
      r.notes.push_back("the float search's grasp does not close (float eps_mu unreliable on this polygon): searched "
                        "again with every incumbent at the level evaluated exactly");
      continue;
    }
    if (K == 2) {  // the seed of the best assignment, exactly, where it is better
      std::lock_guard<std::mutex> lock(seed_mu);
      const auto it = seeds.find({best->a.edges[0], best->a.edges[1]});
      if (it != seeds.end() && it->second.closes) {
        FrictionQuality q = evaluate_friction(P, it->second.fingers, o.mu, o.precision, true);
        if (!r.found || q.eps.lower() > r.quality.eps.upper()) {
          r.fingers = fingers = it->second.fingers;
          r.quality = std::move(q);
          r.found = true;
          r.notes.push_back("the grasp is its edge pair's least-friction grasp (exact), found where the box search "
                            "of a thin polygon's antipodal band reached its cap; the float upper bound stands");
        }
      }
    }
    if (seeded.load()) r.notes.push_back(std::to_string(seeded.load()) + " leaf incumbents from least-friction seeds");
    if (capped.load()) r.notes.push_back(std::to_string(capped.load()) + " leaf searches reached the box limit");
    if (r.found && !o.certificate_path.empty()) {
      r.certificate = write_friction_certificate(o.certificate_path, P, o.mu, fingers, r.quality, r.upper_bound, E, G);
      if (!r.certificate.written) {
        std::ostringstream os;  // %g: a sliver's optimum is 1e-20 ("0.000000" in fixed point)
        os << "no certificate could be written: the split tree did not close at " << r.upper_bound
           << " * (1 + 1e-3) within the box budget";
        throw std::runtime_error(os.str());
      }
      // "certified" means the independent checker accepted the file (about a tenth of the
      // writing time); a rejection is a bug of the writer, and the file is not left behind.
      const certify::Result v = certify::certify_file(o.certificate_path, std::max(1u, o.threads));
      if (!v.certified) {
        std::remove(o.certificate_path.c_str());
        throw std::runtime_error("the frictional certificate was rejected by the checker (a bug: please report it): " +
                                 v.summary());
      }
    }
    {
      std::ostringstream os;
      os << "float search: optimum in [" << S.best << ", " << r.upper_bound << "] (relative tolerance " << kLeafRelTol
         << (capped.load() ? ", wider where a leaf hit its box cap" : "")
         << "; not certified; the value reported is the exact evaluation of these fingers)";
      r.notes.push_back(os.str());
    }
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
  }
}

}  // namespace grasp
