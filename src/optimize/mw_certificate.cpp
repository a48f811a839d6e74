#include "optimize/mw_certificate.hpp"

#include <atomic>
#include <cmath>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "grasp/algebraic.hpp"
#include "grasp/output.hpp"
#include "optimize/certificate.hpp"
#include "optimize/mw_exact.hpp"

namespace grasp::optimizer::mw {

Rational rational_s(double s, int bits) {
  if (!(s > 0)) return Rational(0);
  if (!(s < 1)) return Rational(1);
  const double tol = std::ldexp(1.0, -bits);
  Rational lo(std::max(0.0, s - tol)), hi(std::min(1.0, s + tol));
  return complex::simplest_rational(lo, hi);  // (0 <= lo <= hi: the smallest denominator)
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

namespace {
// May decide (floats, which candidates are tried): that a float finger parameter this
// close to 0 or 1 also gets a candidate snapped to the vertex. Every candidate is
// evaluated exactly and the best exact one wins, so this never gives a wrong value.
constexpr double kSnapCandidate = 1e-9;
}  // namespace

Grasp rational_grasp(const Polygon& P, const Assignment& a, const Vec4& s, unsigned long prec) {
  // Candidates from coarse to fine; a later one replaces the current choice only
  // when its exact quality is strictly larger. So an exactly optimal simple rational
  // (say s = 1/4) wins over a long one within 2^-56 of the float optimum.
  bool near_bound = false;
  for (double x : s) near_bound = near_bound || (x > 0 && x < kSnapCandidate) || (x < 1 && x > 1 - kSnapCandidate);
  std::vector<Grasp> cand;
  for (int snap = near_bound ? 1 : 0; snap >= 0; --snap)
    for (int bits : {30, 56}) {
      Grasp g;
      for (int j = 0; j < 4; ++j) {
        const double t = snap ? (s[j] < kSnapCandidate ? 0.0 : (s[j] > 1 - kSnapCandidate ? 1.0 : s[j])) : s[j];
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

Grasp float_optimum_grasp(const Polygon& P, const Assignment& best_a, const Vec4& best_s, const Assignment& tied_a,
                          const Vec4& tied_s, unsigned long prec) {
  const Grasp plain = rational_grasp(P, best_a, best_s, prec);
  if (tied_a == best_a && tied_s == best_s) return plain;  // (the same inputs: the same grasp)
  return better_grasp(P, rational_grasp(P, tied_a, tied_s, prec), plain, prec);
}

LeafEdges::LeafEdges(const Polygon& P) {
  e.reserve(P.size());
  for (std::size_t i = 0; i < P.size(); ++i) {
    const Edge& d = P.edge(i);
    const Interval L = P.length(i, 64);
    e.push_back({make_di(d.nx), make_di(d.ny), make_di(d.m0), make_di(d.len2), DI{L.lower(), L.upper()},
                 to_double(d.m0) / d.L, d.L});
  }
  const Interval r = P.rho(64);
  rho = {r.lower(), r.upper()};
  direction = normal_direction_classes(P);
}

// The MPFI facet algebra: the same formulas as the DI one, from exact rationals.
struct LeafChecker::Mp {
  Interval rho;
  std::array<std::array<Rational, 5>, 4> det;
  std::array<std::array<std::array<Interval, 5>, 3>, 4> K;
};

namespace {

// The facet algebra of MATH.md §3-4 for one assignment over T (DI or Interval):
// det'_i(s) = det(r_A, r_B, r_C) with third column m0 + s L^2, the coefficient of s_j
// being L_j^2 times the cofactor; K_i = L_C r_A x r_B + L_A r_B x r_C + L_B r_C x r_A,
// each cross product affine in s: (x, y, z) of r_P x r_Q with M = m0 + s L^2.
// Num: the polygon data's arithmetic (DI, or exact Rational for the MPFI path, whose
// products are converted by conv).
template <class T, class Num, class Conv>
void facet_algebra(const std::array<Num, 4>& nx, const std::array<Num, 4>& ny, const std::array<Num, 4>& m0,
                   const std::array<Num, 4>& l2, const std::array<T, 4>& L, int sigma,
                   std::array<std::array<Num, 5>, 4>& det, std::array<std::array<std::array<T, 5>, 3>, 4>& K,
                   const T& zero, const Num& nzero, Conv conv) {
  for (int i = 0; i < 4; ++i) {
    const int A = kOthers[i][0], B = kOthers[i][1], C = kOthers[i][2];
    const bool neg = ((i % 2) ? -1 : 1) * sigma < 0;
    std::array<Num, 5> d;
    for (auto& x : d) x = nzero;
    d[0] = nx[A] * (ny[B] * m0[C] - m0[B] * ny[C]) - ny[A] * (nx[B] * m0[C] - m0[B] * nx[C]) +
           m0[A] * (nx[B] * ny[C] - ny[B] * nx[C]);
    d[1 + A] = l2[A] * (nx[B] * ny[C] - ny[B] * nx[C]);
    d[1 + B] = -(l2[B] * (nx[A] * ny[C] - ny[A] * nx[C]));
    d[1 + C] = l2[C] * (nx[A] * ny[B] - ny[A] * nx[B]);
    if (neg)
      for (auto& x : d) x = -x;
    det[i] = d;
    for (auto& comp : K[i])
      for (auto& x : comp) x = zero;
    auto add_cross = [&](int p, int q, const T& w) {
      // the cross product's 7 entries that are not identically 0 (component c, term t)
      const std::array<std::pair<int, int>, 7> at{{{0, 0}, {0, 1 + q}, {0, 1 + p}, {1, 0}, {1, 1 + p}, {1, 1 + q}, {2, 0}}};
      const std::array<Num, 7> cr{ny[p] * m0[q] - m0[p] * ny[q], ny[p] * l2[q], -(l2[p] * ny[q]),
                                  m0[p] * nx[q] - nx[p] * m0[q], l2[p] * nx[q], -(nx[p] * l2[q]),
                                  nx[p] * ny[q] - ny[p] * nx[q]};
      for (int x = 0; x < 7; ++x) {
        if constexpr (std::is_same_v<Num, Rational>)
          if (sgn(cr[x]) == 0) continue;  // skip the conversion
        T& k = K[i][at[x].first][at[x].second];
        k = k + w * conv(cr[x]);
      }
    };
    add_cross(A, B, L[C]);
    add_cross(B, C, L[A]);
    add_cross(C, A, L[B]);
  }
}

DI di_of(const Interval& x) { return {x.lower(), x.upper()}; }

}  // namespace

LeafChecker::LeafChecker(const Polygon& P, const LeafEdges& E, const Assignment& a, int sigma, unsigned long prec)
    : P_(P), a_(a), sigma_(sigma), prec_(prec), rho_(E.rho) {
  std::array<DI, 4> nx, ny, m0, l2, L;
  for (int j = 0; j < 4; ++j) {
    const LeafEdges::E& e = E.e[a.edges[j]];
    nx[j] = e.nx;
    ny[j] = e.ny;
    m0[j] = e.m0;
    l2[j] = e.l2;
    L[j] = e.L;
  }
  facet_algebra<DI, DI>(nx, ny, m0, l2, L, sigma, det_, K_, DI{}, DI{}, [](const DI& x) { return x; });
  for (int i = 0; i < 4; ++i) {
    const int A = kOthers[i][0], B = kOthers[i][1], C = kOthers[i][2];
    facet_scale_[i] = P.rho_double() * P.edge(a.edges[A]).L * P.edge(a.edges[B]).L * P.edge(a.edges[C]).L;
  }
  for (int j = 0; j < 4; ++j) {
    tau0_[j] = E.e[a.edges[j]].tau0;
    tauL_[j] = E.e[a.edges[j]].length;
  }
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)  // parallel normals pointing the same way
      if (E.direction[a.edges[i]] == E.direction[a.edges[j]]) pairs_.push_back({i, j});
}

std::array<double, 2> LeafChecker::pair_delta(const Pair& q, const std::array<Rational, 4>& lo,
                                              const std::array<Rational, 4>& hi) const {
  // tau_a increases with s_a, tau_b with s_b. On one edge tau_a - tau_b = L (s_a - s_b),
  // its zeros exact (a box that touches the diagonal at its boundary is seen to).
  if (a_.edges[q.a] == a_.edges[q.b])
    return {tauL_[q.a] * to_double(lo[q.a] - hi[q.b]), tauL_[q.a] * to_double(hi[q.a] - lo[q.b])};
  return {tau0_[q.a] + to_double(lo[q.a]) * tauL_[q.a] - tau0_[q.b] - to_double(hi[q.b]) * tauL_[q.b],
          tau0_[q.a] + to_double(hi[q.a]) * tauL_[q.a] - tau0_[q.b] - to_double(lo[q.b]) * tauL_[q.b]};
}

LeafChecker::LeafChecker(const LeafChecker& o, int sigma)
    : P_(o.P_), a_(o.a_), sigma_(sigma), prec_(o.prec_), rho_(o.rho_), det_(o.det_), K_(o.K_),
      facet_scale_(o.facet_scale_), tau0_(o.tau0_), tauL_(o.tauL_), pairs_(o.pairs_) {
  if (sigma != o.sigma_)
    for (auto& d : det_)
      for (DI& x : d) x = -x;
}

LeafChecker::~LeafChecker() = default;

const LeafChecker::Mp& LeafChecker::mp() const {
  if (mp_) return *mp_;
  auto m = std::make_unique<Mp>();
  m->rho = P_.rho(prec_);
  std::array<Rational, 4> nx, ny, m0, l2;
  std::array<Interval, 4> L;
  for (int j = 0; j < 4; ++j) {
    const Edge& e = P_.edge(a_.edges[j]);
    nx[j] = e.nx;
    ny[j] = e.ny;
    m0[j] = e.m0;
    l2[j] = e.len2;
    L[j] = P_.length(a_.edges[j], prec_);
  }
  facet_algebra<Interval, Rational>(nx, ny, m0, l2, L, sigma_, m->det, m->K, Interval(0L, prec_), Rational(0),
                                    [&](const Rational& q) { return Interval(q, prec_); });
  mp_ = std::move(m);
  return *mp_;
}

Interval LeafChecker::leaf_max_mp(const ProofNode& leaf, const std::array<Rational, 4>& lo,
                                  const std::array<Rational, 4>& hi, const Interval& k) const {
  return box_max(leaf_coefs_mp(leaf, k), lo, hi);
}

Interval LeafChecker::box_max(const std::array<Interval, 5>& coef, const std::array<Rational, 4>& lo,
                              const std::array<Rational, 4>& hi) const {
  Interval m = coef[0];
  for (int j = 0; j < 4; ++j) m += max(coef[1 + j] * Interval(lo[j], prec_), coef[1 + j] * Interval(hi[j], prec_));
  return m;
}

std::array<Interval, 5> LeafChecker::leaf_coefs_mp(const ProofNode& leaf, const Interval& k) const {
  const Mp& M = mp();
  std::array<Interval, 5> coef;
  for (auto& c : coef) c = Interval(0L, prec_);
  for (int i = 0; i < 4; ++i) {
    if (leaf.mu[i] == 0) continue;
    const Interval mu(leaf.mu[i], prec_);
    const Interval vx(leaf.v[i][0], prec_), vy(leaf.v[i][1], prec_), vz(leaf.v[i][2], prec_);
    const Interval rvz = M.rho * vz;
    for (int t = 0; t < 5; ++t) {
      Interval term = Interval(M.det[i][t], prec_) - k * (vx * M.K[i][0][t] + vy * M.K[i][1][t] + rvz * M.K[i][2][t]);
      coef[t] += mu * term;
    }
  }
  return coef;
}

bool LeafChecker::refutes_with_pair(const ProofNode& base, const Pair& q, const std::array<Rational, 4>& lo,
                                    const std::array<Rational, 4>& hi, const Interval& k, double margin, double kd,
                                    ProofNode* out) const {
  // g(base + eps pair) = g(base) + eps g(pair): each eps costs five interval products,
  // and only the one that passes is built and checked as a leaf
  const ProofNode unit = with_flat_pair(ProofNode{}, q, lo, hi, Rational(1));
  const std::array<Interval, 5> b = leaf_coefs_mp(base, k), u = leaf_coefs_mp(unit, k);
  const double base_scale = scale(base, kd), unit_scale = scale(unit, kd);
  for (int e = 4; e <= 400; e += 6) {
    Rational eps(1);
    mpq_div_2exp(eps.get_mpq_t(), eps.get_mpq_t(), static_cast<unsigned long>(e));
    const Interval ie(eps, prec_);
    std::array<Interval, 5> c;
    for (int t = 0; t < 5; ++t) c[t] = b[t] + ie * u[t];
    if (!(box_max(c, lo, hi).upper() < -margin * (base_scale + to_double(eps) * unit_scale))) continue;
    ProofNode leaf = with_flat_pair(base, q, lo, hi, eps);
    if (refutes(leaf, lo, hi, k, margin * scale(leaf, kd))) {
      *out = std::move(leaf);
      return true;
    }
  }
  return false;
}

bool LeafChecker::refutes(const ProofNode& leaf, const std::array<Rational, 4>& lo,
                          const std::array<Rational, 4>& hi, const Interval& k, double threshold) const {
  // g(s) = sum_i mu_i (sgn_i det'_i(s) - k v_i . (K_x, K_y, rho K_z)(s)), affine in s.
  const DI kd = di_of(k);
  std::array<DI, 5> coef{};
  for (int i = 0; i < 4; ++i) {
    if (leaf.mu[i] == 0) continue;
    const DI mu = make_di(leaf.mu[i]);
    const DI vx = make_di(leaf.v[i][0]), vy = make_di(leaf.v[i][1]), rvz = rho_ * make_di(leaf.v[i][2]);
    for (int t = 0; t < 5; ++t)
      coef[t] = coef[t] + mu * (det_[i][t] - kd * (vx * K_[i][0][t] + vy * K_[i][1][t] + rvz * K_[i][2][t]));
  }
  DI m = coef[0];
  for (int j = 0; j < 4; ++j) m = m + max(coef[1 + j] * make_di(lo[j]), coef[1 + j] * make_di(hi[j]));
  if (m.hi < -threshold) return true;
  if (m.lo >= -threshold) return false;  // the MPFI value lies in m too
  return leaf_max_mp(leaf, lo, hi, k).upper() < -threshold;
}

double LeafChecker::scale(const ProofNode& leaf, double k) const {
  auto mid = [](const DI& x) { return 0.5 * (x.lo + x.hi); };
  double sum = 0;
  for (int i = 0; i < 4; ++i) {
    const double mu = to_double(leaf.mu[i]);
    if (mu == 0) continue;
    double d = std::fabs(mid(det_[i][0]));
    double kk[3];
    for (int c = 0; c < 3; ++c) kk[c] = mid(K_[i][c][0]);
    for (int t = 1; t < 5; ++t) {
      d += 0.5 * std::fabs(mid(det_[i][t]));
      for (int c = 0; c < 3; ++c) kk[c] += 0.5 * mid(K_[i][c][t]);
    }
    const double r = mid(rho_);
    sum += mu * (d + k * std::sqrt(kk[0] * kk[0] + kk[1] * kk[1] + r * r * kk[2] * kk[2]));
  }
  return sum;
}

ProofNode LeafChecker::with_flat_pair(const ProofNode& leaf, const Pair& q, const std::array<Rational, 4>& lo,
                                      const std::array<Rational, 4>& hi, const Rational& eps) const {
  auto mid = [](const DI& x) { return 0.5 * (x.lo + x.hi); };
  const int a = q.a, b = q.b;
  std::array<double, 4> s, l, h;
  for (int j = 0; j < 4; ++j) {
    l[j] = to_double(lo[j]);
    h[j] = to_double(hi[j]);
    s[j] = 0.5 * (l[j] + h[j]);
  }
  // the diagonal point: s_b from s_a, then s_a back from the clamped s_b
  s[b] = std::clamp((tau0_[a] + s[a] * tauL_[a] - tau0_[b]) / tauL_[b], l[b], h[b]);
  s[a] = std::clamp((tau0_[b] + s[b] * tauL_[b] - tau0_[a]) / tauL_[a], l[a], h[a]);
  std::array<std::array<double, 3>, 2> T;
  std::array<double, 2> len;
  for (int k = 0; k < 2; ++k) {
    const int i = k ? b : a;
    for (int c = 0; c < 3; ++c) {
      T[k][c] = mid(K_[i][c][0]);
      for (int j = 0; j < 4; ++j) T[k][c] += mid(K_[i][c][1 + j]) * s[j];
    }
    T[k][2] *= mid(rho_);
    len[k] = std::sqrt(T[k][0] * T[k][0] + T[k][1] * T[k][1] + T[k][2] * T[k][2]);
  }
  ProofNode n;  // (a leaf: no children to copy)
  n.mu = leaf.mu;
  n.v = leaf.v;
  if (!(len[0] > 0) || !(len[1] > 0)) return n;
  const double least = std::min(len[0], len[1]);
  auto dyadic = [](double x) {  // x rounded toward zero to a multiple of 2^-60
    Rational r(Integer(std::trunc(x * 0x1p60)), Integer(Integer(1) << 60));
    r.canonicalize();
    return r;
  };
  for (int k = 0; k < 2; ++k) {
    const int i = k ? b : a;
    std::array<Rational, 3> u;
    for (int c = 0; c < 3; ++c) u[c] = dyadic(T[k][c] / len[k] * (1 - 0x1p-40));  // the shrink keeps |u| <= 1
    if (u[0] * u[0] + u[1] * u[1] + u[2] * u[2] > 1) return ProofNode{};
    // weight eps |Kt|_min / |Kt_i| (rounded: the det terms then cancel to 2^-60 on the diagonal)
    const Rational w = eps * dyadic(least / len[k]);
    // mu'_i v'_i = mu_i v_i + w u: a convex combination of unit-ball vectors stays in the ball
    const Rational m = n.mu[i] + w;
    for (int c = 0; c < 3; ++c) {
      n.v[i][c] = (n.mu[i] * n.v[i][c] + w * u[c]) / m;
      n.v[i][c].canonicalize();
    }
    n.mu[i] = m;
  }
  return n;
}

// May decide (certificate data only; every leaf is verified): the least relative shrink of
// a leaf's v per retry in make_leaf, and below which relative size (2^-this) a 2^-60
// leaf's weight gets 60 significant bits of its own.
constexpr double kLeafShrink = 0x1p-50;
constexpr int kLeafWeightBits = 20;
// May decide (certificate size only; every leaf is verified): the leaves' roundings tried
// in turn, 4 and 9 decimals (short lines), then multiples of 2^-60 (0).
constexpr std::array<int, 3> kLeafDecimals{4, 9, 0};

std::shared_ptr<ProofNode> LeafChecker::make_leaf(const Dual& d, int decimals) const {
  // decimals > 0: multiples of 10^-decimals (short certificate lines; enough away from the
  // optimum); 0: multiples of 2^-60. v_i is rounded toward zero after scaling it to length
  // <= 1, then shrunk until v_i . v_i <= 1 holds exactly. Every numerator is at most
  // unit <= 2^60 in size: 64-bit integers hold them, and 128-bit ones their squares.
  const bool coarse = decimals > 0;
  long long unit = 1LL << 60;
  if (coarse) {
    unit = 1;
    for (int i = 0; i < decimals; ++i) unit *= 10;
  }
  // m / unit in lowest terms: unit = 2^60 or 2^k 5^k, so only common factors 2 (and 5)
  // are removed, without a gcd.
  auto exact = [&](long long m, Rational& q) {  // q is 0 (a new node's)
    if (m == 0) return;
    int twos = coarse ? decimals : 60, fives = coarse ? decimals : 0;
    const int z = std::min(twos, __builtin_ctzll(static_cast<unsigned long long>(m)));
    m /= 1LL << z;
    twos -= z;
    while (fives > 0 && m % 5 == 0) m /= 5, --fives;
    unsigned long den = 1UL << twos;
    for (int i = 0; i < fives; ++i) den *= 5;
    mpq_set_si(q.get_mpq_t(), m, den);  // canonical: m has no factor of den
  };
  // x * unit rounded (|x| <= 1 + rounding here; anything else, NaN included, is 0: a
  // weight of 0 and the zero vector are valid leaf data)
  auto numerator = [&](double x, bool toward_zero) -> long long {
    const double y = x * static_cast<double>(unit);
    if (!(std::fabs(y) <= 0x1p62)) return 0;
    return static_cast<long long>(toward_zero ? std::trunc(y) : std::nearbyint(y));
  };
  const unsigned __int128 unit2 = static_cast<unsigned __int128>(unit) * static_cast<unsigned __int128>(unit);
  auto node = std::make_shared<ProofNode>();  // built in place: its 16 rationals start at 0
  ProofNode& n = *node;
  double mu[4], mx = 0;
  for (int i = 0; i < 4; ++i) {
    mu[i] = d.lambda[i] > 0 ? d.lambda[i] / facet_scale_[i] : 0.0;
    mx = std::max(mx, mu[i]);
  }
  for (int i = 0; i < 4; ++i) {
    int ex = 0;
    const double fr = !coarse && mx > 0 && mu[i] > 0 ? std::frexp(mu[i] / mx, &ex) : 0.0;
    const long long m = mx > 0 && ex >= -kLeafWeightBits ? numerator(mu[i] / mx, false) : 0;
    if (ex < -kLeafWeightBits) {
      // a weight below 2^-20 of the largest (a facet 1e12 times larger than the others in
      // raw units, next to an edge of length 1e-12): 60 significant bits of its own, not
      // multiples of 2^-60, which leave one or two digits at 1e-18
      mpq_set_si(n.mu[i].get_mpq_t(), std::llround(std::ldexp(fr, 60)), 1);
      mpq_div_2exp(n.mu[i].get_mpq_t(), n.mu[i].get_mpq_t(), static_cast<mp_bitcnt_t>(60 - ex));
    } else if (m > 0) {
      exact(m, n.mu[i]);
    }
    const double len = std::sqrt(d.v[i][0] * d.v[i][0] + d.v[i][1] * d.v[i][1] + d.v[i][2] * d.v[i][2]);
    double f = len > 1 ? 1 / len : 1.0;
    // v = m / unit: v . v <= 1 exactly iff m . m <= unit^2 (integers)
    std::array<long long, 3> v{};
    bool inside = false;
    // Each retry shrinks v by 4 units, but by at least 2^-50 relative: 1 - 4 / 2^60 is 1.0
    // in doubles, so the 2^-60 leaves' retries used not to shrink at all, and a v of
    // length 1 whose rounded squares summed just above 1 became the zero vector.
    for (int it = 0; it < 8 && !inside; ++it, f *= 1 - std::max(4 / static_cast<double>(unit), kLeafShrink)) {
      unsigned __int128 sq = 0;
      for (int c = 0; c < 3; ++c) {
        v[c] = numerator(d.v[i][c] * f, true);
        const unsigned long long a = static_cast<unsigned long long>(v[c] < 0 ? -v[c] : v[c]);
        sq += static_cast<unsigned __int128>(a) * a;
      }
      inside = sq <= unit2;
    }
    if (inside)  // else the zero vector: still valid
      for (int c = 0; c < 3; ++c) exact(v[c], n.v[i][c]);
  }
  return node;
}

namespace {

// Relative rounding of a float quality near the optimum: a float value above the
// level by less is not evidence of a better grasp.
constexpr double kFloatNoise = 1e-12;  // may decide: whether a proof attempt reports a grasp above the level
// The float solve's accuracy when a level is too close for float multipliers and the
// box's KKT point is polished in high precision (floats, search only: the polished
// multipliers are verified by the leaf check).
constexpr double kPolishRelTol = 1e-14;

struct Prover {
  const Problem& p;
  const LeafChecker& chk;
  const Interval& K;
  double Kd;
  ProveStats& st;
  Vec4* better;
  const Polygon* poly;
  double margin;
  const Rational& Klevel;  // K exactly (the polished leaves' level)
  bool found_better = false;

  // Whether a float value above the level is a grasp above it (the kernel decides).
  bool above_level(const Vec4& s) const {
    const Grasp g = rational_grasp(chk.polygon(), p.as, s, 128);
    const GraspQuality q = evaluate_grasp(chk.polygon(), g, 128);
    return q.closure.force_closure && q.mw.lower_rational() > Klevel;
  }

  // The first flat pair whose diagonal the box meets (*across: the box has points on
  // both sides of it), or one with a = -1.
  LeafChecker::Pair pair_on_diagonal(const std::array<Rational, 4>& lo, const std::array<Rational, 4>& hi,
                                     bool* across) const {
    for (const LeafChecker::Pair& q : chk.flat_pairs()) {
      const std::array<double, 2> d = chk.pair_delta(q, lo, hi);
      if (d[0] <= 0 && d[1] >= 0) {
        *across = d[0] < 0 && d[1] > 0;
        return q;
      }
    }
    return {};
  }

  std::shared_ptr<ProofNode> node(const std::array<Rational, 4>& lo, const std::array<Rational, 4>& hi, int depth) {
    if (++st.nodes > kProofNodeBudget) {
      ++st.failures;
      return nullptr;
    }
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
        if (above_level(r.s)) {
          if (better) *better = r.s;
          found_better = true;
          return nullptr;
        }
        r.pruned = false;  // float noise: this attempt neither refutes nor finds a grasp
      }
      if (!r.pruned) continue;
      // the short leaves first, the 2^-60 one where they are not enough
      for (const int decimals : kLeafDecimals) {
        auto leaf = chk.make_leaf(r.dual, decimals);
        if (chk.refutes(*leaf, lo, hi, K, margin * chk.scale(*leaf, Kd))) {
          ++st.leaves;
          return leaf;
        }
      }
    }
    // The best weights for the normals at the box centre (a small LP over the simplex's
    // vertices): where the barrier cannot even start (a sliver's facet far beyond the
    // level dwarfs the others, issue 10), one facet alone often refutes the level.
    {
      Vec4 c;
      for (int j = 0; j < 4; ++j) c[j] = 0.5 * (fb.lo[j] + fb.hi[j]);
      Dual d;
      if (lp_dual(p, fb, c, Kd, &d) < 0)
        for (const int decimals : kLeafDecimals) {
          auto leaf = chk.make_leaf(d, decimals);
          if (chk.refutes(*leaf, lo, hi, K, margin * chk.scale(*leaf, Kd))) {
            ++st.leaves;
            return leaf;
          }
        }
    }
    // A box on a flat pair's diagonal: close enough to it the pair alone refutes the
    // level (the wrench tetrahedron flattens as the two wrenches meet).
    bool across = false;
    const LeafChecker::Pair pair = pair_on_diagonal(lo, hi, &across);
    if (pair.a >= 0) {
      ProofNode leaf = chk.with_flat_pair(ProofNode{}, pair, lo, hi, Rational(1));
      if (chk.refutes(leaf, lo, hi, K, margin * chk.scale(leaf, Kd))) {
        ++st.leaves;
        return std::make_shared<ProofNode>(std::move(leaf));
      }
    }
    if (poly) {
      // The level is too close to the box's optimum for float multipliers: polish
      // the box's KKT point in high precision and take its multipliers.
      SolveOptions so;
      so.rel_tol = kPolishRelTol;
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
          // the tangent at the level's own maximiser first (exact at any level), then at s*
          const LeafLevel at{Klevel, lo, hi};
          for (const LeafLevel* lv : {&at, static_cast<const LeafLevel*>(nullptr)}) {
            ProofNode base = kkt_leaf(*poly, k, 240, lv);
            if (chk.refutes(base, lo, hi, K, margin * chk.scale(base, Kd))) {
              ++st.leaves;
              ++st.precise;
              return std::make_shared<ProofNode>(std::move(base));
            }
            // a box on a flat pair's diagonal: the leaf plus 2^-e times the pair
            ProofNode leaf;
            if (pair.a >= 0 && chk.refutes_with_pair(base, pair, lo, hi, K, margin, Kd, &leaf)) {
              ++st.leaves;
              ++st.precise;
              return std::make_shared<ProofNode>(std::move(leaf));
            }
          }
        }
      }
    }
    if (depth == 0) {
      ++st.failures;
      return nullptr;
    }
    // the widest finger; across a pair's diagonal the one of the pair whose range moves
    // its torque more (only there does a split bring the flat pair's box closer to
    // refutable)
    int j = 0;
    for (int c = 1; c < 4; ++c)
      if (hi[c] - lo[c] > hi[j] - lo[j]) j = c;
    if (pair.a >= 0 && across)
      j = to_double(hi[pair.b] - lo[pair.b]) * chk.torque_slope(pair.b) >
                  to_double(hi[pair.a] - lo[pair.a]) * chk.torque_slope(pair.a)
              ? pair.b
              : pair.a;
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

std::shared_ptr<ProofNode> prove(const Problem& p, const LeafChecker& chk, const Rational& K, const Interval& Ki,
                                 double Kd, int max_depth, ProveStats& st, Vec4* better, const Polygon* poly,
                                 double margin) {
  Prover pr{p, chk, Ki, Kd, st, better, poly, margin, K};
  std::array<Rational, 4> lo, hi;
  for (int j = 0; j < 4; ++j) {
    lo[j] = 0;
    hi[j] = 1;
  }
  return pr.node(lo, hi, max_depth);
}

namespace {

// Keeps epsilon positive for a zero value; nudges the rounding up past float error in
// the division (epsilon only has to be >= the target; decides nothing else).
constexpr double kTinyValue = 1e-300;
constexpr double kRoundUp = 1e-12;
// The relative gap is raised x100 per failed level up to this (a documented limit;
// the error message names it). A wider certified gap is a weaker claim, but a true one,
// and the output says which gap holds; 1e-6 until issue 10's sweep, where thin polygons'
// flat-pair proofs close only at 1e-5 .. 1e-3.
constexpr double kMaxGap = 1e-3;
// Below this relative gap, leaf checks run in more precision and polished multipliers
// are used (a cost switch, never a claim: every leaf is verified).
constexpr double kTightGap = 1e-11;
// The proof tree's depth per assignment and pattern at tight levels (a cost limit): the
// boxes along a flat pair's diagonal need more splits there.
constexpr int kTightDepth = 22;

// epsilon ~ relative * value, rounded up to three significant decimal digits.
Rational choose_epsilon(double value, double relative) {
  const double e = std::max(value, kTinyValue) * relative;
  const int p = static_cast<int>(std::floor(std::log10(e))) - 2;
  const double m = std::ceil(e / std::pow(10.0, p) * (1 + kRoundUp));
  Integer ten_p;
  mpz_ui_pow_ui(ten_p.get_mpz_t(), 10, static_cast<unsigned long>(std::abs(p)));
  Rational q = p >= 0 ? Rational(Integer(static_cast<long>(m)) * ten_p) : Rational(Integer(static_cast<long>(m)), ten_p);
  q.canonicalize();
  return q;
}

}  // namespace

void mw_certificate_gap(const Polygon& poly, const OptimizeOptions& o, const FastPolygon& F, const MwFinish& fin,
                        OptimizeResult& r, bool adopt_better) {
  // The gap starts at the requested relative value; where a proof at that level
  // needs more precision than the multipliers carry (float ones fail within
  // ~1e-12 of an assignment's optimum, polished ones only on degenerate boxes),
  // the level is raised x100 up to kMaxGap. A proof attempt that finds a grasp above
  // the level (the kernel decides) means the search's float optimum was short: it is
  // handed back as BetterGrasp (adopt_better), else the next level is tried.
  mpf_set_default_prec(std::max<mp_bitcnt_t>(mpf_get_default_prec(), 1024));  // polished multipliers
  const double requested = o.gap > 0 ? o.gap : (fin.exact ? std::ldexp(1.0, -100) : kDefaultGap);
  const Rational hi = r.quality.mw.upper_rational(), lo = r.quality.mw.lower_rational();
  const ArcGeometry G = mw_geometry(F);
  const LeafEdges E(poly);
  std::string failure;
  std::vector<double> levels{requested};
  if (requested < kDefaultGap) levels.push_back(kDefaultGap);
  while (levels.back() * 100 <= 1.01 * kMaxGap) levels.push_back(levels.back() * 100);
  for (const double relative : levels) {
    // epsilon rounds up to three digits and hi - lo adds to the gap: aim a little lower
    r.cert_epsilon = choose_epsilon(r.value, relative * 0.98);
    const Rational K = hi + r.cert_epsilon;
    const double Kd = to_double(K);
    // tight levels need leaf checks beyond 128 bits and polished multipliers
    const bool tight = relative < kTightGap;
    const unsigned long prec = tight ? std::max<unsigned long>(o.precision, 448) : o.precision;
    const Interval Ki(K, std::max<unsigned long>(256, prec));  // the leaves' level (every proof's)
    const double margin = std::min(0x1p-44, relative * 0x1p-24);
    std::atomic<std::size_t> leaves{0}, precise{0}, splits{0};
    std::mutex better_mu;
    BetterGrasp found;  // the first better grasp a proof met (sigma 0: none)
    const PatternProver prover = [&](const Assignment& a, std::array<std::shared_ptr<ProofNode>, 2>& out,
                                     bool* better) {
      const LeafChecker plus(poly, E, a, 1, prec), minus(plus, -1);
      for (int pi = 0; pi < 2; ++pi) {
        const int sigma = pi ? -1 : 1;
        ProveStats st;
        Vec4 b{-1, -1, -1, -1};
        out[pi] = prove(make_problem(F, a, sigma), pi ? minus : plus, K, Ki, Kd,
                        tight ? kTightDepth : 10, st, &b, tight ? &poly : nullptr, margin);
        leaves += st.leaves;
        precise += st.precise;
        splits += st.splits;
        if (!out[pi]) {
          *better = b[0] >= 0;
          if (*better) {
            const std::lock_guard<std::mutex> lock(better_mu);
            if (!found.sigma) found = {a, sigma, b, quality(make_problem(F, a, sigma), b), ""};
          }
          return false;
        }
      }
      return true;
    };
    const CertificateOutcome c =
        write_certificate_file(o.certificate_path, poly, Metric::W, r.fingers, lo, hi, r.cert_epsilon, G, prover,
                               o.threads, r.has_algebraic ? algebraic_json(r.algebraic_coeffs, r.iso_lo, r.iso_hi)
                                                          : nlohmann::ordered_json());
    if (c.better) {
      if (fin.exact || !found.sigma)  // above a proven exact optimum: a bug
        throw std::runtime_error("certificate: the proof search found a grasp above the optimum on " + c.failure);
      found.where = c.failure;
      if (adopt_better) throw found;
      failure = "a grasp above the level on " + c.failure;  // the next, wider level may hold
      continue;
    }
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
  std::ostringstream os;
  os << "certificate: could not refute the level optimum * (1 + " << levels.back() << ") on " << failure;
  throw std::runtime_error(os.str());
}

}  // namespace grasp::optimizer::mw
