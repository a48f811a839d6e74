// Frictional contacts (MATH.md §9): exact force closure, facets and eps_mu, mu*.
// CGAL is used only for its certified double interval type (the filters).
#include "grasp/friction.hpp"

#include <CGAL/Interval_nt.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "grasp/error.hpp"
#include "kernel/friction_internal.hpp"

namespace grasp {

namespace {

using I = CGAL::Interval_nt<false>;

// An interval of doubles containing q (mpq_get_d truncates toward zero).
bool to_interval(const Rational& q, I* out) {
  double d = mpq_get_d(q.get_mpq_t());
  if (!std::isfinite(d)) return false;
  int s = sgn(q);
  if (s == 0) {
    *out = I(0.0);
    return true;
  }
  double e = std::nextafter(d, s > 0 ? HUGE_VAL : -HUGE_VAL);
  if (!std::isfinite(e)) return false;
  *out = s > 0 ? I(d, e) : I(e, d);
  return true;
}

// ---- exact sign of sum_i c_i sqrt(s_i), s_i >= 0 rational, at most 4 distinct s_i ----
struct Term {
  Rational c, s;
};

std::vector<Term> merge_terms(const std::vector<Term>& t) {
  std::vector<Term> m;
  for (const auto& x : t) {
    if (sgn(x.c) == 0 || sgn(x.s) == 0) continue;
    bool found = false;
    for (auto& y : m)
      if (y.s == x.s) {
        y.c += x.c;
        found = true;
        break;
      }
    if (!found) m.push_back(x);
  }
  m.erase(std::remove_if(m.begin(), m.end(), [](const Term& x) { return sgn(x.c) == 0; }), m.end());
  return m;
}

std::vector<Term> square_terms(const std::vector<Term>& a) {
  std::vector<Term> r;
  for (std::size_t i = 0; i < a.size(); ++i) {
    r.push_back({a[i].c * a[i].c * a[i].s, Rational(1)});
    for (std::size_t j = i + 1; j < a.size(); ++j) r.push_back({2 * a[i].c * a[j].c, a[i].s * a[j].s});
  }
  return r;
}

// Exact, by repeated squaring: sign(A + B) = sign(A) * sign(A^2 - B^2) when the halves
// A, B have opposite signs. With <= 4 distinct radicands the term count decreases.
int sqrt_sum_sign_exact(const std::vector<Term>& raw) {
  std::vector<Term> m = merge_terms(raw);
  if (m.empty()) return 0;
  if (m.size() == 1) return sgn(m[0].c);
  if (m.size() > 4) throw std::logic_error("sqrt_sum_sign_exact: more than 4 radicands");
  const std::size_t h = m.size() / 2;
  std::vector<Term> A(m.begin(), m.begin() + static_cast<long>(h)), B(m.begin() + static_cast<long>(h), m.end());
  const int sa = sqrt_sum_sign_exact(A), sb = sqrt_sum_sign_exact(B);
  if (sa == 0) return sb;
  if (sb == 0 || sa == sb) return sa;
  std::vector<Term> d = square_terms(A);
  for (const auto& x : square_terms(B)) d.push_back({-x.c, x.s});
  return sa * sqrt_sum_sign_exact(d);
}

// Filtered: certified double intervals first, then the exact procedure.
int sqrt_sum_sign(const std::vector<Term>& t) {
  bool ok = true;
  I iv[4][2];
  if (t.size() > 4) ok = false;
  for (std::size_t i = 0; ok && i < t.size(); ++i) ok = to_interval(t[i].c, &iv[i][0]) && to_interval(t[i].s, &iv[i][1]);
  if (ok) {
    int s = 0;
    {
      CGAL::Protect_FPU_rounding<true> guard;
      I sum(0.0);
      for (std::size_t i = 0; i < t.size(); ++i) sum += iv[i][0] * CGAL::sqrt(iv[i][1]);
      s = sum.inf() > 0 ? 1 : (sum.sup() < 0 ? -1 : 0);
    }
    if (s != 0) return s;
  }
  return sqrt_sum_sign_exact(t);
}

// ---- small exact polynomials (degree <= 3 in practice), coefficients low to high ----
using P = std::vector<Rational>;

void trim(P& p) {
  while (!p.empty() && sgn(p.back()) == 0) p.pop_back();
}
int deg(const P& p) { return static_cast<int>(p.size()) - 1; }
Rational eval(const P& p, const Rational& x) {
  Rational r = 0;
  for (std::size_t i = p.size(); i-- > 0;) r = r * x + p[i];
  return r;
}
P deriv(const P& p) {
  P d;
  for (std::size_t i = 1; i < p.size(); ++i) d.push_back(p[i] * static_cast<long>(i));
  trim(d);
  return d;
}
P pmod(P a, const P& b) {  // remainder of a / b, b != 0
  while (deg(a) >= deg(b) && !a.empty()) {
    const Rational f = a.back() / b.back();
    const int sh = deg(a) - deg(b);
    for (std::size_t i = 0; i < b.size(); ++i) a[i + sh] -= f * b[i];
    a.pop_back();
    trim(a);
  }
  return a;
}
P pdiv(P a, const P& b) {  // exact quotient a / b
  P q(static_cast<std::size_t>(std::max(0, deg(a) - deg(b) + 1)));
  while (deg(a) >= deg(b) && !a.empty()) {
    const Rational f = a.back() / b.back();
    const int sh = deg(a) - deg(b);
    q[sh] = f;
    for (std::size_t i = 0; i < b.size(); ++i) a[i + sh] -= f * b[i];
    a.pop_back();
    trim(a);
  }
  trim(q);
  return q;
}
P monic(P p) {
  if (p.empty()) return p;
  const Rational l = p.back();
  for (auto& c : p) c /= l;
  return p;
}
P pgcd(P a, P b) {
  trim(a);
  trim(b);
  while (!b.empty()) {
    P r = pmod(a, b);
    a = std::move(b);
    b = std::move(r);
  }
  return monic(a);
}
P squarefree(const P& p) { return monic(pdiv(p, pgcd(p, deriv(p)))); }

struct SturmSeq {
  std::vector<P> s;
  explicit SturmSeq(const P& p) {
    s.push_back(p);
    s.push_back(deriv(p));
    while (!s.back().empty()) {
      P r = pmod(s[s.size() - 2], s.back());
      for (auto& c : r) c = -c;
      s.push_back(r);
    }
    s.pop_back();
  }
  int variations(const Rational& x) const {
    int v = 0, last = 0;
    for (const auto& q : s) {
      const int sg = sgn(eval(q, x));
      if (sg == 0) continue;
      if (last != 0 && sg != last) ++v;
      last = sg;
    }
    return v;
  }
  int count(const Rational& a, const Rational& b) const { return variations(a) - variations(b); }  // (a, b]
};

Rational cauchy_bound(const P& p) {
  Rational m = 0;
  for (std::size_t i = 0; i + 1 < p.size(); ++i) m = std::max(m, Rational(abs(p[i] / p.back())));
  return m + 1;
}

std::vector<Integer> primitive_integer(const P& p) {
  Integer l = 1;
  for (const auto& c : p) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), c.get_den_mpz_t());
  std::vector<Integer> z;
  Integer g = 0;
  for (const auto& c : p) {
    Integer v = c.get_num() * (l / c.get_den());
    z.push_back(v);
    mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), v.get_mpz_t());
  }
  if (g != 0)
    for (auto& v : z) v /= g;
  if (!z.empty() && z.back() < 0)
    for (auto& v : z) v = -v;
  return z;  // low to high
}

Rational floor_q(const Rational& a) {
  Integer f;
  mpz_fdiv_q(f.get_mpz_t(), a.get_num_mpz_t(), a.get_den_mpz_t());
  return Rational(f);
}

}  // namespace

// The rational with the smallest denominator in [a, b], a <= b (friction_internal.hpp).
Rational simplest_in(const Rational& a, const Rational& b) {
  if (sgn(a) <= 0 && sgn(b) >= 0) return Rational(0);
  if (sgn(b) < 0) return -simplest_in(-b, -a);
  const Rational fl = floor_q(a);
  if (fl == a) return a;
  if (fl + 1 <= b) return fl + 1;
  Rational r = fl + 1 / simplest_in(1 / (b - fl), 1 / (a - fl));
  r.canonicalize();
  return r;
}

namespace {

// 2^e, exactly.
Rational pow2(long e) {
  Rational r(1);
  if (e >= 0) mpq_mul_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<unsigned long>(e));
  else mpq_div_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<unsigned long>(-e));
  return r;
}

// floor(log2 x) for x > 0.
long floor_log2(const Rational& x) {
  long e = static_cast<long>(mpz_sizeinbase(x.get_num_mpz_t(), 2)) - static_cast<long>(mpz_sizeinbase(x.get_den_mpz_t(), 2));
  if (x < pow2(e)) --e;  // x is in (2^(e-1), 2^(e+1))
  return e;
}

// A split point strictly inside (lo, hi), 0 < 4 lo < hi: the power of two halfway in
// exponent, so that brackets spanning thousands of binary orders (coordinates of 10^10000,
// issue 10) close in tens of steps instead of one step per order.
Rational exponent_midpoint(const Rational& lo, const Rational& hi) {
  const long a = floor_log2(lo), b = floor_log2(hi);  // b >= a + 2
  const long s = a + b + 1;
  return pow2(s >= 0 ? s / 2 : -((-s + 1) / 2));  // 2^floor(s / 2): a < floor(s / 2) < b
}

// The isolating interval reported for an irrational root (MuStar::lo, hi): (lo, hi),
// 0 <= lo < hi, holds p's only root there (a sign change) and is shrunk until
//   hi - lo <= 2^-64 min(1, lo) max(1, 2^-64 lo),
// that is the absolute width 2^-64 for roots in [1, 2^64] (as before), and a relative width
// of 2^-64 below 1 (a sliver's mu* of 1e-50 gets an interval with lo > 0, issue 10) and
// 2^-128 above 2^64. Brackets far wider than the root are first closed in exponent (from
// lo = 0 by doubling steps), so a root near 2^-66000 takes tens of steps. Returns true and
// sets *root when a split point hits the root (never for an irreducible p of degree >= 2).
bool isolate_for_output(const P& p, Rational& lo, Rational& hi, Rational* root) {
  const int slo = sgn(eval(p, lo));
  auto split = [&](const Rational& m) {
    const int sm = sgn(eval(p, m));
    if (sm == 0) *root = m;
    else (sm == slo ? lo : hi) = m;
    return sm == 0;
  };
  const Rational tiny = pow2(-64);
  if (hi - lo <= pow2(64))
    while (hi - lo > tiny)
      if (split((lo + hi) / 2)) return true;
  for (long k = 1; sgn(lo) == 0; k *= 2)
    if (split(pow2(floor_log2(hi) - k))) return true;
  while (hi > 4 * lo)
    if (split(exponent_midpoint(lo, hi))) return true;
  for (;;) {
    Rational target = tiny;
    if (lo < 1) target *= lo;
    else if (lo > pow2(64)) target *= lo * tiny;
    if (hi - lo <= target) return false;
    if (split((lo + hi) / 2)) return true;
  }
}

// A float near p's root in (lo, hi) (a sign change, p's only root there): the interval
// bisected until its ends are the same or adjacent doubles, so within an ulp, whatever the
// root's size. A root outside the doubles' range ends at 0 or infinity at once (both ends
// round to it).
double root_double(const P& p, Rational lo, Rational hi) {
  const int slo = sgn(eval(p, lo));
  for (;;) {
    const double l = to_double(lo), h = to_double(hi);
    if (l == h || std::nextafter(l, h) == h) return l;
    const Rational m = (lo + hi) / 2;
    const int sm = sgn(eval(p, m));
    if (sm == 0) return to_double(m);
    (sm == slo ? lo : hi) = m;
  }
}

// Narrows (lo, hi), which holds the only root x* of p there (a sign change), to a width of
// at most 1 / t (t > 0 an integer), or finds x* = m / t for an integer m (returns true and
// sets *root). With z = c p the primitive integer form (primitive_integer), y = t x turns z into the integer
// polynomial G(y) = t^d z(y / t) = sum z_i t^(d-i) y^i, with the root t x*, and the integer
// bracket (L, U) around it is closed by Newton steps on integers, each followed by a probe
// of the neighbouring integer and safeguarded by bisection: tens of steps for a root of
// 66,000 bits (issue 10), where halving takes one step per bit.
bool narrow(const std::vector<Integer>& z, const Integer& t, Rational& lo, Rational& hi, Rational* root) {
  const std::size_t d = z.size() - 1;
  std::vector<Integer> G(d + 1), dG(d);
  Integer pw = 1;  // t^(d-i)
  for (std::size_t i = d + 1; i-- > 0;) {
    G[i] = z[i] * pw;
    pw *= t;
  }
  for (std::size_t i = 1; i <= d; ++i) dG[i - 1] = G[i] * static_cast<unsigned long>(i);
  auto ev = [](const std::vector<Integer>& c, const Integer& y) {
    Integer v = 0;
    for (std::size_t i = c.size(); i-- > 0;) v = v * y + c[i];
    return v;
  };
  const int slo = sgn(eval(P(z.begin(), z.end()), lo));  // G's sign left of the root (t^d > 0)
  const Rational tlo = Rational(t) * lo, thi = Rational(t) * hi;
  Integer L, U;
  mpz_cdiv_q(L.get_mpz_t(), tlo.get_num_mpz_t(), tlo.get_den_mpz_t());
  mpz_fdiv_q(U.get_mpz_t(), thi.get_num_mpz_t(), thi.get_den_mpz_t());
  auto at = [&](const Integer& m) {
    Rational q = Rational(m) / Rational(t);
    q.canonicalize();
    return q;
  };
  auto hit = [&](const Integer& m) {
    *root = at(m);
    lo = hi = *root;
    return true;
  };
  if (L > U) return false;  // no integer in (t lo, t hi): the width is at most 1 / t
  const Integer gL = ev(G, L), gU = ev(G, U);
  if (sgn(gL) == 0) return hit(L);
  if (sgn(gU) == 0) return hit(U);
  if (sgn(gL) != slo) {  // the root is in (t lo, L)
    hi = at(L);
    return false;
  }
  if (sgn(gU) == slo) {  // the root is in (U, t hi)
    lo = at(U);
    return false;
  }
  // G(L) and G(U) have opposite signs and the root is in (L, U).
  Integer x = abs(gL) < abs(gU) ? L : U;
  bool bisect = false;
  auto probe = [&](const Integer& m) {  // false: the root is m
    const int s = sgn(ev(G, m));
    if (s == 0) return false;
    (s == slo ? L : U) = m;
    return true;
  };
  while (U - L > 1) {
    const Integer w0 = U - L;
    Integer m;
    bool newton = false;
    if (!bisect) {
      const Integer dv = ev(dG, x);
      if (sgn(dv) != 0) {
        Integer q;
        const Integer gv = ev(G, x);
        mpz_fdiv_q(q.get_mpz_t(), gv.get_mpz_t(), dv.get_mpz_t());
        m = x - q;
        newton = L < m && m < U;
      }
    }
    if (!newton) m = L + (U - L) / 2;
    if (!probe(m)) return hit(m);
    if (newton) {  // Newton lands next to the root: its neighbour may close the bracket
      const Integer n = L == m ? Integer(m + 1) : Integer(m - 1);
      if (L < n && n < U && !probe(n)) return hit(n);
    }
    x = m;
    bisect = newton && 2 * (U - L) > w0;  // Newton did not halve the bracket: bisect next
  }
  lo = std::max(lo, at(L));
  hi = std::min(hi, at(U));
  return false;
}

// Is the simple root x* of squarefree p in (lo, hi) (a sign change) rational? Then *r.
// Every rational root of p is m / a, a the leading coefficient of its primitive integer form
// (rational root theorem), so narrowing (lo, hi) to a width of at most 1 / a decides it.
bool rational_root_in(const P& p, Rational lo, Rational hi, Rational* r) {
  if (deg(p) == 1) {
    *r = -p[0] / p[1];
    return true;
  }
  const std::vector<Integer> z = primitive_integer(p);
  return narrow(z, z.back(), lo, hi, r);
}

// Isolating intervals of p's roots in the open (a, b), 0 <= a < b, p squarefree with Sturm
// sequence st: a sign-change box, or an exact root where a split point hits it. Brackets are
// split in exponent while they span more than a factor 4 (exponent_midpoint), then halved.
struct RootBox {
  Rational lo, hi;
  bool exact = false;
};
void root_boxes_in(const P& p, const SturmSeq& st, const Rational& a0, const Rational& b0, std::vector<RootBox>& out) {
  std::vector<std::pair<Rational, Rational>> work{{a0, b0}};
  while (!work.empty()) {
    auto [a, b] = work.back();
    work.pop_back();
    const int n = st.count(a, b) - (sgn(eval(p, b)) == 0 ? 1 : 0);  // roots in (a, b)
    if (n == 0) continue;
    if (n == 1 && sgn(eval(p, a)) != 0 && sgn(eval(p, b)) != 0) {
      out.push_back({a, b, false});
      continue;
    }
    const Rational m = sgn(a) > 0 && b > 4 * a ? exponent_midpoint(a, b) : (a + b) / 2;
    if (sgn(eval(p, m)) == 0) out.push_back({m, m, true});
    work.push_back({a, m});
    work.push_back({m, b});
  }
}

// Every real root of a squarefree p: 0, the positive roots in (1 / C(rev p), C(p)) (Cauchy's
// bound of p and of its reverse), and the negative ones as those of p(-x).
std::vector<RootBox> real_root_boxes(const P& p) {
  std::vector<RootBox> out;
  P q = p;
  if (sgn(q[0]) == 0) {  // squarefree: 0 is a simple root
    out.push_back({Rational(0), Rational(0), true});
    q.erase(q.begin());
  }
  if (deg(q) < 1) return out;
  for (int sign : {1, -1}) {
    P h = q;
    if (sign < 0)
      for (std::size_t i = 1; i < h.size(); i += 2) h[i] = -h[i];
    std::vector<RootBox> pos;
    root_boxes_in(h, SturmSeq(h), 1 / cauchy_bound(P(h.rbegin(), h.rend())), cauchy_bound(h), pos);
    for (const RootBox& r : pos) out.push_back(sign > 0 ? r : RootBox{-r.hi, -r.lo, r.exact});
  }
  return out;
}

// Rows as polynomials in mu: r(mu) = r0 + sigma mu e.
struct SymRow {
  Row r0, e;
  int sigma;
};

std::vector<SymRow> symbolic_rows(const Polygon& poly, const std::vector<Finger>& fingers) {
  std::vector<SymRow> out;
  const Point& c = poly.centroid();
  for (const auto& f : fingers) {
    const Edge& e = poly.edge(f.edge);
    const Point p = poly.point(f.edge, f.s);
    const Rational px = p.x - c.x, py = p.y - c.y;
    Row r0{e.nx, e.ny, px * e.ny - py * e.nx};
    Row ev{e.dx, e.dy, px * e.dy - py * e.dx};
    out.push_back({r0, ev, +1});
    out.push_back({r0, ev, -1});
  }
  return out;
}

Row row_at(const SymRow& s, const Rational& mu) {
  Row r;
  for (int k = 0; k < 3; ++k) r[k] = s.r0[k] + s.sigma * mu * s.e[k];
  return r;
}

// Every exact closure test runs on the rows scaled to integers, r0 and e of a row by one
// positive factor (the lcm of their denominators): positive spanning is unchanged, and at
// mu = p / q the row q r0 + sigma p e costs no gcd. On coordinates of 10^10000 a test took
// 0.15 s in rationals (issue 10); minimal_friction converts the rows once for all its tests.
struct IntSymRow {
  std::array<Integer, 3> r0, e;
  int sigma;
};

std::vector<IntSymRow> integer_rows(const std::vector<SymRow>& sym) {
  std::vector<IntSymRow> out;
  for (const auto& s : sym) {
    Integer l = 1;
    for (int k = 0; k < 3; ++k) {
      mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), s.r0[k].get_den_mpz_t());
      mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), s.e[k].get_den_mpz_t());
    }
    IntSymRow r;
    r.sigma = s.sigma;
    for (int k = 0; k < 3; ++k) {
      r.r0[k] = s.r0[k].get_num() * (l / s.r0[k].get_den());
      r.e[k] = s.e[k].get_num() * (l / s.e[k].get_den());
    }
    out.push_back(std::move(r));
  }
  return out;
}

bool closure_at(const std::vector<IntSymRow>& sym, const Rational& mu) {
  std::vector<Row> rows;
  for (std::size_t j = 0; j < sym.size(); j += sgn(mu) == 0 ? 2 : 1) {
    Row r;
    for (int k = 0; k < 3; ++k)
      r[k] = Rational(sgn(mu) == 0 ? sym[j].r0[k]
                                   : Integer(mu.get_den() * sym[j].r0[k] + sym[j].sigma * mu.get_num() * sym[j].e[k]));
    rows.push_back(std::move(r));
  }
  return positively_spanning(rows);
}

bool closure_at(const std::vector<SymRow>& sym, const Rational& mu) { return closure_at(integer_rows(sym), mu); }

void check_fingers(const std::vector<Finger>& fingers, const Rational& mu) {
  if (fingers.size() < kMinFrictionFingers || fingers.size() > kMaxFrictionFingers)
    throw InputError(ErrorCode::BadFinger, "frictional grasps need 2..6 fingers, got " + std::to_string(fingers.size()));
  if (sgn(mu) < 0) throw InputError(ErrorCode::BadOption, "friction coefficient must be >= 0, got " + to_string(mu));
}

}  // namespace

PrimitiveWrenches primitive_wrenches(const Polygon& poly, const std::vector<Finger>& fingers, const Rational& mu) {
  PrimitiveWrenches w;
  const std::vector<SymRow> sym = symbolic_rows(poly, fingers);
  for (std::size_t j = 0; j < fingers.size(); ++j) {
    if (sgn(mu) == 0) {
      w.rows.push_back(sym[2 * j].r0);
      w.contact.push_back(j);
      w.side.push_back(0);
    } else {
      for (int k = 0; k < 2; ++k) {
        w.rows.push_back(row_at(sym[2 * j + k], mu));
        w.contact.push_back(j);
        w.side.push_back(sym[2 * j + k].sigma);
      }
    }
  }
  return w;
}

// The precision of positively_spanning's filter for rows past the doubles' range. May
// decide nothing: a sign it leaves open is computed exactly.
constexpr unsigned long kWideFilterBits = 128;

bool positively_spanning(const std::vector<Row>& rows) {
  // If the rows span R^3 but not positively, the (pointed) dual cone has an extreme ray
  // v = +-(a x b) for two independent rows a, b, and then det(a, b, w) has one sign
  // (or 0) for every row w. So: positive spanning iff some pair is independent and
  // for every pair the determinants det(a, b, w) take both strict signs or all vanish
  // with a x b = 0.
  // The signs of all triple determinants are computed once: a certified interval filter
  // on rows converted once (doubles, or MPFR past the doubles' range), then exact GMP for
  // the undecided ones.
  const std::size_t m = rows.size();
  if (m < 4) return false;  // fewer than 4 vectors never positively span R^3
  std::vector<std::array<I, 3>> iv(m);
  bool conv = true;
  for (std::size_t i = 0; i < m && conv; ++i)
    for (int k = 0; k < 3 && conv; ++k) conv = to_interval(rows[i][k], &iv[i][k]);
  std::vector<signed char> sg(m * m * m, 0);
  auto at = [&](std::size_t a, std::size_t b, std::size_t c) -> signed char& { return sg[(a * m + b) * m + c]; };
  {
    std::vector<std::array<std::size_t, 3>> undecided;
    // The triple determinants from interval rows v; sign(d) is 1 or -1 where the enclosure
    // d decides it, else 0, and GMP decides those below.
    auto filter = [&](const auto& v, auto sign) {
      for (std::size_t a = 0; a < m; ++a)
        for (std::size_t b = a + 1; b < m; ++b) {
          const auto c0 = v[a][1] * v[b][2] - v[a][2] * v[b][1], c1 = v[a][2] * v[b][0] - v[a][0] * v[b][2],
                     c2 = v[a][0] * v[b][1] - v[a][1] * v[b][0];
          for (std::size_t c = b + 1; c < m; ++c) {
            const int s = sign(c0 * v[c][0] + c1 * v[c][1] + c2 * v[c][2]);
            if (s != 0) at(a, b, c) = static_cast<signed char>(s);
            else undecided.push_back({a, b, c});
          }
        }
    };
    if (conv) {
      CGAL::Protect_FPU_rounding<true> guard;
      filter(iv, [](const I& d) { return d.inf() > 0 ? 1 : d.sup() < 0 ? -1 : 0; });
    } else {
      // Past the doubles' range (10^+-10000 coordinates, issue 10): MPFR intervals of
      // kWideFilterBits, whose exponents do not overflow (each exact determinant there is 9
      // products of 10^5-bit integers).
      std::vector<std::array<Interval, 3>> wide(m);
      for (std::size_t i = 0; i < m; ++i)
        for (int k = 0; k < 3; ++k) wide[i][k] = Interval(rows[i][k], kWideFilterBits);
      filter(wide, [](const Interval& d) { return d.positive() ? 1 : d.negative() ? -1 : 0; });
    }
    for (const auto& t : undecided) at(t[0], t[1], t[2]) = static_cast<signed char>(sgn(det3(rows[t[0]], rows[t[1]], rows[t[2]])));
  }
  // det(a, b, w) for a < b from the table of increasing triples (with the permutation sign).
  auto sign_ab = [&](std::size_t a, std::size_t b, std::size_t w) -> int {
    if (w > b) return at(a, b, w);
    if (w > a) return -at(a, w, b);
    return at(w, a, b);
  };
  bool independent_pair = false;
  for (std::size_t a = 0; a < m; ++a)
    for (std::size_t b = a + 1; b < m; ++b) {
      bool pos = false, neg = false;
      for (std::size_t w = 0; w < m && !(pos && neg); ++w) {
        if (w == a || w == b) continue;
        const int s = sign_ab(a, b, w);
        pos = pos || s > 0;
        neg = neg || s < 0;
      }
      if (pos && neg) {
        independent_pair = true;
        continue;
      }
      if (pos || neg) return false;  // a, b independent and every row on one side
      const Row& x = rows[a];
      const Row& y = rows[b];
      const bool dependent = x[1] * y[2] == x[2] * y[1] && x[2] * y[0] == x[0] * y[2] && x[0] * y[1] == x[1] * y[0];
      if (!dependent) return false;  // every row in the plane of a, b: rank 2
    }
  return independent_pair;
}

namespace {

// The fast path of friction_force_closure: the rows in certified double intervals straight
// from the input rationals (no GMP arithmetic). Returns 1 / 0 when every triple sign is
// decided by the filter (then the verdict is exact), -1 when the exact path must decide.
// The filter on converted inputs: per finger (a_x, a_y, d_x, d_y, s) as intervals.
using FilterInputs = std::array<std::array<I, 5>, kMaxFrictionFingers>;
int closure_filter_on(const FilterInputs& in, std::size_t k, const I& cx, const I& cy, const I& imu, bool fric);

int closure_filter(const Polygon& poly, const std::vector<Finger>& fingers, const Rational& mu) {
  const std::size_t k = fingers.size();
  const bool fric = sgn(mu) != 0;
  if ((fric ? 2 * k : k) < 4) return 0;
  I cx, cy, imu;
  if (!to_interval(poly.centroid().x, &cx) || !to_interval(poly.centroid().y, &cy) || !to_interval(mu, &imu)) return -1;
  // Conversions in the default rounding mode, then the arithmetic rounding upward.
  FilterInputs in;
  for (std::size_t j = 0; j < k; ++j) {
    const Edge& e = poly.edge(fingers[j].edge);
    if (!to_interval(e.a.x, &in[j][0]) || !to_interval(e.a.y, &in[j][1]) || !to_interval(e.dx, &in[j][2]) ||
        !to_interval(e.dy, &in[j][3]) || !to_interval(fingers[j].s, &in[j][4]))
      return -1;
  }
  return closure_filter_on(in, k, cx, cy, imu, fric);
}

int closure_filter_on(const FilterInputs& in, std::size_t k, const I& cx, const I& cy, const I& imu, bool fric) {
  const std::size_t m = fric ? 2 * k : k;
  if (m < 4) return 0;
  std::array<std::array<I, 3>, 2 * kMaxFrictionFingers> r;
  CGAL::Protect_FPU_rounding<true> guard;
  for (std::size_t j = 0; j < k; ++j) {
    const I &ax = in[j][0], &ay = in[j][1], &dx = in[j][2], &dy = in[j][3], &sj = in[j][4];
    const I px = ax + sj * dx - cx, py = ay + sj * dy - cy;
    const I nx = -dy, ny = dx;
    const I m0 = px * ny - py * nx, m1 = px * dy - py * dx;
    if (!fric) {
      r[j] = {nx, ny, m0};
    } else {
      r[2 * j] = {nx + imu * dx, ny + imu * dy, m0 + imu * m1};
      r[2 * j + 1] = {nx - imu * dx, ny - imu * dy, m0 - imu * m1};
    }
  }
  signed char sg[2 * kMaxFrictionFingers][2 * kMaxFrictionFingers][2 * kMaxFrictionFingers];
  for (std::size_t a = 0; a < m; ++a)
    for (std::size_t b = a + 1; b < m; ++b) {
      const I c0 = r[a][1] * r[b][2] - r[a][2] * r[b][1], c1 = r[a][2] * r[b][0] - r[a][0] * r[b][2],
              c2 = r[a][0] * r[b][1] - r[a][1] * r[b][0];
      for (std::size_t c = b + 1; c < m; ++c) {
        const I d = c0 * r[c][0] + c1 * r[c][1] + c2 * r[c][2];
        if (d.inf() > 0) sg[a][b][c] = 1;
        else if (d.sup() < 0) sg[a][b][c] = -1;
        else return -1;
      }
    }
  // Every sign is non-zero: the rows span R^3, and positive spanning fails iff some pair
  // has every other row strictly on one side.
  for (std::size_t a = 0; a < m; ++a)
    for (std::size_t b = a + 1; b < m; ++b) {
      bool pos = false, neg = false;
      for (std::size_t w = 0; w < m && !(pos && neg); ++w) {
        if (w == a || w == b) continue;
        const int x = w > b ? sg[a][b][w] : (w > a ? -sg[a][w][b] : sg[w][a][b]);
        pos = pos || x > 0;
        neg = neg || x < 0;
      }
      if (!(pos && neg)) return 0;
    }
  return 1;
}

}  // namespace

bool friction_force_closure(const Polygon& poly, const std::vector<Finger>& fingers, const Rational& mu) {
  check_fingers(fingers, mu);
  const int f = closure_filter(poly, fingers, mu);
  if (f >= 0) return f == 1;
  return closure_at(symbolic_rows(poly, fingers), mu);
}

namespace {

// Halvings of a bracket (within a factor 4) after which minimal_friction orders the candidate
// roots exactly instead (resolve_by_roots). It decides only the route, never the value: both
// routes are exact. Ordinary polygons separate their roots well within it.
constexpr long kHalvingsBeforeOrdering = 64;

// A root of one of minimal_friction's polynomials: exact (a == b is the root) or the only
// root of that polynomial in (a, b), a sign change; k: the binary precision it was narrowed to.
struct AlgRoot {
  std::size_t poly;
  Rational a, b;
  bool exact = false;
  long k = 0;
};

// Narrows r to a width of at most 2^-k' hi, k' = max(2k, 64) (hi: a power of two above every
// root in play, hi = 2^e), by narrow() with t = 2^(k' - e).
void refine(const P& p, AlgRoot& r, long e) {
  r.k = std::max(2 * r.k, 64L);
  if (r.exact) return;
  Rational root;
  Integer t = 1;
  mpz_mul_2exp(t.get_mpz_t(), t.get_mpz_t(), static_cast<unsigned long>(std::max(1L, r.k - e)));
  if (narrow(primitive_integer(p), t, r.a, r.b, &root)) r.exact = true;
}

// Orders two roots exactly (-1, 0, 1), narrowing them until their intervals are disjoint or a
// common factor of their polynomials has a root where they overlap (then they are equal).
int compare_roots(const std::vector<P>& polys, AlgRoot& x, AlgRoot& y, long e) {
  for (;;) {
    if (x.exact && y.exact) return x.a < y.a ? -1 : (y.a < x.a ? 1 : 0);
    if (x.b <= y.a) return -1;
    if (y.b <= x.a) return 1;
    if (x.exact || y.exact) {  // a point inside the other's interval: equal iff it is its root
      const AlgRoot& pt = x.exact ? x : y;
      const AlgRoot& iv = x.exact ? y : x;
      if (sgn(eval(polys[iv.poly], pt.a)) == 0) return 0;
    } else {
      const P h = pgcd(polys[x.poly], polys[y.poly]);
      if (deg(h) >= 1) {
        const Rational A = std::max(x.a, y.a), B = std::min(x.b, y.b);
        if (SturmSeq(h).count(A, B) - (sgn(eval(h, B)) == 0 ? 1 : 0) > 0) return 0;
      }
    }
    refine(polys[x.poly], x, e);
    refine(polys[y.poly], y, e);
  }
}

// The roots of p in [lo, hi).
void bracket_roots(const P& p, const SturmSeq& st, std::size_t idx, const Rational& lo, const Rational& hi,
                   std::vector<AlgRoot>& out) {
  if (sgn(eval(p, lo)) == 0) out.push_back({idx, lo, lo, true});
  std::vector<RootBox> boxes;
  root_boxes_in(p, st, lo, hi, boxes);
  for (const RootBox& r : boxes) out.push_back({idx, r.lo, r.hi, r.exact});
}

// mu* among the candidate roots in [lo, hi) when halving does not separate them: on the
// 10^10000 triangle the determinants' roots differ by a relative 2^-66000 or so (issue 10),
// one halving (an exact closure test) per bit. Instead: every candidate root in the bracket,
// ordered exactly (compare_roots), and a binary search over them with closure tests at points
// strictly between neighbours (closure is monotone in mu and constant between the roots).
// Returns mu*'s root: exact, or with an interval where it is its polynomial's only root.
AlgRoot resolve_by_roots(const std::vector<P>& polys, const std::vector<SturmSeq>& sturm,
                         const std::vector<IntSymRow>& isym, const Rational& lo, const Rational& hi) {
  const long e = floor_log2(hi) + 1;
  std::vector<AlgRoot> all, cls;
  for (std::size_t i = 0; i < polys.size(); ++i) bracket_roots(polys[i], sturm[i], i, lo, hi, all);
  for (AlgRoot& r : all) {
    std::size_t pos = 0;
    bool merged = false;
    for (; pos < cls.size(); ++pos) {
      const int c = compare_roots(polys, r, cls[pos], e);
      if (c == 0) {
        if (r.exact && !cls[pos].exact) cls[pos] = r;
        merged = true;
        break;
      }
      if (c < 0) break;
    }
    if (!merged) cls.insert(cls.begin() + static_cast<long>(pos), r);
  }
  if (cls.empty()) throw std::logic_error("minimal_friction: no candidate root");
  // A rational strictly between the roots of cls[j] and cls[j + 1].
  auto between = [&](std::size_t j) {
    AlgRoot &x = cls[j], &y = cls[j + 1];
    for (;;) {
      const Rational u = x.exact ? x.a : x.b, w = y.a;
      if (u < w) return Rational((u + w) / 2);
      if (u == w && !x.exact && !y.exact) return u;
      if (!x.exact) refine(polys[x.poly], x, e);
      else refine(polys[y.poly], y, e);
    }
  };
  std::size_t a = 0, b = cls.size() - 1;  // mu* is cls[j] for the least j closing above it
  while (a < b) {
    const std::size_t j = (a + b) / 2;
    if (closure_at(isym, between(j))) b = j;
    else a = j + 1;
  }
  return cls[a];
}

}  // namespace

MuStar minimal_friction(const Polygon& poly, const std::vector<Finger>& fingers) {
  check_fingers(fingers, Rational(0));
  const std::vector<SymRow> sym0 = symbolic_rows(poly, fingers);
  const std::vector<IntSymRow> isym = integer_rows(sym0);
  MuStar r;
  if (closure_at(isym, Rational(0))) {
    r.attained = true;
    r.is_rational = true;
    r.value = 0;
    r.lo = r.hi = 0;
    r.approx = 0;
    return r;
  }
  // The determinants of three primitive rows as polynomials in mu (degree <= 3):
  // force closure is constant between their roots, and switches on at one of them.
  std::vector<P> polys;
  const std::size_t m = sym0.size();
  auto d3 = [](const Row& a, const Row& b, const Row& c) { return det3(a, b, c); };
  for (std::size_t a = 0; a < m; ++a)
    for (std::size_t b = a + 1; b < m; ++b)
      for (std::size_t c = b + 1; c < m; ++c) {
        const Row u[3] = {sym0[a].r0, sym0[b].r0, sym0[c].r0};
        Row v[3];
        const std::size_t idx[3] = {a, b, c};
        for (int i = 0; i < 3; ++i)
          for (int k = 0; k < 3; ++k) v[i][k] = sym0[idx[i]].sigma * sym0[idx[i]].e[k];
        P p(4);
        p[0] = d3(u[0], u[1], u[2]);
        p[1] = d3(v[0], u[1], u[2]) + d3(u[0], v[1], u[2]) + d3(u[0], u[1], v[2]);
        p[2] = d3(v[0], v[1], u[2]) + d3(v[0], u[1], v[2]) + d3(u[0], v[1], v[2]);
        p[3] = d3(v[0], v[1], v[2]);
        trim(p);
        if (deg(p) < 1) continue;
        P s = squarefree(p);
        if (std::find(polys.begin(), polys.end(), s) == polys.end()) polys.push_back(s);
      }
  Rational B = 1;
  for (const auto& p : polys) B = std::max(B, cauchy_bound(p));
  B += 1;
  if (!closure_at(isym, B)) {  // above every root: the verdict for every large mu
    r.infinite = true;
    r.approx = std::numeric_limits<double>::infinity();
    return r;
  }
  std::vector<SturmSeq> sturm;
  for (const auto& p : polys) sturm.emplace_back(p);
  // Invariant: no closure at lo, closure at hi, so mu* in [lo, hi).
  Rational lo = 0, hi = B;
  auto roots_in = [&](std::size_t i) {  // number of roots of polys[i] in [lo, hi)
    return (sgn(eval(polys[i], lo)) == 0 ? 1 : 0) + sturm[i].count(lo, hi) - (sgn(eval(polys[i], hi)) == 0 ? 1 : 0);
  };
  P g;
  const Rational tiny = pow2(-64), huge = pow2(64);
  long gallop = 1, halvings = 0;
  for (;;) {
    std::vector<std::size_t> cand;
    bool single = true;
    for (std::size_t i = 0; i < polys.size(); ++i) {
      const int n = roots_in(i);
      if (n > 0) cand.push_back(i);
      if (n > 1) single = false;
    }
    if (cand.empty()) throw std::logic_error("minimal_friction: no candidate root");
    if (single) {
      g = polys[cand[0]];
      for (std::size_t k = 1; k < cand.size() && deg(g) >= 1; ++k) g = pgcd(g, polys[cand[k]]);
      if (deg(g) >= 1) {
        SturmSeq sg(g);
        const int n = (sgn(eval(g, lo)) == 0 ? 1 : 0) + sg.count(lo, hi) - (sgn(eval(g, hi)) == 0 ? 1 : 0);
        if (n == 1) break;  // every candidate's root here is the root of g: mu*
      }
    }
    // Halving, as always for brackets of ordinary size; past 2^+-64 from lo = 0 doubling
    // steps in exponent, then exponent midpoints (the 10^10000 triangle's mu* is near
    // 2^-66440 under a Cauchy bound near 2^66440: about 132,000 halvings, issue 10).
    // After 64 halvings of a bracket within a factor 4 the roots are ordered exactly instead.
    Rational mid;
    if (sgn(lo) == 0 && (hi < tiny || hi > huge)) {
      mid = pow2(floor_log2(hi) - gallop);
      gallop *= 2;
    } else if (sgn(lo) > 0 && hi > 4 * lo) {
      mid = exponent_midpoint(lo, hi);
    } else if (sgn(lo) > 0 && ++halvings > kHalvingsBeforeOrdering) {
      const AlgRoot root = resolve_by_roots(polys, sturm, isym, lo, hi);
      g = polys[root.poly];
      lo = root.a;
      hi = root.exact ? Rational(root.a + 1) : root.b;
      break;
    } else {
      mid = (lo + hi) / 2;
    }
    (closure_at(isym, mid) ? hi : lo) = mid;
  }
  // mu* is the unique root of g in [lo, hi).
  if (sgn(eval(g, lo)) == 0) {
    r.is_rational = true;
    r.value = r.lo = r.hi = lo;
  } else {
    // mu* is the only root of g in (lo, hi): shrink until g(b) != 0 (a sign change).
    SturmSeq sg(g);
    Rational a = lo, b = hi, root;
    bool hit = false;
    while (sgn(eval(g, b)) == 0) {
      const Rational mm = (a + b) / 2;
      if (sg.count(a, mm) >= 1) {
        if (sgn(eval(g, mm)) == 0) {
          root = mm;
          hit = true;
          break;
        }
        b = mm;
      } else {
        a = mm;
      }
    }
    if (!hit && rational_root_in(g, a, b, &root)) hit = true;
    if (hit) {
      r.is_rational = true;
      r.value = r.lo = r.hi = root;
    } else {
      // Irrational: divide out g's rational roots to leave its irreducible factor.
      P f = g;
      for (const auto& box : real_root_boxes(g)) {
        Rational q;
        const bool rat = box.exact ? (q = box.lo, true) : rational_root_in(g, box.lo, box.hi, &q);
        if (rat) f = pdiv(f, P{-q, Rational(1)});
      }
      Rational root2;
      if (isolate_for_output(f, a, b, &root2)) throw std::logic_error("minimal_friction: irrational root hit exactly");
      const std::vector<Integer> z = primitive_integer(f);
      r.polynomial.assign(z.rbegin(), z.rend());
      r.lo = a;
      r.hi = b;
      r.approx = root_double(f, a, b);
    }
  }
  if (r.is_rational) r.approx = to_double(r.value);
  return r;
}

FrictionQuality evaluate_friction(const Polygon& poly, const std::vector<Finger>& fingers, const Rational& mu,
                                  unsigned long prec, bool with_mu_star) {
  check_fingers(fingers, mu);
  FrictionQuality q;
  q.fingers = fingers;
  q.mu = mu;
  q.precision = prec;
  for (const auto& f : fingers) q.points.push_back(poly.point(f.edge, f.s));
  q.prim = primitive_wrenches(poly, fingers, mu);
  const std::vector<Row>& R = q.prim.rows;
  const std::size_t m = R.size();
  const Interval rho = poly.rho(prec);
  for (std::size_t i = 0; i < m; ++i) {
    const Interval L = poly.length(fingers[q.prim.contact[i]].edge, prec);
    q.wrenches.push_back({(Interval(R[i][0], prec) / L).mid(), (Interval(R[i][1], prec) / L).mid(),
                          (Interval(R[i][2], prec) / (L * rho)).mid()});
  }
  q.force_closure = positively_spanning(R);
  q.eps = Interval(0L, prec);
  if (with_mu_star) {
    q.mu_star = minimal_friction(poly, fingers);
    q.has_mu_star = true;
  }
  if (!q.force_closure) return q;

  // Facets of conv(Q), Q = {r_i / L_i}: triples (a, b, c) with det(r_a, r_b, r_c) != 0 (the
  // plane misses the origin) and no point strictly beyond the plane. The side of q_d is the
  // sign of L_a L_b L_c L_d det(q_b - q_a, q_c - q_a, q_d - q_a) =
  //   L_a det(r_b,r_c,r_d) - L_d det(r_a,r_b,r_c) + L_c det(r_a,r_b,r_d) - L_b det(r_a,r_c,r_d).
  std::vector<Rational> len2(m), len(m);
  std::vector<Interval> Li;
  const bool rn = poly.rational_normal();
  for (std::size_t i = 0; i < m; ++i) {
    const Edge& e = poly.edge(fingers[q.prim.contact[i]].edge);
    len2[i] = e.len2;
    len[i] = e.len;
    Li.push_back(poly.length(fingers[q.prim.contact[i]].edge, prec));
  }
  std::vector<Rational> dt(m * m * m);
  auto D = [&](std::size_t a, std::size_t b, std::size_t c) -> Rational& { return dt[(a * m + b) * m + c]; };
  for (std::size_t a = 0; a < m; ++a)
    for (std::size_t b = a + 1; b < m; ++b)
      for (std::size_t c = b + 1; c < m; ++c) D(a, b, c) = det3(R[a], R[b], R[c]);
  auto det_any = [&](std::size_t a, std::size_t b, std::size_t c) -> Rational {
    std::size_t x[3] = {a, b, c};
    int par = 1;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j + 1 < 3 - i; ++j)
        if (x[j] > x[j + 1]) std::swap(x[j], x[j + 1]), par = -par;
    if (x[0] == x[1] || x[1] == x[2]) return Rational(0);
    return par > 0 ? D(x[0], x[1], x[2]) : Rational(-D(x[0], x[1], x[2]));
  };
  const Interval rho2(poly.rho2(), prec);
  std::vector<std::vector<bool>> seen;
  auto crossr = [](const Row& a, const Row& b) {
    return Row{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  };
  for (std::size_t a = 0; a < m; ++a)
    for (std::size_t b = a + 1; b < m; ++b)
      for (std::size_t c = b + 1; c < m; ++c) {
        const Rational& h = D(a, b, c);
        if (sgn(h) == 0) continue;
        const int s0 = -sgn(h);
        std::vector<bool> on(m, false);
        on[a] = on[b] = on[c] = true;
        bool facet = true;
        for (std::size_t d = 0; d < m && facet; ++d) {
          if (d == a || d == b || d == c) continue;
          std::vector<Term> t{{det_any(b, c, d), len2[a]},
                              {-h, len2[d]},
                              {det_any(a, b, d), len2[c]},
                              {-det_any(a, c, d), len2[b]}};
          int sd;
          if (rn) {
            Rational v = 0;
            const std::size_t who[4] = {a, d, c, b};
            for (int k = 0; k < 4; ++k) v += t[k].c * len[who[k]];
            sd = sgn(v);
          } else {
            sd = sqrt_sum_sign(t);
          }
          if (sd == -s0) facet = false;
          if (sd == 0) on[d] = true;
        }
        if (!facet) continue;
        if (std::find(seen.begin(), seen.end(), on) != seen.end()) continue;
        seen.push_back(on);
        FrictionFacet f;
        for (std::size_t i = 0; i < m; ++i)
          if (on[i]) f.wrenches.push_back(i);
        const Row ab = crossr(R[a], R[b]), bc = crossr(R[b], R[c]), ca = crossr(R[c], R[a]);
        if (rn) {
          Row K;
          for (int k = 0; k < 3; ++k) K[k] = len[c] * ab[k] + len[a] * bc[k] + len[b] * ca[k];
          f.exact = true;
          f.distance_sq = h * h / (K[0] * K[0] + K[1] * K[1] + poly.rho2() * K[2] * K[2]);
          f.distance = sqrt(Interval(f.distance_sq, prec));
        } else {
          std::array<Interval, 3> K;
          for (int k = 0; k < 3; ++k)
            K[k] = Li[c] * Interval(ab[k], prec) + Li[a] * Interval(bc[k], prec) + Li[b] * Interval(ca[k], prec);
          f.distance = Interval(Rational(abs(h)), prec) / sqrt(K[0] * K[0] + K[1] * K[1] + rho2 * K[2] * K[2]);
        }
        q.facets.push_back(std::move(f));
      }
  if (q.facets.empty()) throw std::logic_error("evaluate_friction: force closure without facets");
  q.eps = q.facets[0].distance;
  q.eps_facet = 0;
  for (std::size_t i = 1; i < q.facets.size(); ++i) {
    if (q.facets[i].distance.mid() < q.facets[q.eps_facet].distance.mid()) q.eps_facet = i;
    q.eps = min(q.eps, q.facets[i].distance);
  }
  if (rn) {
    q.exact = true;
    q.eps_sq = q.facets[0].distance_sq;
    for (const auto& f : q.facets)
      if (f.distance_sq < q.eps_sq) q.eps_sq = f.distance_sq;
  }
  return q;
}

namespace {

// A candidate value (x + y sqrt(S)) / z, z > 0 (y = 0: a rational).
struct LfCand {
  Rational x, y, S, z;
  std::vector<Finger> fingers;
  bool fingers_exact = true, squeeze = true;
};
int lf_cmp(const LfCand& a, const LfCand& b) {  // sign(a - b), exact
  return sqrt_sum_sign_exact({{a.x * b.z - b.x * a.z, Rational(1)}, {a.y * b.z, a.S}, {-b.y * a.z, b.S}});
}
Rational crs(const Rational& ax, const Rational& ay, const Rational& bx, const Rational& by) { return ax * by - ay * bx; }

// A rational near edge i's length: the double square root of L^2 where that is well inside
// the doubles' range (the values of every earlier version), else a bound of the kernel's
// enclosure of the length, whose exponent range holds every valid polygon's (issue 10: a
// length of 1e-230 squared is 0 as a double, and a division by it crashed). Decides nothing
// exact: the fingers it places are evaluated exactly.
Rational approx_length(const Polygon& poly, std::size_t i) {
  const double d = to_double(poly.edge(i).len2);
  if (d > 0x1p-1000 && d < 0x1p1000) return Rational(std::sqrt(d));
  return poly.length(i, 64).lower_rational();
}

// The candidates of one pair of edges i < j (the corners of the arc and its bisector), each
// handed to consider().
template <class Consider>
void pair_candidates(const Polygon& poly, std::size_t i, std::size_t j, Consider&& consider) {
  const Edge &Ei = poly.edge(i), &Ej = poly.edge(j);
  // Corners of D = edge_j - edge_i: w(s, u) = a_j + u E_j - a_i - s E_i.
  struct Corner {
    Rational x, y, s, u;
  };
  std::vector<Corner> W;
  for (int s = 0; s < 2; ++s)
    for (int u = 0; u < 2; ++u) {
      Corner c{Ej.a.x + u * Ej.dx - Ei.a.x - s * Ei.dx, Ej.a.y + u * Ej.dy - Ei.a.y - s * Ei.dy, Rational(s), Rational(u)};
      if (sgn(c.x) != 0 || sgn(c.y) != 0) W.push_back(c);
    }
  for (int mode = 0; mode < 2; ++mode) {
    const int si = mode == 0 ? 1 : -1;  // required sign of N_i . d; N_j . d has the other
    // Corners: the closed form of mu* at the grasp (i, s), (j, u).
    for (const Corner& c : W) {
      const Rational ni = Ei.nx * c.x + Ei.ny * c.y, nj = Ej.nx * c.x + Ej.ny * c.y;
      if (sgn(ni) != si || sgn(nj) != -si) continue;
      const Rational ti = abs(Rational(Ei.dx * c.x + Ei.dy * c.y)) / abs(ni);
      const Rational tj = abs(Rational(Ej.dx * c.x + Ej.dy * c.y)) / abs(nj);
      LfCand k{std::max(ti, tj), Rational(0), Rational(1), Rational(1), {Finger{i, c.s}, Finger{j, c.u}}, true, mode == 0};
      consider(k);
    }
    // The bisector b = si (N_i / L_i - N_j / L_j) of the targets, when inside the arc of D.
    if (W.empty()) continue;
    std::size_t ua = 0, ub = 0;
    for (std::size_t a = 0; a < W.size(); ++a) {
      bool is_a = true, is_b = true;
      for (const Corner& w : W) {
        const int cr = sgn(crs(W[a].x, W[a].y, w.x, w.y));
        is_a = is_a && cr >= 0;
        is_b = is_b && cr <= 0;
      }
      if (is_a) ua = a;
      if (is_b) ub = a;
    }
    // sign of cross(v, b) and dot(v, b) for a rational v, b = si (N_i / L_i - N_j / L_j):
    auto sgn_b = [&](const Rational& ci, const Rational& cj) {  // sign of si (ci / L_i - cj / L_j)
      return si * sqrt_sum_sign({{ci, Ej.len2}, {-cj, Ei.len2}});
    };
    const Corner &A = W[ua], &B = W[ub];
    const int c1 = sgn_b(crs(A.x, A.y, Ei.nx, Ei.ny), crs(A.x, A.y, Ej.nx, Ej.ny));   // cross(u_a, b)
    const int c2 = -sgn_b(crs(B.x, B.y, Ei.nx, Ei.ny), crs(B.x, B.y, Ej.nx, Ej.ny));  // cross(b, u_b)
    const int d1 = sgn_b(A.x * Ei.nx + A.y * Ei.ny, A.x * Ej.nx + A.y * Ej.ny);         // dot(u_a, b)
    if (c1 < 0 || c2 < 0 || d1 <= 0) continue;
    const Rational e = Ei.nx * Ej.nx + Ei.ny * Ej.ny;
    const Rational k = abs(crs(Ei.nx, Ei.ny, Ej.nx, Ej.ny));
    if (sgn(k) == 0 && sgn(e) > 0) continue;  // parallel normals pointing the same way: never
    LfCand cand;
    cand.squeeze = mode == 0;
    if (sgn(k) == 0) {  // antiparallel normals: the contact line along both: mu* = 0
      cand.x = 0, cand.y = 0, cand.S = 1, cand.z = 1;
    } else {
      cand.x = e, cand.y = 1, cand.S = Ei.len2 * Ej.len2, cand.z = k;
    }
    // Fingers on a line of direction b: rational b when both lengths are, else a
    // rational direction near it (then the grasp's own mu* is a little larger).
    Rational Li, Lj;
    cand.fingers_exact = Ei.rational_length && Ej.rational_length;
    if (cand.fingers_exact) {
      Li = Ei.len, Lj = Ej.len;
    } else {
      Li = approx_length(poly, i);
      Lj = approx_length(poly, j);
    }
    const Rational bx = si * (Ei.nx / Li - Ej.nx / Lj), by = si * (Ei.ny / Li - Ej.ny / Lj);
    const Rational Aq = crs(Ej.a.x - Ei.a.x, Ej.a.y - Ei.a.y, bx, by), Bj = crs(Ej.dx, Ej.dy, bx, by),
                   Bi = crs(Ei.dx, Ei.dy, bx, by);
    if (sgn(Bj) == 0) continue;  // b along edge j: N_j . b = 0, not a closing direction
    // u(s) = (s Bi - Aq) / Bj in [0, 1] and s in [0, 1]: an interval of s; its midpoint.
    Rational lo = 0, hi = 1;
    if (sgn(Bi) != 0) {
      Rational s0 = Aq / Bi, s1 = (Bj + Aq) / Bi;
      if (s0 > s1) std::swap(s0, s1);
      lo = std::max(lo, s0), hi = std::min(hi, s1);
    } else {
      const Rational u = -Aq / Bj;
      if (u < 0 || u > 1) continue;
    }
    if (lo > hi) continue;
    const Rational sm = (lo + hi) / 2, um = (sm * Bi - Aq) / Bj;
    cand.fingers = {Finger{i, sm}, Finger{j, um}};
    consider(cand);
  }
}

// The consider() that keeps the least candidate in `best` (exact comparisons).
auto keep_least(std::vector<LfCand>& best) {
  return [&best](LfCand c) {
    if (best.empty() || lf_cmp(c, best[0]) < 0) best.assign(1, std::move(c));
  };
}

// The result from the least candidate (none: no pair closes for any mu).
LeastFriction least_friction_of(const std::vector<LfCand>& best) {
  LeastFriction out;
  if (best.empty()) {
    out.value.infinite = true;
    out.value.approx = std::numeric_limits<double>::infinity();
    return out;
  }
  const LfCand& b = best[0];
  out.found = true;
  out.fingers = b.fingers;
  out.fingers_exact = b.fingers_exact;
  out.squeeze = b.squeeze;
  MuStar& m = out.value;
  Rational root;
  if (sgn(b.y) == 0 || rational_sqrt(b.S, &root)) {
    m.is_rational = true;
    m.value = sgn(b.y) == 0 ? Rational(b.x / b.z) : Rational((b.x + b.y * root) / b.z);
    m.lo = m.hi = m.value;
    m.approx = to_double(m.value);
  } else {
    // v = (e + sqrt(S)) / k is the positive root of k v^2 - 2 e v - k (irreducible: S is
    // not a square); the other root is -1/v < 0.
    const P q{-b.z, -2 * b.x, b.z};
    Rational lo = 0, hi = cauchy_bound(q), hit;
    if (isolate_for_output(q, lo, hi, &hit))
      throw std::logic_error("least_friction_two_fingers: irrational root hit exactly");
    const std::vector<Integer> z = primitive_integer(q);
    m.polynomial.assign(z.rbegin(), z.rend());
    m.lo = lo, m.hi = hi;
    m.approx = root_double(q, lo, hi);
  }
  return out;
}

}  // namespace

LeastFriction least_friction_two_fingers(const Polygon& poly) {
  std::vector<LfCand> best;
  for (std::size_t i = 0; i < poly.size(); ++i)
    for (std::size_t j = i + 1; j < poly.size(); ++j) pair_candidates(poly, i, j, keep_least(best));
  return least_friction_of(best);
}

LeastFriction least_friction_two_fingers(const Polygon& poly, std::size_t i, std::size_t j) {
  if (i > j) std::swap(i, j);
  if (i == j || j >= poly.size()) return least_friction_of({});  // one edge: never closure
  std::vector<LfCand> best;
  pair_candidates(poly, i, j, keep_least(best));
  return least_friction_of(best);
}

namespace {
// Float path only: a point counts as on a candidate facet plane when its signed offset
// is within this relative tolerance (so that coplanar primitive wrenches do not hide a
// facet). It decides nothing exact.
constexpr double kFloatFacetTolerance = 1e-12;
}  // namespace

namespace {

using W3 = std::array<double, 3>;

// The primitive wrench(es) of one contact (floats). The operations and their order are those
// of every earlier version of the float path, so its values (and its verdicts next to the
// boundary, recorded in datasets/exactness/friction) do not change.
inline std::size_t float_contact_wrenches(double ax, double ay, double dx, double dy, double unx, double uny, double cx,
                                          double cy, double rho, double s, double mu, W3* w) {
  const double px = ax + s * dx - cx, py = ay + s * dy - cy;
  const double tx = uny, ty = -unx;  // unit tangent E / L (n = (-E.y, E.x) / L)
  const int sides = mu > 0 ? 2 : 1;
  for (int k = 0; k < sides; ++k) {
    const double sg = k == 0 ? 1.0 : -1.0;
    const double fx = unx + sg * mu * tx, fy = uny + sg * mu * ty;
    w[k] = {fx, fy, (px * fy - py * fx) / rho};
  }
  return static_cast<std::size_t>(sides);
}

// eps_mu of the hull of w[0..m): brute-force facet enumeration over triples. A triple is a
// facet plane when every point off the plane (outside the tolerance) lies on one side. The
// two points that refuted the last plane are tried first (neighbouring planes are refuted by
// the same points most of the time); the verdict does not depend on the order in which
// points are tried, so neither does the result.
double float_hull_eps(const W3* w, std::size_t m) {
  double best = std::numeric_limits<double>::infinity();
  bool any = false;
  std::size_t wit0 = 0, wit1 = 1;  // the last refuting pair (any two indices to start)
  for (std::size_t a = 0; a < m; ++a) {
    const W3 A = w[a];
    for (std::size_t b = a + 1; b < m; ++b) {
      const double ux = w[b][0] - A[0], uy = w[b][1] - A[1], uz = w[b][2] - A[2];
      for (std::size_t c = b + 1; c < m; ++c) {
        const double vx = w[c][0] - A[0], vy = w[c][1] - A[1], vz = w[c][2] - A[2];
        const double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
        // Unnormalised normal: the square root only for the planes that are facets.
        const double nn2 = nx * nx + ny * ny + nz * nz;
        if (!(nn2 > 0)) continue;
        const double tol2 = kFloatFacetTolerance * kFloatFacetTolerance * nn2;
        const double off = nx * A[0] + ny * A[1] + nz * A[2];
        auto side_of = [&](std::size_t d) {
          const double v = nx * w[d][0] + ny * w[d][1] + nz * w[d][2] - off;
          return v * v <= tol2 ? 0 : (v > 0 ? 1 : -1);
        };
        const int s0 = side_of(wit0), s1 = side_of(wit1);
        if (s0 * s1 < 0) continue;  // refuted by the last pair again
        int side = 0;
        std::size_t first = 0;
        bool ok = true;
        for (std::size_t d = 0; d < m; ++d) {
          const int sg = side_of(d);
          if (sg == 0) continue;
          if (side == 0) {
            side = sg;
            first = d;
          } else if (sg != side) {
            ok = false;
            wit0 = first;
            wit1 = d;
            break;
          }
        }
        if (!ok || side == 0) continue;
        any = true;
        // Signed distance of the origin to the inner side: positive when inside.
        const double dist = (side < 0 ? off : -off) / std::sqrt(nn2);
        if (!(dist > 0)) return 0.0;  // the origin is not interior
        best = std::min(best, dist);
      }
    }
  }
  if (!any || !(best > 0)) return 0.0;
  return best;
}

// Floats only: mpq_get_d (truncation) is plenty for a float path and far cheaper than
// correct rounding.
inline double trunc_d(const Rational& x) { return mpq_get_d(x.get_mpq_t()); }

}  // namespace

double friction_eps_double(const Polygon& poly, const std::vector<Finger>& fingers, double mu) {
  std::array<W3, 2 * kMaxFrictionFingers> w{};
  std::size_t m = 0;
  const double rho = poly.rho_double();
  const double cx = trunc_d(poly.centroid().x), cy = trunc_d(poly.centroid().y);
  for (const auto& f : fingers) {
    if (m + 2 > w.size()) throw InputError(ErrorCode::BadFinger, "the float path takes at most 6 fingers");
    const Edge& e = poly.edge(f.edge);
    m += float_contact_wrenches(trunc_d(e.a.x), trunc_d(e.a.y), trunc_d(e.dx), trunc_d(e.dy), e.unx, e.uny, cx, cy, rho,
                                trunc_d(f.s), mu, &w[m]);
  }
  return float_hull_eps(w.data(), m);
}

FrictionFloatPolygon::FrictionFloatPolygon(const Polygon& poly)
    : poly_(&poly), cx_(trunc_d(poly.centroid().x)), cy_(trunc_d(poly.centroid().y)), rho_(poly.rho_double()) {
  for (const Edge& e : poly.edges()) e_.push_back({trunc_d(e.a.x), trunc_d(e.a.y), trunc_d(e.dx), trunc_d(e.dy), e.unx, e.uny});
  // The filter's outward intervals of the same numbers (a number that does not fit a
  // double leaves the filter off: every verdict then goes to the exact decision).
  auto put = [&](const Rational& q, std::array<double, 2>& out) {
    I x(0.0);
    filter_ok_ = filter_ok_ && to_interval(q, &x);
    out = {x.inf(), x.sup()};
  };
  put(poly.centroid().x, icx_);
  put(poly.centroid().y, icy_);
  for (const Edge& e : poly.edges()) {
    std::array<std::array<double, 2>, 4> v{};
    put(e.a.x, v[0]), put(e.a.y, v[1]), put(e.dx, v[2]), put(e.dy, v[3]);
    ie_.push_back(v);
  }
}

bool FrictionFloatPolygon::force_closure(const std::vector<Finger>& fingers, const Rational& mu) const {
  check_fingers(fingers, mu);
  const std::size_t k = fingers.size();
  I imu;
  FilterInputs in;
  bool ok = filter_ok_ && to_interval(mu, &imu);
  for (std::size_t j = 0; ok && j < k; ++j) {
    const auto& v = ie_.at(fingers[j].edge);
    for (int c = 0; c < 4; ++c) in[j][c] = I(v[c][0], v[c][1]);
    ok = to_interval(fingers[j].s, &in[j][4]);
  }
  if (ok) {
    const int f = closure_filter_on(in, k, I(icx_[0], icx_[1]), I(icy_[0], icy_[1]), imu, sgn(mu) != 0);
    if (f >= 0) return f == 1;
  }
  return closure_at(symbolic_rows(*poly_, fingers), mu);
}

double FrictionFloatPolygon::eps(const std::vector<Finger>& fingers, double mu) const {
  std::array<W3, 2 * kMaxFrictionFingers> w{};
  std::size_t m = 0;
  for (const auto& f : fingers) {
    if (m + 2 > w.size()) throw InputError(ErrorCode::BadFinger, "the float path takes at most 6 fingers");
    const E& e = e_.at(f.edge);
    m += float_contact_wrenches(e.ax, e.ay, e.dx, e.dy, e.unx, e.uny, cx_, cy_, rho_, trunc_d(f.s), mu, &w[m]);
  }
  return float_hull_eps(w.data(), m);
}

}  // namespace grasp
