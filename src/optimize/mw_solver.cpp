// The per-assignment M_w solver of --method global (see mw_problem.hpp).
//
// For a level k >= 0 the functions c_i(s) = num_i(s) - k ||N_i(s)|| are concave
// (affine minus the norm of an affine map), so
//   F(k) = max_{s in box} min_i w_i c_i(s)      (w_i > 0 fixed weights)
// is a concave maximisation, and F(k) >= 0 iff some grasp in the box reaches k.
// We solve its epigraph form max z s.t. w_i c_i(s) >= z with the log barrier
//   psi(s, z) = z / mu + sum_i log(w_i c_i(s) - z) + sum_j log(s_j - lo_j) + log(hi_j - s_j),
// which is concave, by damped Newton steps, decreasing mu. At a centred point the
// barrier multipliers lambda_i = w_i mu / (w_i c_i - z) and v_i = N_i(s)/||N_i(s)||
// give the affine Lagrangian bound of MATH.md §7 (dual_upper_bound), valid for any
// lambda >= 0 and unit v_i; its gap to F(k) is O(mu). The level k follows the best
// primal value (Dinkelbach from below, with the Crouzeix-Ferland-Schaible weights
// w_i = 1/||N_i|| at the current point): whenever a centred point has z > 0 it
// has a better quality than k, and k moves up; otherwise mu shrinks. The loop
// ends when the primal value and the dual bound agree to rel_tol.
#include <algorithm>
#include <cmath>

#include "optimize/mw_problem.hpp"

namespace grasp::optimizer::mw {
namespace {

// Parameters and tolerances of the float interior-point solver (issue 10). All floats,
// search only: solve() returns float primal and dual bounds; a dual bound used for a
// claim is re-checked (dual_phi at the level, then the certificate), so a wrong decision
// here costs time or a weaker bound, never a wrong claim.
// May decide: the Armijo line search gives up (step length below it).
constexpr double kMinLineStep = 1e-12;
// May decide: the floor of a multiplier when the KKT polish starts from the dual.
constexpr double kMultiplierFloor = 1e-3;
// May decide: the KKT Newton iteration converged (residual) or stalled (step).
constexpr double kKktResidual = 1e-15;
constexpr double kKktStep = 1e-16;
// May decide: a centring Newton step is small enough to stop the extra steps.
constexpr double kCentredDecrement = 1e-14;
// May decide: the barrier parameter at which the end game (kEndGameMu), the KKT polish
// (kPolishMu), the switch from refuting to optimising (kUndecidedMu) and the stop
// (kStopMu) happen.
constexpr double kEndGameMu = 1e-6;
constexpr double kPolishMu = 1e-4;
constexpr double kUndecidedMu = 1e-5;
constexpr double kStopMu = 1e-20;
// May decide: the active-set guess of the polish: a facet with multiplier above
// kActiveMultiplier or value within kActiveRelative of the quality; a coordinate within
// max(kAtBoundFloor, 30 mu) (times the box width) of a bound is at it.
constexpr double kActiveMultiplier = 1e-2;
constexpr double kActiveRelative = 1e-6;
constexpr double kAtBoundFloor = 1e-9;
// The least offset of the barrier's z below the constraints, relative to their size (a
// few units in the last place: the barrier's logarithms stay finite).
constexpr double kZUlps = 0x1p-50;
// The solver's barrier starts at mu = 0.25 and stops at kStopMu, and its KKT polish stops
// at kKktResidual: absolute figures, right for qualities of order 1 (a polygon's
// rho-normalised wrenches). A sliver's qualities can be 1e-20 of that (issue 10): below
// kRescaleBelow (fast_eval.hpp) the problem is rescaled (solve()), and where it cannot be
// (a facet far beyond the level) the mu thresholds and the polish residual are taken
// relative to the level (quality_unit). May decide: only the float search's scale.
inline double quality_unit(double k) { return k > 0 && k < kRescaleBelow ? k : 1.0; }
// Keeps the relative stopping test defined when the lower bound is 0 or negative.
constexpr double kTinyLower = 1e-300;

struct Point5 {
  Vec4 s;
  double z;
};

// Cholesky solve of M x = b for a 5x5 symmetric positive definite M (in place);
// returns false if M is not numerically positive definite.
bool chol_solve(double M[5][5], double b[5]) {
  double L[5][5] = {};
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j <= i; ++j) {
      double sum = M[i][j];
      for (int k = 0; k < j; ++k) sum -= L[i][k] * L[j][k];
      if (i == j) {
        if (!(sum > 0)) return false;
        L[i][i] = std::sqrt(sum);
      } else {
        L[i][j] = sum / L[j][j];
      }
    }
  }
  for (int i = 0; i < 5; ++i) {
    double sum = b[i];
    for (int k = 0; k < i; ++k) sum -= L[i][k] * b[k];
    b[i] = sum / L[i][i];
  }
  for (int i = 4; i >= 0; --i) {
    double sum = b[i];
    for (int k = i + 1; k < 5; ++k) sum -= L[k][i] * b[k];
    b[i] = sum / L[i][i];
  }
  return true;
}

class Barrier {
 public:
  Barrier(const Problem& p, const Box& box) : p_(p), box_(box) {}

  double k = 0, mu = 0.25;
  Vec4 w{1, 1, 1, 1};
  Point5 x{};

  // Weighted c_i at s.
  void constraints(const Vec4& s, Vec4& c, Vec4& nn) const {
    for (int i = 0; i < 4; ++i) {
      nn[i] = facet_norm(p_, i, s);
      c[i] = w[i] * (p_.num[i](s) - k * nn[i]);
    }
  }
  bool inside(const Vec4& s) const {
    for (int j = 0; j < 4; ++j)
      if (!(s[j] > box_.lo[j] && s[j] < box_.hi[j])) return false;
    return true;
  }
  // psi at (s, z); -inf outside the domain. Facet term: log Q_i with
  // Q_i = a_i^2 - b_i^2, a_i = w_i num_i - z, b_i = w_i k ||N_i||, on a_i > 0:
  // the self-concordant barrier of the second-order cone {a >= b}.
  double psi(const Point5& q) const {
    if (!inside(q.s)) return -kInf;
    double v = q.z / mu;
    for (int i = 0; i < 4; ++i) {
      const double a = w[i] * p_.num[i](q.s) - q.z;
      const double b = w[i] * k * facet_norm(p_, i, q.s);
      if (!(a > 0) || !(a > b)) return -kInf;
      v += std::log((a - b) * (a + b));
    }
    for (int j = 0; j < 4; ++j) v += std::log(q.s[j] - box_.lo[j]) + std::log(box_.hi[j] - q.s[j]);
    return v;
  }
  // Resets z below the constraints (after a change of k or w).
  // The offset is at least a few units in the last place of z (a rescaled sliver's
  // facets far from closure are ~2^50 of the level; issue 10).
  void reset_z() {
    Vec4 c, nn;
    constraints(x.s, c, nn);
    const double m = *std::min_element(c.begin(), c.end());
    x.z = m - std::max(mu, kZUlps * std::fabs(m));
  }
  void set_weights_here() {
    for (int i = 0; i < 4; ++i) w[i] = 1.0 / facet_norm(p_, i, x.s);
  }

  // Squared Newton decrement at the current point; when `take`, also a damped
  // Newton step with line search. Returns -1 on a numerical failure.
  double newton(bool take) {
    const Vec4& s = x.s;
    double G[5] = {}, M[5][5] = {};  // gradient of psi, and -Hessian
    G[4] = 1.0 / mu;
    for (int i = 0; i < 4; ++i) {
      // log Q = log(a - b) + log(a + b), b = w k ||N(s)|| convex: its negative Hessian
      //   g- g-^T / (a - b)^2 + g+ g+^T / (a + b)^2 + H_b 2b / ((a - b)(a + b)),
      // g-+ = grad(a -+ b), is a sum of positive semidefinite terms, so it stays positive
      // definite in floats even where a facet far from closure dwarfs its barrier gap (a
      // rescaled sliver's, issue 10), where the form (h2b - 2 da da) / Q + dQ dQ / Q^2 cancels.
      const double nx = p_.Nx[i](s), ny = p_.Ny[i](s), nz = p_.Nz[i];
      const double nn = std::sqrt(nx * nx + ny * ny + nz * nz);
      const double a = w[i] * p_.num[i](s) - x.z, wk = w[i] * k, b = wk * nn;
      const double am = a - b, ap = a + b;
      double dm[5], dp[5], dn[4];
      for (int j = 0; j < 4; ++j) {
        dn[j] = nn > 0 ? (nx * p_.Nx[i].g[j] + ny * p_.Ny[i].g[j]) / nn : 0.0;
        const double da = w[i] * p_.num[i].g[j], db = wk * dn[j];
        dm[j] = da - db;
        dp[j] = da + db;
      }
      dm[4] = dp[4] = -1;
      const double hb = b > 0 && nn > 0 ? 2 * b / (am * ap) * wk / nn : 0.0;  // H_b = wk hn, hn = (...)/nn
      for (int r = 0; r < 5; ++r) {
        G[r] += dm[r] / am + dp[r] / ap;
        for (int c = 0; c <= r; ++c) {
          double h = dm[r] * dm[c] / (am * am) + dp[r] * dp[c] / (ap * ap);
          if (r < 4 && c < 4 && hb != 0)
            h += hb * (p_.Nx[i].g[r] * p_.Nx[i].g[c] + p_.Ny[i].g[r] * p_.Ny[i].g[c] - dn[r] * dn[c]);
          M[r][c] += h;
        }
      }
    }
    for (int j = 0; j < 4; ++j) {
      const double dl = s[j] - box_.lo[j], dh = box_.hi[j] - s[j];
      G[j] += 1.0 / dl - 1.0 / dh;
      M[j][j] += 1.0 / (dl * dl) + 1.0 / (dh * dh);
    }
    for (int r = 0; r < 5; ++r)
      for (int c = 0; c < r; ++c) M[c][r] = M[r][c];
    double d[5];
    for (int r = 0; r < 5; ++r) d[r] = G[r];
    // Diagonal scaling keeps the factorisation accurate when the barrier terms
    // of nearly active bounds grow large.
    double sc[5];
    for (int r = 0; r < 5; ++r) sc[r] = 1.0 / std::sqrt(M[r][r]);
    for (int r = 0; r < 5; ++r) {
      d[r] *= sc[r];
      for (int c = 0; c < 5; ++c) M[r][c] *= sc[r] * sc[c];
    }
    if (!chol_solve(M, d)) return -1;
    for (int r = 0; r < 5; ++r) d[r] *= sc[r];
    double dec = 0;
    for (int r = 0; r < 5; ++r) dec += G[r] * d[r];
    if (!take) return dec;
    // Line search: stay strictly inside, Armijo on psi.
    double amax = 1;
    for (int j = 0; j < 4; ++j) {
      if (d[j] > 0) amax = std::min(amax, 0.99 * (box_.hi[j] - s[j]) / d[j]);
      if (d[j] < 0) amax = std::min(amax, 0.99 * (box_.lo[j] - s[j]) / d[j]);
    }
    const double p0 = psi(x);
    for (double al = amax; al > kMinLineStep; al *= 0.5) {
      Point5 y = x;
      for (int j = 0; j < 4; ++j) y.s[j] += al * d[j];
      y.z += al * d[4];
      const double p1 = psi(y);
      if (p1 >= p0 + 0.1 * al * dec) {
        x = y;
        return dec;
      }
    }
    return -1;
  }

  // Barrier multipliers and normals at the current point.
  Dual dual() const {
    Dual d;
    for (int i = 0; i < 4; ++i) {
      const Vec4& s = x.s;
      const double nx = p_.Nx[i](s), ny = p_.Ny[i](s), nz = p_.Nz[i];
      const double nn = std::sqrt(nx * nx + ny * ny + nz * nz);
      d.v[i] = {nx / nn, ny / nn, nz / nn};
      const double a = w[i] * p_.num[i](s) - x.z, b = w[i] * k * nn;
      d.lambda[i] = w[i] * mu * 2 * a / ((a - b) * (a + b));
    }
    double sum = d.lambda[0] + d.lambda[1] + d.lambda[2] + d.lambda[3];
    for (double& l : d.lambda) l /= sum;
    return d;
  }

 private:
  const Problem& p_;
  const Box& box_;
};



// Facet i's derivatives at s: g = grad(num_i - k ||N_i||), dn = grad ||N_i||,
// and the Hessian of ||N_i|| (the num part is affine).
struct FacetDiff {
  double nn;
  Vec4 dnum, dn;
  double hn[4][4];
};
FacetDiff facet_diff(const Problem& p, int i, const Vec4& s) {
  FacetDiff f;
  const double nx = p.Nx[i](s), ny = p.Ny[i](s), nz = p.Nz[i];
  f.nn = std::sqrt(nx * nx + ny * ny + nz * nz);
  for (int j = 0; j < 4; ++j) {
    f.dnum[j] = p.num[i].g[j];
    f.dn[j] = (nx * p.Nx[i].g[j] + ny * p.Ny[i].g[j]) / f.nn;
  }
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b)
      f.hn[a][b] = ((p.Nx[i].g[a] * p.Nx[i].g[b] + p.Ny[i].g[a] * p.Ny[i].g[b]) - f.dn[a] * f.dn[b]) / f.nn;
  return f;
}

}  // namespace

bool polish(const Problem& p, const Box& box, Vec4& s, Dual& dual, double& k, std::array<bool, 4> active,
            std::array<int, 4> bound) {
  // Newton on the KKT system of max_s min_i f_i(s) for a guessed active set:
  //   num_i(s) - k ||N_i(s)|| = 0            (i active)
  //   sum_i lambda_i d/ds_j (num_i - k ||N_i||) = 0   (j free)
  //   sum_i lambda_i = 1
  // bound[j]: -1 at lo, +1 at hi, 0 free. Unknowns: free s_j, lambda (active), k.
  for (int round = 0; round < 6; ++round) {
    int A[4], nA = 0, V[4], nV = 0;
    for (int i = 0; i < 4; ++i)
      if (active[i]) A[nA++] = i;
    for (int j = 0; j < 4; ++j) {
      if (bound[j] < 0) s[j] = box.lo[j];
      if (bound[j] > 0) s[j] = box.hi[j];
      if (!bound[j]) V[nV++] = j;
    }
    if (nA == 0) return false;
    Vec4 lam{};
    {
      double sum = 0;
      for (int r = 0; r < nA; ++r) sum += std::max(dual.lambda[A[r]], kMultiplierFloor);
      for (int r = 0; r < nA; ++r) lam[A[r]] = std::max(dual.lambda[A[r]], kMultiplierFloor) / sum;
    }
    const int n = nV + nA + 1;
    bool ok = false;
    for (int it = 0; it < 30; ++it) {
      FacetDiff fd[4];
      for (int r = 0; r < nA; ++r) fd[r] = facet_diff(p, A[r], s);
      double M[9][10] = {};
      double res = 0;
      // rows 0..nA-1: facet equations
      for (int r = 0; r < nA; ++r) {
        const int i = A[r];
        const double F = p.num[i](s) - k * fd[r].nn;
        M[r][n] = -F;
        res = std::max(res, std::fabs(F));
        for (int c = 0; c < nV; ++c) M[r][c] = fd[r].dnum[V[c]] - k * fd[r].dn[V[c]];
        M[r][nV + nA] = -fd[r].nn;
      }
      // rows nA..nA+nV-1: stationarity in the free coordinates
      for (int q = 0; q < nV; ++q) {
        const int row = nA + q, j = V[q];
        double F = 0, dk = 0;
        for (int r = 0; r < nA; ++r) {
          const double lr = lam[A[r]];
          const double g = fd[r].dnum[j] - k * fd[r].dn[j];
          F += lr * g;
          dk -= lr * fd[r].dn[j];
          M[row][nV + r] = g;
          for (int c = 0; c < nV; ++c) M[row][c] -= lr * k * fd[r].hn[j][V[c]];
        }
        M[row][nV + nA] = dk;
        M[row][n] = -F;
        res = std::max(res, std::fabs(F));
      }
      // last row: sum lambda = 1
      {
        double F = -1;
        for (int r = 0; r < nA; ++r) {
          M[n - 1][nV + r] = 1;
          F += lam[A[r]];
        }
        M[n - 1][n] = -F;
        res = std::max(res, std::fabs(F));
      }
      if (res < kKktResidual * quality_unit(k)) {
        ok = true;
        break;
      }
      if (!gauss_solve(n, M)) return false;
      double step = 0;
      for (int c = 0; c < nV; ++c) {
        s[V[c]] += M[c][n];
        step = std::max(step, std::fabs(M[c][n]));
      }
      for (int r = 0; r < nA; ++r) lam[A[r]] += M[nV + r][n];
      k += M[nV + nA][n];
      if (!std::isfinite(k) || step > 10) return false;
      if (step < kKktStep && it > 0) {
        ok = true;
        break;
      }
    }
    if (!ok) return false;
    // Check the guess; adjust it once per round.
    bool changed = false;
    for (int c = 0; c < nV; ++c) {
      const int j = V[c];
      if (s[j] < box.lo[j]) {
        bound[j] = -1;
        changed = true;
      } else if (s[j] > box.hi[j]) {
        bound[j] = 1;
        changed = true;
      }
    }
    for (int r = 0; r < nA; ++r)
      if (lam[A[r]] < 0 && nA > 1) {
        active[A[r]] = false;
        changed = true;
      }
    for (int i = 0; i < 4; ++i)
      if (!active[i] && facet_value(p, i, s) < k) {
        active[i] = true;
        changed = true;
      }
    for (int j = 0; j < 4; ++j) {
      if (!bound[j]) continue;
      double d = 0;
      for (int r = 0; r < nA; ++r) {
        const FacetDiff f = facet_diff(p, A[r], s);
        d += lam[A[r]] * (f.dnum[j] - k * f.dn[j]);
      }
      if ((bound[j] < 0 && d > 0) || (bound[j] > 0 && d < 0)) {
        bound[j] = 0;
        changed = true;
      }
    }
    for (int i = 0; i < 4; ++i) dual.lambda[i] = active[i] ? std::max(lam[i], 0.0) : 0.0;
    if (!changed) {
      for (int i = 0; i < 4; ++i) {
        const double nx = p.Nx[i](s), ny = p.Ny[i](s), nz = p.Nz[i];
        const double nn = std::sqrt(nx * nx + ny * ny + nz * nz);
        dual.v[i] = {nx / nn, ny / nn, nz / nn};
      }
      return true;
    }
    for (int j = 0; j < 4; ++j) s[j] = std::min(std::max(s[j], box.lo[j]), box.hi[j]);
  }
  return false;
}


namespace {
SolveResult solve_core(const Problem& p, const Box& box, const SolveOptions& o) {
  SolveResult res;
  Barrier bar(p, box);
  // Start: the box centre, except that two fingers on one edge must not coincide
  // (their facets degenerate there); try both orders and keep the better start.
  {
    Vec4 base;
    for (int j = 0; j < 4; ++j) base[j] = 0.5 * (box.lo[j] + box.hi[j]);
    int pairs[3], np = 0;
    for (int j = 0; j + 1 < 4; ++j)
      if (p.as.edges[j] == p.as.edges[j + 1]) pairs[np++] = j;
    double bestq = -kInf;
    for (int m = 0; m < (1 << np); ++m) {
      Vec4 s = base;
      for (int r = 0; r < np; ++r) {
        const int j = pairs[r];
        const double f0 = (m >> r) & 1 ? 0.7 : 0.3;
        s[j] = box.lo[j] + f0 * (box.hi[j] - box.lo[j]);
        s[j + 1] = box.lo[j + 1] + (1 - f0) * (box.hi[j + 1] - box.lo[j + 1]);
      }
      const double q = quality(p, s);
      if (q > bestq || m == 0) {
        bestq = q;
        bar.x.s = s;
      }
    }
    res.lower = bestq;
    res.s = bar.x.s;
  }
  const bool refuting = o.prune_level > 0;
  bool fixed = refuting;  // the barrier level stays at prune_level
  bar.k = fixed ? o.prune_level : std::max(0.0, res.lower);
  bar.set_weights_here();
  bar.mu = 0.25;
  bar.reset_z();
  bar.x.z -= std::max(1.0 - bar.mu, kZUlps * std::fabs(bar.x.z));

  auto restart_at_best = [&]() {
    bar.k = std::max(0.0, res.lower);
    bar.x.s = res.s;
    bar.set_weights_here();
    bar.reset_z();
  };
  // Records a dual; true when it refutes prune_level.
  auto record_dual = [&](const Dual& d) {
    Aff A, B;
    dual_affine(p, d, A, B);
    const double ub = dual_upper_bound(A, B, box);
    if (ub < res.upper) {
      res.upper = ub;
      res.dual = d;
    }
    if (!refuting) return false;
    const double ph = dual_phi(A, B, box, o.prune_level);
    if (ph < -o.refute_margin || (o.refute_margin == 0 && ub < o.prune_level)) {
      res.dual = d;
      return true;
    }
    return false;
  };
  auto done = [&]() { return res.upper - res.lower <= o.rel_tol * std::max(res.lower, kTinyLower); };
  // The start's own multipliers first: far below the level (most problems a certificate or
  // a round's leaves meet) they refute it before any Newton step.
  if (refuting && record_dual(bar.dual())) {
    res.pruned = true;
    return res;
  }

  for (int step = 0; step < o.max_steps; ++step) {
    const double dec = bar.newton(false);
    res.steps = step + 1;
    if (dec < 0) break;
    const bool centred = dec < 0.1;
    if (!centred && bar.newton(true) < 0) break;
    if (centred) {
      // Near the central point the free-coordinate gradients of the Lagrangian
      // are O(sqrt(mu * decrement)); a few quadratically convergent steps make
      // them O(mu), which is what makes the dual bound tight.
      for (int extra = 0; extra < 4; ++extra) {
        const double d2 = bar.newton(true);
        if (d2 < kCentredDecrement) break;
      }
    }
    const double q = quality(p, bar.x.s);
    if (q > res.lower) {
      res.lower = q;
      res.s = bar.x.s;
    }
    if (centred || step % 4 == 0) {
      if (record_dual(bar.dual())) {
        res.pruned = true;
        return res;
      }
    }
    if (res.upper <= 0) return res;  // no closure with this pattern in the box
    if (fixed && res.lower > o.prune_level) {  // not refutable: optimise instead
      if (o.refute_only) return res;
      fixed = false;
      restart_at_best();
      continue;
    }
    if (!fixed && done()) {
      res.converged = true;
      return res;
    }
    if (!centred) continue;
    if (bar.mu <= kEndGameMu * quality_unit(bar.k) && res.lower > 0) {
      // End game: the best multipliers for the normals at the best point (or, when
      // refuting, at the barrier point), at the level to be certified. This closes
      // problems whose KKT multipliers are not unique, where the polish fails.
      const double lev = fixed ? o.prune_level : res.lower * (1 + 0.5 * o.rel_tol);
      Dual d;
      const double ph = lp_dual(p, box, fixed ? bar.x.s : res.s, lev, &d);
      if (ph < 0) {
        Aff A, B;
        dual_affine(p, d, A, B);
        if (dual_phi(A, B, box, lev) < 0) {
          if (lev < res.upper) {
            res.upper = lev;
            res.dual = d;
          }
          if (refuting && dual_phi(A, B, box, o.prune_level) < -o.refute_margin) {
            res.dual = d;
            res.pruned = true;
            return res;
          }
          if (!fixed && done()) {
            res.converged = true;
            return res;
          }
        }
      }
    }
    if (!fixed && bar.mu <= kPolishMu * quality_unit(bar.k)) {
      // Active-set guess from the barrier point, then Newton on the KKT system.
      Dual d = bar.dual();
      std::array<bool, 4> act;
      std::array<int, 4> bnd;
      const double qs = quality(p, bar.x.s);
      for (int i = 0; i < 4; ++i)
        act[i] = d.lambda[i] > kActiveMultiplier || facet_value(p, i, bar.x.s) <= qs * (1 + kActiveRelative);
      for (int j = 0; j < 4; ++j) {
        const double wdt = box.hi[j] - box.lo[j], tol = std::max(kAtBoundFloor, 30 * bar.mu / quality_unit(bar.k)) * wdt;
        bnd[j] = bar.x.s[j] - box.lo[j] < tol ? -1 : (box.hi[j] - bar.x.s[j] < tol ? 1 : 0);
      }
      Vec4 s = bar.x.s;
      double k = qs;
      if (polish(p, box, s, d, k, act, bnd)) {
        const double qp = quality(p, s);
        if (qp > res.lower) {
          res.lower = qp;
          res.s = s;
        }
        if (record_dual(d)) {
          res.pruned = true;
          return res;
        }
        if (done()) {
          res.converged = true;
          return res;
        }
      }
    }
    if (!fixed && res.lower > bar.k && bar.x.z > 0) {
      // Dinkelbach step: move the level up to the best primal value.
      restart_at_best();
    } else {
      bar.mu *= 0.1;
      if (fixed && !o.refute_only && bar.mu < kUndecidedMu * quality_unit(bar.k)) {  // undecided near the level: optimise instead
        fixed = false;
        restart_at_best();
      }
      if (bar.mu < kStopMu * quality_unit(bar.k)) break;
    }
  }
  return res;
}

// The problem's numerators and levels are scaled by a power of two (exact) below
// kRescaleBelow, the results scaled back; the dual (lambda, v) is invariant. The scale:
// the largest of the prune level and the box centre's facet values and their changes
// across the box (a facet whose value is or becomes far larger than the level keeps the
// problem unscaled: its barrier and the box's stay balanced).
int scale_exponent(const Problem& p, const Box& box, const SolveOptions& o) {
  Vec4 mid;
  for (int j = 0; j < 4; ++j) mid[j] = 0.5 * (box.lo[j] + box.hi[j]);
  double typical = std::max(o.prune_level, 0.0);
  for (int i = 0; i < 4; ++i) {
    const double nn = facet_norm(p, i, mid);
    typical = std::max(typical, std::fabs(p.num[i](mid)) / nn);
    for (int j = 0; j < 4; ++j) typical = std::max(typical, std::fabs(p.num[i].g[j]) * (box.hi[j] - box.lo[j]) / nn);
  }
  if (!(typical > 0) || !std::isfinite(typical) || typical >= kRescaleBelow) return 0;
  return std::ilogb(typical);
}

SolveResult solve_scaled(const Problem& p, const Box& box, const SolveOptions& o);

}  // namespace

SolveResult solve(const Problem& p, const Box& box, const SolveOptions& o) {
  const int e = scale_exponent(p, box, o);
  if (e == 0) return solve_scaled(p, box, o);
  Problem q = p;
  for (Aff& a : q.num) {
    a.c = std::ldexp(a.c, -e);
    for (double& g : a.g) g = std::ldexp(g, -e);
  }
  SolveOptions so = o;
  if (so.prune_level > 0) so.prune_level = std::ldexp(so.prune_level, -e);
  so.refute_margin = std::ldexp(so.refute_margin, -e);
  SolveResult r = solve_scaled(q, box, so);
  r.lower = std::ldexp(r.lower, e);
  r.upper = std::ldexp(r.upper, e);
  return r;
}

namespace {

SolveResult solve_scaled(const Problem& p, const Box& box, const SolveOptions& o) {
  SolveResult r = solve_core(p, box, o);
  if (r.pruned || r.converged || !(r.lower > 0) || o.prune_level > 0) return r;
  // The polish fails on degenerate problems (e.g. a constant facet of two fingers
  // on one edge); then refute a level just above the best value at a fixed level,
  // where the minimax multipliers exist whenever the level is above the optimum.
  for (double rel : {o.rel_tol, 30 * o.rel_tol}) {
    SolveOptions ro = o;
    ro.prune_level = r.lower * (1 + rel);
    ro.refute_margin = 0;
    ro.refute_only = true;
    SolveResult q = solve_core(p, box, ro);
    r.steps += q.steps;
    if (q.lower > r.lower) {
      r.lower = q.lower;
      r.s = q.s;
    }
    if (q.pruned) {
      r.upper = std::min(r.upper, std::max(ro.prune_level, q.upper));
      r.dual = q.dual;
      r.converged = r.upper - r.lower <= 30 * o.rel_tol * r.lower;
      return r;
    }
  }
  return r;
}

}  // namespace

}  // namespace grasp::optimizer::mw
