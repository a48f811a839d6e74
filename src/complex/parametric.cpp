#include "complex/parametric.hpp"

#include <cmath>

#include "complex/small_lp.hpp"

namespace grasp::complex {

namespace {

using Mat5 = std::array<std::array<Rational, 5>, 5>;

void constraint_at(const std::vector<ParamRow>& rows, int q, const Rational& k, std::array<Rational, 5>& a,
                   Rational& b) {
  const int m = static_cast<int>(rows.size());
  if (q < m) {
    const ParamRow& r = rows[q];
    for (int j = 0; j < 4; ++j) a[j] = -(r.p.c[j] + k * r.q.c[j]);
    a[4] = 1;
    b = r.p.c[4] + k * r.q.c[4];
  } else {
    const int j = (q - m) / 2;
    for (auto& v : a) v = 0;
    if ((q - m) % 2 == 0) {
      a[j] = -1;
      b = 0;
    } else {
      a[j] = 1;
      b = 1;
    }
  }
}

// det(B), det(B) B^{-1} b and det(B) * row 4 of B^{-1}; false if singular.
bool adjugate_solve(const Mat5& B0, const std::array<Rational, 5>& b0, Rational& det, std::array<Rational, 5>& X,
                    std::array<Rational, 5>& Y) {
  std::array<std::array<Rational, 10>, 5> M;
  for (int r = 0; r < 5; ++r)
    for (int c = 0; c < 5; ++c) {
      M[r][c] = B0[r][c];
      M[r][5 + c] = r == c ? 1 : 0;
    }
  det = 1;
  for (int col = 0; col < 5; ++col) {
    int piv = -1;
    for (int r = col; r < 5; ++r)
      if (M[r][col] != 0) {
        piv = r;
        break;
      }
    if (piv < 0) return false;
    if (piv != col) {
      std::swap(M[piv], M[col]);
      det = -det;
    }
    det *= M[col][col];
    Rational inv = 1 / M[col][col];
    for (int c = 0; c < 10; ++c) M[col][c] *= inv;
    for (int r = 0; r < 5; ++r) {
      if (r == col || M[r][col] == 0) continue;
      Rational f = M[r][col];
      for (int c = 0; c < 10; ++c) M[r][c] -= f * M[col][c];
    }
  }
  for (int r = 0; r < 5; ++r) {
    Rational v = 0;
    for (int c = 0; c < 5; ++c) v += M[r][5 + c] * b0[c];
    X[r] = v * det;
    Y[r] = M[4][5 + r] * det;
  }
  return true;
}

struct BasisPolys {
  Poly D;
  std::array<Poly, 5> X, Y;
};

bool basis_polys(const std::vector<ParamRow>& rows, const std::array<int, 5>& basis, BasisPolys& out) {
  std::vector<Rational> ks, dv;
  std::array<std::vector<Rational>, 5> xv, yv;
  for (int t = 0; ks.size() < 6 && t < 40; ++t) {
    Rational k(t);
    Mat5 B;
    std::array<Rational, 5> b;
    for (int r = 0; r < 5; ++r) constraint_at(rows, basis[r], k, B[r], b[r]);
    Rational det;
    std::array<Rational, 5> X, Y;
    if (!adjugate_solve(B, b, det, X, Y)) continue;
    ks.push_back(k);
    dv.push_back(det);
    for (int c = 0; c < 5; ++c) {
      xv[c].push_back(X[c]);
      yv[c].push_back(Y[c]);
    }
  }
  if (ks.size() < 6) return false;
  out.D = interpolate(ks, dv);
  for (int c = 0; c < 5; ++c) {
    out.X[c] = interpolate(ks, xv[c]);
    out.Y[c] = interpolate(ks, yv[c]);
  }
  return true;
}

// Rigorous rational interval evaluation of q over [lo, hi]: returns the sign when
// the enclosure excludes 0, else 2 (undecided).
int interval_sign(const Poly& q, const Rational& lo, const Rational& hi) {
  if (q.zero()) return 0;
  Rational a = q.lead(), b = q.lead();
  for (int k = q.degree() - 1; k >= 0; --k) {
    Rational p1 = a * lo, p2 = a * hi, p3 = b * lo, p4 = b * hi;
    Rational mn = p1, mx = p1;
    for (const Rational* p : {&p2, &p3, &p4}) {
      if (*p < mn) mn = *p;
      if (*p > mx) mx = *p;
    }
    a = mn + q.coeff(k);
    b = mx + q.coeff(k);
  }
  if (a > 0) return 1;
  if (b < 0) return -1;
  return 2;
}

int sign_at(const Poly& q, const Algebraic& al) {
  if (al.is_rational) return sgn(q.eval(al.value));
  int s = interval_sign(q, al.lo, al.hi);
  return s != 2 ? s : al.sign_at(q);
}

// Divides out the rational roots of al.p other than al (keeps the interval).
void strip_rational_factors(Algebraic& al) {
  if (al.is_rational) return;
  for (Algebraic r : real_roots(al.p)) {
    if (compare(r, al) == 0) continue;
    if (!r.detect_rational(256)) continue;
    Poly q, rem;
    Poly::divmod(al.p, Poly({-r.value, Rational(1)}), q, rem);
    if (rem.zero()) al.p = q.monic();
  }
}

// Poly of an affine-in-k row coefficient: p + k q
Poly lin(const Rational& p, const Rational& q) { return Poly({p, q}); }

}  // namespace

// Whether the algebraic number is > 0 (exactly). A root k of Z_B at which B is proven
// optimal, with every A_i > 0 at s(k), is the program's optimum only for k > 0: then s(k)
// is a grasp of value k, and a grasp s' of value k' > k would give F(k) > 0 (min_r f_r(s'; .)
// is concave, positive at 0 and 0 at k'). For k <= 0 that argument fails, and an LP
// verified optimal at a negative root was once taken for the optimum (issue 10's campaign:
// a reported M_f of 0.2798 where a grasp of 0.2966 exists). (An A_i row tight at s(k)
// would mean A_i = 0 there, which the positivity test rejects: outcomes have none.)
namespace {
bool positive_root(const Algebraic& a) {
  if (a.is_rational) return sgn(a.value) > 0;
  if (sgn(a.lo) >= 0) return true;
  if (sgn(a.hi) <= 0) return false;
  const int s0 = sgn(a.p.eval(Rational(0)));  // lo < 0 < hi: is the root in (0, hi)?
  return s0 != 0 && s0 * sgn(a.p.eval(a.hi)) < 0;
}
}  // namespace

ParamOutcome solve_parametric(const std::vector<ParamRow>& given, const std::vector<Aff<Rational>>& positive,
                              double guess, const std::array<int, 5>* hint) {
  ParamOutcome out;
  // The numerators A_i as rows of their own (p = A_i, q = 0): then F(k) > 0 needs a point
  // where every A_i > 0 (the program's domain), so F vanishes at k* by construction, not
  // only where the rows A_i + k g_iv already force A_i > 0. (In issue 10's campaign the
  // missed optima came from real_roots, not from points outside the domain: with these
  // rows or without, the 570 M_f outputs compared were the same.) Their ids are
  // given.size() .. + positive.size() - 1 here; the box's ids after them are translated to
  // the caller's (m_given + 2j + side) in the hint and the outcome.
  std::vector<ParamRow> rows = given;
  for (const auto& g : positive) rows.push_back({g, Aff<Rational>{}});
  const int m = static_cast<int>(rows.size()), m_given = static_cast<int>(given.size()), extra = m - m_given;
  auto outer = [&](int q) { return q < m_given ? q : q - extra; };  // (no A_i row is tight at k*)
  Rational k(guess);
  std::array<int, 5> basis{};
  bool have = false;
  if (hint) {
    for (int c = 0; c < 5; ++c) basis[c] = (*hint)[c] < m_given ? (*hint)[c] : (*hint)[c] + extra;
    have = true;
  }
  const std::array<Rational, 4> lo{0, 0, 0, 0}, hi{1, 1, 1, 1};
  Rational width(1);
  width /= Rational(Integer(1) << 110);
  std::array<int, 5> prev_basis{};
  bool tried_hi = false;
  for (int round = 0; round < 8; ++round) {
    out.rounds = round + 1;
    std::vector<Aff<Rational>> at(m);
    for (int r = 0; r < m; ++r)
      for (int c = 0; c < 5; ++c) at[r].c[c] = rows[r].p.c[c] + k * rows[r].q.c[c];
    LpResult<Rational> lp = SmallLp<Rational>::solve(at, lo, hi, {0, 0, 0, 0}, have ? &basis : nullptr, false,
                                                     Rational(0), 5000);
    if (lp.status != LpStatus::Optimal) {
      out.note = "exact LP did not reach an optimum";
      return out;
    }
    basis = lp.basis;
    have = true;
    BasisPolys bp;
    if (!basis_polys(rows, basis, bp)) {
      out.note = "basis determinant vanishes identically";
      return out;
    }
    const Poly& Z = bp.X[4];
    if (Z.zero()) {
      out.note = "z vanishes identically on the basis";
      return out;
    }
    // Only a positive root can be k* (see positive_root); the one nearest the level.
    std::vector<Algebraic> roots = real_roots(Z);
    const double kd = to_double(k);
    std::size_t best = roots.size();
    double bd = 1e300;
    for (std::size_t i = 0; i < roots.size(); ++i) {
      double d = std::fabs(roots[i].to_double() - kd);
      if (positive_root(roots[i]) && d < bd) {
        bd = d;
        best = i;
      }
    }
    if (best == roots.size()) {
      out.note = roots.empty() ? "no real root" : "no positive root";
      return out;
    }
    Algebraic al = roots[best];
    al.refine(width);
    al.detect_rational(512);
    const int sD = sign_at(bp.D, al);
    bool good = sD != 0;
    // dual feasibility at the root
    for (int c = 0; c < 5 && good; ++c) good = sign_at(bp.Y[c], al) * sD >= 0;
    // primal feasibility and the active set
    std::vector<int> active;
    for (int q = 0; q < m + 8 && good; ++q) {
      bool in = false;
      for (int c = 0; c < 5; ++c) in = in || basis[c] == q;
      if (in) {
        active.push_back(q);
        continue;
      }
      Poly S;
      if (q < m) {
        const ParamRow& r = rows[q];
        S = bp.D * lin(r.p.c[4], r.q.c[4]) - bp.X[4];
        for (int j = 0; j < 4; ++j) S = S + bp.X[j] * lin(r.p.c[j], r.q.c[j]);
      } else {
        const int j = (q - m) / 2;
        S = (q - m) % 2 == 0 ? bp.X[j] : bp.D - bp.X[j];
      }
      const int ss = sign_at(S, al) * sD;
      if (ss < 0) good = false;
      if (ss == 0) active.push_back(q);
    }
    // positivity of the numerators at the optimal point
    for (const auto& g : positive) {
      if (!good) break;
      Poly G = bp.D * Poly::constant(g.c[4]);
      for (int j = 0; j < 4; ++j) G = G + bp.X[j] * Poly::constant(g.c[j]);
      good = sign_at(G, al) * sD > 0;
    }
    if (good) {
      strip_rational_factors(al);
      out.ok = true;
      out.root = al;
      for (int c = 0; c < 5; ++c) out.basis[c] = outer(basis[c]);
      for (int q : active) out.active.push_back(outer(q));
      Rational kk = al.is_rational ? al.value : al.lo;
      Rational dk = bp.D.eval(kk);
      if (dk == 0) {
        kk = al.hi;
        dk = bp.D.eval(kk);
      }
      for (int j = 0; j < 4; ++j) {
        Rational v = bp.X[j].eval(kk) / dk;
        if (v < 0) v = 0;
        if (v > 1) v = 1;
        out.point[j] = v;
      }
      return out;
    }
    // not optimal at the root: re-solve next to it (at a positive level)
    Rational next = al.is_rational ? al.value - width : al.lo;
    if (sgn(next) <= 0) next = al.is_rational ? al.value / 2 : al.hi / 2;
    if (basis == prev_basis) {
      if (tried_hi) {
        out.note = "basis at the root could not be certified";
        return out;
      }
      next = al.is_rational ? al.value + width : al.hi;
      tried_hi = true;
    }
    prev_basis = basis;
    k = next;
  }
  out.note = "no certified basis after 8 rounds";
  return out;
}

}  // namespace grasp::complex
