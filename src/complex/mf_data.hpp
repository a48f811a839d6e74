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

#include "complex/affine.hpp"
#include "grasp/grasp.hpp"
#include "grasp/optimize.hpp"
#include "grasp/polygon.hpp"

namespace grasp::complex {

inline const int kOthers[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};

// Polygon data. For a rational-normal polygon every quantity below is exact. For
// any other polygon `L` holds rational approximations L~ of the edge lengths
// (|L~ - L| <= 2^-50 L) and the rational data are exact for that surrogate
// (used where the complex must be built in exact arithmetic); the floats are
// always the polygon's own.
struct MfPolygon {
  std::size_t n = 0;
  bool rational_normal = false;
  std::vector<Rational> L;       // per edge: exact length, or the surrogate L~
  std::vector<Row> R;            // per edge: (N.x, N.y, m0), m0 = cross(v_i - origin, N)
  std::vector<Rational> len2;    // per edge: L^2 (exact)
  std::vector<Row> vrow;         // 2n vertex rows r_v (exact)
  std::vector<std::array<Rational, 3>> w;  // r_v / L_v (exact or surrogate)
  std::vector<int> dir_class;    // edges with the same unit normal share a class
  // floats
  std::vector<std::array<double, 3>> Rd;
  std::vector<double> len2d, Ld, ux, uy;  // L^2, L, unit normal
  std::vector<std::array<double, 3>> wd;  // r_v / L_v
  std::vector<double> tau_lo, tau_hi;     // M/L at s = 0 and s = 1 (= rho t: torque times rho)
  double tau_plus = 0, tau_minus = 0;     // max_j tau_hi, -min_j tau_lo (both > 0)
  std::vector<double> adv_angle;          // sorted angles of the adversary forces -n_j
  std::vector<std::size_t> adv_edge;      // the edge of each sorted angle
};

// origin: the torque origin (nullptr: the centroid). Any origin gives the same M_f.
MfPolygon make_mf_polygon(const Polygon& P, const Point* origin = nullptr);

template <class T>
struct AssignData {
  Assignment A;
  std::array<Aff<T>, 4> det;             // det'_i(s)
  std::array<AffVec<T>, 4> K;            // K_i(s)
  std::array<std::vector<Aff<T>>, 4> Kw;  // K_i(s) . r_v / L_v, v = 0..2n-1
};

AssignData<double> build_double(const MfPolygon& M, const Assignment& A);
// with_kw = false leaves Kw empty (det and K only).
AssignData<Rational> build_exact(const MfPolygon& M, const Assignment& A, bool with_kw = true);

// The L-free parts of K_i: K_i = L_c ab + L_a bc + L_b ca (a < b < c the fingers
// other than i; L_x the length of finger x's edge).
struct FacetCross {
  int a = 0, b = 0, c = 0;
  AffVec<Rational> ab, bc, ca;
};
std::array<FacetCross, 4> facet_crosses(const MfPolygon& M, const Assignment& A);

inline int facet_sign(int sigma, int i) { return (i % 2) ? -sigma : sigma; }

// Patterns worth searching: both, except when two fingers share an edge (swapping
// them maps pattern + to pattern -, so + covers both).
std::vector<int> search_patterns(const Assignment& A);

// Float M_f at s for the pattern (0 when some A_i <= 0). G (optional) receives the
// four denominators max_v g_iv(s), A the four numerators.
double mf_value(const AssignData<double>& D, int sigma, const std::array<double, 4>& s,
                std::array<double, 4>* G = nullptr, std::array<double, 4>* Anum = nullptr);

// The cheap upper bounds of docs/MF.md (floats; valid for both patterns).
struct CheapBound {
  double force = 0;   // B_F: k (-n_j) in conv(n_e0..n_e3) for every edge j
  double torque = 0;  // B_T: the torque projection
  double value() const { return force < torque ? force : torque; }
};
CheapBound cheap_bound(const MfPolygon& M, const Assignment& A);

}  // namespace grasp::complex
