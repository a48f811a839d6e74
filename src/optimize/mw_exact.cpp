#include "optimize/mw_exact.hpp"

#include "optimize/mw_certificate.hpp"

#include "grasp/interval.hpp"

#include <fplll.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <mutex>

namespace grasp::optimizer::mw {

namespace {

using complex::Algebraic;
using complex::Poly;

// GMP floats take the default precision when default-constructed and keep their own
// precision on assignment: every function here works inside a scope whose default
// is its working precision (restored on exit), so no temporary is silently short.
struct PrecScope {
  mp_bitcnt_t old;
  explicit PrecScope(mp_bitcnt_t p) : old(mpf_get_default_prec()) { mpf_set_default_prec(std::max(old, p)); }
  ~PrecScope() { mpf_set_default_prec(old); }
  PrecScope(const PrecScope&) = delete;
  PrecScope& operator=(const PrecScope&) = delete;
};

Big mk(const Rational& q, unsigned prec) {
  Big r(0, prec);
  mpf_set_q(r.get_mpf_t(), q.get_mpq_t());
  return r;
}
Big mk(double d, unsigned prec) {
  Big r(0, prec);
  mpf_set_d(r.get_mpf_t(), d);
  return r;
}
Rational exact_of(const Big& x) {
  Rational q;
  mpq_set_f(q.get_mpq_t(), x.get_mpf_t());
  return q;
}
Integer round_big(const Big& x) {
  Big t(x + 0.5, x.get_prec());
  mpf_floor(t.get_mpf_t(), t.get_mpf_t());
  Integer z;
  mpz_set_f(z.get_mpz_t(), t.get_mpf_t());
  return z;
}
Big pow2(long e, unsigned prec) {
  Big r(1, prec);
  if (e >= 0) mpf_mul_2exp(r.get_mpf_t(), r.get_mpf_t(), static_cast<unsigned long>(e));
  else mpf_div_2exp(r.get_mpf_t(), r.get_mpf_t(), static_cast<unsigned long>(-e));
  return r;
}
Rational two_pow(long e) {
  Rational r(1);
  if (e >= 0) mpq_mul_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<unsigned long>(e));
  else mpq_div_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<unsigned long>(-e));
  return r;
}

// The facet algebra, written once over T (the same formulas as LeafChecker).
template <class T, class Len>
FacetAlgebra<T> facet_algebra(const Polygon& P, const Assignment& a, int sigma, Len len, const T& zero) {
  FacetAlgebra<T> f;
  std::array<T, 4> nx, ny, m0, l2, L;
  for (int j = 0; j < 4; ++j) {
    const Edge& e = P.edge(a.edges[j]);
    nx[j] = T(e.nx);
    ny[j] = T(e.ny);
    m0[j] = T(e.m0);
    l2[j] = T(e.len2);
    L[j] = len(a.edges[j]);
  }
  f.rho2 = T(P.rho2());
  for (int i = 0; i < 4; ++i) {
    const int A = kOthers[i][0], B = kOthers[i][1], C = kOthers[i][2];
    const T sg(((i % 2) ? -1 : 1) * sigma);
    auto& d = f.det[i];
    for (auto& x : d) x = zero;
    d[0] = nx[A] * (ny[B] * m0[C] - m0[B] * ny[C]) - ny[A] * (nx[B] * m0[C] - m0[B] * nx[C]) +
           m0[A] * (nx[B] * ny[C] - ny[B] * nx[C]);
    d[1 + A] = l2[A] * (nx[B] * ny[C] - ny[B] * nx[C]);
    d[1 + B] = -l2[B] * (nx[A] * ny[C] - ny[A] * nx[C]);
    d[1 + C] = l2[C] * (nx[A] * ny[B] - ny[A] * nx[B]);
    for (auto& x : d) x = T(x * sg);
    for (auto& comp : f.K[i])
      for (auto& x : comp) x = zero;
    auto add_cross = [&](int p, int q, const T& w) {
      auto& K = f.K[i];
      K[0][0] += w * (ny[p] * m0[q] - m0[p] * ny[q]);
      K[0][1 + q] += w * ny[p] * l2[q];
      K[0][1 + p] -= w * l2[p] * ny[q];
      K[1][0] += w * (m0[p] * nx[q] - nx[p] * m0[q]);
      K[1][1 + p] += w * l2[p] * nx[q];
      K[1][1 + q] -= w * nx[p] * l2[q];
      K[2][0] += w * (nx[p] * ny[q] - ny[p] * nx[q]);
    };
    add_cross(A, B, L[C]);
    add_cross(B, C, L[A]);
    add_cross(C, A, L[B]);
  }
  return f;
}

// ---- the KKT system in high precision -------------------------------------------
// Float tolerances of the KKT derivation (issue 10: named, each with what it may decide).
// None decides a claim: a derived point is proved by exact_mw (exact arithmetic) or
// verified by the certificate's leaf checks; a wrong decision fails a derivation.
// May decide: a converged point's float sanity check (an inactive facet's relative value,
// an active facet's multiplier, may be this far below 0).
constexpr double kPlausibleSlack = 1e-20;
// May decide: which facets the derivation starts from as tied (within this relative
// margin of the float optimum's quality).
constexpr double kKktTiedRelative = 1e-7;
// May decide: that a finger sits at a box bound (within this fraction of the box width).
constexpr double kKktAtBound = 1e-9;
// May decide: that no tied facet depends on a finger (its derivative within this fraction
// of the facet's largest derivative term): the finger is fixed at a simple rational.
constexpr double kKktFlatRelative = 1e-7;
constexpr long kSingular = 1L << 40;
constexpr long kTiny = -(1L << 40);
long log2abs(const Big& x) {
  if (sgn(x) == 0) return kTiny;
  long e;
  mpf_get_d_2exp(&e, x.get_mpf_t());
  return e;
}
// An affine form g[0] + sum_j g[1 + j] s_j of the facet algebra at s.
Big affine_at(const std::array<Big, 5>& g, const std::array<Big, 4>& s, unsigned prec) {
  Big r(g[0], prec);
  for (int j = 0; j < 4; ++j) r += g[1 + j] * s[j];
  return r;
}

struct Sys {
  const FacetAlgebra<Big>& f;
  unsigned prec;
  std::array<int, 4> fixed;
  std::array<bool, 4> act;
  std::array<Big, 4> s;
  Big m;
  std::array<Big, 4> nu;
  bool with_nu = true;  // false: the point alone from F_i = 0 (i in act), nv + 1 of them

  Big aff(const std::array<Big, 5>& g) const { return affine_at(g, s, prec); }
  // F_i, dF_i/ds_j, d2F_i/ds_j ds_l, dQ_i/ds_j, Q_i at the current point
  struct Local {
    Big det, Q, F;
    std::array<Big, 4> dF, dQ;
    std::array<std::array<Big, 4>, 4> H;
  };
  Local local(int i, bool hessian = true) const {
    Local L;
    const Big d = aff(f.det[i]), kx = aff(f.K[i][0]), ky = aff(f.K[i][1]), kz(f.K[i][2][0], prec);
    L.det = d;
    L.Q = Big(kx * kx + ky * ky + f.rho2 * kz * kz, prec);
    L.F = Big(d * d - m * L.Q, prec);
    for (int j = 0; j < 4; ++j) {
      L.dQ[j] = Big(2 * (kx * f.K[i][0][1 + j] + ky * f.K[i][1][1 + j]), prec);
      L.dF[j] = Big(2 * d * f.det[i][1 + j] - m * L.dQ[j], prec);
    }
    for (int j = 0; j < 4 && hessian; ++j)
      for (int l = 0; l < 4; ++l)
        L.H[j][l] = Big(2 * f.det[i][1 + j] * f.det[i][1 + l] -
                            2 * m * (f.K[i][0][1 + j] * f.K[i][0][1 + l] + f.K[i][1][1 + j] * f.K[i][1][1 + l]),
                        prec);
    return L;
  }
  // One Newton step; returns log2 of the largest (relative) change, kSingular
  // when the system is singular.
  long step() {
    int V[4], nv = 0, A[4], na = 0;
    for (int j = 0; j < 4; ++j)
      if (!fixed[j]) V[nv++] = j;
    for (int i = 0; i < 4; ++i)
      if (act[i]) A[na++] = i;
    const int n = with_nu ? nv + 1 + na : nv + 1;
    if (!with_nu && na != nv + 1) return kSingular;
    std::vector<std::vector<Big>> M(n, std::vector<Big>(n + 1, Big(0, prec)));
    Local loc[4];
    for (int r = 0; r < na; ++r) loc[r] = local(A[r], with_nu);
    for (int r = 0; r < na; ++r) {
      for (int c = 0; c < nv; ++c) M[r][c] = loc[r].dF[V[c]];
      M[r][nv] = -loc[r].Q;
      M[r][n] = -loc[r].F;
    }
    for (int q = 0; q < nv && with_nu; ++q) {
      const int row = na + q, j = V[q];
      Big g(0, prec), gm(0, prec);
      for (int r = 0; r < na; ++r) {
        g += nu[A[r]] * loc[r].dF[j];
        gm -= nu[A[r]] * loc[r].dQ[j];
        M[row][nv + 1 + r] = loc[r].dF[j];
        for (int c = 0; c < nv; ++c) M[row][c] += nu[A[r]] * loc[r].H[j][V[c]];
      }
      M[row][nv] = gm;
      M[row][n] = -g;
    }
    if (with_nu) {
      Big g(-1, prec);
      for (int r = 0; r < na; ++r) {
        M[n - 1][nv + 1 + r] = 1;
        g += nu[A[r]];
      }
      M[n - 1][n] = -g;
    }
    // Gaussian elimination with partial pivoting
    for (int c = 0; c < n; ++c) {
      int piv = c;
      for (int r = c + 1; r < n; ++r)
        if (abs(M[r][c]) > abs(M[piv][c])) piv = r;
      if (sgn(M[piv][c]) == 0) return kSingular;
      std::swap(M[c], M[piv]);
      for (int r = c + 1; r < n; ++r) {
        if (sgn(M[r][c]) == 0) continue;
        const Big fct(M[r][c] / M[c][c], prec);
        for (int k = c; k <= n; ++k) M[r][k] -= fct * M[c][k];
      }
    }
    std::vector<Big> x(n, Big(0, prec));
    for (int r = n - 1; r >= 0; --r) {
      Big sum(M[r][n], prec);
      for (int k = r + 1; k < n; ++k) sum -= M[r][k] * x[k];
      x[r] = Big(sum / M[r][r], prec);
    }
    long change = kTiny;
    for (int c = 0; c < nv; ++c) {
      s[V[c]] += x[c];
      change = std::max(change, log2abs(x[c]));
    }
    m += x[nv];
    change = std::max(change, log2abs(x[nv]) - log2abs(m));
    for (int r = 0; r < na && with_nu; ++r) {
      nu[A[r]] += x[nv + 1 + r];
      change = std::max(change, log2abs(x[nv + 1 + r]));
    }
    return change;
  }
  // Newton to full precision; false if it diverges or stalls.
  bool converge() {
    const long target = -static_cast<long>(prec) + 48;
    long last = 1L << 40;
    for (int it = 0; it < 80; ++it) {
      const long c = step();
      if (c == kSingular || c > 3) return false;
      if (c <= target) return true;
      // quadratic convergence seen (the change doubled its bits): this step's point
      // is accurate to about 2c, so stop without the confirming step
      if (it > 0 && c <= 2 * last + 16 && 2 * c + 16 <= target) return true;
      if (it > 8 && c > last / 2 + 8 && c < -20 && last < -20) {
        // no longer converging quadratically: accept only at full precision
      }
      if (it > 30 && c >= last) return false;
      last = c;
    }
    return false;
  }
};

// Float-level checks of a converged KKT point (the exact proof is exact_mw's).
bool plausible(const Sys& y, const std::array<Rational, 4>& lo, const std::array<Rational, 4>& hi) {
  const double tol = kPlausibleSlack;
  for (int j = 0; j < 4; ++j) {
    if (y.fixed[j]) continue;
    const double sj = y.s[j].get_d();
    if (!(sj > to_double(lo[j])) || !(sj < to_double(hi[j]))) return false;
  }
  if (!(y.m.get_d() > 0)) return false;
  std::array<Sys::Local, 4> L;
  for (int i = 0; i < 4; ++i) {
    L[i] = y.local(i, false);
    if (sgn(L[i].det) <= 0) return false;
    const double rel = L[i].F.get_d() / (L[i].det.get_d() * L[i].det.get_d());
    if (!y.act[i] && rel < -tol) return false;
    if (y.act[i] && y.nu[i].get_d() < -tol) return false;
  }
  for (int j = 0; j < 4; ++j) {
    if (!y.fixed[j]) continue;
    // the sum in the system's precision: a gradient that a row of the system sets to
    // zero is zero far below double rounding, and the tolerance (kPlausibleSlack) is below it too
    Big gb(0, y.prec);
    double scale = 0;
    for (int i = 0; i < 4; ++i)
      if (y.act[i]) {
        gb += y.nu[i] * L[i].dF[j];
        // the size of the two terms of dF (they cancel on a flat facet), over every
        // finger: a derivative that is zero only up to the rounding of the facet data
        // (a finger whose coefficient is a cross product of two parallel normals) is
        // measured against the facet's scale, not against its own rounding
        double most = 0;
        for (int t = 0; t < 4; ++t)
          most = std::max(most, std::fabs(2 * L[i].det.get_d() * y.f.det[i][1 + t].get_d()) +
                                    std::fabs(y.m.get_d() * L[i].dQ[t].get_d()));
        scale += std::fabs(y.nu[i].get_d()) * most;
      }
    const double g = gb.get_d();
    const bool at_lo = exact_of(y.s[j]) == lo[j], at_hi = exact_of(y.s[j]) == hi[j];
    if (at_lo && !at_hi && g > tol * scale) return false;
    if (at_hi && !at_lo && g < -tol * scale) return false;
    if (!at_lo && !at_hi && std::fabs(g) > tol * scale) return false;
  }
  return true;
}

}  // namespace

FacetAlgebra<Rational> facet_algebra_exact(const Polygon& P, const Assignment& a, int sigma) {
  return facet_algebra<Rational>(
      P, a, sigma, [&](std::size_t e) { return P.edge(e).len; }, Rational(0));
}

FacetAlgebra<Big> facet_algebra_big(const Polygon& P, const Assignment& a, int sigma, unsigned prec) {
  const PrecScope scope(prec);
  const Big zero(0, prec);
  FacetAlgebra<Big> f;
  std::array<Big, 4> nx, ny, m0, l2, L;
  for (int j = 0; j < 4; ++j) {
    const Edge& e = P.edge(a.edges[j]);
    nx[j] = mk(e.nx, prec);
    ny[j] = mk(e.ny, prec);
    m0[j] = mk(e.m0, prec);
    l2[j] = mk(e.len2, prec);
    L[j] = e.rational_length ? mk(e.len, prec) : Big(sqrt(l2[j]), prec);
  }
  // Exact (rational) coefficients where possible, then the irrational L in Big.
  f.rho2 = mk(P.rho2(), prec);
  for (int i = 0; i < 4; ++i) {
    const int A = kOthers[i][0], B = kOthers[i][1], C = kOthers[i][2];
    const int sg = ((i % 2) ? -1 : 1) * sigma;
    auto& d = f.det[i];
    for (auto& x : d) x = zero;
    auto rdet = [&](const Rational& v) { return mk(Rational(v * sg), prec); };
    const Edge &eA = P.edge(a.edges[A]), &eB = P.edge(a.edges[B]), &eC = P.edge(a.edges[C]);
    d[0] = rdet(eA.nx * (eB.ny * eC.m0 - eB.m0 * eC.ny) - eA.ny * (eB.nx * eC.m0 - eB.m0 * eC.nx) +
                eA.m0 * (eB.nx * eC.ny - eB.ny * eC.nx));
    d[1 + A] = rdet(eA.len2 * (eB.nx * eC.ny - eB.ny * eC.nx));
    d[1 + B] = rdet(-eB.len2 * (eA.nx * eC.ny - eA.ny * eC.nx));
    d[1 + C] = rdet(eC.len2 * (eA.nx * eB.ny - eA.ny * eB.nx));
    for (auto& comp : f.K[i])
      for (auto& x : comp) x = zero;
    auto add_cross = [&](int p, int q, const Big& w) {
      const Edge &ep = P.edge(a.edges[p]), &eq = P.edge(a.edges[q]);
      auto& K = f.K[i];
      K[0][0] += w * mk(Rational(ep.ny * eq.m0 - ep.m0 * eq.ny), prec);
      K[0][1 + q] += w * mk(Rational(ep.ny * eq.len2), prec);
      K[0][1 + p] -= w * mk(Rational(ep.len2 * eq.ny), prec);
      K[1][0] += w * mk(Rational(ep.m0 * eq.nx - ep.nx * eq.m0), prec);
      K[1][1 + p] += w * mk(Rational(ep.len2 * eq.nx), prec);
      K[1][1 + q] -= w * mk(Rational(ep.nx * eq.len2), prec);
      K[2][0] += w * mk(Rational(ep.nx * eq.ny - ep.ny * eq.nx), prec);
    };
    add_cross(A, B, L[C]);
    add_cross(B, C, L[A]);
    add_cross(C, A, L[B]);
  }
  return f;
}

KktPoint polish_kkt(const Polygon& P, const Problem& p, const Vec4& s0, const std::array<Rational, 4>& lo,
                    const std::array<Rational, 4>& hi, unsigned prec, const KktPoint* warm) {
  const PrecScope scope(prec);
  KktPoint out;
  out.a = p.as;
  out.sigma = p.sigma;
  out.prec = prec;
  const FacetAlgebra<Big> f = facet_algebra_big(P, p.as, p.sigma, prec);
  const double q = quality(p, s0);
  // A float start that is not finite (a degenerate sliver's solve, issue 10's sweep) would
  // make GMP's mpf_set_d raise SIGFPE: no derivation from it.
  if (!std::isfinite(q) || !std::all_of(s0.begin(), s0.end(), [](double x) { return std::isfinite(x); })) {
    out.note = "the float start is not finite";
    return out;
  }
  if (!(q > 0)) {
    out.note = "not force closure";
    return out;
  }
  // Tied facets and fixed fingers from the float optimum.
  std::array<bool, 4> tied{};
  for (int i = 0; i < 4; ++i) tied[i] = facet_value(p, i, s0) <= q * (1 + kKktTiedRelative);
  std::array<int, 4> fixed{};
  std::array<Rational, 4> fixed_at;
  for (int j = 0; j < 4; ++j) {
    const double l = to_double(lo[j]), h = to_double(hi[j]), w = h - l;
    if (s0[j] - l < kKktAtBound * w) {
      fixed[j] = 1;
      fixed_at[j] = lo[j];
    } else if (h - s0[j] < kKktAtBound * w) {
      fixed[j] = 1;
      fixed_at[j] = hi[j];
    }
  }
  // A finger no tied facet depends on (at the float point, to first order) is flat:
  // fix it at a simple rational near its float value.
  {
    Sys y{f, 64, fixed, tied, {}, mk(q * q, 64), {}};
    for (int j = 0; j < 4; ++j) y.s[j] = mk(s0[j], 64);
    for (int j = 0; j < 4; ++j) {
      if (fixed[j]) continue;
      bool flat = true;
      for (int i = 0; i < 4 && flat; ++i) {
        if (!tied[i]) continue;
        const Sys::Local L = y.local(i);
        double big = 0;
        for (int c = 1; c < 5; ++c) big = std::max(big, std::fabs(f.det[i][c].get_d()) * std::fabs(L.det.get_d()));
        flat = std::fabs(L.dF[j].get_d()) <= kKktFlatRelative * big;
      }
      if (flat) {
        fixed[j] = 1;
        fixed_at[j] = rational_s(s0[j], 20);
        if (fixed_at[j] < lo[j]) fixed_at[j] = lo[j];
        if (fixed_at[j] > hi[j]) fixed_at[j] = hi[j];
      }
    }
  }
  int nv = 0;
  for (int j = 0; j < 4; ++j) nv += !fixed[j];
  std::vector<int> tiedv;
  for (int i = 0; i < 4; ++i)
    if (tied[i]) tiedv.push_back(i);
  const int nt = static_cast<int>(tiedv.size());
  auto subsets_of = [](const std::array<bool, 4>& from, int size) {
    std::vector<std::array<bool, 4>> out;
    for (int mask = 1; mask < 16; ++mask) {
      if (__builtin_popcount(mask) != size) continue;
      std::array<bool, 4> act{};
      bool ok = true;
      for (int i = 0; i < 4; ++i) {
        act[i] = (mask >> i) & 1;
        ok = ok && (!act[i] || from[i]);
      }
      if (ok) out.push_back(act);
    }
    return out;
  };
  auto start = [&](Sys& y, const std::array<bool, 4>& act) {
    int na = 0;
    for (bool b : act) na += b;
    for (int j = 0; j < 4; ++j) y.s[j] = fixed[j] ? mk(fixed_at[j], prec) : mk(s0[j], prec);
    for (int i = 0; i < 4; ++i) y.nu[i] = mk(act[i] ? 1.0 / na : 0.0, prec);
    if (warm && warm->ok) {
      // the previous tier's point: Newton doubles its bits per step
      for (int j = 0; j < 4; ++j)
        if (!fixed[j]) y.s[j] = Big(warm->s[j], prec);
      if (warm->active == act)
        for (int i = 0; i < 4; ++i) y.nu[i] = Big(warm->nu[i], prec);
      y.m = Big(warm->m, prec);
    }
  };
  auto accept = [&](const Sys& y) {
    out.ok = true;
    out.active = y.act;
    out.tied = tied;
    out.fixed = fixed;
    out.fixed_at = fixed_at;
    out.s = y.s;
    out.nu = y.nu;
    out.m = y.m;
  };
  // (after accept(y))
  auto reduce_support = [&](const Sys& y) {
      // A tied facet with a zero multiplier may leave the optimum non-unique (a
      // triangle's vertical facet): drop it, fix the fingers no remaining facet
      // depends on at simple rationals, and keep that point if it still verifies.
      std::array<bool, 4> sup = y.act;
      bool dropped = false;
      for (int i = 0; i < 4; ++i)
        if (y.act[i] && log2abs(y.nu[i]) < -static_cast<long>(prec) / 2) {
          sup[i] = false;
          dropped = true;
        }
      if (!dropped) return;
      Sys z{f, prec, fixed, sup, {}, Big(y.m, prec), {}};
      for (int j = 0; j < 4; ++j) z.s[j] = y.s[j];
      for (int i = 0; i < 4; ++i) z.nu[i] = sup[i] ? Big(y.nu[i], prec) : Big(0, prec);
      bool any = false;
      for (int j = 0; j < 4; ++j) {
        if (z.fixed[j]) continue;
        bool flat = true;
        for (int i = 0; i < 4 && flat; ++i)
          if (sup[i]) flat = log2abs(z.local(i).dF[j]) < -static_cast<long>(prec) / 2 + log2abs(z.local(i).Q) + 8;
        if (!flat) continue;
        z.fixed[j] = 1;
        any = true;
      }
      if (!any) return;
      // the float search point lies inside the optimal region more often than the
      // KKT point, which sits on its boundary
      for (int t = 0; t < 6; ++t) {
        const int bits = t % 3 == 0 ? 12 : (t % 3 == 1 ? 30 : 56);
        Sys w = z;
        std::array<Rational, 4> fa = fixed_at;
        for (int j = 0; j < 4; ++j) {
          if (fixed[j] || !w.fixed[j]) continue;
          Rational at = rational_s(t < 3 ? s0[j] : y.s[j].get_d(), bits);
          if (at <= lo[j] || at >= hi[j]) at = (lo[j] + hi[j]) / 2;
          w.s[j] = mk(at, prec);
          fa[j] = at;
        }
        if (w.converge() && plausible(w, lo, hi)) {
          fixed = w.fixed;
          fixed_at = fa;
          accept(w);
          return;
        }
      }
  };
  if (nt >= nv + 1) {
    // Vertex case (a + b >= 5): nv + 1 tied facets determine the point; the
    // multipliers are then a vertex of a small LP over the tied facets.
    for (const auto& eqs : subsets_of(tied, nv + 1)) {
      Sys y{f, prec, fixed, eqs, {}, mk(q * q, prec), {}};
      y.with_nu = false;
      start(y, eqs);
      if (!y.converge()) continue;
      std::array<Sys::Local, 4> L;
      bool pt = sgn(y.m) > 0;
      for (int j = 0; j < 4 && pt; ++j)
        if (!fixed[j]) pt = y.s[j] > mk(lo[j], prec) && y.s[j] < mk(hi[j], prec);
      for (int i = 0; i < 4; ++i) L[i] = y.local(i, false);
      for (int i = 0; i < 4 && pt; ++i)
        pt = sgn(L[i].det) > 0 && L[i].F.get_d() >= -kPlausibleSlack * L[i].det.get_d() * L[i].det.get_d();
      if (!pt) continue;
      // multipliers: support T of tied facets, E fixed fingers whose gradient is 0
      // (the previous tier's support first: it is almost always this tier's)
      std::vector<std::array<bool, 4>> supports;
      if (warm && warm->ok) supports.push_back(warm->active);
      for (int size = 1; size <= nt; ++size)
        for (const auto& T : subsets_of(tied, size))
          if (!(warm && warm->ok && T == warm->active)) supports.push_back(T);
      for (const auto& T : supports) {
          int size = 0;
          bool in_tied = true;
          for (int i = 0; i < 4; ++i) {
            size += T[i];
            in_tied = in_tied && (!T[i] || tied[i]);
          }
          if (size == 0 || !in_tied) continue;
          for (int emask = 0; emask < 16; ++emask) {
            bool okE = true;
            int ne = 0;
            for (int j = 0; j < 4; ++j)
              if ((emask >> j) & 1) {
                okE = okE && fixed[j];
                ++ne;
              }
            if (!okE || nv + ne + 1 < size) continue;
            const int rows = nv + ne + 1;
            int Ti[4], k = 0;
            for (int i = 0; i < 4; ++i)
              if (T[i]) Ti[k++] = i;
            std::vector<std::vector<Big>> M(rows, std::vector<Big>(size + 1, Big(0, prec)));
            int row = 0;
            for (int j = 0; j < 4; ++j) {
              if (fixed[j] && !((emask >> j) & 1)) continue;
              for (int c = 0; c < size; ++c) M[row][c] = L[Ti[c]].dF[j];
              ++row;
            }
            for (int c = 0; c < size; ++c) M[row][c] = 1;
            M[row][size] = 1;
            // rows >= columns: eliminate with row pivoting; the rows left over
            // (identically zero ones, e.g. of a flat facet) must be consistent
            bool sing = false;
            Big scale(0, prec);
            for (const auto& rw : M)
              for (const auto& x : rw)
                if (abs(x) > scale) scale = abs(x);
            const long tiny = log2abs(scale) - static_cast<long>(prec) / 2;
            for (int c = 0; c < size && !sing; ++c) {
              int piv = c;
              for (int r = c + 1; r < rows; ++r)
                if (abs(M[r][c]) > abs(M[piv][c])) piv = r;
              if (log2abs(M[piv][c]) < tiny) {
                sing = true;
                break;
              }
              std::swap(M[c], M[piv]);
              for (int r = 0; r < rows; ++r) {
                if (r == c || sgn(M[r][c]) == 0) continue;
                const Big fct(M[r][c] / M[c][c], prec);
                for (int kk = c; kk <= size; ++kk) M[r][kk] -= fct * M[c][kk];
              }
            }
            for (int r = size; r < rows && !sing; ++r) sing = log2abs(M[r][size]) >= tiny;
            if (sing) continue;
            Sys z = y;
            z.act = T;
            for (int i = 0; i < 4; ++i) z.nu[i] = mk(0.0, prec);
            for (int c = 0; c < size; ++c) z.nu[Ti[c]] = Big(M[c][size] / M[c][c], prec);
            if (!plausible(z, lo, hi)) continue;
            accept(z);
            reduce_support(z);
            return out;
          }
      }
    }
    // No vertex: the float tie test may have counted facets that are only nearly tied
    // (star5: two facets 2.7e-15 above the optimum); the stationary case below tries
    // the smaller active sets.
  }
  // Stationary case: the full KKT system on the tied facets (or a subset).
  for (int size = nt; size >= 1; --size)
    for (const auto& act : subsets_of(tied, size)) {
      Sys y{f, prec, fixed, act, {}, mk(q * q, prec), {}};
      start(y, act);
      if (!y.converge() || !plausible(y, lo, hi)) continue;
      accept(y);
      reduce_support(y);
      return out;
    }
  out.note = "no regular KKT system on the tied facets converged";
  return out;
}

// ---- irreducibility over Q by reduction mod p ----------------------------------------
// If p does not divide the leading coefficient of P in Z[x] and P mod p is irreducible
// over F_p, P is irreducible over Q (a factorisation over Z keeps its degrees mod p).
// P mod p is tested by Ben-Or: no gcd(x^(p^i) - x, P) for i <= deg/2 is non-trivial.
namespace {

using PolyP = std::vector<std::uint64_t>;  // coefficients mod p, lowest degree first

void trim(PolyP& a) {
  while (!a.empty() && a.back() == 0) a.pop_back();
}
std::uint64_t inv_mod(std::uint64_t a, std::uint64_t p) {
  std::uint64_t r = 1, e = p - 2;
  for (; e; e >>= 1, a = a * a % p)
    if (e & 1) r = r * a % p;
  return r;
}
PolyP rem_mod(PolyP a, const PolyP& m, std::uint64_t p) {  // m monic
  trim(a);
  while (a.size() >= m.size()) {
    const std::uint64_t c = a.back(), sh = a.size() - m.size();
    for (std::size_t i = 0; i < m.size(); ++i) a[sh + i] = (a[sh + i] + (p - c) * m[i]) % p;
    trim(a);
  }
  return a;
}
PolyP mulmod(const PolyP& a, const PolyP& b, const PolyP& m, std::uint64_t p) {
  if (a.empty() || b.empty()) return {};
  PolyP c(a.size() + b.size() - 1, 0);
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j) c[i + j] = (c[i + j] + a[i] * b[j]) % p;
  return rem_mod(c, m, p);
}
std::size_t gcd_degree(PolyP a, PolyP b, std::uint64_t p) {
  trim(a);
  trim(b);
  while (!b.empty()) {
    const std::uint64_t il = inv_mod(b.back(), p);
    for (auto& x : b) x = x * il % p;
    a = rem_mod(a, b, p);
    std::swap(a, b);
  }
  return a.empty() ? 0 : a.size() - 1;
}

// P (integer coefficients, lowest degree first) is squarefree over Q if P mod p is
// squarefree for a prime p not dividing its leading coefficient (a square factor over
// Z would stay one mod p, and the degree is kept). false: not shown.
bool squarefree_mod_p(std::vector<Integer> c) {
  while (!c.empty() && c.back() == 0) c.pop_back();
  const std::size_t n = c.size();
  if (n < 2) return false;
  if (n == 2) return true;
  int tried = 0;
  for (std::uint64_t p = 1009; tried < 4 && p < 100000; p += 2) {
    bool prime = true;
    for (std::uint64_t q = 3; q * q <= p && prime; q += 2) prime = p % q != 0;
    if (!prime) continue;
    if (c.back() % p == 0) continue;
    ++tried;
    PolyP m(n), dm(n - 1);
    for (std::size_t i = 0; i < n; ++i) {
      Integer r = c[i] % p;
      if (r < 0) r += p;
      m[i] = r.get_ui();
    }
    for (std::size_t i = 1; i < n; ++i) dm[i - 1] = m[i] * (i % p) % p;
    if (gcd_degree(m, dm, p) == 0) return true;
  }
  return false;
}

}  // namespace

bool proven_irreducible(std::vector<Integer> c) {
  while (!c.empty() && c.back() == 0) c.pop_back();
  const std::size_t n = c.size();
  if (n < 2) return false;
  if (n == 2) return c[1] != 0;
  const int d = static_cast<int>(n) - 1;
  int tried = 0;
  for (std::uint64_t p = 1009; tried < kIrreduciblePrimes && p < 100000; p += 2) {
    bool prime = true;
    for (std::uint64_t q = 3; q * q <= p && prime; q += 2) prime = p % q != 0;
    if (!prime) continue;
    const Integer lr = c.back() % p;
    if (lr == 0) continue;
    ++tried;
    PolyP m(n);
    for (std::size_t i = 0; i < n; ++i) {
      Integer r = c[i] % p;
      if (r < 0) r += p;
      m[i] = r.get_ui();
    }
    const std::uint64_t il = inv_mod(m.back(), p);
    for (auto& x : m) x = x * il % p;
    PolyP h{0, 1};  // x^(p^i) mod m
    bool irreducible = true;
    for (int i = 1; i <= d / 2 && irreducible; ++i) {
      // h <- h^p
      PolyP r{1}, b = h;
      for (std::uint64_t e = p; e; e >>= 1) {
        if (e & 1) r = mulmod(r, b, m, p);
        b = mulmod(b, b, m, p);
      }
      h = r;
      PolyP t = h;
      t.resize(std::max<std::size_t>(t.size(), 2), 0);
      t[1] = (t[1] + p - 1) % p;
      irreducible = gcd_degree(m, t, p) == 0;
    }
    if (irreducible) return true;
  }
  return false;
}

// ---- integer relations: LLL by fplll (Debian libfplll-dev) ------------------------
// The lattice of (e_i, round(2^scale x_i)); fplll's wrapper (floating Gram-Schmidt in
// doubles, long doubles, dpe or MPFR as the entries need, with early reduction) is two
// orders of magnitude faster than the textbook LLL in GMP floats that was here before
// (issue 13: 4 numbers of 2^1800, 60 ms -> 1 ms). A heuristic: every use is verified.
std::vector<Integer> integer_relation(const std::vector<Big>& x, long scale) {
  return integer_relations(x, scale).front();
}

std::vector<std::vector<Integer>> integer_relations(const std::vector<Big>& x, long scale) {
  const int n = static_cast<int>(x.size());
  unsigned prec = 64;
  for (const Big& v : x) prec = std::max<unsigned>(prec, static_cast<unsigned>(v.get_prec()));
  prec = std::max<unsigned>(prec, static_cast<unsigned>(scale) + 64);
  const PrecScope scope(prec);
  fplll::ZZ_mat<mpz_t> B(n, n + 1);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j <= n; ++j) B[i][j] = 0L;
    B[i][i] = 1L;
    const Integer z = round_big(Big(x[i] * pow2(scale, prec), prec));
    mpz_set(B[i][n].get_data(), z.get_mpz_t());
  }
  std::vector<std::vector<Integer>> out;
  if (fplll::lll_reduction(B, 0.99, 0.51, fplll::LM_WRAPPER) != fplll::RED_SUCCESS) return {{}};
  for (int i = 0; i < n; ++i) {
    std::vector<Integer> c(n);
    for (int j = 0; j < n; ++j) mpz_set(c[j].get_mpz_t(), B[i][j].get_data());
    out.push_back(std::move(c));
  }
  return out;
}

bool relation_significant(const std::vector<Integer>& c, long scale) {
  // For n generic reals the reduced lattice's vectors have norm ~ 2^(scale/n); a true
  // relation of height H is found (and is no accident) when H << 2^(scale/n).
  const long n = static_cast<long>(c.size());
  if (n == 0) return false;
  long bits = 0;
  bool nonzero = false;
  for (const Integer& v : c) {
    if (v != 0) nonzero = true;
    bits = std::max<long>(bits, static_cast<long>(mpz_sizeinbase(v.get_mpz_t(), 2)));
  }
  return nonzero && bits + n + kRelationMargin < scale / n;
}

// ---- exact verification in Q(alpha) -------------------------------------------------
namespace {

// The field element y = R(alpha), deg R < d, from an integer relation on
// (1, alpha, ..., alpha^{d-1}, y); false if none is found.
bool field_element(const std::vector<Big>& powers, const Big& y, long scale, Poly* R, bool* insignificant) {
  const int d = static_cast<int>(powers.size());
  std::vector<Big> x(powers);
  x.push_back(y);
  const std::vector<Integer> c = integer_relation(x, scale);
  if (!relation_significant(c, scale)) {
    *insignificant = true;
    return false;
  }
  if (c[d] == 0) return false;
  std::vector<Rational> r(d);
  for (int i = 0; i < d; ++i) r[i] = Rational(-c[i], c[d]);
  for (auto& v : r) v.canonicalize();
  *R = Poly(r);
  return true;
}

// Rigorous MPFI enclosure of q over [lo, hi] (Horner at `prec` bits, outward rounding).
Interval enclose_mp(const Poly& q, const Rational& lo, const Rational& hi, unsigned long prec) {
  if (q.zero()) return Interval(0L, prec);
  const Interval x = lo == hi ? Interval(lo, prec) : hull(Interval(lo, prec), Interval(hi, prec));
  Interval r(q.lead(), prec);
  for (int k = q.degree() - 1; k >= 0; --k) {
    r *= x;
    r += Interval(q.coeff(k), prec);
  }
  return r;
}

// The working precision of enclosures at alpha: the bits of its isolating interval
// plus the coefficients' (cancellation), at least 256.
unsigned long enclosure_bits(const Algebraic& al, const Poly& q) {
  long bits = 256;
  if (!al.is_rational) {
    const Rational w = al.hi - al.lo;
    bits = std::max<long>(bits, static_cast<long>(mpz_sizeinbase(w.get_den_mpz_t(), 2)) + 64);
  }
  long cb = 0;
  for (const Rational& c : q.coeffs())
    cb = std::max<long>(cb, static_cast<long>(mpz_sizeinbase(c.get_num_mpz_t(), 2)) -
                                static_cast<long>(mpz_sizeinbase(c.get_den_mpz_t(), 2)));
  return static_cast<unsigned long>(bits + std::max<long>(cb, 0));
}

// P has exactly one root in (lo, hi): a sign change at the ends, and either P' has
// no root in [lo, hi] (an MPFI enclosure without 0: P is monotone there) or Sturm's count.
bool isolates(const Poly& P, const Rational& lo, const Rational& hi) {
  const int a = sgn(P.eval(lo)), b = sgn(P.eval(hi));
  if (a == 0 || b == 0 || a == b) return false;
  if (P.degree() == 1) return true;
  const Poly dP = P.derivative();
  Algebraic box;
  box.lo = lo;
  box.hi = hi;
  const Interval e = enclose_mp(dP, lo, hi, enclosure_bits(box, dP));
  if (e.positive() || e.negative()) return true;
  return complex::Sturm(P).count(lo, hi) == 1;
}

// Elements of Q[x] as an integer polynomial over a positive integer denominator,
// without gcds (the rational Poly canonicalises after every operation, which cost
// most of the verification); reduced modulo P by pseudo-division with P's primitive
// integer form. Equalities at alpha are tested as "the reduced numerator is 0".
struct ZP {
  std::vector<Integer> c;  // lowest degree first, no trailing zeros
  Integer den = 1;
  void trim() {
    while (!c.empty() && c.back() == 0) c.pop_back();
  }
  bool zero() const { return c.empty(); }
  int degree() const { return static_cast<int>(c.size()) - 1; }
};
ZP zp_const(const Rational& q) {
  ZP r;
  if (q != 0) r.c.push_back(q.get_num());
  r.den = q.get_den();
  return r;
}
ZP zp_of(const Poly& p) {
  ZP r;
  for (const Rational& q : p.coeffs()) mpz_lcm(r.den.get_mpz_t(), r.den.get_mpz_t(), q.get_den_mpz_t());
  for (const Rational& q : p.coeffs()) r.c.push_back(Integer(q.get_num() * (r.den / q.get_den())));
  r.trim();
  return r;
}
Poly poly_of(const ZP& a) {
  std::vector<Rational> c;
  for (const Integer& v : a.c) {
    Rational q(v, a.den);
    q.canonicalize();
    c.push_back(q);
  }
  return Poly(c);
}
ZP operator+(const ZP& a, const ZP& b) {
  if (a.zero()) return b;
  if (b.zero()) return a;
  ZP r;
  r.c.assign(std::max(a.c.size(), b.c.size()), Integer(0));
  if (a.den == b.den) {
    r.den = a.den;
    for (std::size_t i = 0; i < a.c.size(); ++i) r.c[i] = a.c[i];
    for (std::size_t i = 0; i < b.c.size(); ++i) r.c[i] += b.c[i];
  } else {
    // over the lcm (one gcd per operation, not one per coefficient)
    mpz_lcm(r.den.get_mpz_t(), a.den.get_mpz_t(), b.den.get_mpz_t());
    const Integer fa = r.den / a.den, fb = r.den / b.den;
    for (std::size_t i = 0; i < a.c.size(); ++i) r.c[i] = a.c[i] * fa;
    for (std::size_t i = 0; i < b.c.size(); ++i) mpz_addmul(r.c[i].get_mpz_t(), b.c[i].get_mpz_t(), fb.get_mpz_t());
  }
  r.trim();
  return r;
}
ZP operator-(const ZP& a) {
  ZP r = a;
  for (auto& v : r.c) v = -v;
  return r;
}
ZP operator-(const ZP& a, const ZP& b) { return a + (-b); }
ZP operator*(const ZP& a, const ZP& b) {
  ZP r;
  r.den = a.den * b.den;
  if (a.zero() || b.zero()) return r;
  r.c.assign(a.c.size() + b.c.size() - 1, Integer(0));
  for (std::size_t i = 0; i < a.c.size(); ++i)
    for (std::size_t j = 0; j < b.c.size(); ++j) mpz_addmul(r.c[i + j].get_mpz_t(), a.c[i].get_mpz_t(), b.c[j].get_mpz_t());
  r.trim();
  return r;
}
ZP operator*(const ZP& a, const Rational& q) {
  ZP r;
  if (q == 0) return r;
  r.den = a.den * q.get_den();
  for (const Integer& v : a.c) r.c.push_back(Integer(v * q.get_num()));
  return r;
}
// a mod P (Pz: P's primitive integer coefficients, leading one positive)
ZP zreduce(ZP a, const std::vector<Integer>& Pz) {
  const int d = static_cast<int>(Pz.size()) - 1;
  while (a.degree() >= d) {
    const Integer t = a.c.back();
    const int sh = a.degree() - d;
    for (auto& v : a.c) v *= Pz.back();
    for (int i = 0; i <= d; ++i) mpz_submul(a.c[sh + i].get_mpz_t(), t.get_mpz_t(), Pz[i].get_mpz_t());
    a.den *= Pz.back();
    a.trim();
  }
  return a;
}
// sign at alpha (exact): the numerator's MPFI enclosure, else the exact sign
int sign_at_root(const Algebraic& al, const ZP& q) {
  if (q.zero()) return 0;
  if (al.is_rational) {
    Rational v(0);
    for (int k = q.degree(); k >= 0; --k) v = v * al.value + Rational(q.c[k]);
    return sgn(v);
  }
  long cb = 0;
  for (const Integer& v : q.c) cb = std::max<long>(cb, static_cast<long>(mpz_sizeinbase(v.get_mpz_t(), 2)));
  const Rational w = al.hi - al.lo;
  const unsigned long prec = static_cast<unsigned long>(cb + static_cast<long>(mpz_sizeinbase(w.get_den_mpz_t(), 2)) + 64);
  const Interval x = hull(Interval(al.lo, prec), Interval(al.hi, prec));
  Interval r(Rational(q.c.back()), prec);
  for (int k = q.degree() - 1; k >= 0; --k) {
    r *= x;
    r += Interval(Rational(q.c[k]), prec);
  }
  if (r.positive()) return 1;
  if (r.negative()) return -1;
  return al.sign_at(poly_of(q));
}
// Determinant of a small square matrix over Q[x]/(P) (Laplace expansion, n <= 4).
ZP zdet(const std::vector<std::vector<ZP>>& M, const std::vector<Integer>& Pz) {
  const std::size_t n = M.size();
  if (n == 1) return M[0][0];
  ZP r;
  for (std::size_t c = 0; c < n; ++c) {
    if (M[0][c].zero()) continue;
    std::vector<std::vector<ZP>> sub;
    for (std::size_t i = 1; i < n; ++i) {
      std::vector<ZP> row;
      for (std::size_t j = 0; j < n; ++j)
        if (j != c) row.push_back(M[i][j]);
      sub.push_back(std::move(row));
    }
    const ZP t = zreduce(M[0][c] * zdet(sub, Pz), Pz);
    r = c % 2 ? r - t : r + t;
  }
  return r;
}

long height_bits(const std::vector<Integer>& c) {
  long bits = 0;
  for (const Integer& v : c) bits = std::max<long>(bits, static_cast<long>(mpz_sizeinbase(v.get_mpz_t(), 2)));
  return bits;
}

// A candidate minimal polynomial of m*: a significant degree-d integer relation on
// (1, m, .., m^d) at k's precision, squarefree, with its root next to m isolated.
struct MinPoly {
  bool ok = false;
  bool no_relation = false;  // no significant degree-d relation at this precision
  std::string why;
  Poly P;
  long height = 0;  // log2 of the relation's largest coefficient
};
MinPoly find_minpoly(const KktPoint& k, int d) {
  MinPoly mp;
  const unsigned prec = k.prec;
  const long scale = static_cast<long>(prec) - 96;
  std::vector<Big> powers;
  Big x(1, prec);
  for (int i = 0; i <= d; ++i) {
    powers.push_back(x);
    x = Big(x * k.m, prec);
  }
  const std::vector<Integer> c = integer_relation(powers, scale);
  if (!relation_significant(c, scale) || c[d] == 0) {
    mp.no_relation = true;
    mp.why = "no integer relation of degree " + std::to_string(d) + " at " + std::to_string(prec) + " bits";
    return mp;
  }
  Poly P = Poly::from_integers(c);
  if (P.degree() != d) return mp;
  if (!squarefree_mod_p(c)) P = P.squarefree();
  if (P.degree() != d) {
    mp.why = "not squarefree";
    return mp;
  }
  mp.ok = true;
  mp.P = P;
  mp.height = height_bits(c);
  return mp;
}

// The root of P next to k.m, isolated in an interval of width 2^-(prec/2) (accurate
// to about 2^-(prec-48), so that enclosures at alpha need no bisection; 2^-(prec/3)
// if not); false if P has no root there.
bool isolate_near(const Poly& P, const KktPoint& k, Algebraic* out) {
  const Rational mq = exact_of(k.m);
  Algebraic al;
  al.p = P;
  if (P.eval(mq) == 0) {
    al.is_rational = true;
    al.value = al.lo = al.hi = mq;
  } else {
    bool isolated = false;
    for (const long div : {2L, 3L}) {
      const Rational w = two_pow(-static_cast<long>(k.prec) / div);
      al.lo = mq - w;
      al.hi = mq + w;
      if (isolates(P, al.lo, al.hi)) {
        isolated = true;
        break;
      }
    }
    if (!isolated) return false;
  }
  if (P.degree() == 1 && !al.is_rational) {
    al.is_rational = true;
    al.value = Rational(-P.coeff(0) / P.coeff(1));
    al.lo = al.hi = al.value;
  }
  *out = al;
  return true;
}

// The precision for the fingers' relations once P (degree d, height 2^h) is known:
// (d + 1) reals of height up to ~1.6 h must pass relation_significant.
unsigned finger_precision(int d, long h) {
  const long scale = (d + 1) * (h * 8 / 5 + d + 1 + kRelationMargin + 8);
  return static_cast<unsigned>((scale + 96 + 63) / 64 * 64);
}

struct Attempt {
  bool ok = false;
  bool more_bits = false;  // a coordinate needs more precision
  std::string why;
  Algebraic alpha;
  std::array<Poly, 4> S;
};

// Given the candidate P (root alpha next to m*): the free fingers in Q(alpha) by
// integer relations, the multipliers by exact linear algebra over Q[x]/(P) (the
// stationarity rows are linear in nu; integer relations only where that system does
// not determine them), then the exact verification of the whole KKT point.
Attempt derive(const FacetAlgebra<Rational>& f, const KktPoint& k, const Poly& P) {
  Attempt at;
  const int d = P.degree();
  const unsigned prec = k.prec;
  const long scale = static_cast<long>(prec) - 96;
  Algebraic al;
  if (!isolate_near(P, k, &al)) {
    at.why = "no isolated root next to the float value";
    return at;
  }
  std::vector<Big> base;
  {
    Big x(1, prec);
    for (int i = 0; i < d; ++i) {
      base.push_back(x);
      x = Big(x * k.m, prec);
    }
  }
  std::array<Poly, 4> S, Nu;
  for (int j = 0; j < 4; ++j) {
    if (k.fixed[j]) {
      S[j] = Poly::constant(k.fixed_at[j]);
    } else if (!field_element(base, k.s[j], scale, &S[j], &at.more_bits)) {
      at.why = at.more_bits ? "a finger needs more than " + std::to_string(prec) + " bits" : "finger not in Q(M_w^2)";
      return at;
    }
  }
  // Exact arithmetic in Q[x]/(P) on integer numerators (ZP); the fingers over one
  // common denominator, the affine rows over theirs
  const std::vector<Integer> Pz = P.primitive_integer();
  std::array<ZP, 4> T;
  Integer DS(1);
  for (int j = 0; j < 4; ++j) {
    T[j] = zp_of(S[j]);
    mpz_lcm(DS.get_mpz_t(), DS.get_mpz_t(), T[j].den.get_mpz_t());
  }
  for (int j = 0; j < 4; ++j) {
    const Integer m = DS / T[j].den;
    for (auto& v : T[j].c) v *= m;
    T[j].den = DS;
  }
  auto aff = [&](const std::array<Rational, 5>& g) {
    Integer Dg(1);
    for (const Rational& q : g) mpz_lcm(Dg.get_mpz_t(), Dg.get_mpz_t(), q.get_den_mpz_t());
    ZP r;
    r.c.assign(static_cast<std::size_t>(std::max(d, 1)), Integer(0));
    r.c[0] = Integer(g[0] * Dg) * DS;
    for (int j = 0; j < 4; ++j) {
      if (g[1 + j] == 0) continue;
      const Integer G(g[1 + j] * Dg);
      for (std::size_t t = 0; t < T[j].c.size(); ++t) mpz_addmul(r.c[t].get_mpz_t(), G.get_mpz_t(), T[j].c[t].get_mpz_t());
    }
    r.den = Dg * DS;
    r.trim();
    return r;
  };
  ZP X;
  X.c = {Integer(0), Integer(1)};
  auto sign_at = [&](const ZP& q) { return sign_at_root(al, q); };
  std::array<ZP, 4> det, F;
  std::array<std::array<ZP, 4>, 4> dF;
  for (int i = 0; i < 4; ++i) {
    det[i] = aff(f.det[i]);
    const ZP kx = aff(f.K[i][0]), ky = aff(f.K[i][1]);
    const Rational kz = f.K[i][2][0];
    const ZP Q = zreduce(kx * kx + ky * ky + zp_const(f.rho2 * kz * kz), Pz);
    F[i] = zreduce(det[i] * det[i] - X * Q, Pz);
    if (!k.active[i]) continue;
    for (int j = 0; j < 4; ++j)
      dF[i][j] = zreduce(det[i] * Rational(2 * f.det[i][1 + j]) -
                             X * (kx * Rational(2 * f.K[i][0][1 + j]) + ky * Rational(2 * f.K[i][1][1 + j])),
                         Pz);
  }
  for (int i = 0; i < 4; ++i)
    if (k.active[i] && !F[i].zero()) {
      at.why = "active facet equation fails";
      return at;
    }
  // Multipliers nu_i = N_i / D: Cramer's rule on the sum row and |A| - 1 of the rows
  // sum_i nu_i dF_i/ds_j = 0 (j free, or fixed inside the box), D(alpha) != 0; the
  // other rows are verified below. (Integer relations only where no such choice works.)
  std::vector<int> A;
  for (int i = 0; i < 4; ++i)
    if (k.active[i]) A.push_back(i);
  const std::size_t na = A.size();
  std::array<ZP, 4> N;
  ZP D;
  {
    std::vector<int> eq;  // the equality rows' fingers
    for (int j = 0; j < 4; ++j)
      if (!k.fixed[j] || (k.fixed_at[j] != 0 && k.fixed_at[j] != 1)) eq.push_back(j);
    bool found = false;
    const int ne = static_cast<int>(eq.size());
    for (int mask = 0; mask < (1 << ne) && !found; ++mask) {
      if (__builtin_popcount(mask) != static_cast<int>(na) - 1) continue;
      std::vector<std::vector<ZP>> M;  // rows: the chosen stationarity rows, then the sum row
      for (int q = 0; q < ne; ++q)
        if ((mask >> q) & 1) {
          std::vector<ZP> row;
          for (int i : A) row.push_back(dF[i][eq[q]]);
          M.push_back(std::move(row));
        }
      M.emplace_back(na, zp_const(Rational(1)));
      const ZP det_m = zdet(M, Pz);
      if (det_m.zero() || sign_at(det_m) == 0) continue;
      // N_c: column c replaced by the right-hand side (0, .., 0, 1)
      for (std::size_t c = 0; c < na; ++c) {
        std::vector<std::vector<ZP>> Mc = M;
        for (std::size_t r = 0; r < na; ++r) Mc[r][c] = r + 1 == na ? zp_const(Rational(1)) : ZP();
        N[A[c]] = zdet(Mc, Pz);
      }
      D = det_m;
      found = true;
    }
    if (!found) {
      for (int i : A) {
        Poly nu;
        if (!field_element(base, k.nu[i], scale, &nu, &at.more_bits)) {
          at.why = at.more_bits ? "a multiplier needs more than " + std::to_string(prec) + " bits" : "multiplier not in Q(M_w^2)";
          return at;
        }
        N[i] = zp_of(nu);
      }
      D = zp_const(Rational(1));
    }
  }
  const int sD = sign_at(D);
  // exact verification modulo P (nu = N / D: equalities on N, signs times sign(D))
  {
    ZP sum = -D;
    for (int i : A) sum = sum + N[i];
    if (!zreduce(sum, Pz).zero()) {
      at.why = "multipliers do not sum to 1";
      return at;
    }
  }
  for (int j = 0; j < 4; ++j) {
    ZP g;
    for (int i : A) g = g + N[i] * dF[i][j];
    g = zreduce(g, Pz);
    if (!k.fixed[j]) {
      if (!g.zero()) {
        at.why = "stationarity fails";
        return at;
      }
      // the free finger inside the box: 0 <= s_j <= 1
      const int lo = sign_at(T[j]), hi = sign_at(zp_const(Rational(1)) - T[j]);
      if (lo < 0 || hi < 0) {
        at.why = "free finger outside [0, 1]";
        return at;
      }
      continue;
    }
    const int sg = sign_at(g) * sD;
    if (k.fixed_at[j] == 0 && sg > 0) {
      at.why = "a finger at s = 0 wants to move in";
      return at;
    }
    if (k.fixed_at[j] == 1 && sg < 0) {
      at.why = "a finger at s = 1 wants to move in";
      return at;
    }
    if (k.fixed_at[j] != 0 && k.fixed_at[j] != 1 && sg != 0) {
      at.why = "a fixed interior finger is not stationary";
      return at;
    }
  }
  for (int i = 0; i < 4; ++i) {
    if (sign_at(det[i]) <= 0) {
      at.why = "not force closure at the exact point";
      return at;
    }
    if (sign_at(F[i]) < 0) {
      at.why = "an inactive facet is nearer";
      return at;
    }
    if (k.active[i] && sign_at(N[i]) * sD < 0) {
      at.why = "negative multiplier";
      return at;
    }
  }
  at.ok = true;
  at.alpha = al;
  at.S = S;
  return at;
}

}  // namespace

void output_interval(const Algebraic& x, Rational* lo, Rational* hi) {
  if (x.is_rational) {
    *lo = x.value - two_pow(-110);
    *hi = x.value + two_pow(-110);
  } else {
    Algebraic y = x;
    y.refine(two_pow(-110));
    *lo = y.lo;
    *hi = y.hi;
  }
}

namespace {
// dst = src at src's precision (an mpf assignment keeps the target's precision).
void assign_kkt(KktPoint& dst, const KktPoint& src) {
  for (int j = 0; j < 4; ++j) {
    dst.s[j].set_prec(src.prec);
    dst.nu[j].set_prec(src.prec);
  }
  dst.m.set_prec(src.prec);
  dst = src;
}
}  // namespace

ExactMw exact_mw(const Polygon& P, const Problem& p, const Vec4& s0, KktPoint* kkt) {
  ExactMw out;
  if (!P.rational_normal()) {
    out.note = "polygon is not rational-normal";
    return out;
  }
  const FacetAlgebra<Rational> f = facet_algebra_exact(P, p.as, p.sigma);
  const std::array<Rational, 4> lo{0, 0, 0, 0}, hi{1, 1, 1, 1};
  KktPoint prev;
  {
    // Newton's first steps from the float point at 256 bits (cheap), then each tier
    // from the previous one (about two steps)
    const PrecScope scope(256);
    const KktPoint k0 = polish_kkt(P, p, s0, lo, hi, 256);
    if (k0.ok) assign_kkt(prev, k0);
  }
  // Precision and degree grow together (a degree-d relation of height H needs about
  // (d + 1) log2 H bits); a degree is tried only when a significant relation shows.
  // The first tier is predicted from the facet algebra's coefficients: on the bench
  // and paper30 polygons P's height is 1.1-1.13x their largest numerator's bits (a
  // wrong guess costs time, never a result).
  std::vector<ExactTier> tiers;
  {
    long nb = 0;
    auto acc = [&](const Rational& q) { nb = std::max<long>(nb, static_cast<long>(mpz_sizeinbase(q.get_num_mpz_t(), 2))); };
    for (const auto& r : f.det)
      for (const Rational& q : r) acc(q);
    for (const auto& c : f.K)
      for (const auto& r : c)
        for (const Rational& q : r) acc(q);
    acc(f.rho2);
    const long h = nb * 9 / 8 + 32;  // a degree-3 P's height, predicted
    const long p0 = std::min<long>(kExactTiers.back().prec, std::max<long>(kExactTiers.front().prec, (4 * (h + 28) + 96 + 63) / 64 * 64));
    int dmax = p0 <= kExactTiers.front().prec ? kExactTiers.front().dmax : 4;
    for (const ExactTier& t : kExactTiers)
      if (t.prec <= p0) dmax = std::max(dmax, t.dmax);
    tiers.push_back({static_cast<unsigned>(p0), dmax});
    for (const ExactTier& t : kExactTiers)
      if (t.prec > p0 * 5 / 4) tiers.push_back(t);
  }
  for (const ExactTier& t : tiers) {
    const PrecScope scope(t.prec);
    KktPoint k = polish_kkt(P, p, s0, lo, hi, t.prec, prev.ok ? &prev : nullptr);
    if (!k.ok && prev.ok) k = polish_kkt(P, p, s0, lo, hi, t.prec);  // (cold, as at the first tier)
    if (!k.ok) {
      out.note = k.note;
      return out;
    }
    assign_kkt(prev, k);
    if (kkt) *kkt = k;  // (at the caller's precision)
    bool more_bits = false;
    for (int d = 1; d <= t.dmax && !more_bits; ++d) {
      const MinPoly mp = find_minpoly(k, d);
      if (!mp.ok) {
        if (!mp.no_relation) out.note = "degree " + std::to_string(d) + ": " + mp.why;
        continue;
      }
      // P is known: the fingers' relations (heights up to ~1.5x P's on the bench and
      // paper30 polygons) at the precision that this predicts, raised x1.5 if short
      // (first at this tier's precision when fingers as high as P would pass: on half
      // of the bench polygons they are)
      Attempt at;
      unsigned want = finger_precision(d, mp.height);
      if (static_cast<long>(k.prec) - 96 >= (d + 1) * (mp.height + d + 1 + kRelationMargin + 8)) want = k.prec;
      for (;;) {
        if (want > k.prec) {
          KktPoint k2 = polish_kkt(P, p, s0, lo, hi, want, &k);
          if (!k2.ok) k2 = polish_kkt(P, p, s0, lo, hi, want);
          if (!k2.ok) {
            at.why = k2.note;
            break;
          }
          assign_kkt(k, k2);
          if (kkt) *kkt = k;
        }
        const PrecScope inner(k.prec);
        at = derive(f, k, mp.P);
        if (at.ok || !at.more_bits || k.prec >= kExactTiers.back().prec) break;
        want = std::min(kExactTiers.back().prec,
                        std::max(finger_precision(d, mp.height), (k.prec * 3 / 2 + 63) / 64 * 64));
      }
      if (!at.ok) {
        out.note = "degree " + std::to_string(d) + ": " + at.why;
        more_bits = at.more_bits;
        continue;
      }
      out.ok = true;
      out.sq = at.alpha;
      // irreducibility: degree 1, or irreducible mod a prime (then alpha is not
      // rational either); otherwise a rational alpha is looked for
      out.irreducible = out.sq.is_rational || proven_irreducible(out.sq.p.primitive_integer());
      if (!out.irreducible) out.sq.detect_rational(512);
      out.irreducible = out.irreducible || out.sq.is_rational;
      // the point
      Algebraic al = out.sq;
      out.point_exact = al.is_rational;
      for (int j = 0; j < 4; ++j) {
        if (k.fixed[j]) {
          out.s[j] = k.fixed_at[j];
          continue;
        }
        if (al.is_rational) {
          out.s[j] = at.S[j].eval(al.value);
          continue;
        }
        Algebraic b = al;
        for (long bits = 128;; bits += 64) {
          b.refine(two_pow(-bits));
          if (b.is_rational) {
            out.s[j] = at.S[j].eval(b.value);
            break;
          }
          // an MPFI enclosure, rounded outward to multiples of 2^-128
          const Interval e = enclose_mp(at.S[j], b.lo, b.hi, enclosure_bits(b, at.S[j]));
          const Rational g = two_pow(128);
          Integer l, h;
          const Rational el = e.lower_rational() * g, eh = e.upper_rational() * g;
          mpz_fdiv_q(l.get_mpz_t(), el.get_num_mpz_t(), el.get_den_mpz_t());
          mpz_cdiv_q(h.get_mpz_t(), eh.get_num_mpz_t(), eh.get_den_mpz_t());
          const Rational lo = Rational(l) / g, hi = Rational(h) / g;
          if (hi - lo < two_pow(-112)) {
            out.s[j] = complex::simplest_rational(lo, hi);
            break;
          }
          if (bits > 4096) {
            out.ok = false;
            out.note = "could not enclose a finger";
            return out;
          }
        }
        if (out.s[j] < 0) out.s[j] = 0;
        if (out.s[j] > 1) out.s[j] = 1;
      }
      // M_w = sqrt(M_w^2): a root of P(x^2)
      if (out.sq.is_rational) {
        Rational r;
        if (rational_sqrt(out.sq.value, &r)) {
          out.mw.is_rational = true;
          out.mw.value = out.mw.lo = out.mw.hi = r;
          out.mw.p = Poly({-r, Rational(1)});
          return out;
        }
      }
      const Poly& p = out.sq.p;
      std::vector<Rational> c2(2 * p.degree() + 1, Rational(0));
      for (int i = 0; i <= p.degree(); ++i) c2[2 * i] = p.coeff(i);
      Algebraic mw;
      mw.p = Poly(c2).squarefree();
      Algebraic sq = out.sq;
      if (sq.is_rational) {
        // an irrational square root of a rational: isolate it directly
        sq.lo = sq.hi = sq.value;
      }
      const unsigned pr = 512;
      Big kf(sqrt(Big(k.m, pr)), pr);
      for (long bits = 200;; bits += 100) {
        const Rational e = two_pow(-bits);
        const Rational klo = exact_of(kf) - e, khi = exact_of(kf) + e;
        // (klo^2, khi^2) contains alpha's isolating interval and no other root of P,
        // so sqrt(alpha) is the one root of P(x^2) in (klo, khi)
        const Rational l2 = klo * klo, h2 = khi * khi;
        if (klo > 0 && isolates(mw.p, klo, khi) &&
            (sq.is_rational ? (l2 < sq.value && h2 > sq.value) : (l2 <= sq.lo && h2 >= sq.hi && isolates(sq.p, l2, h2)))) {
          mw.lo = klo;
          mw.hi = khi;
          break;
        }
        if (bits > 400) {
          out.ok = false;
          out.note = "could not isolate M_w";
          return out;
        }
      }
      out.mw = mw;
      return out;
    }
    if (more_bits) break;  // (the fingers need more than the last tier's precision)
  }
  out.budget = true;
  out.note = "beyond the exact derivation's budget (degree <= " + std::to_string(kExactTiers.back().dmax) + ", " +
             std::to_string(kExactTiers.back().prec) + " bits)" + (out.note.empty() ? std::string() : "; last: " + out.note);
  return out;
}

namespace {

// Kt_i(s) with its z component scaled by rho, and det_i(s).
struct FacetAt {
  Big d;
  std::array<Big, 3> K;
};
FacetAt facet_at(const FacetAlgebra<Big>& f, const Big& rho, int i, const std::array<Big, 4>& s, unsigned prec) {
  return {affine_at(f.det[i], s, prec),
          {affine_at(f.K[i][0], s, prec), affine_at(f.K[i][1], s, prec), Big(affine_at(f.K[i][2], s, prec) * rho, prec)}};
}

// The maximiser over the box of L_K(s) = sum_i mu_i (det_i(s) - K |Kt_i(s)|) (concave),
// by projected Newton steps from s (a search: the leaf built from it is verified).
std::array<Big, 4> level_point(const FacetAlgebra<Big>& f, const Big& rho, const std::array<Big, 4>& mu,
                               const LeafLevel& lv, std::array<Big, 4> s, unsigned prec) {
  const Big K = mk(lv.K, prec);
  std::array<Big, 4> lo, hi;
  for (int j = 0; j < 4; ++j) {
    lo[j] = mk(lv.lo[j], prec);
    hi[j] = mk(lv.hi[j], prec);
    if (s[j] < lo[j]) s[j] = lo[j];
    if (s[j] > hi[j]) s[j] = hi[j];
  }
  // L_K(x), and false where a facet of the leaf degenerates (|Kt_i| = 0: two fingers at
  // one point, where L_K is not smooth): such points are never taken
  auto value = [&](const std::array<Big, 4>& x, Big& L) {
    L = Big(0, prec);
    for (int i = 0; i < 4; ++i) {
      if (sgn(mu[i]) == 0) continue;
      const FacetAt a = facet_at(f, rho, i, x, prec);
      const Big n(sqrt(a.K[0] * a.K[0] + a.K[1] * a.K[1] + a.K[2] * a.K[2]), prec);
      if (sgn(n) == 0) return false;
      L += mu[i] * (a.d - K * n);
    }
    return true;
  };
  Big cur(0, prec);
  if (!value(s, cur)) return s;
  const Big stop = pow2(-static_cast<long>(prec) + 48, prec);
  for (int it = 0; it < 80; ++it) {
    std::array<Big, 4> g;
    std::array<std::array<Big, 4>, 4> H;
    for (int j = 0; j < 4; ++j) {
      g[j] = Big(0, prec);
      for (auto& h : H[j]) h = Big(0, prec);
    }
    Big size(0, prec);  // the scale of L's terms, for the stopping test
    for (int i = 0; i < 4; ++i) {
      if (sgn(mu[i]) == 0) continue;
      const FacetAt a = facet_at(f, rho, i, s, prec);
      const Big n(sqrt(a.K[0] * a.K[0] + a.K[1] * a.K[1] + a.K[2] * a.K[2]), prec);
      size += mu[i] * (abs(a.d) + K * n);
      // d Kt_i / d s_j has no z component (K_z is constant)
      const auto& Kx = f.K[i][0];
      const auto& Ky = f.K[i][1];
      std::array<Big, 4> kc;  // Kt_i . d Kt_i / d s_j
      for (int j = 0; j < 4; ++j) {
        kc[j] = Big(a.K[0] * Kx[1 + j] + a.K[1] * Ky[1 + j], prec);
        g[j] += mu[i] * (f.det[i][1 + j] - K * kc[j] / n);
      }
      for (int j = 0; j < 4; ++j)
        for (int l = 0; l < 4; ++l) {
          const Big cc(Kx[1 + j] * Kx[1 + l] + Ky[1 + j] * Ky[1 + l], prec);
          H[j][l] -= K * mu[i] * (cc / n - kc[j] * kc[l] / (n * n * n));
        }
    }
    // free coordinates: not held at a bound by the gradient
    std::array<bool, 4> fr{};
    Big worst(0, prec);
    for (int j = 0; j < 4; ++j) {
      fr[j] = !((s[j] <= lo[j] && sgn(g[j]) <= 0) || (s[j] >= hi[j] && sgn(g[j]) >= 0));
      if (fr[j]) worst = std::max(worst, Big(abs(g[j]) * (hi[j] - lo[j]), prec));
    }
    if (worst <= stop * size) break;
    // (-H + tau I) d = g on the free coordinates; tau regularises the directions in
    // which L is affine (their steps then run to a bound).
    Big hmax(0, prec);
    for (int j = 0; j < 4; ++j)
      for (int l = 0; l < 4; ++l) hmax = std::max(hmax, Big(abs(H[j][l]), prec));
    const Big tau = Big(hmax * pow2(-static_cast<long>(prec) / 2, prec) + pow2(-static_cast<long>(prec), prec), prec);
    std::vector<int> F;
    for (int j = 0; j < 4; ++j)
      if (fr[j]) F.push_back(j);
    const std::size_t m = F.size();
    std::vector<std::vector<Big>> A(m, std::vector<Big>(m + 1, Big(0, prec)));
    for (std::size_t a = 0; a < m; ++a) {
      for (std::size_t b = 0; b < m; ++b) A[a][b] = Big(-H[F[a]][F[b]], prec);
      A[a][a] += tau;
      A[a][m] = g[F[a]];
    }
    for (std::size_t c = 0; c < m; ++c) {  // -H + tau I is positive definite: no pivoting needed
      for (std::size_t r = c + 1; r < m; ++r) {
        const Big t(A[r][c] / A[c][c], prec);
        for (std::size_t k2 = c; k2 <= m; ++k2) A[r][k2] -= t * A[c][k2];
      }
    }
    std::vector<Big> d(m, Big(0, prec));
    for (std::size_t c = m; c-- > 0;) {
      Big t(A[c][m], prec);
      for (std::size_t k2 = c + 1; k2 < m; ++k2) t -= A[c][k2] * d[k2];
      d[c] = Big(t / A[c][c], prec);
    }
    // the projected step, halved until L_K grows (no growth: converged)
    bool improved = false;
    Big step(1, prec);
    for (int halve = 0; halve < 60 && !improved; ++halve, step /= 2) {
      std::array<Big, 4> x = s;
      for (std::size_t a = 0; a < m; ++a) {
        x[F[a]] += step * d[a];
        if (x[F[a]] < lo[F[a]]) x[F[a]] = lo[F[a]];
        if (x[F[a]] > hi[F[a]]) x[F[a]] = hi[F[a]];
      }
      Big val(0, prec);
      if (value(x, val) && val > cur) {
        improved = true;
        s = x;
        cur = val;
      }
    }
    if (!improved) break;
  }
  return s;
}

}  // namespace

ProofNode kkt_leaf(const Polygon& P, const KktPoint& k, int bits, const LeafLevel* level) {
  const PrecScope scope(std::max<unsigned>(k.prec, 2 * bits + 64));
  ProofNode n;
  const unsigned prec = std::max<unsigned>(k.prec, 2 * bits + 64);
  const FacetAlgebra<Big> f = facet_algebra_big(P, k.a, k.sigma, prec);
  const Big rho(sqrt(f.rho2), prec);
  std::array<Big, 4> mu, s;
  for (int j = 0; j < 4; ++j) s[j] = Big(k.s[j], prec);
  Big mx(0, prec);
  for (int i = 0; i < 4; ++i) {
    const FacetAt a = facet_at(f, rho, i, s, prec);
    mu[i] = Big(k.active[i] && sgn(k.nu[i]) > 0 ? Big(k.nu[i] * a.d, prec) : Big(0, prec), prec);
    if (mu[i] > mx) mx = mu[i];
  }
  if (level) s = level_point(f, rho, mu, *level, s, prec);
  std::array<std::array<Big, 3>, 4> v;
  for (int i = 0; i < 4; ++i) {
    const FacetAt a = facet_at(f, rho, i, s, prec);
    const Big nn(sqrt(a.K[0] * a.K[0] + a.K[1] * a.K[1] + a.K[2] * a.K[2]), prec);
    for (int c = 0; c < 3; ++c) v[i][c] = sgn(nn) > 0 ? Big(a.K[c] / nn, prec) : Big(0, prec);
  }
  const Big scale = pow2(bits, prec);
  auto dyadic = [&](const Big& x) {
    Rational q(round_big(Big(x * scale, prec)));
    q /= two_pow(bits);
    q.canonicalize();
    return q;
  };
  const Rational shrink = 1 - two_pow(-(bits - 8));
  for (int i = 0; i < 4; ++i) {
    n.mu[i] = sgn(mx) > 0 ? dyadic(Big(mu[i] / mx, prec)) : Rational(0);
    if (n.mu[i] < 0) n.mu[i] = 0;
    std::array<Rational, 3> w;
    for (int c = 0; c < 3; ++c) w[c] = dyadic(v[i][c]);
    for (int it = 0; it < 64 && w[0] * w[0] + w[1] * w[1] + w[2] * w[2] > 1; ++it)
      for (auto& x : w) x *= shrink;
    n.v[i] = w;
  }
  return n;
}

Rational rational_near(const Big& x, long bits) {
  const Rational c = exact_of(x), e = two_pow(-bits);
  Rational q = complex::simplest_rational(c - e, c + e);
  if (q < 0) q = 0;
  if (q > 1) q = 1;
  return q;
}

MwFinish finish_mw_exact(const Polygon& P, const OptimizeOptions& o, const FastPolygon& F,
                         const std::vector<NearOptimum>& near, double best, const Grasp& float_grasp) {
  // the KKT points kept here (for the certificate leaves) carry 1024 bits
  mpf_set_default_prec(std::max<mp_bitcnt_t>(mpf_get_default_prec(), 1024));
  MwFinish out;
  out.fingers = float_grasp;
  const bool rn = P.rational_normal() && o.exact_mw;
  out.requested = rn;
  struct Cand {
    KktPoint k;
    ExactMw e;
  };
  std::vector<Cand> got;
  std::size_t failed = 0;
  // GMP's default float precision is process-wide and the derivation's precision
  // scopes raise and restore it: concurrent optimize() calls (grasp experiment's
  // threads) must not interleave them, or a scope's exit would lower another's working
  // precision (a slower or failed derivation, never a wrong one: the proof is exact).
  static std::mutex exact_mutex;
  std::unique_lock<std::mutex> lock(exact_mutex, std::defer_lock);
  if (rn) lock.lock();
  for (const NearOptimum& c : near) {
    if (c.value < best * (1 - kNearTie)) continue;
    const Problem p = make_problem(F, c.a, c.sigma);
    Cand cd;
    if (rn) {
      cd.e = exact_mw(P, p, c.s, &cd.k);
      if (!cd.e.ok) {
        ++failed;
        out.why = cd.e.note;
        continue;
      }
    } else {
      cd.k = polish_kkt(P, p, c.s, {0, 0, 0, 0}, {1, 1, 1, 1}, 512);
      if (!cd.k.ok) {
        ++failed;
        out.why = cd.k.note;
        continue;
      }
    }
    got.push_back(std::move(cd));
  }
  if (got.empty()) return out;
  std::size_t w = 0;
  for (std::size_t t = 1; t < got.size(); ++t) {
    const bool better = rn ? complex::compare(got[t].e.sq, got[w].e.sq) > 0 : got[t].k.m > got[w].k.m;
    if (better) w = t;
  }
  const Cand& c = got[w];
  Grasp g;
  for (int j = 0; j < 4; ++j) g[j] = Finger{c.k.a.edges[j], rn ? c.e.s[j] : rational_near(c.k.s[j], 112)};
  out.fingers = better_grasp(P, g, float_grasp, o.precision);
  out.polished = true;
  out.kkt = c.k;
  out.failed = failed;
  if (rn && failed == 0) {
    // (a near-tied candidate that could not be solved might be the larger one: then
    // no exact claim; the float optimum keeps its certified gap)
    out.exact = true;
    out.e = c.e;
  }
  return out;
}

void set_mw_algebraic(const Polygon& P, const MwFinish& fin, OptimizeResult& r) {
  if (fin.failed)
    r.notes.push_back(std::to_string(fin.failed) + " near-tied candidate(s) could not be solved " +
                      (P.rational_normal() ? "exactly" : "in high precision") + " (" + fin.why + ")");
  if (!fin.exact) {
    if (!P.rational_normal()) {
      r.algebraic_missing = "the polygon is not rational-normal";
    } else if (!fin.requested) {
      r.algebraic_missing = "turned off (--no-exact)";
    } else {
      r.algebraic_missing = "could not be derived: " + fin.why;
      r.notes.push_back("the exact M_w optimum could not be derived (" + fin.why + "); the optimum is a float");
    }
    return;
  }
  const ExactMw& e = fin.e;
  r.has_algebraic = true;
  r.algebraic_coeffs = e.mw.integer_coeffs();
  output_interval(e.mw, &r.iso_lo, &r.iso_hi);
  r.has_squared = true;
  r.squared_coeffs = e.sq.integer_coeffs();
  output_interval(e.sq, &r.squared_lo, &r.squared_hi);
  r.algebraic_irreducible = e.irreducible;
  const int d = e.sq.p.degree();
  std::string msg = "exact optimum (rational-normal polygon): M_w^2 is ";
  if (e.sq.is_rational)
    msg += "the rational " + to_string(e.sq.value);
  else
    msg += std::string("a root of a degree-") + std::to_string(d) + " integer polynomial, " +
           (e.irreducible ? "proven irreducible" : "squarefree (irreducibility not proven)");
  msg += ", proved the assignment's maximum by an exact KKT point in Q(M_w^2)";
  r.notes.push_back(msg);
  if (e.point_exact && r.quality.exact && e.sq.is_rational && r.quality.mw_sq == e.sq.value) {
    r.notes.push_back("the reported fingers are the exact optimal point");
  } else if (r.quality.exact) {
    // |M_w^2(fingers) - root| <= the larger distance to the ends of the interval
    const Rational d1 = abs(Rational(r.squared_hi - r.quality.mw_sq)), d2 = abs(Rational(r.quality.mw_sq - r.squared_lo));
    r.notes.push_back("the reported fingers are a rational point within 2^-110 of the optimal point; their exact M_w^2 "
                      "differs from the root by less than " +
                      Interval(std::max(d1, d2), 64).upper_string(3));
  }
}

}  // namespace grasp::optimizer::mw
