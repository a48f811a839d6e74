// Numbers for the checker: one template code path evaluated in three arithmetics.
//   Rational  exact (force closure; quality on rational-normal polygons),
//   DI        double intervals widened by one ulp after every rounded operation
//             (the cheap filter: IEEE binary64, any rounding mode, no contraction),
//   Interval  MPFI at 128, 256, ..., 4096 bits (the fallback when DI cannot decide).
// The wrench algebra of MATH.md §2-§4 is written once, over Field<T>.
#pragma once

#include <mpfr.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <mutex>
#include <type_traits>
#include <vector>

#include "grasp/certify.hpp"
#include "grasp/double_interval.hpp"
#include "grasp/interval.hpp"
#include "grasp/number.hpp"
#include "grasp/polygon.hpp"

namespace grasp::certify {

// ---- double intervals: the kernel's grasp/double_interval.hpp ---------------
using grasp::DI, grasp::DIDotColumns, grasp::dn, grasp::kInf, grasp::make_di, grasp::up;

// ---- certain signs (false when undecided) -----------------------------------
using grasp::ge0, grasp::gt0, grasp::le0, grasp::lt0;
inline bool lt0(const Interval& x) { return x.negative(); }
inline bool le0(const Interval& x) { return x.upper() <= 0; }
inline bool gt0(const Interval& x) { return x.positive(); }
inline bool ge0(const Interval& x) { return x.lower() >= 0; }
inline bool lt0(const Rational& x) { return sgn(x) < 0; }
inline bool le0(const Rational& x) { return sgn(x) <= 0; }
inline bool gt0(const Rational& x) { return sgn(x) > 0; }
inline bool ge0(const Rational& x) { return sgn(x) >= 0; }

// ---- the polygon's numbers in one arithmetic --------------------------------
template <class T>
struct EdgeNums {
  T nx, ny, m0, len2, L, d0;  // N = (nx, ny), M(s) = m0 + s len2, L = |N|, d0 = (a - c) . N (friction; else 0)
};

template <class T>
struct Field {
  unsigned long prec = 0;  // Interval only
  std::vector<EdgeNums<T>> e;
  T rho2, rho, k;  // rho is unset for T = Rational (it is irrational in general)

  T of(const Rational& q) const {
    if constexpr (std::is_same_v<T, DI>) return make_di(q);
    else if constexpr (std::is_same_v<T, Interval>) return Interval(q, prec);
    else return q;
  }
  // For T = Rational, L is meaningful only for edges of rational length.
  // The numbers of P scaled by 2^-size_exponent (number.hpp): lengths by 2^-x, areas by 4^-x.
  Field(const Polygon& P, const Rational& level, unsigned long precision = 0, bool d0s = false) : prec(precision) {
    const long x = size_exponent(P.rho2());
    auto sc = [&](const Rational& q, long deg) {
      Rational r;
      if (x * deg >= 0) mpq_div_2exp(r.get_mpq_t(), q.get_mpq_t(), static_cast<unsigned long>(x * deg));
      else mpq_mul_2exp(r.get_mpq_t(), q.get_mpq_t(), static_cast<unsigned long>(-x * deg));
      return of(r);
    };
    for (const Edge& d : P.edges()) {
      T L = sc(d.len, 1);
      if constexpr (!std::is_same_v<T, Rational>)
        if (!d.rational_length) L = sqrt(sc(d.len2, 2));
      const Rational d0 = d0s ? (d.a.x - P.centroid().x) * d.nx + (d.a.y - P.centroid().y) * d.ny : Rational(0);
      e.push_back({sc(d.nx, 1), sc(d.ny, 1), sc(d.m0, 2), sc(d.len2, 2), L, sc(d0, 2)});
    }
    rho2 = sc(P.rho2(), 2);
    if constexpr (!std::is_same_v<T, Rational>) rho = sqrt(rho2);
    k = of(level);
  }
};

template <class T>
T dot3(const std::array<T, 3>& d, const std::array<T, 3>& w) {
  return d[0] * w[0] + d[1] * w[1] + d[2] * w[2];
}

// Edge j's wrench at its end t: w = (N / L, M / (L rho)), M = m0 + t L^2.
template <class T>
std::array<T, 3> wrench(const Field<T>& F, std::size_t j, int t) {
  const EdgeNums<T>& E = F.e[j];
  const T M = t ? T(E.m0 + E.len2) : E.m0;
  return {E.nx / E.L, E.ny / E.L, M / (E.L * F.rho)};
}

// The DI field (with the end wrenches, u = 2j + t) and, built on demand, the MPFI
// fields at 128 << level bits.
constexpr int kLevels = 6;  // 128 ... 4096 bits
struct Fields {
  const Polygon& P;
  Rational k;
  Field<DI> di;
  std::vector<std::array<DI, 3>> ends;
  mutable std::array<std::unique_ptr<Field<Interval>>, kLevels> mp;
  mutable std::array<std::once_flag, kLevels> once;  // built on first use, by one thread
  const bool d0s;  // with the d0's (frictional certificates)
  Fields(const Polygon& poly, const Rational& level, bool d = false) : P(poly), k(level), di(poly, level, 0, d), d0s(d) {
    for (std::size_t u = 0; u < 2 * poly.size(); ++u) ends.push_back(wrench(di, u / 2, int(u % 2)));
  }
  const Field<Interval>& mpfi(int level) const {
    std::call_once(once[level], [&] { mp[level] = std::make_unique<Field<Interval>>(P, k, 128ul << level, d0s); });
    return *mp[level];
  }
};

// Is expr(F) < 0? Tried in DI, then MPFI at doubling precision; stops as soon as
// the sign is known. An expression that stays undecided at 4096 bits counts as "no".
template <class Expr>
bool surely_negative(const Fields& fs, Expr expr) {
  const DI d = expr(fs.di);
  if (lt0(d)) return true;
  if (ge0(d)) return false;
  for (int l = 0; l < kLevels; ++l) {
    const Interval x = expr(fs.mpfi(l));
    if (lt0(x)) return true;
    if (ge0(x)) return false;
  }
  return false;
}

// ---- facets of four fingers, affine in s = (s_0..s_3) -----------------------
template <class T>
using Aff = std::array<T, 5>;  // c[0] + sum_j c[1 + j] s_j
using Edges = std::array<std::size_t, 4>;
constexpr int kOthers[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};

template <class T>
void axpy(Aff<T>& y, const typename Aff<T>::value_type& a, const Aff<T>& x, unsigned m = 31) {  // y += a x, entries in m
  for (int j = 0; j < 5; ++j)  // (the others are 0 by the formulas: skipped, exactly)
    if (m >> j & 1) y[j] = y[j] + a * x[j];
}
inline unsigned on(int p) { return 1u | 2u << p; }  // the entries of M_p, r_p's third column

template <class T>
struct Facets {
  std::array<Aff<T>, 4> det;                   // det'_i = det(r_a, r_b, r_c), a < b < c != i
  std::array<std::array<Aff<T>, 3>, 4> K;      // K_i = L_c r_a x r_b + L_a r_b x r_c + L_b r_c x r_a
};

// Rows r_j = (N_x, N_y, M_j), M_j = m0 + s_j L^2. det(r_a, r_b, r_c) is linear in the
// M's: M_a cr(b,c) + M_b cr(c,a) + M_c cr(a,b) with cr(p,q) = N_p x N_q; and
// r_p x r_q = (N_py M_q - M_p N_qy, M_p N_qx - N_px M_q, cr(p,q)).
template <class T>
Facets<T> facets(const Field<T>& F, const Edges& ed, bool with_K) {
  std::array<Aff<T>, 4> M;  // (every arithmetic default-constructs zeros)
  for (int j = 0; j < 4; ++j) {
    M[j][0] = F.e[ed[j]].m0;
    M[j][1 + j] = F.e[ed[j]].len2;
  }
  auto cr = [&](int p, int q) -> T {
    const auto &P = F.e[ed[p]], &Q = F.e[ed[q]];
    return P.nx * Q.ny - P.ny * Q.nx;
  };
  auto cross = [&](int p, int q) {
    const auto &P = F.e[ed[p]], &Q = F.e[ed[q]];
    std::array<Aff<T>, 3> r;
    axpy(r[0], P.ny, M[q], on(q));
    axpy(r[0], -Q.ny, M[p], on(p));
    axpy(r[1], Q.nx, M[p], on(p));
    axpy(r[1], -P.nx, M[q], on(q));
    r[2][0] = cr(p, q);
    return r;
  };
  Facets<T> f;
  for (int i = 0; i < 4; ++i) {
    const int a = kOthers[i][0], b = kOthers[i][1], c = kOthers[i][2];
    axpy(f.det[i], cr(b, c), M[a], on(a));
    axpy(f.det[i], cr(c, a), M[b], on(b));
    axpy(f.det[i], cr(a, b), M[c], on(c));
    if (!with_K) continue;
    const auto ab = cross(a, b), bc = cross(b, c), ca = cross(c, a);
    for (int x = 0; x < 3; ++x) {
      axpy(f.K[i][x], F.e[ed[c]].L, ab[x], x < 2 ? on(a) | on(b) : 1);
      axpy(f.K[i][x], F.e[ed[a]].L, bc[x], x < 2 ? on(b) | on(c) : 1);
      axpy(f.K[i][x], F.e[ed[b]].L, ca[x], x < 2 ? on(c) | on(a) : 1);
    }
  }
  return f;
}

template <class T>
T at(const Aff<T>& g, const std::array<T, 4>& s) {
  T r = g[0];
  for (int j = 0; j < 4; ++j) r = r + g[1 + j] * s[j];
  return r;
}

// Maximum of an affine function over the box lo <= s <= hi (an enclosure of it).
template <class T>
T box_max(const Aff<T>& g, const std::array<T, 4>& lo, const std::array<T, 4>& hi) {
  T r = g[0];
  for (int j = 0; j < 4; ++j) r = r + max(g[1 + j] * lo[j], g[1 + j] * hi[j]);
  return r;
}

inline int facet_sign(int sigma, int i) { return (i % 2) ? -sigma : sigma; }  // sgn_i

}  // namespace grasp::certify
