// Certificate data for M_f (docs/CERTIFICATE.md, docs/MF.md §Certificates).
//
// Level k = hi + epsilon, hi the upper end of the reported grasp's M_f enclosure.
// Every assignment whose cheap bound min(B_F, B_T) (docs/MF.md) is not below k by
// a safe margin gets, for both patterns, a proof: the LP at level k over the box
// is infeasible, and its optimal dual is a Farkas combination g(s) =
// sum lambda_{i,v} sgn_i (det'_i(s) + k K_i(s) . r_v / L_v) with max over the box < 0.
// Each leaf is verified before it is emitted: exactly on rational-normal polygons,
// otherwise in double intervals first (outward rounding, the lengths as outward square
// roots) and in MPFI (the polygon's true lengths) where doubles cannot tell. A leaf that
// fails is replaced by a split of the box (halving the widest finger range).
#include <atomic>
#include <cmath>
#include <memory>

#include "complex/glfp.hpp"
#include "complex/small_lp.hpp"
#include "grasp/double_interval.hpp"
#include "grasp/output.hpp"
#include "optimize/certificate.hpp"
#include "optimize/fast_eval.hpp"
#include "optimize/internal.hpp"
#include "optimize/mf_internal.hpp"

namespace grasp::optimizer {

namespace {

using Box = std::array<Rational, 4>;

DI length_di(const Polygon& P, std::size_t e) {
  const DI l2 = make_di(P.edge(e).len2);
  return sqrt(l2);
}

}  // namespace

FacetsDI facets_di(const complex::MfPolygon& M, const Assignment& A) {
  using Lin = std::array<DI, 5>;  // an affine function of s (coefficients of s_0..s_3, constant)
  struct RowDI {
    DI x, y;
    Lin z;  // M_j = m0 + s_j L^2
  };
  std::array<RowDI, 4> r;
  for (int j = 0; j < 4; ++j) {
    const std::size_t e = A.edges[j];
    r[j].x = make_di(M.R[e][0]);
    r[j].y = make_di(M.R[e][1]);
    r[j].z = Lin{};
    r[j].z[j] = make_di(M.len2[e]);
    r[j].z[4] = make_di(M.R[e][2]);
  }
  auto times = [](const Lin& a, DI t) {
    Lin o;
    for (int c = 0; c < 5; ++c) o[c] = a[c] * t;
    return o;
  };
  auto minus = [](const Lin& a, const Lin& b) {
    Lin o;
    for (int c = 0; c < 5; ++c) o[c] = a[c] - b[c];
    return o;
  };
  // complex::cross: (u_y v_z - u_z v_y, u_z v_x - u_x v_z, u_x v_y - u_y v_x)
  auto cross = [&](const RowDI& u, const RowDI& v, std::array<Lin, 3>& out) {
    out[0] = minus(times(v.z, u.y), times(u.z, v.y));
    out[1] = minus(times(u.z, v.x), times(v.z, u.x));
    out[2] = Lin{};
    out[2][4] = u.x * v.y - u.y * v.x;
  };
  FacetsDI f;
  for (int i = 0; i < 4; ++i) {
    const RowDI &a = r[complex::kOthers[i][0]], &b = r[complex::kOthers[i][1]], &c = r[complex::kOthers[i][2]];
    cross(a, b, f.ab[i]);
    cross(b, c, f.bc[i]);
    cross(c, a, f.ca[i]);
    // det(r_a, r_b, r_c) = r_a . (r_b x r_c), as complex::dot
    const Lin xy = times(f.bc[i][0], a.x), yy = times(f.bc[i][1], a.y), zz = times(a.z, f.bc[i][2][4]);
    for (int q = 0; q < 5; ++q) f.det[i][q] = xy[q] + yy[q] + zz[q];
  }
  return f;
}

namespace {

struct Prover {
  const Polygon& P;
  const complex::MfPolygon& M;
  const Assignment& A;
  int sigma;
  Rational k;
  double kd;
  unsigned long prec;
  const complex::AssignData<double>& D;
  const complex::AssignData<Rational>* E;            // exact data (rational-normal), else null
  std::array<complex::FacetCross, 4> X;              // for the interval check
  std::array<complex::Aff<Rational>, 4> det;
  bool have_cross = false;
  const FacetsDI* xd = nullptr;                      // the same in double intervals (not rational-normal)
  std::size_t leaves = 0, splits = 0;

  std::size_t nv() const { return 2 * M.n; }

  // Rigorous max over the box of g for the given weights; true when < 0.
  bool verify(const std::vector<ProofNode::Weight>& wts, const Box& lo, const Box& hi) {
    if (M.rational_normal) {
      complex::Aff<Rational> g;
      for (const auto& w : wts) {
        const Rational sg(complex::facet_sign(sigma, w.facet));
        g += (E->det[w.facet] + E->Kw[w.facet][w.vertex] * k) * (sg * w.weight);
      }
      return g.max_over_box(lo, hi) < 0;
    }
    if (xd && verify_di(wts, lo, hi)) return true;
    if (!have_cross) {
      X = complex::facet_crosses(M, A);
      det = complex::facet_dets(M, A);
      have_cross = true;
    }
    std::array<Interval, 4> Lf;
    for (int j = 0; j < 4; ++j) Lf[j] = P.length(A.edges[j], prec);
    std::array<Interval, 5> g;
    for (auto& x : g) x = Interval(0L, prec);
    const Interval kk(k, prec);
    for (const auto& w : wts) {
      const complex::FacetCross& f = X[w.facet];
      const std::size_t v = w.vertex;
      const Interval Lv = P.length(v / 2, prec);
      const Row& rv = M.vrow[v];
      const Interval coef(Rational(complex::facet_sign(sigma, w.facet)) * w.weight, prec);
      for (int c = 0; c < 5; ++c) {
        Interval kw(0L, prec);
        for (int q = 0; q < 3; ++q) {
          Interval Kq = Interval(f.ab[q].c[c], prec) * Lf[f.c] + Interval(f.bc[q].c[c], prec) * Lf[f.a] +
                        Interval(f.ca[q].c[c], prec) * Lf[f.b];
          kw += Kq * Interval(rv[q], prec);
        }
        kw /= Lv;
        g[c] += coef * (Interval(det[w.facet].c[c], prec) + kk * kw);
      }
    }
    // max over the box of c4 + sum c_j s_j, bounded above
    Interval m = g[4];
    for (int j = 0; j < 4; ++j) m += max(g[j] * Interval(lo[j], prec), g[j] * Interval(hi[j], prec));
    return m.negative();
  }

  // verify's check in double intervals: true when they show max < 0 (else MPFI decides).
  bool verify_di(const std::vector<ProofNode::Weight>& wts, const Box& lo, const Box& hi) const {
    std::array<DI, 4> Lf;
    for (int j = 0; j < 4; ++j) Lf[j] = length_di(P, A.edges[j]);
    std::array<DI, 5> g{};
    const DI kk = make_di(k);
    for (const auto& w : wts) {
      const int i = static_cast<int>(w.facet);
      const int fa = complex::kOthers[i][0], fb = complex::kOthers[i][1], fc = complex::kOthers[i][2];
      const Row& rv = M.vrow[w.vertex];
      const std::array<DI, 3> r{make_di(rv[0]), make_di(rv[1]), make_di(rv[2])};
      const DI Lv = length_di(P, w.vertex / 2);
      const DI coef = make_di(Rational(complex::facet_sign(sigma, i)) * w.weight);
      for (int c = 0; c < 5; ++c) {
        DI kw{};
        for (int q = 0; q < 3; ++q)
          kw = kw + (xd->ab[i][q][c] * Lf[fc] + xd->bc[i][q][c] * Lf[fa] + xd->ca[i][q][c] * Lf[fb]) * r[q];
        g[c] = g[c] + coef * (xd->det[i][c] + kk * (kw / Lv));
      }
    }
    DI m = g[4];
    for (int j = 0; j < 4; ++j) m = m + max(g[j] * make_di(lo[j]), g[j] * make_di(hi[j]));
    return m.hi < 0;
  }

  std::shared_ptr<ProofNode> leaf_from_lp(const Box& lo, const Box& hi) {
    std::array<double, 4> lod, hid, mid;
    for (int j = 0; j < 4; ++j) {
      lod[j] = to_double(lo[j]);
      hid[j] = to_double(hi[j]);
      mid[j] = 0.5 * (lod[j] + hid[j]);
    }
    const std::array<double, 4> sc = complex::facet_scales(D, sigma, mid);
    thread_local std::vector<complex::Aff<double>> rows;  // reused (8n rows per leaf)
    complex::level_rows(D, sigma, kd, sc, rows);
    const int m = static_cast<int>(rows.size());
    auto lp = complex::SmallLp<double>::solve(rows, lod, hid, complex::corner_near(mid));
    // z <= 0: a candidate only (its weights are verified exactly below). A sliver's box on
    // a degenerate diagonal (two fingers of one edge meeting: their facets vanish) can
    // have z = 0 in floats with weights that refute it exactly (issue 10).
    const bool float_ok = lp.status == complex::LpStatus::Optimal && lp.z <= 0;
    if (float_ok) {
      std::vector<ProofNode::Weight> wts;
      for (int c = 0; c < 5; ++c) {
        const int q = lp.basis[c];
        if (q >= m || !(lp.y[c] > 0)) continue;
        const int i = q / static_cast<int>(nv());
        wts.push_back({i, static_cast<std::size_t>(q % nv()), Rational(lp.y[c] / sc[i])});
      }
      if (!wts.empty() && verify(wts, lo, hi)) return make_leaf(std::move(wts));
    }
    if (M.rational_normal) {
      // exact LP at level k, warm-started from the float basis
      const std::size_t n4 = 4 * nv();
      std::vector<complex::Aff<Rational>> er(n4);
      for (int i = 0; i < 4; ++i) {
        const Rational sg(complex::facet_sign(sigma, i));
        for (std::size_t v = 0; v < nv(); ++v) er[i * nv() + v] = (E->det[i] + E->Kw[i][v] * k) * sg;
      }
      auto el = complex::SmallLp<Rational>::solve(er, lo, hi, complex::corner_near(mid), lp.status == complex::LpStatus::Optimal ? &lp.basis : nullptr, false, Rational(0), 5000);
      if (el.status == complex::LpStatus::Optimal && el.z < 0) {
        std::vector<ProofNode::Weight> ew;
        for (int c = 0; c < 5; ++c) {
          const int q = el.basis[c];
          if (q >= static_cast<int>(n4) || !(el.y[c] > 0)) continue;
          ew.push_back({q / static_cast<int>(nv()), static_cast<std::size_t>(q % nv()), el.y[c]});
        }
        if (!ew.empty() && verify(ew, lo, hi)) return make_leaf(std::move(ew));
      }
    }
    return nullptr;
  }

  std::shared_ptr<ProofNode> make_leaf(std::vector<ProofNode::Weight> w) {
    auto n = std::make_shared<ProofNode>();
    n->lambda = std::move(w);
    ++leaves;
    return n;
  }

  std::shared_ptr<ProofNode> prove(const Box& lo, const Box& hi, int depth) {
    if (auto l = leaf_from_lp(lo, hi)) return l;
    if (depth >= 12) return nullptr;
    int j = 0;
    for (int q = 1; q < 4; ++q)
      if (hi[q] - lo[q] > hi[j] - lo[j]) j = q;
    const Rational at = (lo[j] + hi[j]) / 2;
    Box h1 = hi, l2 = lo;
    h1[j] = at;
    l2[j] = at;
    auto a = prove(lo, h1, depth + 1);
    if (!a) return nullptr;
    auto b = prove(l2, hi, depth + 1);
    if (!b) return nullptr;
    auto n = std::make_shared<ProofNode>();
    n->split_finger = j;
    n->split_at = at;
    // ProofNode holds unique_ptr children: move the trees in
    n->low = std::make_unique<ProofNode>(std::move(*a));
    n->high = std::make_unique<ProofNode>(std::move(*b));
    ++splits;
    return n;
  }
};

}  // namespace

void mf_certificates(const Polygon& P, const complex::MfPolygon& M, const OptimizeOptions& o, OptimizeResult& r) {
  if (!r.found) return;
  const Rational lo = r.quality.mf.lower_rational(), hi = r.quality.mf.upper_rational();
  // epsilon: 2^-64 hi when the optimum is known exactly (the fingers are within
  // 2^-110 of it), else 2^-30 hi (the float search is good to ~1e-14 relative).
  const unsigned shift = r.has_algebraic ? 64 : 30;
  r.cert_epsilon = hi / Rational(Integer(1) << shift);
  const Rational k = hi + r.cert_epsilon;
  const double kd = to_double(k);
  std::atomic<std::size_t> leaves{0}, splits{0};
  const PatternProver prover = [&](const Assignment& A, std::array<std::shared_ptr<ProofNode>, 2>& out, bool*) {
    thread_local complex::AssignData<double> D;  // reused per thread (fresh ones cost page faults at large n)
    complex::build_double(M, A, D);
    std::unique_ptr<complex::AssignData<Rational>> E;
    if (M.rational_normal) E = std::make_unique<complex::AssignData<Rational>>(complex::build_exact(M, A));
    // the interval check's facet data, shared by both patterns (the exact X and det, for
    // MPFI, are built by a Prover only where a leaf needs them)
    std::array<complex::FacetCross, 4> X;
    std::array<complex::Aff<Rational>, 4> det;
    FacetsDI xd;
    if (!M.rational_normal) xd = facets_di(M, A);
    for (int pi = 0; pi < 2; ++pi) {
      Prover pr{P, M, A, pi ? -1 : 1, k, kd, o.precision, D, E.get(), X, det, false,
                M.rational_normal ? nullptr : &xd, 0, 0};
      out[pi] = pr.prove({0, 0, 0, 0}, {1, 1, 1, 1}, 0);
      leaves += pr.leaves;
      splits += pr.splits;
      if (!out[pi]) return false;
    }
    return true;
  };
  const CertificateOutcome c = write_certificate_file(o.certificate_path, P, Metric::F, r.fingers, lo, hi,
                                                      r.cert_epsilon, mf_geometry(FastPolygon(P)), prover, o.threads,
                                                      r.has_algebraic ? algebraic_json(r.algebraic_coeffs, r.iso_lo, r.iso_hi)
                                                                      : nlohmann::ordered_json());
  if (!c.ok)
    throw std::runtime_error("certificate: could not refute the level hi + epsilon (epsilon = hi * 2^-" +
                             std::to_string(shift) + ") on " + c.failure);
  r.certificate = {true, c.bytes, c.survivors, c.directions, c.proofs, c.nodes};
  r.notes.push_back("certificate: level hi + epsilon, epsilon = hi * 2^-" + std::to_string(shift) + "; " +
                    std::to_string(c.survivors) + " survivors of " + std::to_string(c.nodes) + " arc nodes, " +
                    std::to_string(c.directions) + " refuted by a direction, " + std::to_string(c.proofs) +
                    " by proofs (" + std::to_string(leaves.load()) + " leaves, " + std::to_string(splits.load()) +
                    " splits)");
}

}  // namespace grasp::optimizer
