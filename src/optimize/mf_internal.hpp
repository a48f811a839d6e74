// Internal interface of the M_f optimizers (issue 4), for the methods, the
// theory checks (grasp mf-theorems) and the tests. Not a public header.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "complex/glfp.hpp"
#include "complex/mf_data.hpp"
#include "complex/parametric.hpp"
#include "grasp/double_interval.hpp"
#include "grasp/optimize.hpp"

namespace grasp::optimizer {

// One assignment and pattern solved by the float GLFP.
struct MfCandidate {
  Assignment A;
  int sigma = 0;
  double value = 0;
  std::array<double, 4> s{};
  std::array<int, 5> basis{};
};

// The exact optimum of one assignment and pattern (rational-normal polygons).
struct MfExact {
  bool ok = false;
  Assignment A;
  int sigma = 0;
  complex::ParamOutcome param;  // root, basis, point, active constraints (row = i * 2n + v)
};

struct MfGlobalDetail {
  OptimizeResult result;
  std::vector<MfCandidate> candidates;  // within kMfNearTie (mf_common.hpp, relative) of the best float value
  bool exact = false;                   // the optimum is known exactly (result.has_algebraic)
  MfExact optimum;                      // when exact
};

// The global M_f optimizer. origin: the torque origin for the wrench data
// (nullptr: the centroid; M_f does not depend on it, which the tests check).
MfGlobalDetail mf_global_detail(const Polygon& P, const OptimizeOptions& o, const Point* origin = nullptr);

// The exact optimum of one assignment and pattern from a float solution.
MfExact mf_exact_optimum(const complex::MfPolygon& M, const MfCandidate& c);

// Fills result.has_algebraic / algebraic_coeffs / iso_lo / iso_hi from a root.
void set_algebraic(OptimizeResult& r, const complex::Algebraic& root);

// The facet data of an M_f proof leaf's interval check in double intervals: enclosures of
// the rationals of complex::facet_crosses (ab, bc, ca) and facet_dets, computed in double
// intervals from the rows' enclosures by the same expressions (no rationals: the exact
// data are built only where a leaf needs MPFI).
struct FacetsDI {
  std::array<std::array<std::array<DI, 5>, 3>, 4> ab, bc, ca;  // [facet][component][coefficient]
  std::array<std::array<DI, 5>, 4> det;
};
FacetsDI facets_di(const complex::MfPolygon& M, const Assignment& A);

// Certificate data (docs/CERTIFICATE.md, docs/MF.md) for the result's fingers.
void mf_certificates(const Polygon& P, const complex::MfPolygon& M, const OptimizeOptions& o, OptimizeResult& r);

// Theorems 5 and 6 at an exact optimum: where the optimum lies.
struct MfTheoryCheck {
  bool interior = false;             // no finger at a vertex (no box bound active)
  std::vector<int> fingers_at_vertices;
  std::array<std::vector<std::size_t>, 4> active_vertices;  // per facet: the active adversary vertices v
  int active_facet_count = 0;        // facets with an active row (ratio equal to the optimum)
  bool on_skeleton = false;          // some facet has two active sites at distinct places (a wall)
  bool theorem5_ok = false;          // interior => all four ratios equal
  bool theorem6_ok = false;          // on the boundary of P or on the skeleton of C
  std::string text;
};
MfTheoryCheck mf_theory_check(const complex::MfPolygon& M, const MfExact& e);

}  // namespace grasp::optimizer
