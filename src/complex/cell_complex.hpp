// The cell complex C of one assignment and sign pattern (paper §3, MATH.md §8),
// in s-space: the common refinement of the four facets' power-diagram prisms,
// cut by the force-closure polytope P = { s in [0,1]^4 : sgn_i det'_i(s) >= 0 }.
//
// Exactness: on a rational-normal polygon every constraint, vertex and interior
// point is exact. On any other polygon P is exact (det'_i is rational) and the
// walls are exact for the surrogate lengths L~ of mf_data.hpp (|L~ - L| <= 2^-50 L).
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "complex/affine.hpp"
#include "complex/mf_data.hpp"
#include "complex/power_diagram.hpp"

namespace grasp::complex {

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

}  // namespace grasp::complex
