// Private (grasp_complex and its tests): the exact steps of trace_equal_ratio_set
// (curve.cpp) that decide the topology of the equal-ratio set, exposed so that tests
// can feed them near-degenerate data directly (issue 10). No float decides any of them.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "grasp/mf.hpp"

namespace grasp::complex::detail {

// A point (k, s) of the set, exactly: k algebraic, s_j = num_j(k) / den(k).
// den(k) == 0 means "not a finite point" (never equal to anything).
struct ExactPoint {
  Algebraic k;
  std::array<Poly, 4> num;
  Poly den;
};

// Exact equality of two points: k equal (exact comparison of algebraic numbers) and
// num_j den' - num'_j den vanishing at k for j = 0..3 (exact sign at an algebraic
// number). Decides (exactly): arc ends that are one point of the set.
bool same_point(const ExactPoint& p, const ExactPoint& q);

// The four equal-ratio equations of a cell, row i: (a_i + k b_i) . (s, 1) = 0.
struct CellSystem {
  std::array<Aff<Rational>, 4> a, b;
};

// The part inside the closed polyhedron {h.f >= 0 for h in H} of the solution line of
// the system at k = r, where M(r) has rank 3 and the system is consistent (at a root of
// gcd(D, N_0..N_3) both hold when the rank is 3: the five maximal minors of the
// augmented matrix vanish). The line is s_f = t, s_c = (Nc_c(k) - t Pc_c(k)) / m(k)
// (Cramer on a 3x3 minor m with m(r) != 0, exactly). Every decision is exact: r > 0,
// the rank (some 3x3 minor non-zero at r), a constraint parallel to the line and the
// line outside it, the binding bound at each end (comparisons of -H0/Hn at r), and
// non-emptiness (t_lo < t_hi strictly; a single point is not a segment).
struct ConstantKSegment {
  ExactPoint lo, hi;                 // the ends, exactly
  std::string end_lo, end_hi;        // the kinds of the binding constraints
  double k = 0;                      // float of r
  std::array<double, 4> s_lo{}, s_hi{};  // floats of the ends (picture)
  std::array<double, 4> sp{}, nd{};  // float line s = sp + t nd (picture)
  double t_lo = 0, t_hi = 0;         // floats of the end parameters (picture)
};
std::optional<ConstantKSegment> constant_k_segment(const CellSystem& S, const std::vector<HalfSpace>& H,
                                                   const Algebraic& r);

}  // namespace grasp::complex::detail
