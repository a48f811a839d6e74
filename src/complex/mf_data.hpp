// The M_f problem in the rational row form of include/grasp/grasp.hpp, for one
// polygon and one edge assignment (MATH.md §3, §6, §8).
//
// For an assignment (edges e_0..e_3) and a sign pattern sigma, facet i (opposite
// finger i) with sgn_i = sigma (-1)^i has
//   A_i(s)    = sgn_i det'_i(s)                 (affine; > 0 on the closure region)
//   g_iv(s)   = -sgn_i K_i(s) . r_v / L_v        (affine; v = 2j + e the 2n vertex rows)
//   M_f(s)    = min_i A_i(s) / max_v g_iv(s)
// and the level-k constraints are f_iv(s; k) = sgn_i (det'_i(s) + k Kw_iv(s)) >= 0 with
// Kw_iv = K_i . r_v / L_v. rho never appears: M_f is rho-free (MATH.md §5).
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "grasp/grasp.hpp"
#include "grasp/assignment.hpp"
#include "grasp/mf.hpp"
#include "grasp/polygon.hpp"

namespace grasp::complex {

template <class T>
struct AssignData {
  Assignment A;
  std::array<Aff<T>, 4> det;             // det'_i(s)
  std::array<AffVec<T>, 4> K;            // K_i(s)
  std::array<std::vector<Aff<T>>, 4> Kw;  // K_i(s) . r_v / L_v, v = 0..2n-1
};

AssignData<double> build_double(const MfPolygon& M, const Assignment& A);
// The same into D, reusing its storage (for callers that build many in a row);
// with_kw = false leaves D.Kw unfilled (sized, stale) until fill_kw(M, D).
void build_double(const MfPolygon& M, const Assignment& A, AssignData<double>& D, bool with_kw = true);
void fill_kw(const MfPolygon& M, AssignData<double>& D);
// One Kw_iv = K_i . w_v (fill_kw's doubles, also what the level test builds on demand).
inline Aff<double> kw_of(const AffVec<double>& K, const std::array<double, 3>& w) {
  Aff<double> o;
  for (int c = 0; c < 5; ++c) o.c[c] = K[0].c[c] * w[0] + K[1].c[c] * w[1] + K[2].c[c] * w[2];
  return o;
}
// with_kw = false leaves Kw empty (det and K only).
AssignData<Rational> build_exact(const MfPolygon& M, const Assignment& A, bool with_kw = true);

// The L-free parts of K_i: K_i = L_c ab + L_a bc + L_b ca (a < b < c the fingers
// other than i; L_x the length of finger x's edge).
struct FacetCross {
  int a = 0, b = 0, c = 0;
  AffVec<Rational> ab, bc, ca;
};
std::array<FacetCross, 4> facet_crosses(const MfPolygon& M, const Assignment& A);
// det'_i(s) alone (exact, no edge length involved): build_exact's det without its K.
std::array<Aff<Rational>, 4> facet_dets(const MfPolygon& M, const Assignment& A);

inline int facet_sign(int sigma, int i) { return (i % 2) ? -sigma : sigma; }

// Patterns worth searching: both, except when two fingers share an edge (swapping
// them maps pattern + to pattern -, so + covers both).
std::vector<int> search_patterns(const Assignment& A);

// Float M_f at s for the pattern (0 when some A_i <= 0). G (optional) receives the
// four denominators max_v g_iv(s), A the four numerators.
double mf_value(const AssignData<double>& D, int sigma, const std::array<double, 4>& s,
                std::array<double, 4>* G = nullptr, std::array<double, 4>* Anum = nullptr);

// The largest mf_value over the 16 corners of the box (s_j in {0, 1}): the same doubles
// as 16 calls of mf_value (at a corner each affine value is a sum of coefficients, added
// in mf_value's order), in one pass over the rows.
double mf_corner_best(const AssignData<double>& D, int sigma);

// The cheap upper bounds of docs/MF.md (floats; valid for both patterns).
struct CheapBound {
  double force = 0;   // B_F: k (-n_j) in conv(n_e0..n_e3) for every edge j
  double torque = 0;  // B_T: the torque projection
  double value() const { return force < torque ? force : torque; }
};
CheapBound cheap_bound(const MfPolygon& M, const Assignment& A);

}  // namespace grasp::complex
