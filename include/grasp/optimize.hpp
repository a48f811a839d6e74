// The optimizers' public interface: one entry point, one result shape for both
// metrics and every method (issues 3 and 4), and the certificate data (issue 5).
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "grasp/assignment.hpp"
#include "grasp/grasp.hpp"
#include "grasp/number.hpp"
#include "grasp/polygon.hpp"

namespace grasp {

enum class Metric { W, F };
inline const char* metric_name(Metric m) { return m == Metric::W ? "w" : "f"; }

// The same, stored (for n = 100: 4.4 million assignments, 140 MB).
std::vector<Assignment> all_assignments(std::size_t n);

struct OptimizeOptions {
  Metric metric = Metric::W;
  std::string method = "global";  // w: discrete | paper | global;  f: discrete | global | complex
  int resolution = 50;            // discrete: K equally spaced boundary points (plus the vertices)
  double rel_accuracy = 1e-12;    // global: relative accuracy of the optimum
  unsigned long precision = kDefaultPrecision;  // bits for the enclosures
  std::string certificate_path;   // global methods: write the optimality certificate there
                                  // (format grasp-certificate-2, docs/CERTIFICATE.md); "" = none
  // M_w certificates: the relative gap epsilon / value asked for; 0 = the default
  // (1e-15, or 2^-100 when the optimum is known exactly). Wider gaps are cheaper.
  double gap = 0;
  // M_w (method global), rational-normal polygons: derive the optimum as an exact
  // algebraic number (issue 13, docs/MW.md; bounded work, beyond it the float optimum).
  // On by default (1.5-1.9x the float optimum with certificate, docs/PERFORMANCE.md);
  // no effect for M_f or on other polygons.
  bool exact_mw = true;
  unsigned threads = 1;            // global methods: worker threads (0: every core); results do not depend on it
  bool progress = false;          // a refreshing progress line on stderr (a terminal only) after ~2 s
  // When set and it becomes true, the global methods' arc search stops between subtrees
  // and single assignments and optimize() throws grasp::Cancelled (error.hpp).
  const std::atomic<bool>* cancel = nullptr;
};

struct OptimizeResult {
  Metric metric = Metric::W;
  std::string method;
  bool found = false;          // false only if no force-closure grasp exists at all
  Grasp fingers;               // exact rational positions
  GraspQuality quality;        // the kernel's exact/enclosed evaluation of `fingers`
  double value = 0;            // the optimum as a float (quality.mw / mf midpoint)
  Assignment assignment;       // the fingers' edges in canonical order
  int sign_pattern = 0;
  int type = 0;                // M_w: the paper's type 1-4 (number of active facets); 0 if n/a
  std::vector<int> active_facets;        // facets whose value equals the optimum
  std::vector<int> fingers_at_vertices;  // fingers with s = 0 or s = 1
  std::size_t assignments = 0, pruned = 0, evaluations = 0;
  std::size_t nodes = 0, rounds = 0;  // global methods: arc nodes visited, levels tried (docs/SEARCH.md)
  double seconds = 0;

  // Optional exact algebraic optimum (rational-normal polygons; M_f and, issue 13,
  // M_w): the root of sum_k coeffs[k] x^k in the isolating interval [iso_lo, iso_hi]
  // is the optimum itself. For M_w also M_w^2 (squared_*); `irreducible` tells
  // whether the polynomial was proven irreducible (else it is squarefree only).
  bool has_algebraic = false;
  std::vector<Integer> algebraic_coeffs;
  Rational iso_lo, iso_hi;
  bool has_squared = false;
  std::vector<Integer> squared_coeffs;
  Rational squared_lo, squared_hi;
  bool algebraic_irreducible = false;
  // M_w (method global), when has_algebraic is false: why (JSON quality_algebraic_missing):
  // "not requested (--exact)", "the polygon is not rational-normal", or the exact
  // derivation's failure, e.g. beyond its budget (the optimum is then the float one).
  std::string algebraic_missing;

  // The certificate written (OptimizeOptions::certificate_path): it proves that the
  // optimum over every grasp is < quality upper bound + cert_epsilon.
  Rational cert_epsilon;
  struct CertificateInfo {
    bool written = false;
    std::size_t bytes = 0, survivors = 0, direction_records = 0, proof_records = 0, nodes = 0;
  } certificate;
  double cert_gap = 0;  // achieved relative gap (hi + epsilon - lo) / lo, rounded up (a float)

  std::vector<std::string> notes;  // free-form remarks for the human output
};

// The float optimum of one assignment and sign pattern: the per-assignment solver
// of --method global (M_w: the quasi-concave solver; M_f: the generalized
// linear-fractional program), over the whole box [0,1]^4. A float search value,
// not a certified one; found = false when no grasp of the assignment is force
// closure with this pattern.
struct AssignmentOptimum {
  bool found = false;
  double value = 0;           // float
  std::array<double, 4> s{};  // float finger parameters, in the assignment's order
};
AssignmentOptimum optimize_assignment(const Polygon& poly, Metric metric, const Assignment& a, int sigma);

// The paper's Theorems 5 and 6 checked at the M_f optimum (grasp mf-theorems): the
// optimum lies on the boundary of P (a finger at a vertex) or on the skeleton of
// the cell complex C; if it is interior, all four facet ratios are equal. The
// active set is exact for the polygon when it is rational-normal, otherwise for the
// surrogate data (edge lengths rounded within 2^-50, docs/MF.md).
struct MfTheoremCheck {
  double optimum = 0;                   // float M_f of the global optimum
  bool checked = false;                 // false: no exact active set was available
  bool exact_for_polygon = false;       // true: rational-normal; false: the surrogate
  Assignment assignment;
  int sigma = 0;
  std::vector<Integer> polynomial;      // the exact optimum's integer polynomial
  bool rational = false;                // the exact optimum is rational
  bool interior = false;                // no finger at a vertex
  std::vector<int> fingers_at_vertices;
  std::array<std::vector<std::size_t>, 4> active_vertices;  // per facet, the active adversary vertices
  int active_facets = 0;
  bool on_skeleton = false;
  bool theorem5 = false, theorem6 = false;
  std::string text;                     // one line for humans
};
MfTheoremCheck check_mf_theorems(const Polygon& poly);

// Dispatches on options.metric and options.method; throws InputError(BadOption)
// for an unknown method.
OptimizeResult optimize(const Polygon& poly, const OptimizeOptions& options);

}  // namespace grasp
