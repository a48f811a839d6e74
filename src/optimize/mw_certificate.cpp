#include "optimize/mw_certificate.hpp"

#include <atomic>
#include <sstream>

#include "grasp/output.hpp"
#include "optimize/certificate.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "optimize/mw_exact.hpp"

namespace grasp::optimizer::mw {
namespace {

Rational floor_q(const Rational& q) {
  Integer f;
  mpz_fdiv_q(f.get_mpz_t(), q.get_num_mpz_t(), q.get_den_mpz_t());
  return Rational(f);
}

// The rational with the smallest denominator in [a, b], 0 <= a <= b.
Rational simplest_in(const Rational& a, const Rational& b, int depth = 0) {
  const Rational fl = floor_q(a);
  if (fl == a) return a;
  if (fl + 1 <= b || depth > 200) return fl + 1;
  Rational inner = simplest_in(1 / (b - fl), 1 / (a - fl), depth + 1);
  return fl + 1 / inner;
}

// x rounded to a multiple of 2^-60 (|x| <= 2).
Rational dyadic60(double x) {
  const double y = std::ldexp(x, 60);
  Rational q(Integer(static_cast<long>(std::llround(y))), Integer(1));
  q /= Rational(Integer(1) << 60);
  q.canonicalize();
  return q;
}

}  // namespace

Rational rational_s(double s, int bits) {
  if (!(s > 0)) return Rational(0);
  if (!(s < 1)) return Rational(1);
  const double tol = std::ldexp(1.0, -bits);
  Rational lo(std::max(0.0, s - tol)), hi(std::min(1.0, s + tol));
  Rational q = simplest_in(lo, hi);
  q.canonicalize();
  return q;
}

namespace {

// M_w of a grasp for comparisons: exact squared value on rational-normal polygons,
// else an MPFI enclosure (cheaper than evaluate_grasp, which also computes M_f).
struct MwValue {
  bool closure = false, exact = false;
  Rational sq;
  Interval mw;
};

MwValue mw_value(const Polygon& P, const Grasp& g, unsigned long prec) {
  MwValue v;
  std::array<Row, 4> r;
  for (int j = 0; j < 4; ++j) r[j] = finger_row(P, g[j]);
  v.closure = force_closure(r).force_closure;
  if (!v.closure) return v;
  v.exact = P.rational_normal();
  auto cross = [](const Row& x, const Row& y) -> Row {
    return Row{x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]};
  };
  const Interval rho2(P.rho2(), prec);
  bool first = true;
  for (int i = 0; i < 4; ++i) {
    const int a = kOthers[i][0], b = kOthers[i][1], c = kOthers[i][2];
    const Rational det = det3(r[a], r[b], r[c]);
    const Row ab = cross(r[a], r[b]), bc = cross(r[b], r[c]), ca = cross(r[c], r[a]);
    const Edge &ea = P.edge(g[a].edge), &eb = P.edge(g[b].edge), &ec = P.edge(g[c].edge);
    if (v.exact) {
      Row K;
      for (int k = 0; k < 3; ++k) K[k] = ec.len * ab[k] + ea.len * bc[k] + eb.len * ca[k];
      const Rational sq = det * det / (K[0] * K[0] + K[1] * K[1] + P.rho2() * K[2] * K[2]);
      if (first || sq < v.sq) v.sq = sq;
    } else {
      auto len = [&](const Edge& e) { return sqrt(Interval(e.len2, prec)); };
      const Interval La = len(ea), Lb = len(eb), Lc = len(ec);
      std::array<Interval, 3> K;
      for (int k = 0; k < 3; ++k)
        K[k] = Lc * Interval(ab[k], prec) + La * Interval(bc[k], prec) + Lb * Interval(ca[k], prec);
      const Interval d = abs(Interval(det, prec)) / sqrt(K[0] * K[0] + K[1] * K[1] + rho2 * K[2] * K[2]);
      v.mw = first ? d : min(v.mw, d);
    }
    first = false;
  }
  return v;
}

// b strictly better than a
bool mw_better(const MwValue& b, const MwValue& a) {
  if (!b.closure) return false;
  if (!a.closure) return true;
  if (a.exact && b.exact) return b.sq > a.sq;
  return b.mw.mid() > a.mw.mid();
}

}  // namespace

Grasp rational_grasp(const Polygon& P, const Assignment& a, const Vec4& s, unsigned long prec) {
  // Candidates from coarse to fine; a later one replaces the current choice only
  // when its exact quality is strictly larger. So an exactly optimal simple rational
  // (say s = 1/4) wins over a long one within 2^-56 of the float optimum.
  bool near_bound = false;
  for (double x : s) near_bound = near_bound || (x > 0 && x < 1e-9) || (x < 1 && x > 1 - 1e-9);
  std::vector<Grasp> cand;
  for (int snap = near_bound ? 1 : 0; snap >= 0; --snap)
    for (int bits : {30, 56}) {
      Grasp g;
      for (int j = 0; j < 4; ++j) {
        const double t = snap ? (s[j] < 1e-9 ? 0.0 : (s[j] > 1 - 1e-9 ? 1.0 : s[j])) : s[j];
        g[j] = Finger{a.edges[j], rational_s(t, bits)};
      }
      bool dup = false;
      for (const Grasp& h : cand)
        dup = dup || (h[0].s == g[0].s && h[1].s == g[1].s && h[2].s == g[2].s && h[3].s == g[3].s);
      if (!dup) cand.push_back(g);
    }
  if (cand.size() == 1) return cand[0];
  Grasp best = cand.back();
  MwValue bq;
  bool have = false;
  for (const Grasp& g : cand) {
    MwValue q = mw_value(P, g, prec);
    if (!q.closure) continue;
    if (!have || mw_better(q, bq)) {
      best = g;
      bq = std::move(q);
      have = true;
    }
  }
  return best;
}

const Grasp& better_grasp(const Polygon& P, const Grasp& a, const Grasp& b, unsigned long prec) {
  if (a[0].s == b[0].s && a[1].s == b[1].s && a[2].s == b[2].s && a[3].s == b[3].s && a[0].edge == b[0].edge &&
      a[1].edge == b[1].edge && a[2].edge == b[2].edge && a[3].edge == b[3].edge)
    return a;
  return mw_better(mw_value(P, b, prec), mw_value(P, a, prec)) ? b : a;
}

LeafChecker::LeafChecker(const Polygon& P, const Assignment& a, int sigma, unsigned long prec)
    : prec_(prec), rho_(P.rho(prec)) {
  std::array<Rational, 4> nx, ny, m0, l2;
  std::array<Interval, 4> L;
  std::array<double, 4> Ld;
  for (int j = 0; j < 4; ++j) {
    const Edge& e = P.edge(a.edges[j]);
    nx[j] = e.nx;
    ny[j] = e.ny;
    m0[j] = e.m0;
    l2[j] = e.len2;
    L[j] = P.length(a.edges[j], prec);
    Ld[j] = e.L;
  }
  const Interval zero(0L, prec);
  for (int i = 0; i < 4; ++i) {
    const int A = kOthers[i][0], B = kOthers[i][1], C = kOthers[i][2];
    const int sg = ((i % 2) ? -1 : 1) * sigma;
    // det'_i(s) = det(r_A, r_B, r_C) with third column m0 + s L^2; the coefficient
    // of s_j is L_j^2 times the cofactor of that entry.
    auto det3q = [](const Rational& a1, const Rational& a2, const Rational& a3, const Rational& b1,
                    const Rational& b2, const Rational& b3, const Rational& c1, const Rational& c2,
                    const Rational& c3) -> Rational {
      return a1 * (b2 * c3 - b3 * c2) - a2 * (b1 * c3 - b3 * c1) + a3 * (b1 * c2 - b2 * c1);
    };
    std::array<Rational, 5> d;
    for (auto& x : d) x = 0;
    d[0] = det3q(nx[A], ny[A], m0[A], nx[B], ny[B], m0[B], nx[C], ny[C], m0[C]);
    d[1 + A] = l2[A] * (nx[B] * ny[C] - ny[B] * nx[C]);
    d[1 + B] = -l2[B] * (nx[A] * ny[C] - ny[A] * nx[C]);
    d[1 + C] = l2[C] * (nx[A] * ny[B] - ny[A] * nx[B]);
    for (auto& x : d) x *= sg;
    det_[i] = d;
    // K_i = L_C r_A x r_B + L_A r_B x r_C + L_B r_C x r_A; each cross product is
    // affine in s: (x, y, z) of r_P x r_Q with M = m0 + s L^2.
    for (int c = 0; c < 3; ++c)
      for (int t = 0; t < 5; ++t) K_[i][c][t] = zero;
    auto add_cross = [&](int Pp, int Qq, const Interval& Lw) {
      std::array<std::array<Rational, 5>, 3> cr;
      for (auto& row : cr)
        for (auto& x : row) x = 0;
      // x = Ny_P M_Q - M_P Ny_Q ; y = M_P Nx_Q - Nx_P M_Q ; z = Nx_P Ny_Q - Ny_P Nx_Q
      cr[0][0] = ny[Pp] * m0[Qq] - m0[Pp] * ny[Qq];
      cr[0][1 + Qq] += ny[Pp] * l2[Qq];
      cr[0][1 + Pp] -= l2[Pp] * ny[Qq];
      cr[1][0] = m0[Pp] * nx[Qq] - nx[Pp] * m0[Qq];
      cr[1][1 + Pp] += l2[Pp] * nx[Qq];
      cr[1][1 + Qq] -= nx[Pp] * l2[Qq];
      cr[2][0] = nx[Pp] * ny[Qq] - ny[Pp] * nx[Qq];
      for (int c = 0; c < 3; ++c)
        for (int t = 0; t < 5; ++t)
          if (cr[c][t] != 0) K_[i][c][t] += Lw * Interval(cr[c][t], prec);
    };
    add_cross(A, B, L[C]);
    add_cross(B, C, L[A]);
    add_cross(C, A, L[B]);
    facet_scale_[i] = P.rho_double() * Ld[A] * Ld[B] * Ld[C];
  }
}

Interval LeafChecker::leaf_max(const ProofNode& leaf, const std::array<Rational, 4>& lo,
                               const std::array<Rational, 4>& hi, const Interval& k) const {
  std::array<Interval, 5> coef;
  for (auto& c : coef) c = Interval(0L, prec_);
  for (int i = 0; i < 4; ++i) {
    if (leaf.mu[i] == 0) continue;
    const Interval mu(leaf.mu[i], prec_);
    const Interval vx(leaf.v[i][0], prec_), vy(leaf.v[i][1], prec_), vz(leaf.v[i][2], prec_);
    const Interval rvz = rho_ * vz;
    for (int t = 0; t < 5; ++t) {
      Interval term = Interval(det_[i][t], prec_) - k * (vx * K_[i][0][t] + vy * K_[i][1][t] + rvz * K_[i][2][t]);
      coef[t] += mu * term;
    }
  }
  Interval m = coef[0];
  for (int j = 0; j < 4; ++j) m += max(coef[1 + j] * Interval(lo[j], prec_), coef[1 + j] * Interval(hi[j], prec_));
  return m;
}

double LeafChecker::scale(const ProofNode& leaf, double k) const {
  double sum = 0;
  for (int i = 0; i < 4; ++i) {
    const double mu = to_double(leaf.mu[i]);
    if (mu == 0) continue;
    double d = std::fabs(to_double(det_[i][0]));
    double kk[3];
    for (int c = 0; c < 3; ++c) kk[c] = K_[i][c][0].mid();
    for (int t = 1; t < 5; ++t) {
      d += 0.5 * std::fabs(to_double(det_[i][t]));
      for (int c = 0; c < 3; ++c) kk[c] += 0.5 * K_[i][c][t].mid();
    }
    const double r = rho_.mid();
    sum += mu * (d + k * std::sqrt(kk[0] * kk[0] + kk[1] * kk[1] + r * r * kk[2] * kk[2]));
  }
  return sum;
}

ProofNode LeafChecker::make_leaf(const Dual& d) const {
  ProofNode n;
  double mu[4], mx = 0;
  for (int i = 0; i < 4; ++i) {
    mu[i] = d.lambda[i] > 0 ? d.lambda[i] / facet_scale_[i] : 0.0;
    mx = std::max(mx, mu[i]);
  }
  for (int i = 0; i < 4; ++i) {
    n.mu[i] = mx > 0 ? dyadic60(mu[i] / mx) : Rational(0);
    if (n.mu[i] < 0) n.mu[i] = 0;
    std::array<Rational, 3> v;
    for (int c = 0; c < 3; ++c) v[c] = dyadic60(d.v[i][c]);
    const Rational shrink(Integer((Integer(1) << 52) - 1), Integer(Integer(1) << 52));
    for (int it = 0; it < 64 && v[0] * v[0] + v[1] * v[1] + v[2] * v[2] > 1; ++it)
      for (auto& x : v) x *= shrink;
    n.v[i] = v;
  }
  return n;
}

namespace {

// Relative rounding of a float quality near the optimum: a float value above the
// level by less is not evidence of a better grasp.
constexpr double kFloatNoise = 1e-12;  // may decide: whether a proof attempt reports a grasp above the level

struct Prover {
  const Problem& p;
  const LeafChecker& chk;
  Interval K;
  double Kd;
  ProveStats& st;
  Vec4* better;
  const Polygon* poly;
  double margin;
  bool found_better = false;

  std::shared_ptr<ProofNode> node(const std::array<Rational, 4>& lo, const std::array<Rational, 4>& hi, int depth) {
    Box fb;
    for (int j = 0; j < 4; ++j) {
      fb.lo[j] = to_double(lo[j]);
      fb.hi[j] = to_double(hi[j]);
    }
    // First the solver in its pruning mode: it refutes K directly when that is
    // easy, and otherwise optimises the box (its polished KKT multipliers are
    // the tight ones) while testing every dual against K. Then a pure
    // fixed-level refutation. Each candidate leaf is verified in MPFI.
    for (int attempt = 0; attempt < 2; ++attempt) {
      SolveOptions so;
      so.prune_level = Kd;
      so.refute_margin = Kd * std::ldexp(1.0, -40);
      so.refute_only = attempt == 1;
      so.max_steps = 600;
      SolveResult r = solve(p, fb, so);
      ++st.solves;
      // A float value above K by more than its rounding is a grasp above the level.
      if (r.lower > Kd * (1 + kFloatNoise)) {
        if (better) *better = r.s;
        found_better = true;
        return nullptr;
      }
      if (!r.pruned) continue;
      auto leaf = std::make_shared<ProofNode>(chk.make_leaf(r.dual));
      const Interval m = chk.leaf_max(*leaf, lo, hi, K);
      if (m.upper() < -margin * chk.scale(*leaf, Kd)) {
        ++st.leaves;
        return leaf;
      }
    }
    if (poly) {
      // The level is too close to the box's optimum for float multipliers: polish
      // the box's KKT point in high precision and take its multipliers.
      SolveOptions so;
      so.rel_tol = 1e-14;
      so.max_steps = 600;
      const SolveResult r = solve(p, fb, so);
      ++st.solves;
      if (r.lower > 0) {
        const KktPoint k = polish_kkt(*poly, p, r.s, lo, hi, 640);
        if (k.ok) {
          if (k.m.get_d() > Kd * Kd * (1 + kFloatNoise)) {
            if (better) *better = r.s;
            found_better = true;
            return nullptr;
          }
          auto leaf = std::make_shared<ProofNode>(kkt_leaf(*poly, k, 240));
          const Interval m = chk.leaf_max(*leaf, lo, hi, K);
          if (m.upper() < -margin * chk.scale(*leaf, Kd)) {
            ++st.leaves;
            ++st.precise;
            return leaf;
          }
        }
      }
    }
    if (depth == 0) {
      ++st.failures;
      return nullptr;
    }
    int j = 0;
    for (int c = 1; c < 4; ++c)
      if (hi[c] - lo[c] > hi[j] - lo[j]) j = c;
    auto split = std::make_shared<ProofNode>();
    split->split_finger = j;
    split->split_at = (lo[j] + hi[j]) / 2;
    std::array<Rational, 4> h1 = hi, l2 = lo;
    h1[j] = split->split_at;
    l2[j] = split->split_at;
    std::shared_ptr<ProofNode> a = node(lo, h1, depth - 1);
    if (!a) return nullptr;
    std::shared_ptr<ProofNode> b = node(l2, hi, depth - 1);
    if (!b) return nullptr;
    // ProofNode owns its children through unique_ptr: move the subtrees in.
    split->low = std::make_unique<ProofNode>(std::move(*a));
    split->high = std::make_unique<ProofNode>(std::move(*b));
    ++st.splits;
    return split;
  }
};

}  // namespace

std::shared_ptr<ProofNode> prove(const Problem& p, const LeafChecker& chk, const Rational& K, double Kd, int max_depth,
                                 ProveStats& st, Vec4* better, const Polygon* poly, double margin) {
  Prover pr{p, chk, Interval(K, std::max<unsigned long>(256, chk.precision())), Kd, st, better, poly, margin};
  std::array<Rational, 4> lo, hi;
  for (int j = 0; j < 4; ++j) {
    lo[j] = 0;
    hi[j] = 1;
  }
  return pr.node(lo, hi, max_depth);
}

namespace {

// epsilon ~ relative * value, rounded up to three significant decimal digits.
Rational choose_epsilon(double value, double relative) {
  const double e = std::max(value, 1e-300) * relative;
  const int p = static_cast<int>(std::floor(std::log10(e))) - 2;
  const double m = std::ceil(e / std::pow(10.0, p) * (1 + 1e-12));
  Integer ten_p;
  mpz_ui_pow_ui(ten_p.get_mpz_t(), 10, static_cast<unsigned long>(std::abs(p)));
  Rational q = p >= 0 ? Rational(Integer(static_cast<long>(m)) * ten_p) : Rational(Integer(static_cast<long>(m)), ten_p);
  q.canonicalize();
  return q;
}

}  // namespace

void mw_certificate_gap(const Polygon& poly, const OptimizeOptions& o, const FastPolygon& F, const MwFinish& fin,
                        OptimizeResult& r) {
  // The gap starts at the requested relative value; where a proof at that level
  // needs more precision than the multipliers carry (float ones fail within
  // ~1e-12 of an assignment's optimum, polished ones only on degenerate boxes),
  // the level is raised x100 up to a relative 1e-6. A proof attempt that finds a
  // grasp above the level would mean the search missed it: an error, never retried.
  mpf_set_default_prec(std::max<mp_bitcnt_t>(mpf_get_default_prec(), 1024));  // polished multipliers
  const double requested = o.gap > 0 ? o.gap : (fin.exact ? std::ldexp(1.0, -100) : kDefaultGap);
  const Rational hi = r.quality.mw.upper_rational(), lo = r.quality.mw.lower_rational();
  const ArcGeometry G = mw_geometry(F);
  std::string failure;
  std::vector<double> levels{requested};
  if (requested < kDefaultGap) levels.push_back(kDefaultGap);
  while (levels.back() * 100 <= 1.01e-6) levels.push_back(levels.back() * 100);
  for (const double relative : levels) {
    // epsilon rounds up to three digits and hi - lo adds to the gap: aim a little lower
    r.cert_epsilon = choose_epsilon(r.value, relative * 0.98);
    const Rational K = hi + r.cert_epsilon;
    const double Kd = to_double(K);
    // tight levels need leaf checks beyond 128 bits and polished multipliers
    const bool tight = relative < 1e-11;
    const unsigned long prec = tight ? std::max<unsigned long>(o.precision, 448) : o.precision;
    const double margin = std::min(0x1p-44, relative * 0x1p-24);
    std::atomic<std::size_t> leaves{0}, precise{0}, splits{0};
    const PatternProver prover = [&](const Assignment& a, std::array<std::shared_ptr<ProofNode>, 2>& out,
                                     bool* better) {
      for (int pi = 0; pi < 2; ++pi) {
        const int sigma = pi ? -1 : 1;
        ProveStats st;
        Vec4 b{-1, -1, -1, -1};
        out[pi] = prove(make_problem(F, a, sigma), LeafChecker(poly, a, sigma, prec), K, Kd, 10, st, &b,
                        tight ? &poly : nullptr, margin);
        leaves += st.leaves;
        precise += st.precise;
        splits += st.splits;
        if (!out[pi]) {
          *better = b[0] >= 0;
          return false;
        }
      }
      return true;
    };
    const CertificateOutcome c =
        write_certificate_file(o.certificate_path, poly, Metric::W, r.fingers, lo, hi, r.cert_epsilon, G, prover,
                               o.threads, r.has_algebraic ? algebraic_json(r.algebraic_coeffs, r.iso_lo, r.iso_hi)
                                                          : nlohmann::ordered_json());
    if (c.better)
      throw std::runtime_error("certificate: the proof search found a grasp above the optimum on " + c.failure);
    if (c.ok) {
      r.cert_gap = Interval(Rational((K - lo) / lo), 64).upper();
      r.certificate = {true, c.bytes, c.survivors, c.directions, c.proofs, c.nodes};
      std::ostringstream os;
      os << "certificate: " << c.survivors << " survivors of " << c.nodes << " arc nodes, " << c.directions
         << " refuted by a direction, " << c.proofs << " by proofs (" << leaves.load() << " leaves, " << precise.load()
         << " from polished multipliers, " << splits.load() << " splits); epsilon " << to_string(r.cert_epsilon)
         << " (relative " << relative << "); certified gap (hi + epsilon - lo) / lo <= " << r.cert_gap;
      if (relative > requested) os << "; the requested gap " << requested << " could not be proved";
      r.notes.push_back(os.str());
      return;
    }
    failure = c.failure;
  }
  throw std::runtime_error("certificate: could not refute the level optimum * (1 + 1e-6) on " + failure);
}

}  // namespace grasp::optimizer::mw
