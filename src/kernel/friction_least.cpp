// The three-finger grasp needing the least friction (issue 12, docs/FRICTION.md;
// grasp optimize --objective mustar --fingers 3). See grasp/friction.hpp for the method.
//
// Exact: the zero test (signs of rational cross products, the slabs' rational lines) and
// the reported grasp's mu* (minimal_friction). Floats: the branch and bound, its
// incumbents and its lower bound (conservative in the direction stated at each test, not
// certified).
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <queue>

#include "grasp/error.hpp"
#include "grasp/friction.hpp"
#include "kernel/friction_internal.hpp"

namespace grasp {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// May decide (floats, search only): a plane through the origin separates the corner rows
// (no grasp of the box closes) only when every other row lies strictly beyond it by this
// margin relative to |v| |r|; a plane is taken as crossed (for the incumbents' "closes"
// verdict) only when rows lie on both sides by the same margin. Erring toward "undecided"
// only lowers a lower bound or raises an incumbent.
constexpr double kSeparationMargin = 1e-10;
// May decide: a pair of rows with |r_a x r_b| below this fraction of |r_a| |r_b| is treated
// as parallel (it spans no plane to separate with).
constexpr double kParallel = 1e-12;
// Friction coefficients above this are treated as infinite (no closure below it).
constexpr double kMuCap = 1e6;
// May decide: boxes narrower than this (in s) are not split (their bound stays as stated).
constexpr double kMinBoxWidth = 1e-12;
// Snap a finger parameter to the simplest rational within this distance when the exact
// mu* is not larger (readable fingers; a search choice only).
constexpr double kSnap = 1e-9;

using R3 = std::array<double, 3>;

// Per edge: the primitive row of a contact at s with side sigma at friction mu is
//   (nx + sigma mu tx, ny + sigma mu ty, A0 + s B0 + sigma mu A1)
// with (nx, ny) the unit inward normal, t = E / L, torques about the centroid over rho:
// cross(a + s E - c, n + sigma mu t) = cross(a - c, n) + s cross(E, n) + sigma mu cross(a - c, t)
// (cross(E, t) = 0). A positive multiple of the true wrench row: positive spanning is kept.
struct FE {
  double nx, ny, tx, ty, A0, B0, A1;
};

std::vector<FE> float_edges(const Polygon& P) {
  std::vector<FE> out;
  const double rho = P.rho_double();
  const double cx = to_double(P.centroid().x), cy = to_double(P.centroid().y);
  for (const Edge& e : P.edges()) {
    FE f;
    f.nx = e.unx, f.ny = e.uny;
    f.tx = e.uny, f.ty = -e.unx;
    const double ax = to_double(e.a.x) - cx, ay = to_double(e.a.y) - cy, Ex = to_double(e.dx), Ey = to_double(e.dy);
    f.A0 = (ax * f.ny - ay * f.nx) / rho;
    f.B0 = (Ex * f.ny - Ey * f.nx) / rho;
    f.A1 = (ax * f.ty - ay * f.tx) / rho;
    out.push_back(f);
  }
  return out;
}

// +1: the rows certainly positively span R^3 (every well-conditioned pair's plane has rows
// strictly on both sides); -1: certainly not (a plane through the origin with every other
// row strictly on one side, or fewer than 4 rows); 0: undecided (floats).
int classify(const R3* r, int m) {
  if (m < 4) return -1;
  double nr[12];
  for (int i = 0; i < m; ++i) nr[i] = std::sqrt(r[i][0] * r[i][0] + r[i][1] * r[i][1] + r[i][2] * r[i][2]);
  bool all_crossed = true, any_pair = false;
  for (int a = 0; a < m; ++a)
    for (int b = a + 1; b < m; ++b) {
      const R3 v{r[a][1] * r[b][2] - r[a][2] * r[b][1], r[a][2] * r[b][0] - r[a][0] * r[b][2],
                 r[a][0] * r[b][1] - r[a][1] * r[b][0]};
      const double nv = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      if (!(nv > kParallel * nr[a] * nr[b])) continue;
      any_pair = true;
      bool pos = false, neg = false, unsure = false;
      for (int i = 0; i < m; ++i) {
        if (i == a || i == b) continue;
        const double d = v[0] * r[i][0] + v[1] * r[i][1] + v[2] * r[i][2];
        const double tol = kSeparationMargin * nv * nr[i];
        if (d > tol) pos = true;
        else if (d < -tol) neg = true;
        else unsure = true;
      }
      if (!unsure && !(pos && neg)) return -1;  // every other row strictly on one side
      if (!(pos && neg)) all_crossed = false;
    }
  return any_pair && all_crossed ? 1 : 0;
}

struct Triple {
  std::array<std::size_t, 3> e;
};

struct Searcher {
  const std::vector<FE>& E;
  double abs_tol, rel_tol;

  // The corner rows of a box at friction mu (one row per corner when lo == hi, one side
  // when mu = 0).
  int rows(const Triple& t, const double* lo, const double* hi, double mu, R3* out) const {
    int m = 0;
    for (int j = 0; j < 3; ++j) {
      const FE& f = E[t.e[j]];
      const int ns = lo[j] == hi[j] ? 1 : 2;
      for (int c = 0; c < ns; ++c) {
        const double s = c == 0 ? lo[j] : hi[j];
        if (mu == 0) {
          out[m++] = {f.nx, f.ny, f.A0 + s * f.B0};
        } else {
          out[m++] = {f.nx + mu * f.tx, f.ny + mu * f.ty, f.A0 + s * f.B0 + mu * f.A1};
          out[m++] = {f.nx - mu * f.tx, f.ny - mu * f.ty, f.A0 + s * f.B0 - mu * f.A1};
        }
      }
    }
    return m;
  }
  int test(const Triple& t, const double* lo, const double* hi, double mu) const {
    R3 r[12];
    const int m = rows(t, lo, hi, mu, r);
    return classify(r, m);
  }
  double gap(double U) const { return std::max(abs_tol, rel_tol * (std::isfinite(U) ? U : 1.0)); }

  // Bisection on mu for a monotone predicate below(mu) (true below a threshold, false above:
  // closure only grows with mu): a bracket [a, b] of width <= a quarter of the gap, a from
  // `from`, b = U (or grown from max(1, 2 from) by factors 4 when U is infinite). False when
  // below(U) holds, or below stays true up to kMuCap.
  template <class Below>
  bool bracket(const Below& below, double from, double U, double* a, double* b) const {
    *a = from;
    if (std::isfinite(U)) {
      if (below(U)) return false;
      *b = U;
    } else {
      *b = std::max(1.0, 2 * from);
      while (below(*b)) {
        *a = *b;
        *b *= 4;
        if (*b > kMuCap) return false;
      }
    }
    const double tol = 0.25 * gap(U);
    while (*b - *a > tol) {
      const double mid = 0.5 * (*a + *b);
      (below(mid) ? *a : *b) = mid;
    }
    return true;
  }
  // A lower bound on mu*(G) over the box: a mu at which no grasp of the box closes (its
  // corner rows are certainly separated), within the bisection tolerance of the least such.
  // from: a known bound (the parent's). Returns >= U when the box cannot beat U.
  double lower(const Triple& t, const double* lo, const double* hi, double from, double U) const {
    if (from == 0 && test(t, lo, hi, 0) != -1) return 0;
    double a, b;
    if (!bracket([&](double mu) { return test(t, lo, hi, mu) == -1; }, from, U, &a, &b)) return std::isfinite(U) ? U : kInf;
    return a;
  }
  // A float mu*(G) of one grasp from above (a mu where it certainly closes), when below U;
  // else +inf. from: a known lower bound.
  double upper(const Triple& t, const double* s, double from, double U) const {
    double a, b;
    if (!bracket([&](double mu) { return test(t, s, s, mu) != 1; }, from, U, &a, &b)) return kInf;
    return b;
  }
};

struct Box {
  std::size_t t;
  std::array<double, 3> lo, hi;
  double lb, est;
};
struct BoxOrder {  // the least bound first; among equal bounds the best centre (a dive)
  bool operator()(const Box& x, const Box& y) const { return x.lb != y.lb ? x.lb > y.lb : x.est > y.est; }
};

int cross_sign(const Edge& a, const Edge& b) { return sgn(Rational(a.nx * b.ny - a.ny * b.nx)); }

// Step 2: three edges whose normals positively span R^2 and whose slabs meet: a grasp with
// mu* = 0 (checked exactly by minimal_friction).
bool concurrent_grasp(const Polygon& P, std::size_t i, std::size_t j, std::size_t k, std::vector<Finger>* out) {
  const Edge* E[3] = {&P.edge(i), &P.edge(j), &P.edge(k)};
  const int c0 = cross_sign(*E[0], *E[1]), c1 = cross_sign(*E[1], *E[2]), c2 = cross_sign(*E[2], *E[0]);
  if (c0 == 0 || c0 != c1 || c1 != c2) return false;
  // Slab of edge e: 0 <= (X - a) . D <= D . D. Boundary lines X . D = a . D + {0, D . D}.
  struct Line {
    Rational x, y, c;  // x X + y Y = c
  };
  std::vector<Line> L;
  std::array<std::pair<Rational, Rational>, 3> range;
  for (int q = 0; q < 3; ++q) {
    const Edge& e = *E[q];
    const Rational ad = e.a.x * e.dx + e.a.y * e.dy;
    range[q] = {ad, ad + e.len2};
    L.push_back({e.dx, e.dy, ad});
    L.push_back({e.dx, e.dy, ad + e.len2});
  }
  Rational sx = 0, sy = 0;
  int cnt = 0;
  for (std::size_t u = 0; u < L.size(); ++u)
    for (std::size_t v = u + 1; v < L.size(); ++v) {
      const Rational det = L[u].x * L[v].y - L[u].y * L[v].x;
      if (sgn(det) == 0) continue;
      const Rational X = (L[u].c * L[v].y - L[u].y * L[v].c) / det, Y = (L[u].x * L[v].c - L[u].c * L[v].x) / det;
      bool ok = true;
      for (int q = 0; q < 3 && ok; ++q) {
        const Rational p = X * E[q]->dx + Y * E[q]->dy;
        ok = p >= range[q].first && p <= range[q].second;
      }
      if (!ok) continue;
      sx += X, sy += Y, ++cnt;
    }
  if (cnt == 0) return false;
  const Rational X = sx / cnt, Y = sy / cnt;  // a convex combination: inside every slab
  out->clear();
  for (int q = 0; q < 3; ++q) {
    const Edge& e = *E[q];
    Rational s = ((X - e.a.x) * e.dx + (Y - e.a.y) * e.dy) / e.len2;
    s.canonicalize();
    out->push_back(Finger{q == 0 ? i : (q == 1 ? j : k), s});
  }
  const MuStar m = minimal_friction(P, *out);
  return !m.infinite && m.is_rational && sgn(m.value) == 0;
}

bool better(const MuStar& a, const MuStar& b) {  // a < b (exact when both are rational)
  if (a.infinite) return false;
  if (b.infinite) return true;
  if (a.is_rational && b.is_rational) return a.value < b.value;
  return a.approx < b.approx;
}

}  // namespace

LeastFrictionThree least_friction_three_fingers(const Polygon& P, const LeastFrictionOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  LeastFrictionThree out;
  const std::size_t n = P.size();
  auto finish = [&]() {
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
  };
  auto adopt = [&](const std::vector<Finger>& f, const MuStar& m, const char* how) {
    if (m.infinite || (out.found && !better(m, out.value))) return;
    out.found = true;
    out.fingers = f;
    out.value = m;
    out.how = how;
  };
  // Step 1: the two-finger optimum and a third finger (mu* can only fall).
  std::vector<Triple> T;
  if (opt.triples.empty()) {
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i; j < n; ++j)
        for (std::size_t k = j; k < n; ++k)
          if (!(i == j && j == k)) T.push_back(Triple{{i, j, k}});
  } else {
    for (auto e : opt.triples) {
      std::sort(e.begin(), e.end());
      if (e[2] >= n) throw InputError(ErrorCode::BadFinger, "least friction: edge " + std::to_string(e[2]) + " out of range");
      if (e[0] == e[2]) continue;  // three fingers on one edge push along one normal: never closure
      T.push_back(Triple{e});
    }
  }
  out.triples = T.size();
  if (opt.two_finger_start && opt.triples.empty()) {
    const LeastFriction lf = least_friction_two_fingers(P);
    if (lf.found) {
      std::size_t e3 = 0;
      while (e3 == lf.fingers[0].edge || e3 == lf.fingers[1].edge) ++e3;
      std::vector<Finger> f{lf.fingers[0], lf.fingers[1], Finger{e3, Rational(1, 2)}};
      std::sort(f.begin(), f.end(), [](const Finger& a, const Finger& b) { return a.edge < b.edge; });
      adopt(f, minimal_friction(P, f), "two-finger optimum and a third finger");
    }
    if (out.found && out.value.is_rational && sgn(out.value.value) == 0) {
      out.infimum_reached = true;
      out.lower_bound = 0;
      return finish();
    }
  }
  // Step 2: concurrent normals (exact).
  if (opt.exact_zero_test) {
    std::vector<Finger> f;
    for (const Triple& t : T)
      if (t.e[0] != t.e[1] && t.e[1] != t.e[2] && concurrent_grasp(P, t.e[0], t.e[1], t.e[2], &f)) {
        adopt(f, minimal_friction(P, f), "concurrent normals");
        out.infimum_reached = true;
        out.lower_bound = 0;
        return finish();
      }
  }
  // Step 3: branch and bound (floats).
  const std::vector<FE> fe = float_edges(P);
  const Searcher S{fe, opt.abs_tol, opt.rel_tol};
  double U = out.found ? out.value.approx : kInf;
  std::size_t best_t = T.size();
  std::array<double, 3> best_s{};
  std::priority_queue<Box, std::vector<Box>, BoxOrder> Q;
  double final_lb = kInf;   // the least bound of boxes too narrow to split
  double pruned_lb = kInf;  // the least bound of boxes dropped as unable to beat the incumbent
  auto centre_est = [&](Box& b) {
    const double c[3] = {0.5 * (b.lo[0] + b.hi[0]), 0.5 * (b.lo[1] + b.hi[1]), 0.5 * (b.lo[2] + b.hi[2])};
    b.est = S.upper(T[b.t], c, b.lb, U);
    if (b.est < U) {
      U = b.est;
      best_t = b.t;
      best_s = {c[0], c[1], c[2]};
    }
  };
  for (std::size_t t = 0; t < T.size(); ++t) {
    Box b{t, {0, 0, 0}, {1, 1, 1}, 0, kInf};
    b.lb = S.lower(T[t], b.lo.data(), b.hi.data(), 0, U);
    if (b.lb >= U - S.gap(U)) {
      ++out.triples_pruned;
      pruned_lb = std::min(pruned_lb, b.lb);
      continue;
    }
    centre_est(b);
    Q.push(b);
  }
  while (!Q.empty()) {
    Box b = Q.top();
    if (b.lb >= U - S.gap(U)) break;  // every box left is within the gap
    if (out.boxes >= opt.max_boxes) {
      out.capped = true;
      break;
    }
    Q.pop();
    ++out.boxes;
    int w = 0;
    for (int d = 1; d < 3; ++d)
      if (b.hi[d] - b.lo[d] > b.hi[w] - b.lo[w]) w = d;
    if (b.hi[w] - b.lo[w] < kMinBoxWidth) {
      final_lb = std::min(final_lb, b.lb);
      continue;
    }
    const double mid = 0.5 * (b.lo[w] + b.hi[w]);
    for (int h = 0; h < 2; ++h) {
      Box c = b;
      (h == 0 ? c.hi : c.lo)[w] = mid;
      c.lb = S.lower(T[c.t], c.lo.data(), c.hi.data(), b.lb, U);
      if (c.lb >= U - S.gap(U)) {
        pruned_lb = std::min(pruned_lb, c.lb);
        continue;
      }
      centre_est(c);
      Q.push(c);
    }
  }
  // The infimum over every grasp: every box was pruned (with its bound), split into boxes
  // still in the queue, or left final; and the incumbent's grasp is one of the grasps.
  out.lower_bound = std::min({U, pruned_lb, final_lb, Q.empty() ? kInf : Q.top().lb});
  if (best_t < T.size()) {
    std::vector<Finger> f, snapped;
    for (int j = 0; j < 3; ++j) {
      const Rational s(best_s[j]);
      f.push_back(Finger{T[best_t].e[j], s});
      snapped.push_back(Finger{T[best_t].e[j], simplest_in(Rational(std::max(0.0, best_s[j] - kSnap)),
                                                             Rational(std::min(1.0, best_s[j] + kSnap)))});
    }
    const MuStar mf = minimal_friction(P, f), ms = minimal_friction(P, snapped);
    if (!better(mf, ms)) adopt(snapped, ms, "branch and bound");
    else adopt(f, mf, "branch and bound");
  }
  if (out.found && out.value.is_rational && sgn(out.value.value) == 0) {
    out.infimum_reached = true;
    out.lower_bound = 0;
  }
  if (!out.found) out.value.infinite = true, out.value.approx = kInf;
  return finish();
}

}  // namespace grasp
