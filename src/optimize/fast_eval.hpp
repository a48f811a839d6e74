// Float evaluation for the optimizers' searches (never a final verdict: every
// reported grasp is re-evaluated exactly by the kernel, see finish_result).
#pragma once

#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "grasp/polygon.hpp"

namespace grasp::optimizer {

using W3 = std::array<double, 3>;

// Qualities and levels below this are a sliver's (issue 10): the float searches scale
// such problems by a power of two (exact) so that their absolute tolerances, set for
// qualities of order 1, still apply. May decide: only the float search's scale.
inline constexpr double kRescaleBelow = 0x1p-30;

inline double dot(const W3& a, const W3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline W3 crossw(const W3& a, const W3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// Float copy of the polygon's wrench data.
struct FastPolygon {
  std::size_t n = 0;
  double rho = 0;
  std::vector<double> nx, ny, l, u;  // unit inward normal, torque range per edge
  std::vector<W3> adversary;         // -w_v for the 2n vertex wrenches (v = 2j + e)

  explicit FastPolygon(const Polygon& P) : n(P.size()), rho(P.rho_double()) {
    for (const Edge& e : P.edges()) {
      nx.push_back(e.unx);
      ny.push_back(e.uny);
      l.push_back(e.l);
      u.push_back(e.u);
    }
    for (std::size_t j = 0; j < n; ++j) {
      adversary.push_back({-nx[j], -ny[j], -l[j]});
      adversary.push_back({-nx[j], -ny[j], -u[j]});
    }
  }
  W3 wrench(std::size_t edge, double s) const { return {nx[edge], ny[edge], l[edge] + s * (u[edge] - l[edge])}; }
};

// Facet i is opposite w_i; (a, b, c) are the others in increasing order.
struct FastFacets {
  std::array<double, 4> D;   // D_i = det(a, b, c)
  std::array<W3, 4> N;       // N_i = a x b + b x c + c x a
  int sigma = 0;             // common sign of (-1)^i D_i, 0 if not closure (float test)
};

inline FastFacets fast_facets(const std::array<W3, 4>& w) {
  static const int others[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};
  FastFacets f;
  int pos = 0, neg = 0;
  for (int i = 0; i < 4; ++i) {
    const W3 &a = w[others[i][0]], &b = w[others[i][1]], &c = w[others[i][2]];
    const W3 ab = crossw(a, b), bc = crossw(b, c), ca = crossw(c, a);
    f.D[i] = dot(ab, c);
    f.N[i] = {ab[0] + bc[0] + ca[0], ab[1] + bc[1] + ca[1], ab[2] + bc[2] + ca[2]};
    const double sd = (i % 2) ? -f.D[i] : f.D[i];
    pos += sd > 0;
    neg += sd < 0;
  }
  f.sigma = pos == 4 ? 1 : (neg == 4 ? -1 : 0);
  return f;
}

// M_w as a float (0 if not closure by the float test).
inline double fast_mw(const std::array<W3, 4>& w) {
  FastFacets f = fast_facets(w);
  if (!f.sigma) return 0;
  double m = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) m = std::min(m, std::fabs(f.D[i]) / std::sqrt(dot(f.N[i], f.N[i])));
  return m;
}

// M_f as a float (0 if not closure by the float test).
inline double fast_mf(const std::array<W3, 4>& w, const std::vector<W3>& adversary) {
  FastFacets f = fast_facets(w);
  if (!f.sigma) return 0;
  double m = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) {
    const double sd = f.D[i] > 0 ? 1.0 : -1.0;
    double best = 0;
    for (const W3& q : adversary) best = std::max(best, sd * dot(f.N[i], q));
    if (best > 0) m = std::min(m, std::fabs(f.D[i]) / best);
  }
  return m;
}

}  // namespace grasp::optimizer
