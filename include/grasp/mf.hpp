// The M_f machinery's public interface (owned by grasp_complex, namespace
// grasp::complex): affine functions of the finger parameters, the polygon's M_f
// data, the four power diagrams, the cell complex C of one assignment and sign
// pattern with its skeleton, and the equal-ratio set of the paper's §3 conjecture
// (MATH.md §3, §6, §8; docs/MF.md). Exact numbers are GMP rationals; the float
// members are labelled as such.
#pragma once

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <cstddef>
#include <string>
#include <vector>

#include "grasp/algebraic.hpp"
#include "grasp/assignment.hpp"
#include "grasp/grasp.hpp"
#include "grasp/number.hpp"
#include "grasp/polygon.hpp"

namespace grasp::complex {

// ---- affine functions -------------------------------------------------------------
// Affine functions of the four finger parameters s = (s_0..s_3):
// f(s) = c[0] s_0 + c[1] s_1 + c[2] s_2 + c[3] s_3 + c[4].
// Used with T = double (searches) and T = Rational (exact work).
template <class T>
struct Aff {
  std::array<T, 5> c{};  // c[0..3]: coefficients of s_0..s_3, c[4]: constant

  static Aff constant(const T& v) {
    Aff a;
    a.c[4] = v;
    return a;
  }
  static Aff variable(int j, const T& coef, const T& cst) {
    Aff a;
    a.c[j] = coef;
    a.c[4] = cst;
    return a;
  }
  bool is_constant() const { return c[0] == 0 && c[1] == 0 && c[2] == 0 && c[3] == 0; }
  template <class S>
  T operator()(const S& s) const {
    T v = c[4];
    for (int j = 0; j < 4; ++j) v += c[j] * s[j];
    return v;
  }
  Aff& operator+=(const Aff& o) {
    for (int k = 0; k < 5; ++k) c[k] += o.c[k];
    return *this;
  }
  Aff& operator-=(const Aff& o) {
    for (int k = 0; k < 5; ++k) c[k] -= o.c[k];
    return *this;
  }
  Aff& operator*=(const T& t) {
    for (int k = 0; k < 5; ++k) c[k] *= t;
    return *this;
  }
  friend Aff operator+(Aff a, const Aff& b) { return a += b; }
  friend Aff operator-(Aff a, const Aff& b) { return a -= b; }
  friend Aff operator*(Aff a, const T& t) { return a *= t; }
  friend Aff operator*(const T& t, Aff a) { return a *= t; }
  Aff operator-() const {
    Aff a = *this;
    for (int k = 0; k < 5; ++k) a.c[k] = -a.c[k];
    return a;
  }
  // Maximum over the box [lo, hi] (per coordinate).
  template <class S>
  T max_over_box(const S& lo, const S& hi) const {
    T v = c[4];
    for (int j = 0; j < 4; ++j) v += c[j] > 0 ? c[j] * hi[j] : c[j] * lo[j];
    return v;
  }
};

// Product of two affine functions of which at least one is constant (the only
// products that occur in the wrench determinants: each s_j enters one row only).
template <class T>
Aff<T> mul(const Aff<T>& a, const Aff<T>& b) {
  if (a.is_constant()) return b * a.c[4];
  assert(b.is_constant());
  return a * b.c[4];
}

template <class T>
using AffVec = std::array<Aff<T>, 3>;

template <class T>
AffVec<T> cross(const AffVec<T>& a, const AffVec<T>& b) {
  return {mul(a[1], b[2]) - mul(a[2], b[1]), mul(a[2], b[0]) - mul(a[0], b[2]), mul(a[0], b[1]) - mul(a[1], b[0])};
}

template <class T>
Aff<T> dot(const AffVec<T>& a, const AffVec<T>& b) {
  return mul(a[0], b[0]) + mul(a[1], b[1]) + mul(a[2], b[2]);
}

template <class T, class V>
Aff<T> dot_const(const AffVec<T>& a, const V& w) {
  return a[0] * T(w[0]) + a[1] * T(w[1]) + a[2] * T(w[2]);
}

// ---- the polygon's M_f data -------------------------------------------------------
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
  // per kWdBlock of wd (the last block may be short): the ranges of x, y, z and the largest
  // |x|, |y|, |z|, for bounds of u . wd over a block (level_feasible's scans skip blocks)
  static constexpr std::size_t kWdBlock = 16;
  std::vector<std::array<double, 9>> wd_blocks;  // (PointBox, below)
  std::vector<double> tau_lo, tau_hi;     // M/L at s = 0 and s = 1 (= rho t: torque times rho)
  double tau_plus = 0, tau_minus = 0;     // max_j tau_hi, -min_j tau_lo (both > 0)
  std::vector<double> adv_angle;          // sorted angles of the adversary forces -n_j
  std::vector<std::size_t> adv_edge;      // the edge of each sorted angle
};

// origin: the torque origin (nullptr: the centroid). Any origin gives the same M_f.
MfPolygon make_mf_polygon(const Polygon& P, const Point* origin = nullptr);
// MfPolygon::wd_blocks of these points (per kWdBlock: x, y, z ranges, |x|, |y|, |z| maxima).
std::vector<std::array<double, 9>> wd_block_bounds(const std::vector<std::array<double, 3>>& w);

// The box of a block of points (both M_f scans over the adversary wrenches skip blocks by
// it: this module's level test and the arc search's single test; docs/SEARCH.md, "Adversary
// blocks"): xlo, xhi, ylo, yhi, zlo, zhi and the largest |x|, |y|, |z|.
using PointBox = std::array<double, 9>;
constexpr PointBox kEmptyBox{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                             std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                             std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), 0, 0, 0};
inline void box_add(PointBox& b, const std::array<double, 3>& p) {
  for (int m = 0; m < 3; ++m)
    b[2 * m] = std::min(b[2 * m], p[m]), b[2 * m + 1] = std::max(b[2 * m + 1], p[m]), b[6 + m] = std::max(b[6 + m], std::fabs(p[m]));
}
// Room for the rounding of a box's bound and of each point's u . w as the scans compute it
// (each within 3 ulps of its sum of magnitudes; 32 ulps, 2^-53 each, allowed): decides only
// which blocks are computed, never a value.
constexpr double kBoxBoundRoom = 0x1p-48;
// At least u . w (as ((u0 w0 + u1 w1) + u2 w2) in doubles) for every point w of the box.
inline double box_bound(const PointBox& k, const std::array<double, 3>& u) {
  return u[0] * (u[0] >= 0 ? k[1] : k[0]) + u[1] * (u[1] >= 0 ? k[3] : k[2]) + u[2] * (u[2] >= 0 ? k[5] : k[4]) +
         kBoxBoundRoom * (std::fabs(u[0]) * k[6] + std::fabs(u[1]) * k[7] + std::fabs(u[2]) * k[8]);
}


// ---- power diagrams ----------------------------------------------------------------
// 2-D power diagrams of the adversary sites, one per facet (MATH.md §8), built by
// CGAL's Regular_triangulation_2 over exact rationals (power_diagram_cgal.cpp is
// the only translation unit that includes CGAL for them).
//
// For facet i of an assignment and pattern, with H(s) = sgn_i K_xy,i(s) (a linear
// map of the three other fingers' parameters) and the constant C = sgn_i K_z,i,
//   g_iv(s) = H(s) . q_xy(v) + C q_tau(v),   q(v) = -r_v / L_v (the adversary wrench),
// so the vertex v maximising g_iv is the site whose power cell contains H(s): the
// sites are q_xy(v), the weights |q_xy(v)|^2 + 2 C q_tau(v) (the power distance
// |H - q_xy|^2 - weight is |H|^2 - 2 g_iv). Both ends of an edge share a site with
// different weights, so at least n of the 2n sites are hidden (empty cells).
struct PowerSite {
  std::size_t v = 0;            // adversary vertex 2j + e
  Rational x, y, weight;        // site q_xy and weight
  bool hidden = false;          // empty power cell
  long duplicate_of = -1;       // same weighted point as an earlier site (shares its cell)
  std::vector<std::size_t> neighbours;  // sites whose cells share an edge with this one
};

struct PowerDiagram {
  int dimension = -1;  // of the regular triangulation of the visible sites
  std::vector<PowerSite> sites;
  std::size_t hidden_count() const {
    std::size_t h = 0;
    for (const auto& s : sites) h += s.hidden || s.duplicate_of >= 0;
    return h;
  }
};

// sites[k] = (x, y, weight); the result's sites are in the same order (v = k).
PowerDiagram build_power_diagram(const std::vector<std::array<Rational, 3>>& sites);

// ---- the cell complex ---------------------------------------------------------------
// The cell complex C of one assignment and sign pattern (paper §3, MATH.md §8),
// in s-space: the common refinement of the four facets' power-diagram prisms,
// cut by the force-closure polytope P = { s in [0,1]^4 : sgn_i det'_i(s) >= 0 }.
//
// Exactness: on a rational-normal polygon every constraint, vertex and interior
// point is exact. On any other polygon P is exact (det'_i is rational) and the
// walls are exact for the surrogate lengths L~ of mf_data.hpp (|L~ - L| <= 2^-50 L).
using Q4 = std::array<Rational, 4>;

enum class HKind { BoxLower, BoxUpper, Closure, Wall };
const char* hkind_name(HKind k);

// f(s) >= 0
struct HalfSpace {
  Aff<Rational> f;
  HKind kind = HKind::Wall;
  int index = 0;             // box: finger j; closure: facet i; wall: facet i
  std::size_t v = 0, w = 0;  // wall: g_iv - g_iw >= 0
};

struct Cell {
  std::array<std::size_t, 4> label{};  // (q_alpha, q_beta, q_gamma, q_delta): the maximising vertex per facet
  std::vector<HalfSpace> H;            // box, closure, and the walls of the four prisms
  Q4 interior{};                       // an exact interior point
  Rational depth;                      // its LP depth (normalised rows)
  // with faces:
  std::vector<int> facets;             // indices into H of the irredundant constraints
  std::vector<std::size_t> vertices;   // global vertex ids
  std::vector<std::size_t> neighbours; // cells sharing a 3-face
};

struct Face {
  int dim = 0;
  std::vector<std::size_t> vertices;  // global ids, sorted
  std::vector<std::size_t> cells;     // incident cells
};

struct FacetDiagram {
  int facet = 0;
  int sign = 0;                        // sgn_i
  Rational C;                          // sgn_i K_z,i
  std::array<Aff<Rational>, 2> H;      // H(s) = sgn_i K_xy,i(s)
  PowerDiagram pd;
  // Sites whose function g_iv(s) equals an earlier visible site's identically (this
  // happens when H(s) has a one-dimensional image, e.g. two fingers of the facet on
  // one edge and C = 0): the earlier site represents both; -1 otherwise.
  std::vector<long> same_as;
  std::vector<std::size_t> meets_P;    // sites whose prism meets the interior of P
};

struct ComplexOptions {
  bool faces = true;  // vertices, face lattice, adjacency (DD per cell)
};

struct CellComplex {
  Assignment A;
  int sigma = 0;
  bool exact = false;  // rational-normal polygon
  std::array<FacetDiagram, 4> diagrams;
  std::vector<HalfSpace> P;          // box + closure
  bool P_empty = true;
  Q4 P_interior{};
  std::vector<Q4> P_vertices;        // with faces
  std::vector<Cell> cells;
  std::vector<Q4> vertices;          // global vertices (with faces)
  std::vector<Face> faces;           // every face of dimension 0..3 (with faces)
  std::array<std::size_t, 5> f{};    // f-vector: faces per dimension, f[4] = cells
  long euler = 0;                    // f0 - f1 + f2 - f3 + f4 (1 for a non-empty complex)
  std::size_t lps = 0;               // LPs solved while refining
};

CellComplex build_complex(const MfPolygon& M, const Assignment& A, int sigma, const ComplexOptions& o = {});

// The complex as `grasp mf-complex --json` prints it: the four power diagrams, the
// cells with exact H-representations and interior points, and (faces) the vertices,
// adjacency and skeleton; exact rationals as "p/q" strings, an "exactness" key.
nlohmann::ordered_json complex_json(const Polygon& P, const CellComplex& X, bool faces);

// Exact interior test of { s : f(s) >= 0 for all f } (box included): a point and
// its depth when the interior is non-empty.
bool interior_point(const std::vector<Aff<Rational>>& H, Q4& point, Rational& depth, std::size_t* lps = nullptr);

// Vertices of { s in [0,1]^4 : f(s) >= 0 } with their tight sets (double description).
struct DDVertex {
  Q4 x;
  std::vector<int> tight;  // indices into H (after the 8 box constraints, which come first: see dd_vertices)
};
// H must start with the 8 box constraints s_0 >= 0, 1 - s_0 >= 0, s_1 >= 0, ...
std::vector<DDVertex> dd_vertices(const std::vector<Aff<Rational>>& H);

// The box constraints in the order dd_vertices expects.
std::vector<HalfSpace> box_halfspaces();

// ---- the equal-ratio set ------------------------------------------------------------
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
  // (decided exactly, issue 10; s_lo, s_hi and the samples are floats of the exact
  // end points, where the line leaves the cell).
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
