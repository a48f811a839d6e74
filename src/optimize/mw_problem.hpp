// Shared machinery of the M_w optimizers (issue 3): the facet data of one edge
// assignment and sign pattern as affine functions of the finger parameters s, the
// cheap upper bounds of MATH.md §7, Lagrangian (dual) upper bounds, and the
// per-assignment solver used by --method global. Floats only: every reported grasp
// is re-evaluated exactly by the kernel, every certificate leaf is verified in MPFI
// (mw_certificate.cpp).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "grasp/optimize.hpp"
#include "optimize/fast_eval.hpp"

namespace grasp::optimizer::mw {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Float tolerances of the M_w search shared by mw_problem.cpp and mw_paper.cpp (issue 10).
// May decide (floats, classification only): that a facet's value is tied with the
// quality (relative), for the paper's type and hypotheses; a wrong decision changes the
// reported type, never a quality value or a certificate.
constexpr double kMwTieRelative = 1e-9;
// May decide (floats, classification only): which grasps count as optimal when the
// most tied one is sought (quality >= target (1 - kMwTargetRelative)).
constexpr double kMwTargetRelative = 1e-12;
// May decide (floats, search only): that a pivot is zero (the system singular); a wrong
// decision drops one Newton or vertex step of a float search.
constexpr double kSingularPivot = 1e-300;
// The default stopping accuracy of solve() (relative gap between the float primal and
// dual bounds); floats, search only: the exact finish and the certificate re-decide.
constexpr double kDefaultRelTol = 1e-13;
// Facet i is opposite finger i; its fingers in increasing order.
inline constexpr int kOthers[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};

using Vec4 = std::array<double, 4>;

// c + g . s
struct Aff {
  double c = 0;
  Vec4 g{};
  double operator()(const Vec4& s) const { return c + g[0] * s[0] + g[1] * s[1] + g[2] * s[2] + g[3] * s[3]; }
};

// A box of finger parameters s (lo_j < hi_j).
struct Box {
  Vec4 lo{0, 0, 0, 0}, hi{1, 1, 1, 1};
};

// Maximum of an affine function over a box, and the maximising vertex.
inline double aff_max(const Aff& a, const Box& b, Vec4* arg = nullptr) {
  double m = a.c;
  for (int j = 0; j < 4; ++j) {
    const double x = a.g[j] > 0 ? b.hi[j] : b.lo[j];
    m += a.g[j] * x;
    if (arg) (*arg)[j] = x;
  }
  return m;
}

// The cheap bounds of MATH.md §7 (pattern independent). force_plane_bound: the
// distance from the origin to the boundary of conv(n_0..n_3), 0 unless the normals
// positively span the plane. torque_bound: min(max_i u_i, -min_i l_i).
double force_plane_bound(const FastPolygon& F, const Assignment& a);
double torque_bound(const FastPolygon& F, const Assignment& a);
inline double cheap_bound(const FastPolygon& F, const Assignment& a) {
  return std::min(force_plane_bound(F, a), torque_bound(F, a));
}

// An assignment with its cheap bound, stored compactly (polygons of up to 65535 edges).
struct Candidate {
  double bound;
  std::array<std::uint16_t, 4> e;
  Assignment assignment() const { return Assignment{{e[0], e[1], e[2], e[3]}}; }
};

// The cheap bounds for many assignments: the normals' angles computed once per edge.
class CheapBounds {
 public:
  explicit CheapBounds(const FastPolygon& F);
  double operator()(const Assignment& a) const;
  // Every assignment with a positive bound, in decreasing bound order.
  std::vector<Candidate> sorted_candidates() const;

 private:
  const FastPolygon& F_;
  std::vector<double> angle_;
};

// One assignment and sign pattern sigma, in wrench space with t_j = l_j + s_j (u_j - l_j):
//   num_i(s) = sigma (-1)^i D_i(s)   (affine)
//   N_i(s)   = (Nx_i(s), Ny_i(s), Nz_i)   (x, y affine; z = n_a x n_b + n_b x n_c + n_c x n_a constant)
// The grasp is force closure with this pattern iff every num_i > 0, and then its
// M_w is min_i num_i / ||N_i||.
struct Problem {
  Assignment as;
  int sigma = 1;
  std::array<Aff, 4> num, Nx, Ny;
  Vec4 Nz{};
};
Problem make_problem(const FastPolygon& F, const Assignment& a, int sigma);

inline double facet_norm(const Problem& p, int i, const Vec4& s) {
  const double x = p.Nx[i](s), y = p.Ny[i](s);
  return std::sqrt(x * x + y * y + p.Nz[i] * p.Nz[i]);
}
// A facet whose normal vanishes (its three wrenches on one line: two fingers of one edge
// meeting) has no plane; its value is 0 (the hull is flat there), not 0 / 0 or +-inf.
inline double facet_value(const Problem& p, int i, const Vec4& s) {
  const double nn = facet_norm(p, i, s);
  return nn > 0 ? p.num[i](s) / nn : 0.0;
}
// min_i num_i / ||N_i||: the M_w of s when positive (closure with this pattern).
inline double quality(const Problem& p, const Vec4& s) {
  double m = kInf;
  for (int i = 0; i < 4; ++i) m = std::min(m, facet_value(p, i, s));
  return m;
}

// Lagrangian upper bound (MATH.md §7): weights lambda_i >= 0 and unit vectors v_i.
// Every s of quality >= k satisfies h_k(s) = sum_i lambda_i (num_i(s) - k v_i . N_i(s)) >= 0,
// and h_k = A - k B with A, B affine.
struct Dual {
  Vec4 lambda{};
  std::array<std::array<double, 3>, 4> v{};
};
void dual_affine(const Problem& p, const Dual& d, Aff& A, Aff& B);
// phi(k) = max over the box of h_k.
inline double dual_phi(const Aff& A, const Aff& B, const Box& box, double k) {
  Aff h;
  h.c = A.c - k * B.c;
  for (int j = 0; j < 4; ++j) h.g[j] = A.g[j] - k * B.g[j];
  return aff_max(h, box);
}
// The smallest k >= 0 with phi(k) <= 0 (phi is convex piecewise linear): an upper
// bound on the quality of every grasp in the box with this pattern. 0 when phi(0) < 0
// (no closure with this pattern in the box); +inf when phi stays positive.
double dual_upper_bound(const Aff& A, const Aff& B, const Box& box);

// The best weights for fixed v_i = N_i(s)/||N_i(s)|| at level k: lambda on the simplex
// minimising phi(k) (a small LP: phi is convex piecewise linear in lambda, so the
// minimum is at a vertex of the arrangement of lambda_i = 0 and of the planes where a
// box coordinate's coefficient vanishes; they are enumerated). Returns that phi(k).
// Tight at an optimum s whose multipliers are not unique (a singular KKT system).
double lp_dual(const Problem& p, const Box& box, const Vec4& s, double k, Dual* d);

// The per-assignment solver (--method global). The problem max_s min_i num_i/||N_i||
// over a box is quasi-concave (MATH.md §6); the solver is a Dinkelbach-type iteration
// whose inner problem max_{s,z} z s.t. w_i (num_i(s) - k ||N_i(s)||) >= z is concave
// and solved by a log-barrier Newton method. Every iterate gives a primal value (a
// grasp) and, from the barrier multipliers, a dual bound; the solver stops when
// they meet, or when the dual bound refutes the prune level.
struct SolveOptions {
  double prune_level = -1;  // > 0: stop as soon as phi(prune_level) < -refute_margin
  double refute_margin = 0;  // absolute
  bool refute_only = false;  // never switch from refuting to optimising
  double rel_tol = kDefaultRelTol;   // stop when upper - lower <= rel_tol * lower
  int max_steps = 400;
};
struct SolveResult {
  bool pruned = false;     // the dual refuted prune_level
  bool converged = false;  // upper - lower <= rel_tol * lower
  double lower = -kInf;    // best primal value, attained at s
  Vec4 s{};
  double upper = kInf;     // best dual upper bound (from `dual`)
  Dual dual;               // multipliers of the last refutation / best bound
  int steps = 0;
};
SolveResult solve(const Problem& p, const Box& box, const SolveOptions& o);

// The paper's type is the largest number of facets tied at the optimum over all
// optimal grasps (a triangle's optimum, for one, is not unique). mw_paper.cpp: the
// paper's hypotheses on one problem; among candidates of quality >= target (1 - kMwTargetRelative)
// the one with the most facets within kMwTieRelative of its quality wins (then the larger
// quality). Returns that number of facets and the grasp in *s, or 0.
int most_tied_optimum(const Problem& p, double target, Vec4* s);

// Whether an optimum s of value `best` may be one of many (then other optimal
// grasps may tie more facets): a single active facet, an active vertical facet (two
// equal normals among its fingers: its value does not depend on the torques), or a
// coordinate strictly inside the box along which no active facet changes. Otherwise
// the optimum is locally unique and its ties are the type.
bool maybe_degenerate(const Problem& p, const Vec4& s, double best);

// An optimised problem whose value came near the best: a candidate for ties.
struct NearOptimum {
  double value;
  Assignment a;
  int sigma;
  Vec4 s;
};

// The paper's type over the candidates within a relative `accuracy` of `best`: the
// most facets tied (within kMwTieRelative) at any of their optimal grasps, starting from `ties`
// (the incumbent's count). Sets *s and *a to the grasp that ties the most.
int most_tied_candidate(const FastPolygon& F, const std::vector<NearOptimum>& near, double best, double accuracy,
                        int ties, Vec4* s, Assignment* a);

// Gaussian elimination with partial pivoting on the n x n system [A | b] held in the
// first n rows (n <= R); the solution replaces column n. False when singular.
template <int R>
bool gauss_solve(int n, double (&A)[R][R + 1]) {
  for (int c = 0; c < n; ++c) {
    int piv = c;
    for (int r = c + 1; r < n; ++r)
      if (std::fabs(A[r][c]) > std::fabs(A[piv][c])) piv = r;
    if (!(std::fabs(A[piv][c]) > kSingularPivot)) return false;
    if (piv != c)
      for (int k = 0; k <= n; ++k) std::swap(A[c][k], A[piv][k]);
    for (int r = c + 1; r < n; ++r) {
      const double f = A[r][c] / A[c][c];
      if (f == 0) continue;
      for (int k = c; k <= n; ++k) A[r][k] -= f * A[c][k];
    }
  }
  for (int r = n - 1; r >= 0; --r) {
    double sum = A[r][n];
    for (int k = r + 1; k < n; ++k) sum -= A[r][k] * A[k][n];
    A[r][n] = sum / A[r][r];
    if (!std::isfinite(A[r][n])) return false;
  }
  return true;
}

}  // namespace grasp::optimizer::mw
