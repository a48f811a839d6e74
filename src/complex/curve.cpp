#include "complex/mf_data.hpp"
#include "grasp/mf.hpp"

#include "complex/small_lp.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <numeric>

namespace grasp::complex {

namespace {

// Float tolerances of the equal-ratio tracer (floats for searching: none of them decides
// an exact claim; issue 10 names them, their proofs are not done):
// May decide: the numerical rank of a constant-k arc's 4x5 system (below it a pivot is
// zero; a wrong rank only skips or keeps a candidate arc, which mf-curve then reports).
constexpr double kPivotRelative = 1e-9;
// May decide: that a half-space's normal is orthogonal to a constant-k arc's line, and
// then (kParallelSlack) whether the whole line lies outside it.
constexpr double kParallelDirection = 1e-14;
constexpr double kParallelSlack = 1e-9;
// May decide: that a constant-k arc's parameter range inside its cell is empty.
constexpr double kEmptyParameterRange = 1e-12;
// May decide (topology): that two arcs are one (same samples) and that two arc ends are
// one point of the curve (with an exactly equal k): the components of the equal-ratio set.
constexpr double kSameCurvePoint = 1e-7;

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


// ---- the steps of trace_equal_ratio_set -------------------------------------------
// One cell at a time (labels q): the four equal-ratio equations
//   sgn_i (det_i(s) + k Kw_{i,q_i}(s)) = (a_i + k b_i) . s + (a_i4 + k b_i4) = 0,  i = 0..3,
// a 4x4 linear system M(k) s = rhs(k) with entries affine in k.

struct CellSystem {
  std::array<Aff<Rational>, 4> a, b;  // row i: a_i + k b_i (coefficients 0..3 of s, 4 the constant)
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

// The constant-k segment at a root r of gcd(D, N_0..N_3): M(r) is singular but the system
// is consistent; where its solution set is a line, the part of it inside the cell.
// Computed in floats (kPivotRelative, kParallelDirection, kParallelSlack,
// kEmptyParameterRange decide the rank and whether the part is empty). Appends the arc.
void add_constant_k_segment(std::size_t ci, const Cell& c, const CellSystem& S, const Algebraic& r, int samples,
                            Curve& out) {
  const auto& a = S.a;
  const auto& b = S.b;
  const double kd = r.to_double();
  if (!(kd > 0)) return;
  double m[4][5];
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) m[i][j] = to_double(a[i].c[j]) + kd * to_double(b[i].c[j]);
    m[i][4] = -(to_double(a[i].c[4]) + kd * to_double(b[i].c[4]));
  }
  // reduced row echelon form with partial pivoting
  double scale = 0;
  for (auto& row : m)
    for (double v : row) scale = std::max(scale, std::fabs(v));
  int piv[4], rank = 0;
  for (int col = 0; col < 4 && rank < 4; ++col) {
    int best = -1;
    double bv = kPivotRelative * scale;
    for (int i = rank; i < 4; ++i)
      if (std::fabs(m[i][col]) > bv) {
        bv = std::fabs(m[i][col]);
        best = i;
      }
    if (best < 0) continue;
    for (int k = 0; k < 5; ++k) std::swap(m[best][k], m[rank][k]);
    const double d = m[rank][col];
    for (int k = 0; k < 5; ++k) m[rank][k] /= d;
    for (int i = 0; i < 4; ++i)
      if (i != rank) {
        const double f = m[i][col];
        for (int k = 0; k < 5; ++k) m[i][k] -= f * m[rank][k];
      }
    piv[rank++] = col;
  }
  if (rank != 3) return;
  int free_col = 0;
  for (int col = 0; col < 4; ++col) {
    bool is_piv = false;
    for (int q = 0; q < 3; ++q) is_piv = is_piv || piv[q] == col;
    if (!is_piv) free_col = col;
  }
  std::array<double, 4> sp{}, nd{};
  nd[free_col] = 1;
  for (int q = 0; q < 3; ++q) {
    sp[piv[q]] = m[q][4];
    nd[piv[q]] = -m[q][free_col];
  }
  double tlo = -1e300, thi = 1e300;
  std::string wlo, whi;
  for (const auto& h : c.H) {
    double h0 = to_double(h.f.c[4]), hn = 0;
    for (int j = 0; j < 4; ++j) {
      h0 += to_double(h.f.c[j]) * sp[j];
      hn += to_double(h.f.c[j]) * nd[j];
    }
    if (std::fabs(hn) < kParallelDirection) {
      if (h0 < -kParallelSlack) tlo = 1e300;
      continue;
    }
    const double t = -h0 / hn;
    if (hn > 0 && t > tlo) {
      tlo = t;
      wlo = hkind_name(h.kind);
    }
    if (hn < 0 && t < thi) {
      thi = t;
      whi = hkind_name(h.kind);
    }
  }
  if (!(tlo < thi - kEmptyParameterRange)) return;
  CurveArc arc;
  arc.cell = ci;
  arc.label = c.label;
  arc.constant_k = true;
  arc.k_lo = arc.k_hi = r;
  arc.lo = arc.hi = kd;
  arc.end_lo = wlo;
  arc.end_hi = whi;
  for (int j = 0; j < 4; ++j) {
    arc.s_lo[j] = sp[j] + tlo * nd[j];
    arc.s_hi[j] = sp[j] + thi * nd[j];
  }
  const int K = std::max(2, samples);
  for (int q = 0; q < K; ++q) {
    const double t = tlo + (thi - tlo) * q / (K - 1);
    arc.samples.push_back({kd, sp[0] + t * nd[0], sp[1] + t * nd[1], sp[2] + t * nd[2], sp[3] + t * nd[3]});
  }
  out.arcs.push_back(arc);
}

// Cancels G = gcd(D, N_0..N_3) (removable singularities, e.g. at k = 0) from the Cramer
// polynomials, after tracing the constant-k segments at its roots. Exact (polynomial
// division); the segments are decided as add_constant_k_segment says.
void cancel_common_factor(std::size_t ci, const Cell& c, const CellSystem& S, int samples, CramerPolys& C,
                          Curve& out) {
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

// The critical values k > 0: the distinct positive real roots of D and of every
// condition, sorted, with pairwise disjoint isolating intervals. Exact (root isolation,
// exact comparison of algebraic numbers).
std::vector<Algebraic> critical_values(const Poly& D, const std::vector<Cond>& conds) {
  std::vector<Algebraic> crit;
  auto add_roots = [&](const Poly& p) {
    for (auto& r : real_roots(p)) {
      if (r.is_rational ? r.value <= 0 : r.hi <= 0) continue;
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

// Appends the arc s(k), k in [lo, hi] (a single point if `point`), with float end points
// and samples for the picture (floats; decide nothing).
void emit_rational_arc(std::size_t ci, const Cell& c, const CramerPolys& C, const Algebraic& lo, const Algebraic& hi,
                       const std::string& why_lo, const std::string& why_hi, bool point, int samples, Curve& out) {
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
    arc.s_lo[j] = arc.lo > 0 ? eval_ratio(N[j], D, arc.lo) : eval_ratio(N[j], D, 1e-300);
    arc.s_hi[j] = eval_ratio(N[j], D, arc.hi);
  }
  const int K = point ? 1 : std::max(2, samples);
  for (int q = 0; q < K; ++q) {
    const double k = point ? arc.lo : arc.lo + (arc.hi - arc.lo) * q / (K - 1);
    std::array<double, 5> smp{k, 0, 0, 0, 0};
    for (int j = 0; j < 4; ++j) smp[j + 1] = eval_ratio(N[j], D, k > 0 ? k : 1e-300);
    arc.samples.push_back(smp);
  }
  out.arcs.push_back(arc);
}

// The maximal closed k-intervals (and isolated points) on which s(k) lies in the cell,
// assembled from the open intervals and the critical values. Exact decisions (signs at
// rational samples and at algebraic critical values); appends the arcs.
void add_rational_arcs(std::size_t ci, const Cell& c, const CramerPolys& C, int samples, Curve& out) {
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

// Arcs lying in a wall are found from the cells on both sides: merges them (same kind,
// exactly equal k interval, samples within kSameCurvePoint). Decides (floats): which
// arcs are one; counts duplicate_arcs, fills also_in.
void merge_wall_duplicates(Curve& out) {
  std::vector<CurveArc> uniq;
  for (auto& a : out.arcs) {
    bool dup = false;
    for (auto& u : uniq) {
      if (u.isolated_point != a.isolated_point || u.constant_k != a.constant_k || compare(u.k_lo, a.k_lo) != 0 ||
          compare(u.k_hi, a.k_hi) != 0)
        continue;
      double d = 0;
      for (std::size_t q = 0; q < a.samples.size() && q < u.samples.size(); ++q)
        for (int j = 1; j < 5; ++j) d = std::max(d, std::fabs(a.samples[q][j] - u.samples[q][j]));
      if (d > kSameCurvePoint) continue;
      u.also_in.push_back(a.cell);
      dup = true;
      ++out.duplicate_arcs;
      break;
    }
    if (!dup) uniq.push_back(std::move(a));
  }
  out.arcs.swap(uniq);
}

// Connectivity: arc ends with exactly equal k and s within kSameCurvePoint are one point
// of the set. Decides (floats for s): components, branch points, junctions, loose ends.
void connect_arcs(Curve& out) {
  const std::size_t A = out.arcs.size();
  std::vector<int> parent(A);
  std::iota(parent.begin(), parent.end(), 0);
  std::function<int(int)> find = [&](int x) { return parent[x] == x ? x : parent[x] = find(parent[x]); };
  struct End {
    std::size_t arc;
    const Algebraic* k;
    std::array<double, 4> s;
  };
  std::vector<End> ends;
  for (std::size_t q = 0; q < A; ++q) {
    const auto& a = out.arcs[q];
    ends.push_back({q, &a.k_lo, a.s_lo});
    if (!a.isolated_point) ends.push_back({q, &a.k_hi, a.s_hi});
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
      double d = 0;
      for (int j = 0; j < 4; ++j) d = std::max(d, std::fabs(ends[e].s[j] - ends[f].s[j]));
      if (d > kSameCurvePoint) continue;
      if (compare(*ends[e].k, *ends[f].k) != 0) continue;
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
  for (std::size_t ci = 0; ci < X.cells.size(); ++ci) {
    const Cell& c = X.cells[ci];
    const CellSystem S = cell_system(E, X.sigma, c);
    CramerPolys C = cramer_polys(S);
    if (C.D.zero()) {
      out.degenerate_cells.push_back(describe_degenerate_cell(ci, c, S, k_hint));
      continue;
    }
    cancel_common_factor(ci, c, S, samples, C, out);
    add_rational_arcs(ci, c, C, samples, out);
  }
  merge_wall_duplicates(out);
  connect_arcs(out);
  for (const auto& a : out.arcs)
    if (a.hi > out.k_max) {
      out.k_max = a.hi;
      out.s_at_max = a.s_hi;
    }
  return out;
}

}  // namespace grasp::complex
