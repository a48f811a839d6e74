// The optimizers' public interface: one entry point, one result shape for both
// metrics and every method (issues 3 and 4), and the certificate data (issue 5).
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "grasp/grasp.hpp"
#include "grasp/number.hpp"
#include "grasp/polygon.hpp"

namespace grasp {

enum class Metric { W, F };
inline const char* metric_name(Metric m) { return m == Metric::W ? "w" : "f"; }

// The edges of the four fingers, non-decreasing, each edge at most twice (three
// fingers on one edge are never force closure: their wrenches are collinear).
struct Assignment {
  std::array<std::size_t, 4> edges{};
};
inline bool operator==(const Assignment& a, const Assignment& b) { return a.edges == b.edges; }

// Every canonical assignment of an n-gon, in lexicographic order, without storing
// them: f(assignment) is called for each.
template <class F>
void for_each_assignment(std::size_t n, F&& f) {
  Assignment a;
  for (std::size_t p = 0; p < n; ++p)
    for (std::size_t q = p; q < n; ++q)
      for (std::size_t r = q; r < n; ++r)
        for (std::size_t s = r; s < n; ++s) {
          if (p == r || q == s) continue;  // an edge three times
          a.edges = {p, q, r, s};
          f(a);
        }
}
// Their number: C(n, 4) + n C(n-1, 2) + C(n, 2) (four edges; one twice; two twice).
inline std::size_t assignment_count(std::size_t n) {
  if (n < 2) return 0;
  const std::size_t c4 = n < 4 ? 0 : n * (n - 1) * (n - 2) * (n - 3) / 24;
  const std::size_t c1 = n < 3 ? 0 : n * ((n - 1) * (n - 2) / 2);
  return c4 + c1 + n * (n - 1) / 2;
}

// The same, stored (for n = 100: 4.4 million assignments, 140 MB).
std::vector<Assignment> all_assignments(std::size_t n);

struct OptimizeOptions {
  Metric metric = Metric::W;
  std::string method = "global";  // w: discrete | paper | global;  f: discrete | global | complex
  int resolution = 50;            // discrete: K equally spaced boundary points (plus the vertices)
  double rel_accuracy = 1e-12;    // global: relative accuracy of the optimum
  unsigned long precision = kDefaultPrecision;  // bits for the enclosures
  bool certificate = false;       // fill OptimizeResult::certificates
  unsigned threads = 1;
};

// Upper-bound proof for one assignment and sign pattern (docs/CERTIFICATE.md):
// a tree of boxes of s = (s_0..s_3); each leaf refutes the level on its box.
struct ProofNode {
  // split node: split_finger >= 0, children low (s_j <= at) and high (s_j >= at)
  int split_finger = -1;
  Rational split_at;
  std::unique_ptr<ProofNode> low, high;
  // M_w leaf
  std::array<Rational, 4> mu;
  std::array<std::array<Rational, 3>, 4> v;
  // M_f leaf
  struct Weight {
    int facet;
    std::size_t vertex;  // 2j + e
    Rational weight;
  };
  std::vector<Weight> lambda;
};

struct AssignmentCertificate {
  Assignment assignment;
  int pattern = +1;  // sigma
  std::shared_ptr<ProofNode> proof;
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
  double seconds = 0;

  // Optional exact algebraic optimum (M_f, rational-normal polygons): the root of
  // sum_k coeffs[k] x^k in the isolating interval [iso_lo, iso_hi].
  bool has_algebraic = false;
  std::vector<Integer> algebraic_coeffs;
  Rational iso_lo, iso_hi;

  // Certificate data (when OptimizeOptions::certificate): the optimum over every
  // assignment is < quality upper bound + cert_epsilon; every assignment not listed
  // is refuted by the cheap bounds of MATH.md §7 at that level.
  Rational cert_epsilon;
  std::vector<AssignmentCertificate> certificates;

  std::vector<std::string> notes;  // free-form remarks for the human output
};

// Dispatches on options.metric and options.method; throws InputError(BadOption)
// for an unknown method.
OptimizeResult optimize(const Polygon& poly, const OptimizeOptions& options);

}  // namespace grasp
