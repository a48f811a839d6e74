// --method paper for M_w: the numerical algorithm of the paper's §2, completed with
// the types it left out (docs/MW.md). For every edge assignment and sign pattern
// each type is hypothesised, its reduced problem solved, and the candidate kept
// only if it verifies (closure, and the inactive facets at least as far as the
// active ones); the best verified candidate wins.
//
// Facet orientation (Lemma 1): with pattern sigma the outward normal of facet i has
// torque component sigma (-1)^i Nz_i. On an "upper" facet (> 0) raising a torque
// moves the facet away from the origin, so its fingers at a vertex sit at u
// (s = 1); on a "lower" facet at l (s = 0). Where the facets that hold a finger at a
// vertex disagree, or a facet is vertical (two equal normals: repeated or parallel
// edges), both ends are tried.
//
//   type 1: one active facet; its three fingers at their preferred ends, the fourth
//           at either end (Theorem 2).
//   type 2: two active facets i, j sharing fingers p, q (Theorem 3):
//           (a) the unshared fingers at vertices and max f_i along f_i = f_j in
//               (s_p, s_q): a one-parameter search over s_p with the curve point
//               found by a bracketed root finder in s_q, refined by Brent's
//               method (safeguarded, never outside the box);
//           (b) three fingers at vertices (facet i's or facet j's), the fourth
//               solved from f_i = f_j by a bracketed root finder.
//   type 3: three active facets and at least one finger at a vertex (Theorem 4):
//           one finger fixed, a one-parameter search along f_a = f_b = f_c; or
//           two fingers fixed, the other two solved from the two equations.
//   type 4: all four facets equal: a one-parameter search along the curve of three
//           equations; or one finger fixed and three equations in three unknowns.
// Assignments come from the branch and bound over arcs (arc_search.hpp), which skips
// those whose bounds are below the best candidate (a valid bound never changes the
// result). With a repeated edge one sign pattern suffices: swapping the two
// fingers on that edge maps one pattern onto the other.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "optimize/arc_search.hpp"
#include "optimize/internal.hpp"
#include "optimize/mw_certificate.hpp"
#include "optimize/mw_problem.hpp"

namespace grasp::optimizer {
namespace {

using namespace mw;

// Float tolerances of the paper's method (issue 10); kMwTieRelative and
// kMwTargetRelative are shared (mw_problem.hpp). All floats, search only: the reported
// grasp is evaluated exactly and certified; these decide which candidates the
// hypothesis search keeps.
// May decide: the sign of a facet's torque preference (|sigma N_z| below it: none).
constexpr double kPreferenceZero = 1e-12;
// May decide: Newton on the tie equations converged (residual below kNewtonResidual),
// stalled (step below kNewtonStep) and then converged only if the residual is below
// kNewtonStalledResidual.
constexpr double kNewtonResidual = 1e-15;
constexpr double kNewtonStep = 1e-16;
constexpr double kNewtonStalledResidual = 1e-10;
// May decide: a safeguarded 1-D root iteration has converged (step or bracket width).
constexpr double kRootStep = 1e-17;
constexpr double kRootBracket = 1e-16;
// May decide: Brent's maximisation has converged (relative and absolute parts).
constexpr double kBrentRelative = 1e-12;
constexpr double kBrentAbsolute = 1e-14;

// d f_i / d s_j
inline void facet_grad(const Problem& p, int i, const Vec4& s, double& f, Vec4& g) {
  const double nx = p.Nx[i](s), ny = p.Ny[i](s), nz = p.Nz[i];
  const double nn = std::sqrt(nx * nx + ny * ny + nz * nz);
  const double num = p.num[i](s);
  f = num / nn;
  for (int j = 0; j < 4; ++j) {
    const double dn = (nx * p.Nx[i].g[j] + ny * p.Ny[i].g[j]) / nn;
    g[j] = (p.num[i].g[j] * nn - num * dn) / (nn * nn);
  }
}


class PaperSearch {
 public:
  explicit PaperSearch(const Problem& p) : p_(p) {
    for (int i = 0; i < 4; ++i) {
      const double up = p.sigma * ((i % 2) ? -1.0 : 1.0) * p.Nz[i];
      pref_[i] = up > kPreferenceZero ? 1 : (up < -kPreferenceZero ? -1 : 0);
    }
  }

  double best = 0;
  Vec4 best_s{};
  int best_type = 0, best_mask = 0;
  std::size_t candidates = 0;
  double tie_target = -1;  // > 0: keep the most tied candidate of quality >= tie_target (1 - kMwTargetRelative)
  int best_ties = 0;

  void run() {
    type1();
    type2();
    type3();
    type4();
  }

 private:
  const Problem& p_;
  int pref_[4];

  static bool in(int mask, int i) { return (mask >> i) & 1; }

  // Ends allowed for finger j when the facets in `mask` holding it want it at a vertex.
  void ends(int j, int mask, int out[2], int& n) const {
    bool up = false, down = false;
    for (int i = 0; i < 4; ++i) {
      if (i == j || !in(mask, i)) continue;
      if (pref_[i] >= 0) up = true;
      if (pref_[i] <= 0) down = true;
    }
    n = 0;
    if (down || (!up && !down)) out[n++] = 0;
    if (up || (!up && !down)) out[n++] = 1;
  }

  // Verify and keep: closure, the active facets equal (by construction), the
  // inactive ones not nearer.
  void consider(const Vec4& s, int mask) {
    ++candidates;
    for (int j = 0; j < 4; ++j)
      if (!(s[j] >= 0 && s[j] <= 1)) return;
    double f[4], fa = kInf;
    for (int i = 0; i < 4; ++i) {
      f[i] = facet_value(p_, i, s);
      if (!(f[i] > 0)) return;
      if (in(mask, i)) fa = std::min(fa, f[i]);
    }
    for (int i = 0; i < 4; ++i)
      if (!in(mask, i) && f[i] < fa * (1 - kMwTieRelative)) return;
    const double q = std::min(std::min(f[0], f[1]), std::min(f[2], f[3]));
    if (tie_target > 0) {
      if (q < tie_target * (1 - kMwTargetRelative)) return;
      int ties = 0;
      for (int i = 0; i < 4; ++i) ties += f[i] <= q * (1 + kMwTieRelative);
      if (ties > best_ties || (ties == best_ties && q > best)) {
        best_ties = ties;
        best = q;
        best_s = s;
        best_mask = mask;
        best_type = ties;
      }
      return;
    }
    if (q > best) {
      best = q;
      best_s = s;
      best_mask = mask;
      best_type = __builtin_popcount(static_cast<unsigned>(mask));
    }
  }

  // Newton on f_A[r] = f_A[r+1] (r < m) for the m coordinates U, the others fixed;
  // iterates are clamped to the box. True when converged inside the box.
  bool solve_equal(Vec4& s, const int* U, int m, const int* A) const {
    double prev = kInf;
    int slow = 0;
    for (int it = 0; it < 30; ++it) {
      double M[3][4] = {};
      double f[4];
      Vec4 g[4];
      for (int r = 0; r <= m; ++r) facet_grad(p_, A[r], s, f[r], g[r]);
      double res = 0;
      for (int r = 0; r < m; ++r) {
        M[r][m] = -(f[r] - f[r + 1]);
        res = std::max(res, std::fabs(f[r] - f[r + 1]));
        for (int c = 0; c < m; ++c) M[r][c] = g[r][U[c]] - g[r + 1][U[c]];
      }
      if (res < kNewtonResidual) return true;
      // Newton converges quadratically near a root; stagnation means no root
      // here (typically the clamped iterate sits on the box boundary).
      if (res > 0.5 * prev && ++slow >= 4) return false;
      prev = res;
      if (!gauss_solve(m, M)) return false;
      double step = 0;
      for (int c = 0; c < m; ++c) {
        s[U[c]] = std::min(1.0, std::max(0.0, s[U[c]] + M[c][m]));
        step = std::max(step, std::fabs(M[c][m]));
      }
      if (step < kNewtonStep) return res < kNewtonStalledResidual;
    }
    return false;
  }

  // All roots in [0, 1] of f_a - f_b as a function of s_u (the rest fixed):
  // sign changes on a grid, then Newton safeguarded by bisection in each bracket.
  int roots_1d(const Vec4& base, int u, int a, int b, double out[8]) const {
    auto F = [&](double x) {
      Vec4 s = base;
      s[u] = x;
      return facet_value(p_, a, s) - facet_value(p_, b, s);
    };
    const int N = 8;
    int n = 0;
    double x0 = 0, f0 = F(0);
    for (int k = 1; k <= N && n < 8; ++k) {
      const double x1 = static_cast<double>(k) / N, f1 = F(x1);
      if (f0 == 0) {
        out[n++] = x0;
      } else if (std::isfinite(f0) && std::isfinite(f1) && (f0 < 0) != (f1 < 0) && f1 != 0) {
        double lo = x0, hi = x1, flo = f0, x = 0.5 * (lo + hi);
        for (int it = 0; it < 60; ++it) {
          Vec4 s = base;
          s[u] = x;
          double fa, fb;
          Vec4 ga, gb;
          facet_grad(p_, a, s, fa, ga);
          facet_grad(p_, b, s, fb, gb);
          const double fx = fa - fb, d = ga[u] - gb[u];
          if (fx == 0) break;
          if ((fx < 0) == (flo < 0)) {
            lo = x;
            flo = fx;
          } else {
            hi = x;
          }
          double xn = d != 0 ? x - fx / d : 0.5 * (lo + hi);
          if (!(xn > lo && xn < hi)) xn = 0.5 * (lo + hi);
          if (std::fabs(xn - x) < kRootStep || hi - lo < kRootBracket) {
            x = xn;
            break;
          }
          x = xn;
        }
        out[n++] = x;
      }
      x0 = x1;
      f0 = f1;
    }
    if (f0 == 0 && n < 8) out[n++] = 1;
    return n;
  }

  // Maximise phi(x) on [lo, hi] from a bracketing sample: Brent's method.
  template <class Phi>
  double brent_max(Phi phi, double a, double b, double x, double fx, double* xbest) const {
    const double cg = 0.3819660112501051;
    double w = x, v = x, fw = fx, fv = fx, d = 0, e = 0;
    for (int it = 0; it < 60; ++it) {
      const double m = 0.5 * (a + b), tol = kBrentRelative * std::fabs(x) + kBrentAbsolute;
      if (std::fabs(x - m) <= 2 * tol - 0.5 * (b - a)) break;
      bool golden = true;
      if (std::fabs(e) > tol) {
        const double r = (x - w) * (fv - fx), q0 = (x - v) * (fw - fx);
        double pp = (x - v) * q0 - (x - w) * r, q = 2 * (q0 - r);
        if (q > 0) pp = -pp;
        q = std::fabs(q);
        if (std::fabs(pp) < std::fabs(0.5 * q * e) && pp > q * (a - x) && pp < q * (b - x)) {
          e = d;
          d = pp / q;
          golden = false;
        }
      }
      if (golden) {
        e = (x < m ? b : a) - x;
        d = cg * e;
      }
      const double u = x + (std::fabs(d) >= tol ? d : (d > 0 ? tol : -tol));
      const double fu = phi(u);
      if (fu >= fx) {
        if (u < x) b = x; else a = x;
        v = w; fv = fw; w = x; fw = fx; x = u; fx = fu;
      } else {
        if (u < x) a = u; else b = u;
        if (fu >= fw || w == x) {
          v = w; fv = fw; w = u; fw = fu;
        } else if (fu >= fv || v == x || v == w) {
          v = u; fv = fu;
        }
      }
    }
    *xbest = x;
    return fx;
  }

  // One-parameter search along the curve where the facets A[0..m] are equal, for
  // the free coordinates U[0..m-1] (s_U[0] is the parameter).
  void curve_max(const Vec4& base, const int* U, int m, const int* A, int mask) {
    Vec4 warm = base;
    auto point = [&](double x, Vec4& s) -> bool {
      if (m == 2) {  // type 2(a): the curve point by a bracketed root in s_U[1]
        Vec4 b = base;
        b[U[0]] = x;
        double r[8];
        const int nr = roots_1d(b, U[1], A[0], A[1], r);
        double bestf = -kInf;
        for (int k = 0; k < nr; ++k) {
          Vec4 t = b;
          t[U[1]] = r[k];
          const double q = quality(p_, t);
          if (q > bestf) {
            bestf = q;
            s = t;
          }
        }
        return nr > 0;
      }
      // Newton from the previous curve point and from a few fixed starts; the
      // curve may have several branches: keep the best closure point.
      bool ok = false;
      double bestf = -kInf;
      for (int start = 0; start < 4; ++start) {
        Vec4 t = warm;
        if (start > 0) {
          const double c = start == 1 ? 0.5 : (start == 2 ? 0.2 : 0.8);
          for (int r = 1; r < m; ++r) t[U[r]] = (r % 2) ? c : 1 - c;
        }
        t[U[0]] = x;
        if (!solve_equal(t, U + 1, m - 1, A)) continue;
        const double q = quality(p_, t);
        if (!ok || q > bestf) {
          ok = true;
          bestf = q;
          s = t;
        }
      }
      if (ok) warm = s;
      return ok;
    };
    // The value along the curve: the active facets' common value, -inf off closure.
    auto phi = [&](double x) {
      Vec4 s;
      if (!point(x, s)) return -kInf;
      for (int i = 0; i < 4; ++i)
        if (!(p_.num[i](s) > 0)) return -kInf;
      return facet_value(p_, A[0], s);
    };
    const int N = 8;
    double xs[N + 1], fs[N + 1];
    int kb = -1;
    for (int k = 0; k <= N; ++k) {
      xs[k] = static_cast<double>(k) / N;
      fs[k] = phi(xs[k]);
      if (std::isfinite(fs[k]) && (kb < 0 || fs[k] > fs[kb])) kb = k;
    }
    if (kb < 0) return;
    for (int k = 0; k <= N; ++k) {
      Vec4 s;
      if (std::isfinite(fs[k]) && point(xs[k], s)) consider(s, mask);
    }
    const double lo = xs[std::max(0, kb - 1)], hi = xs[std::min(N, kb + 1)];
    double xb;
    brent_max(phi, lo, hi, xs[kb], fs[kb], &xb);
    Vec4 s;
    if (point(xb, s)) consider(s, mask);
  }

  void type1() {
    for (int i = 0; i < 4; ++i) {
      int e[4][2], ne[4];
      for (int j = 0; j < 4; ++j) {
        if (j == i) {
          e[j][0] = 0;
          e[j][1] = 1;
          ne[j] = 2;
        } else {
          ends(j, 1 << i, e[j], ne[j]);
        }
      }
      for (int a = 0; a < ne[0]; ++a)
        for (int b = 0; b < ne[1]; ++b)
          for (int c = 0; c < ne[2]; ++c)
            for (int d = 0; d < ne[3]; ++d)
              consider(Vec4{double(e[0][a]), double(e[1][b]), double(e[2][c]), double(e[3][d])}, 1 << i);
    }
  }

  void type2() {
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) {
        const int mask = (1 << i) | (1 << j);
        const int A[2] = {i, j};
        int shared[2], ns = 0;
        for (int k = 0; k < 4; ++k)
          if (k != i && k != j) shared[ns++] = k;
        // (a) finger j only in facet i, finger i only in facet j: at vertices.
        int ej[2], nej, ei[2], nei;
        ends(j, 1 << i, ej, nej);
        ends(i, 1 << j, ei, nei);
        for (int a = 0; a < nej; ++a)
          for (int b = 0; b < nei; ++b) {
            Vec4 base{0.5, 0.5, 0.5, 0.5};
            base[j] = ej[a];
            base[i] = ei[b];
            curve_max(base, shared, 2, A, mask);
          }
        // (b) three fingers at vertices: one facet's fingers at its ends, the
        // finger outside that facet free.
        for (int side = 0; side < 2; ++side) {
          const int facet = side ? j : i, other = side ? i : j;
          const int fr = facet;  // the finger not in `facet`
          int e[4][2], ne[4];
          for (int k = 0; k < 4; ++k)
            if (k != fr) ends(k, 1 << facet, e[k], ne[k]);
          int ks[3], nk = 0;
          for (int k = 0; k < 4; ++k)
            if (k != fr) ks[nk++] = k;
          for (int a = 0; a < ne[ks[0]]; ++a)
            for (int b = 0; b < ne[ks[1]]; ++b)
              for (int c = 0; c < ne[ks[2]]; ++c) {
                Vec4 base{};
                base[ks[0]] = e[ks[0]][a];
                base[ks[1]] = e[ks[1]][b];
                base[ks[2]] = e[ks[2]][c];
                double r[8];
                const int nr = roots_1d(base, fr, facet, other, r);
                for (int t = 0; t < nr; ++t) {
                  Vec4 s = base;
                  s[fr] = r[t];
                  consider(s, mask);
                }
              }
        }
      }
  }

  void type3() {
    for (int l = 0; l < 4; ++l) {
      const int mask = 15 & ~(1 << l);
      int A[3], na = 0;
      for (int i = 0; i < 4; ++i)
        if (i != l) A[na++] = i;
      // one finger at a vertex: a curve in the other three
      for (int f = 0; f < 4; ++f) {
        int e[2], ne;
        ends(f, mask, e, ne);
        int U[3], nu = 0;
        for (int k = 0; k < 4; ++k)
          if (k != f) U[nu++] = k;
        for (int a = 0; a < ne; ++a) {
          Vec4 base{0.5, 0.5, 0.5, 0.5};
          base[f] = e[a];
          curve_max(base, U, 3, A, mask);
        }
      }
      // two fingers at vertices: two equations in the other two
      for (int f = 0; f < 4; ++f)
        for (int g = f + 1; g < 4; ++g) {
          int ef[2], nef, eg[2], neg;
          ends(f, mask, ef, nef);
          ends(g, mask, eg, neg);
          int U[2], nu = 0;
          for (int k = 0; k < 4; ++k)
            if (k != f && k != g) U[nu++] = k;
          for (int a = 0; a < nef; ++a)
            for (int b = 0; b < neg; ++b)
              for (double start : {0.25, 0.5, 0.75}) {
                Vec4 s{start, start, start, start};
                s[U[1]] = 1 - start;
                s[f] = ef[a];
                s[g] = eg[b];
                if (solve_equal(s, U, 2, A)) consider(s, mask);
              }
        }
    }
  }

  void type4() {
    const int A[4] = {0, 1, 2, 3};
    {
      const int U[4] = {0, 1, 2, 3};
      curve_max(Vec4{0.5, 0.5, 0.5, 0.5}, U, 4, A, 15);
    }
    for (int f = 0; f < 4; ++f) {
      int e[2], ne;
      ends(f, 15, e, ne);
      int U[3], nu = 0;
      for (int k = 0; k < 4; ++k)
        if (k != f) U[nu++] = k;
      for (int a = 0; a < ne; ++a)
        for (double start : {0.3, 0.5, 0.7}) {
          Vec4 s{start, 1 - start, start, 1 - start};
          s[f] = e[a];
          if (solve_equal(s, U, 3, A)) consider(s, 15);
        }
    }
  }
};

}  // namespace

namespace mw {
int most_tied_optimum(const Problem& p, double target, Vec4* s) {
  PaperSearch ps(p);
  ps.tie_target = target;
  ps.run();
  if (ps.best_ties == 0) return 0;
  *s = ps.best_s;
  return ps.best_ties;
}
}  // namespace mw

OptimizeResult optimize_mw_paper(const Polygon& poly, const OptimizeOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  OptimizeResult r;
  const FastPolygon F(poly);
  r.assignments = assignment_count(poly.size());
  // The leaf step: the paper's hypotheses on each pattern, above the prune level.
  const LeafFn leaf = [&](const Assignment& a, double level, std::vector<Finding>& out, LeafCounts& c) {
    const bool repeated = a.edges[0] == a.edges[1] || a.edges[1] == a.edges[2] || a.edges[2] == a.edges[3];
    for (int sigma : {1, -1}) {
      if (repeated && sigma < 0) continue;
      const Problem p = make_problem(F, a, sigma);
      for (int m = 0; m < 16 && want_hint(c, level); ++m)
        c.primal = std::max(c.primal, quality(p, Vec4{double(m & 1), double(m >> 1 & 1), double(m >> 2 & 1), double(m >> 3 & 1)}));
      PaperSearch ps(p);
      ps.best = level;
      ps.run();
      c.solves += ps.candidates;
      if (ps.best_type == 0) {
        ++c.refuted;
        continue;
      }
      c.primal = std::max(c.primal, ps.best);
      Finding f{ps.best, a, sigma, ps.best_s};
      f.ties = ps.best_type;
      f.basis[0] = ps.best_mask;  // the active facets, for the note
      out.push_back(f);
    }
  };
  ArcSearchOptions ao;
  ao.threads = o.threads;
  ao.progress = o.progress;
  ao.cancel = o.cancel;
  ao.label = "grasp optimize --method paper";
  ao.tie = kMwTargetRelative;
  const ArcSearchResult S = arc_search(mw_geometry(F), leaf, ao);
  r.evaluations = S.leaf.solves;
  r.pruned = r.assignments - std::min(r.assignments, S.last_singles - S.last_hull_pruned);
  r.nodes = S.nodes;
  r.rounds = S.rounds;
  double best = 0;
  Vec4 best_s{};
  Assignment best_a;
  int best_type = 0, best_mask = 0;
  std::vector<NearOptimum> near;
  for (const Finding& f : S.near) {
    near.push_back({f.value, f.a, f.sigma, f.s});
    if (f.value > best) {
      best = f.value;
      best_s = f.s;
      best_a = f.a;
      best_type = f.ties;
      best_mask = f.basis[0];
    }
  }
  // The paper's type: the most facets tied over all optimal grasps; the reported
  // grasp is the one with the best exact quality (see mw_global.cpp).
  int ties = 0;
  Vec4 tied_s = best_s;
  Assignment tied_a = best_a;
  if (best_type != 0) ties = most_tied_candidate(F, near, best, kMwTargetRelative, ties, &tied_s, &tied_a);
  if (best_type == 0) {
    r.found = false;
    r.notes.push_back("no hypothesis verified");
  } else {
    r.fingers = float_optimum_grasp(poly, best_a, best_s, tied_a, tied_s, o.precision);
    finish_result(poly, o, r);
    r.type = std::max(r.type, ties);
    std::ostringstream os;
    os << "best hypothesis: " << best_type << " facets tied, active facets";
    for (int i = 0; i < 4; ++i)
      if ((best_mask >> i) & 1) os << " " << i;
    os << " (in the assignment's finger order)";
    r.notes.push_back(os.str());
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace grasp::optimizer
