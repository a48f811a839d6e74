#include "complex/mf_data.hpp"
#include "grasp/mf.hpp"

#include "complex/curve_steps.hpp"
#include "complex/small_lp.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <numeric>
#include <optional>

namespace grasp::complex {

namespace {

// No float decides anything here (issue 10): every topology decision (which arcs exist,
// which arcs are one, which arc ends are one point) is an exact sign or comparison of
// algebraic numbers; floats are only the picture (end points and samples of the arcs).
// One float input remains, as a choice of samples, not a decision: the 16 rational k at
// which degenerate cells are probed for 2-D pieces come from the caller's k_hint.
// A k just above 0 at which the float picture of an arc that starts at k = 0 is
// evaluated (s(k) = N(k)/D(k) in doubles; D(0) may vanish). Floats, picture only:
// decides nothing.
constexpr double kPictureNearZeroK = 1e-300;
// Relative width of the rational approximation of an algebraic k at which the float
// picture of a constant-k segment is evaluated. Picture only: decides nothing.
constexpr unsigned kPictureBits = 60;

Rational det4(std::array<std::array<Rational, 4>, 4> m) {
  Rational d(1);
  for (int c = 0; c < 4; ++c) {
    int p = -1;
    for (int r = c; r < 4; ++r)
      if (m[r][c] != 0) {
        p = r;
        break;
      }
    if (p < 0) return Rational(0);
    if (p != c) {
      std::swap(m[p], m[c]);
      d = -d;
    }
    d *= m[c][c];
    for (int r = c + 1; r < 4; ++r) {
      if (m[r][c] == 0) continue;
      Rational f = m[r][c] / m[c][c];
      for (int k = c; k < 4; ++k) m[r][k] -= f * m[c][k];
    }
  }
  return d;
}

int sign_at(const Poly& q, const Algebraic& a) { return a.is_rational ? sgn(q.eval(a.value)) : a.sign_at(q); }

double eval_ratio(const Poly& n, const Poly& d, double k) { return n.eval_double(k) / d.eval_double(k); }

struct Cond {
  Poly P;  // h(s(k)) * D(k)
  HKind kind;
};

// rank of a rational matrix with `cols` columns
int rank_of(std::vector<std::vector<Rational>> m, int cols) {
  int r = 0;
  for (int c = 0; c < cols && r < static_cast<int>(m.size()); ++c) {
    int p = -1;
    for (std::size_t i = r; i < m.size(); ++i)
      if (m[i][c] != 0) {
        p = static_cast<int>(i);
        break;
      }
    if (p < 0) continue;
    std::swap(m[p], m[r]);
    for (std::size_t i = 0; i < m.size(); ++i) {
      if (static_cast<int>(i) == r || m[i][c] == 0) continue;
      Rational f = m[i][c] / m[r][c];
      for (int k = c; k < cols; ++k) m[i][k] -= f * m[r][k];
    }
    ++r;
  }
  return r;
}


Rational det3(const std::array<std::array<Rational, 3>, 3>& m) {
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

// The 3x3 minor of the augmented system (columns 0..3 of M(k), column 4 the right-hand
// side -(a_i4 + k b_i4)) on rows R and columns cols, as a polynomial in k (degree <= 3,
// exact by interpolation at k = 0..3).
Poly minor3(const detail::CellSystem& S, const std::array<int, 3>& R, const std::array<int, 3>& cols) {
  std::vector<Rational> ks, v;
  for (int t = 0; t <= 3; ++t) {
    const Rational k(t);
    std::array<std::array<Rational, 3>, 3> m;
    for (int p = 0; p < 3; ++p)
      for (int q = 0; q < 3; ++q) {
        const int i = R[p], j = cols[q];
        m[p][q] = j < 4 ? Rational(S.a[i].c[j] + k * S.b[i].c[j]) : Rational(-(S.a[i].c[4] + k * S.b[i].c[4]));
      }
    ks.push_back(k);
    v.push_back(det3(m));
  }
  return interpolate(ks, v);
}

// A rational within a relative 2^-kPictureBits of r > 0 (for the float picture only).
Rational near_rational(const Algebraic& r) {
  if (r.is_rational) return r.value;
  Algebraic a = r;
  Rational eps(1);
  mpq_div_2exp(eps.get_mpq_t(), eps.get_mpq_t(), kPictureBits);
  while (!a.is_rational && !(a.lo > 0 && a.hi - a.lo <= eps * a.lo)) a.refine((a.hi - a.lo) / 2);
  return a.is_rational ? a.value : (a.lo + a.hi) / 2;
}

double ratio_double(const Rational& n, const Rational& d) { return d == 0 ? 0.0 : to_double(n / d); }

}  // namespace

namespace detail {

bool same_point(const ExactPoint& p, const ExactPoint& q) {
  if (compare(p.k, q.k) != 0) return false;
  if (sign_at(p.den, p.k) == 0 || sign_at(q.den, q.k) == 0) return false;
  for (int j = 0; j < 4; ++j)
    if (sign_at(p.num[j] * q.den - q.num[j] * p.den, p.k) != 0) return false;
  return true;
}

std::optional<ConstantKSegment> constant_k_segment(const CellSystem& S, const std::vector<HalfSpace>& H,
                                                   const Algebraic& r) {
  if (sign_at(Poly::x(), r) <= 0) return std::nullopt;  // k > 0 only
  const Rational kq = near_rational(r);
  // a 3x3 minor of M non-zero at r (exact); among them the largest in floats, for the
  // conditioning of the picture only
  struct Choice {
    int row_out, free_col;
    Poly m;
    double size;
  };
  std::vector<Choice> choices;
  for (int o = 0; o < 4; ++o)
    for (int f = 0; f < 4; ++f) {
      std::array<int, 3> R{}, C{};
      for (int i = 0, p = 0; i < 4; ++i)
        if (i != o) R[p++] = i;
      for (int j = 0, q = 0; j < 4; ++j)
        if (j != f) C[q++] = j;
      Poly m = minor3(S, R, C);
      if (m.zero()) continue;
      const double size = std::fabs(to_double(m.eval(kq)));
      choices.push_back({o, f, std::move(m), size});
    }
  std::stable_sort(choices.begin(), choices.end(), [](const Choice& x, const Choice& y) { return x.size > y.size; });
  const Choice* pick = nullptr;
  for (const auto& ch : choices)
    if (sign_at(ch.m, r) != 0) {
      pick = &ch;
      break;
    }
  if (!pick) return std::nullopt;  // rank <= 2 at r: not a line (such pieces are not traced)
  const int f = pick->free_col;
  const Poly& m = pick->m;
  std::array<int, 3> R{}, C{};
  for (int i = 0, p = 0; i < 4; ++i)
    if (i != pick->row_out) R[p++] = i;
  for (int j = 0, q = 0; j < 4; ++j)
    if (j != f) C[q++] = j;
  // Cramer on rows R, columns C with s_f = t: s_c = (Nc_c - t Pc_c) / m
  std::array<Poly, 4> Nc, Pc;
  for (int q = 0; q < 3; ++q) {
    std::array<int, 3> cr = C, cf = C;
    cr[q] = 4;
    cf[q] = f;
    Nc[C[q]] = minor3(S, R, cr);
    Pc[C[q]] = minor3(S, R, cf);
  }
  // h(s(t)) m = H0 + t Hn; with sm = sgn m(r): h >= 0 iff sm (H0(r) + t Hn(r)) >= 0
  const int sm = sign_at(m, r);
  struct Bound {
    Poly H0, Hn;
    HKind kind = HKind::Wall;
    bool set = false;
  };
  // t_x < t_y for t = -H0 / Hn: t_x - t_y = (H0_y Hn_x - H0_x Hn_y) / (Hn_x Hn_y)
  auto less = [&](const Bound& x, const Bound& y) {
    return sign_at(y.H0 * x.Hn - x.H0 * y.Hn, r) * sign_at(x.Hn, r) * sign_at(y.Hn, r) < 0;
  };
  Bound lo, hi;
  for (const auto& h : H) {
    Poly H0 = m * h.f.c[4], Hn = m * h.f.c[f];
    for (int c : C) {
      H0 = H0 + Nc[c] * h.f.c[c];
      Hn = Hn - Pc[c] * h.f.c[c];
    }
    const int sn = sm * sign_at(Hn, r);
    if (sn == 0) {  // the line is parallel to the constraint's hyperplane
      if (sm * sign_at(H0, r) < 0) return std::nullopt;  // and outside it
      continue;
    }
    Bound b{std::move(H0), std::move(Hn), h.kind, true};
    if (sn > 0) {  // t >= -H0/Hn: keep the largest lower bound (the first on a tie)
      if (!lo.set || less(lo, b)) lo = std::move(b);
    } else if (!hi.set || less(b, hi)) {
      hi = std::move(b);
    }
  }
  if (!lo.set || !hi.set || !less(lo, hi)) return std::nullopt;  // empty or a single point
  ConstantKSegment seg;
  auto end_point = [&](const Bound& b) {
    ExactPoint p;
    p.k = r;
    p.den = m * b.Hn;
    p.num[f] = b.H0 * m * Rational(-1);
    for (int c : C) p.num[c] = Nc[c] * b.Hn + b.H0 * Pc[c];
    return p;
  };
  seg.lo = end_point(lo);
  seg.hi = end_point(hi);
  seg.end_lo = hkind_name(lo.kind);
  seg.end_hi = hkind_name(hi.kind);
  // the float picture at the rational kq next to r
  seg.k = r.to_double();
  const Rational mq = m.eval(kq);
  seg.nd[f] = 1;
  for (int c : C) {
    seg.sp[c] = ratio_double(Nc[c].eval(kq), mq);
    seg.nd[c] = -ratio_double(Pc[c].eval(kq), mq);
  }
  seg.t_lo = -ratio_double(lo.H0.eval(kq), lo.Hn.eval(kq));
  seg.t_hi = -ratio_double(hi.H0.eval(kq), hi.Hn.eval(kq));
  for (int j = 0; j < 4; ++j) {
    seg.s_lo[j] = ratio_double(seg.lo.num[j].eval(kq), seg.lo.den.eval(kq));
    seg.s_hi[j] = ratio_double(seg.hi.num[j].eval(kq), seg.hi.den.eval(kq));
  }
  return seg;
}

}  // namespace detail

namespace {

// ---- the steps of trace_equal_ratio_set -------------------------------------------
// One cell at a time (labels q): the four equal-ratio equations
//   sgn_i (det_i(s) + k Kw_{i,q_i}(s)) = (a_i + k b_i) . s + (a_i4 + k b_i4) = 0,  i = 0..3,
// a 4x4 linear system M(k) s = rhs(k) with entries affine in k.

using detail::CellSystem;
using detail::ConstantKSegment;
using detail::ExactPoint;

// An arc while tracing: the public CurveArc and its two ends exactly.
struct Traced {
  CurveArc arc;
  ExactPoint lo, hi;
};

// Computes the cell's system from the exact assignment data. Decides nothing.
CellSystem cell_system(const AssignData<Rational>& E, int sigma, const Cell& c) {
  CellSystem S;
  for (int i = 0; i < 4; ++i) {
    const Rational sg(facet_sign(sigma, i));
    S.a[i] = E.det[i] * sg;
    S.b[i] = E.Kw[i][c.label[i]] * sg;
  }
  return S;
}

// Cramer's rule as polynomials in k: D(k) = det M(k), N_j(k) = det M(k) with column j
// replaced by rhs(k) (degree <= 4, exact by interpolation at k = 0..4). Decides nothing.
struct CramerPolys {
  Poly D;
  std::array<Poly, 4> N;
};

CramerPolys cramer_polys(const CellSystem& S) {
  std::vector<Rational> ks, dv;
  std::array<std::vector<Rational>, 4> nv;
  for (int t = 0; t <= 4; ++t) {
    const Rational k(t);
    std::array<std::array<Rational, 4>, 4> m;
    std::array<Rational, 4> rhs;
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) m[i][j] = S.a[i].c[j] + k * S.b[i].c[j];
      rhs[i] = -(S.a[i].c[4] + k * S.b[i].c[4]);
    }
    ks.push_back(k);
    dv.push_back(det4(m));
    for (int j = 0; j < 4; ++j) {
      auto mj = m;
      for (int i = 0; i < 4; ++i) mj[i][j] = rhs[i];
      nv[j].push_back(det4(mj));
    }
  }
  CramerPolys C;
  C.D = interpolate(ks, dv);
  for (int j = 0; j < 4; ++j) C.N[j] = interpolate(ks, nv[j]);
  return C;
}

// A cell with det M(k) = 0 identically: its generic rank and consistency (exact, at the
// rational k = 7/13) and whether the solution set meets the cell at 16 sampled rational
// k in (0, k_hint] (exact LPs). Decides (exactly): rank, consistent, meets_cell for the
// sampled k; a piece met only between the samples is not seen.
DegenerateCell describe_degenerate_cell(std::size_t ci, const Cell& c, const CellSystem& S, double k_hint) {
  DegenerateCell dg;
  dg.cell = ci;
  auto system_at = [&](const Rational& k, bool aug) {
    std::vector<std::vector<Rational>> m(4, std::vector<Rational>(aug ? 5 : 4));
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) m[i][j] = S.a[i].c[j] + k * S.b[i].c[j];
      if (aug) m[i][4] = -(S.a[i].c[4] + k * S.b[i].c[4]);
    }
    return m;
  };
  const Rational kg(7, 13);
  dg.rank = rank_of(system_at(kg, false), 4);
  dg.consistent = rank_of(system_at(kg, true), 5) == dg.rank;
  if (dg.consistent) {
    // is there a solution inside the cell for some k? exact LP on the slice
    for (int q = 1; q <= 16; ++q) {
      const Rational k = Rational(q, 16) * Rational(k_hint);
      std::vector<Aff<Rational>> H;
      for (const auto& h : c.H) H.push_back(h.f);
      for (int i = 0; i < 4; ++i) {
        Aff<Rational> e = S.a[i] + S.b[i] * k;
        H.push_back(e);
        H.push_back(-e);
      }
      std::vector<Aff<Rational>> rows = H;
      const Q4 lo{0, 0, 0, 0}, hi{1, 1, 1, 1};
      auto lp = SmallLp<Rational>::solve(rows, lo, hi, {0, 0, 0, 0}, nullptr, false, Rational(0), 5000);
      if (lp.status == LpStatus::Optimal && lp.z >= 0) {
        dg.meets_cell = true;
        dg.k_with_solutions.push_back(to_double(k));
      }
    }
  }
  return dg;
}

// Appends the constant-k segment at a root r of gcd(D, N_0..N_3) inside the cell, if
// there is one (decided exactly by detail::constant_k_segment), with float
// samples for the picture.
void add_constant_k_segment(std::size_t ci, const Cell& c, const CellSystem& S, const Algebraic& r, int samples,
                            std::vector<Traced>& out) {
  const std::optional<ConstantKSegment> seg = detail::constant_k_segment(S, c.H, r);
  if (!seg) return;
  Traced t;
  CurveArc& arc = t.arc;
  arc.cell = ci;
  arc.label = c.label;
  arc.constant_k = true;
  arc.k_lo = arc.k_hi = r;
  arc.lo = arc.hi = seg->k;
  arc.end_lo = seg->end_lo;
  arc.end_hi = seg->end_hi;
  arc.s_lo = seg->s_lo;
  arc.s_hi = seg->s_hi;
  const int K = std::max(2, samples);
  for (int q = 0; q < K; ++q) {
    const double tq = seg->t_lo + (seg->t_hi - seg->t_lo) * q / (K - 1);
    std::array<double, 5> smp{seg->k, 0, 0, 0, 0};
    for (int j = 0; j < 4; ++j) smp[j + 1] = seg->sp[j] + tq * seg->nd[j];
    arc.samples.push_back(smp);
  }
  t.lo = seg->lo;
  t.hi = seg->hi;
  out.push_back(std::move(t));
}

// Cancels G = gcd(D, N_0..N_3) (removable singularities, e.g. at k = 0) from the Cramer
// polynomials, after tracing the constant-k segments at its roots. Exact (polynomial
// division); the segments are decided as add_constant_k_segment says.
void cancel_common_factor(std::size_t ci, const Cell& c, const CellSystem& S, int samples, CramerPolys& C,
                          std::vector<Traced>& out) {
  Poly G = C.D;
  for (int j = 0; j < 4; ++j) G = Poly::gcd(G, C.N[j]);
  if (G.degree() < 1) return;
  // constant-k pieces: at a root of G the system is singular but consistent
  for (const Algebraic& r : real_roots(G)) add_constant_k_segment(ci, c, S, r, samples, out);
  Poly q, rem;
  Poly::divmod(C.D, G, q, rem);
  C.D = q;
  for (int j = 0; j < 4; ++j) {
    Poly::divmod(C.N[j], G, q, rem);
    C.N[j] = q;
  }
}

// The cell's constraints composed with s(k) = N(k)/D(k), times D(k): h(s(k)) D(k).
// A constraint that vanishes identically (the curve lies in its hyperplane) is dropped.
// Exact; decides nothing.
std::vector<Cond> cell_conditions(const Cell& c, const CramerPolys& C) {
  std::vector<Cond> conds;
  for (const auto& h : c.H) {
    Poly P = C.D * Poly::constant(h.f.c[4]);
    for (int j = 0; j < 4; ++j) P = P + C.N[j] * Poly::constant(h.f.c[j]);
    if (P.zero()) continue;  // the curve lies in this hyperplane: no restriction
    conds.push_back({P, h.kind});
  }
  return conds;
}

// Critical values are tested for a rational root at an interval width of 2^-this (a
// presentation choice: a root not recognised stays an exact isolating interval).
constexpr unsigned kRationalEndBits = 64;

// The critical values k > 0: the distinct positive real roots of D and of every
// condition, sorted, with pairwise disjoint isolating intervals. Exact (root isolation,
// exact comparison of algebraic numbers).
std::vector<Algebraic> critical_values(const Poly& D, const std::vector<Cond>& conds) {
  std::vector<Algebraic> crit;
  auto add_roots = [&](const Poly& p) {
    for (auto& r : real_roots(p)) {
      if (r.is_rational ? r.value <= 0 : r.hi <= 0) continue;
      // a rational root with a denominator below 2^32 is recognised (it is the simplest
      // rational of its interval at width 2^-64; exact test): end points are then printed
      // as that rational, not as an interval around it
      if (Algebraic t = r; t.detect_rational(kRationalEndBits)) r = t;  // else r keeps its interval
      // shrink an interval straddling 0 until its sign is known (0 is not an
      // irrational root)
      while (!r.is_rational && r.lo < 0 && r.hi > 0) r.refine((r.hi - r.lo) / 2);
      if (r.is_rational ? r.value <= 0 : r.hi <= 0) continue;
      bool dup = false;
      for (const auto& c2 : crit)
        if (compare(c2, r) == 0) {
          dup = true;
          break;
        }
      if (!dup) crit.push_back(r);
    }
  };
  add_roots(D);
  for (const auto& cd : conds) add_roots(cd.P);
  std::sort(crit.begin(), crit.end(), [](const Algebraic& x, const Algebraic& y) { return compare(x, y) < 0; });
  // separate the isolating intervals
  for (std::size_t k = 0; k + 1 < crit.size(); ++k)
    while (!(crit[k].hi <= crit[k + 1].lo)) {
      crit[k].refine((crit[k].hi - crit[k].lo) / 2);
      crit[k + 1].refine((crit[k + 1].hi - crit[k + 1].lo) / 2);
    }
  return crit;
}

// Whether s(k) lies in the closed cell at a rational k (D(k) != 0 and every condition's
// sign agrees with D's). Exact.
bool holds_at(const Rational& k, const Poly& D, const std::vector<Cond>& conds) {
  const int sd = sgn(D.eval(k));
  if (sd == 0) return false;
  for (const auto& cd : conds)
    if (sgn(cd.P.eval(k)) * sd < 0) return false;
  return true;
}

// The same at an algebraic k; `what` (if given and empty) receives the kind of the
// first constraint that is tight there, or "pole". Exact (signs at an algebraic number).
bool holds_at_root(const Algebraic& r, const Poly& D, const std::vector<Cond>& conds, std::string* what) {
  const int sd = sign_at(D, r);
  if (sd == 0) {
    if (what) *what = "pole";
    return false;
  }
  bool ok = true;
  for (const auto& cd : conds) {
    const int s = sign_at(cd.P, r) * sd;
    if (s < 0) ok = false;
    if (s == 0 && what && what->empty()) *what = hkind_name(cd.kind);
  }
  return ok;
}

// For the open intervals (0, c_0), (c_0, c_1), ..., (c_last, inf) between the critical
// values: whether s(k) lies in the cell there, tested at one rational sample inside each
// (the signs are constant on it). Exact.
std::vector<char> open_interval_holds(const std::vector<Algebraic>& crit, const Poly& D,
                                      const std::vector<Cond>& conds) {
  const std::size_t m = crit.size();
  std::vector<char> open_ok(m + 1);
  for (std::size_t t = 0; t <= m; ++t) {
    Rational sample;
    if (m == 0)
      sample = 1;
    else if (t == 0)
      sample = (crit[0].is_rational ? crit[0].value : crit[0].lo) / 2;
    else if (t == m)
      sample = (crit[m - 1].is_rational ? crit[m - 1].value : crit[m - 1].hi) + 1;
    else
      sample = ((crit[t - 1].is_rational ? crit[t - 1].value : crit[t - 1].hi) +
                (crit[t].is_rational ? crit[t].value : crit[t].lo)) /
               2;
    open_ok[t] = holds_at(sample, D, conds);
  }
  return open_ok;
}

// Appends the arc s(k), k in [lo, hi] (a single point if `point`), its ends exactly
// (s_j = N_j / D at k_lo, k_hi) and float end points and samples for the picture (floats;
// they decide nothing).
void emit_rational_arc(std::size_t ci, const Cell& c, const CramerPolys& C, const Algebraic& lo, const Algebraic& hi,
                       const std::string& why_lo, const std::string& why_hi, bool point, int samples,
                       std::vector<Traced>& out) {
  const Poly& D = C.D;
  const auto& N = C.N;
  CurveArc arc;
  arc.cell = ci;
  arc.label = c.label;
  arc.D = D;
  arc.N = N;
  arc.k_lo = lo;
  arc.k_hi = hi;
  arc.isolated_point = point;
  arc.lo = lo.to_double();
  arc.hi = hi.to_double();
  arc.end_lo = why_lo;
  arc.end_hi = why_hi;
  for (int j = 0; j < 4; ++j) {
    arc.s_lo[j] = arc.lo > 0 ? eval_ratio(N[j], D, arc.lo) : eval_ratio(N[j], D, kPictureNearZeroK);
    arc.s_hi[j] = eval_ratio(N[j], D, arc.hi);
  }
  const int K = point ? 1 : std::max(2, samples);
  for (int q = 0; q < K; ++q) {
    const double k = point ? arc.lo : arc.lo + (arc.hi - arc.lo) * q / (K - 1);
    std::array<double, 5> smp{k, 0, 0, 0, 0};
    for (int j = 0; j < 4; ++j) smp[j + 1] = eval_ratio(N[j], D, k > 0 ? k : kPictureNearZeroK);
    arc.samples.push_back(smp);
  }
  Traced t{std::move(arc), ExactPoint{lo, N, D}, ExactPoint{hi, N, D}};
  out.push_back(std::move(t));
}

// The maximal closed k-intervals (and isolated points) on which s(k) lies in the cell,
// assembled from the open intervals and the critical values. Exact decisions (signs at
// rational samples and at algebraic critical values); appends the arcs.
void add_rational_arcs(std::size_t ci, const Cell& c, const CramerPolys& C, int samples, std::vector<Traced>& out) {
  const std::vector<Cond> conds = cell_conditions(c, C);
  const std::vector<Algebraic> crit = critical_values(C.D, conds);
  const std::vector<char> open_ok = open_interval_holds(crit, C.D, conds);
  const std::size_t m = crit.size();
  auto holds = [&](const Algebraic& r, std::string* what) { return holds_at_root(r, C.D, conds, what); };
  auto emit = [&](const Algebraic& lo, const Algebraic& hi, const std::string& why_lo, const std::string& why_hi,
                  bool point) { emit_rational_arc(ci, c, C, lo, hi, why_lo, why_hi, point, samples, out); };
  Algebraic zero;
  zero.is_rational = true;
  zero.p = Poly::x();
  std::size_t t = 0;
  while (t <= m) {
    if (!open_ok[t]) {
      // isolated points at a critical value between two failing intervals
      if (t < m && !(t + 1 <= m && open_ok[t + 1])) {
        std::string w;
        if (holds(crit[t], &w)) emit(crit[t], crit[t], w, w, true);
      }
      ++t;
      continue;
    }
    // arc starts at crit[t-1] (or 0) and extends while the separating roots hold
    std::string why_lo = t == 0 ? "k=0" : "";
    if (t > 0) holds(crit[t - 1], &why_lo);
    std::size_t u = t;
    std::string why_hi;
    while (u < m) {
      std::string w;
      const bool ok = holds(crit[u], &w);
      if (ok && u + 1 <= m && open_ok[u + 1]) {
        ++u;
        continue;
      }
      why_hi = w;
      break;
    }
    if (u == m) {
      why_hi = "unbounded";
      // cannot happen for a bounded cell; keep a finite end
      Algebraic far;
      far.is_rational = true;
      far.value = m ? Rational((crit[m - 1].is_rational ? crit[m - 1].value : crit[m - 1].hi) + 1) : Rational(1);
      far.lo = far.hi = far.value;
      far.p = Poly({-far.value, Rational(1)});
      emit(t == 0 ? zero : crit[t - 1], far, why_lo, why_hi, false);
    } else {
      emit(t == 0 ? zero : crit[t - 1], crit[u], why_lo, why_hi, false);
    }
    t = u + 1;
  }
}

// Whether two traced arcs are one arc of the set (found from the two cells of a wall):
// the same kind, exactly the same k interval, and the same point set: for rational arcs
// the same rational curve (N_j D' - N'_j D = 0 as polynomials: two rational curves that
// agree on an interval agree everywhere), for isolated points and constant-k segments
// the same end points (unordered). Exact.
bool same_arc(const Traced& u, const Traced& a) {
  if (u.arc.isolated_point != a.arc.isolated_point || u.arc.constant_k != a.arc.constant_k ||
      compare(u.arc.k_lo, a.arc.k_lo) != 0 || compare(u.arc.k_hi, a.arc.k_hi) != 0)
    return false;
  using detail::same_point;
  if (a.arc.isolated_point) return same_point(u.lo, a.lo);
  if (a.arc.constant_k)
    return (same_point(u.lo, a.lo) && same_point(u.hi, a.hi)) || (same_point(u.lo, a.hi) && same_point(u.hi, a.lo));
  for (int j = 0; j < 4; ++j)
    if (!(u.arc.N[j] * a.arc.D - a.arc.N[j] * u.arc.D).zero()) return false;
  return true;
}

// Merges the arcs found twice (same_arc, exact); counts duplicate_arcs, fills also_in.
void merge_wall_duplicates(std::vector<Traced>& arcs, Curve& out) {
  std::vector<Traced> uniq;
  for (auto& a : arcs) {
    bool dup = false;
    for (auto& u : uniq) {
      if (!same_arc(u, a)) continue;
      u.arc.also_in.push_back(a.arc.cell);
      dup = true;
      ++out.duplicate_arcs;
      break;
    }
    if (!dup) uniq.push_back(std::move(a));
  }
  arcs.swap(uniq);
}

// Connectivity: arc ends that are one point of the set (detail::same_point, exact)
// are joined. Decides (exactly): components, branch points (>= 3 ends), junctions (2),
// loose ends (1).
void connect_arcs(const std::vector<Traced>& arcs, Curve& out) {
  const std::size_t A = arcs.size();
  std::vector<int> parent(A);
  std::iota(parent.begin(), parent.end(), 0);
  std::function<int(int)> find = [&](int x) { return parent[x] == x ? x : parent[x] = find(parent[x]); };
  struct End {
    std::size_t arc;
    const ExactPoint* p;
  };
  std::vector<End> ends;
  for (std::size_t q = 0; q < A; ++q) {
    ends.push_back({q, &arcs[q].lo});
    if (!arcs[q].arc.isolated_point) ends.push_back({q, &arcs[q].hi});
  }
  std::vector<int> cluster(ends.size(), -1);
  int nclusters = 0;
  std::vector<int> cluster_size;
  for (std::size_t e = 0; e < ends.size(); ++e) {
    if (cluster[e] >= 0) continue;
    cluster[e] = nclusters;
    cluster_size.push_back(1);
    for (std::size_t f = e + 1; f < ends.size(); ++f) {
      if (cluster[f] >= 0) continue;
      if (!detail::same_point(*ends[e].p, *ends[f].p)) continue;
      cluster[f] = nclusters;
      ++cluster_size.back();
      const int a = find(static_cast<int>(ends[e].arc)), b = find(static_cast<int>(ends[f].arc));
      if (a != b) parent[a] = b;
    }
    ++nclusters;
  }
  for (int sz : cluster_size) {
    if (sz >= 3) ++out.branch_points;
    else if (sz == 2) ++out.junctions;
    else ++out.loose_ends;
  }
  std::map<int, int> comp;
  out.component.resize(A);
  for (std::size_t q = 0; q < A; ++q) {
    const int r = find(static_cast<int>(q));
    auto it = comp.find(r);
    if (it == comp.end()) it = comp.emplace(r, static_cast<int>(comp.size())).first;
    out.component[q] = it->second;
  }
  out.components = static_cast<int>(comp.size());
}

}  // namespace

Curve trace_equal_ratio_set(const MfPolygon& Mp, const CellComplex& X, int samples, double k_hint) {
  Curve out;
  if (X.P_empty) return out;
  const AssignData<Rational> E = build_exact(Mp, X.A);
  std::vector<Traced> traced;
  for (std::size_t ci = 0; ci < X.cells.size(); ++ci) {
    const Cell& c = X.cells[ci];
    const CellSystem S = cell_system(E, X.sigma, c);
    CramerPolys C = cramer_polys(S);
    if (C.D.zero()) {
      out.degenerate_cells.push_back(describe_degenerate_cell(ci, c, S, k_hint));
      continue;
    }
    cancel_common_factor(ci, c, S, samples, C, traced);
    add_rational_arcs(ci, c, C, samples, traced);
  }
  merge_wall_duplicates(traced, out);
  connect_arcs(traced, out);
  for (auto& t : traced) out.arcs.push_back(std::move(t.arc));
  for (const auto& a : out.arcs)
    if (a.hi > out.k_max) {
      out.k_max = a.hi;
      out.s_at_max = a.s_hi;
    }
  return out;
}

}  // namespace grasp::complex
