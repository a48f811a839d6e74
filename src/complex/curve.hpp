// The set { s in P : s_alpha = s_beta = s_gamma = s_delta } of the paper's §3
// conjecture, traced exactly cell by cell through the complex C.
//
// In a cell with labels (q_0..q_3) the four facet ratios are A_i / g_{i,q_i}; they
// all equal k iff  A_i(s) - k g_{i,q_i}(s) = 0  for i = 0..3: four linear equations
// in s whose coefficients are affine in k. So, where det M(k) != 0, the set is the
// rational curve s(k) = N(k) / D(k) (Cramer; N_j, D of degree <= 4), parametrised by
// the common value k itself; the cell keeps the k for which s(k) satisfies the
// cell's constraints: a finite union of intervals with algebraic end points
// (exact root isolation). A cell where det M(k) vanishes identically is reported
// as degenerate (the set may be of higher dimension there).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "complex/cell_complex.hpp"
#include "complex/upoly.hpp"

namespace grasp::complex {

struct CurveArc {
  std::size_t cell = 0;
  std::vector<std::size_t> also_in;  // other cells containing the same arc (it lies in their common wall)
  std::array<std::size_t, 4> label{};
  Poly D;
  std::array<Poly, 4> N;           // s_j(k) = N_j(k) / D(k)
  Algebraic k_lo, k_hi;            // the closed k-interval (k_lo may be the rational 0)
  bool isolated_point = false;     // k_lo == k_hi, a single point
  // A segment at one value k = k_lo = k_hi where M(k) drops rank but stays
  // consistent (the roots of gcd(D, N_0..N_3)): s runs along a line of solutions
  // (computed in floats; the end points are where the line leaves the cell).
  bool constant_k = false;
  double lo = 0, hi = 0;           // floats of the end points
  std::array<double, 4> s_lo{}, s_hi{};
  std::string end_lo, end_hi;      // what bounds the arc: "wall", "box", "closure", "k=0", "pole"
  std::vector<std::array<double, 5>> samples;  // (k, s_0..s_3)
};

struct DegenerateCell {
  std::size_t cell = 0;
  int rank = 0;               // generic rank of M(k)
  bool consistent = false;    // M(k) s = -b(k) solvable for generic k
  bool meets_cell = false;    // consistent and some sampled k has a solution in the cell: a piece of dimension >= 2
  std::vector<double> k_with_solutions;  // sampled k with a solution in the cell
};

struct Curve {
  std::vector<CurveArc> arcs;
  std::vector<DegenerateCell> degenerate_cells;  // det M(k) == 0 identically
  std::size_t duplicate_arcs = 0;               // arcs lying in a wall, found from both sides (merged)
  std::vector<int> component;                  // per arc
  int components = 0;
  int branch_points = 0;                       // end points shared by >= 3 arc ends
  int junctions = 0;                           // end points shared by exactly 2 arc ends
  int loose_ends = 0;                          // end points of a single arc
  double k_max = 0;                            // the largest common value on the set
  std::array<double, 4> s_at_max{};
};

// k_hint: an upper bound of the common value (e.g. the assignment optimum), for
// sampling degenerate cells.
Curve trace_equal_ratio_set(const MfPolygon& M, const CellComplex& X, int samples = 24, double k_hint = 1.0);

}  // namespace grasp::complex
