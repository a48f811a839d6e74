// Fingers, wrenches, the exact force-closure predicate and the quality of a grasp
// under M_w and M_f (MATH.md §1-§4).
//
// Notation. A finger f_j on edge e has the rational row r_j = (N.x, N.y, M_j) with
// N the unnormalised inward normal and M_j = cross(p_j - c, N); its unit-force
// wrench is w_j = diag(1, 1, 1/rho) r_j / L_e. For facet i (the three fingers
// other than i, in increasing order a < b < c):
//   det'_i = det(r_a, r_b, r_c)                    (rational)
//   D_i    = det'_i / (rho L_a L_b L_c)            (the facet's plane offset)
//   K_i    = L_c r_a x r_b + L_a r_b x r_c + L_b r_c x r_a
//   N_i    = diag(1/rho, 1/rho, 1) K_i / (L_a L_b L_c)   (the facet normal)
// so that the M_w facet distance is |det'_i| / sqrt(K_x^2 + K_y^2 + rho^2 K_z^2)
// and the M_f facet ratio is |det'_i| / max_v(-sgn(det'_i) K_i . r_v / L_v) over the
// 2n vertex rows r_v (rho cancels).
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "grasp/interval.hpp"
#include "grasp/number.hpp"
#include "grasp/polygon.hpp"

namespace grasp {

struct Finger {
  std::size_t edge = 0;
  Rational s;  // in [0, 1]
};
using Grasp = std::array<Finger, 4>;

// Parses "i:s" (i an edge index, s a decimal or p/q in [0, 1]); throws InputError.
Finger parse_finger(const std::string& spec, const Polygon& poly);

using Row = std::array<Rational, 3>;
Row finger_row(const Polygon& poly, const Finger& f);
// Row of the vertex wrench of edge j at end e (0: s = 0, 1: s = 1): index v = 2j + e.
Row vertex_row(const Polygon& poly, std::size_t v);

// Float wrench (n.x, n.y, t) of a finger: for output and optimizer fast paths only.
std::array<double, 3> finger_wrench_double(const Polygon& poly, const Finger& f);

// Three-valued sign, CGAL style.
enum class Sign { Negative = -1, Zero = 0, Positive = 1 };
inline int to_int(Sign s) { return static_cast<int>(s); }

Rational det3(const Row& a, const Row& b, const Row& c);

// Sign of det(a, b, c) for rational rows: a double interval filter (certified by
// outward rounding) decides when it can, otherwise exact GMP arithmetic.
// *filtered, when given, tells whether the filter decided.
Sign det3_sign(const Row& a, const Row& b, const Row& c, bool* filtered = nullptr);

struct ClosureVerdict {
  std::array<Sign, 4> signs;  // signs of (-1)^i D_i
  bool force_closure = false; // all four equal and non-zero
  int sigma = 0;              // the common sign (the sign pattern) or 0
  int filtered = 0;           // how many of the four signs the float filter decided
};
ClosureVerdict force_closure(const std::array<Row, 4>& rows);
ClosureVerdict force_closure(const Polygon& poly, const Grasp& g);

// The naive floating-point closure test (doubles, no filter): for tests that show
// where it is wrong. Never used for a decision.
bool force_closure_naive_double(const Polygon& poly, const Grasp& g);

struct GraspQuality {
  Grasp fingers;
  std::array<Point, 4> points;
  std::array<Row, 4> rows;
  std::array<std::array<double, 3>, 4> wrenches;  // floats
  std::array<Rational, 4> det;                    // det'_i
  ClosureVerdict closure;
  unsigned long precision = kDefaultPrecision;

  // Facet values are meaningful only when closure.force_closure; otherwise M = 0.
  std::array<Interval, 4> mw_facet;  // enclosures of the facet distances
  Interval mw;                       // enclosure of M_w
  std::array<Interval, 4> mf_facet;  // enclosures of the M_f facet ratios
  Interval mf;                       // enclosure of M_f
  std::array<std::size_t, 4> mf_vertex{};  // vertex row index v = 2j+e limiting each facet

  // Exact values, present when `exact` (rational-normal polygon and force closure):
  bool exact = false;
  std::array<Rational, 4> mw_facet_sq;  // squared facet distances
  Rational mw_sq;                       // M_w^2
  std::array<Rational, 4> mf_facet_exact;
  Rational mf_exact;                    // M_f

  // Floats: the midpoints of the enclosures.
  double mw_double() const { return closure.force_closure ? mw.mid() : 0.0; }
  double mf_double() const { return closure.force_closure ? mf.mid() : 0.0; }
};

GraspQuality evaluate_grasp(const Polygon& poly, const Grasp& g,
                            unsigned long prec = kDefaultPrecision);

}  // namespace grasp
