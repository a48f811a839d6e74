// The certificate writer, format grasp-certificate-2 (docs/CERTIFICATE.md): the
// checker's own traversal (certify::Frontier) at level k = hi + epsilon names the
// survivors; each gets a direction record (the hull direction of arc_search.hpp,
// kept only when the checker's own test accepts it) or a proof tree per sign pattern
// from the method's prover. Records are produced in parallel chunks and streamed to a
// temporary file, renamed when complete: the certificate is never held whole.
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "grasp/optimize.hpp"
#include "optimize/arc_search.hpp"
#include "optimize/proof.hpp"

namespace grasp::optimizer {

// Proofs of both sign patterns of one assignment at the certificate level (index 0:
// pattern +, 1: pattern -). Returns false when a pattern cannot be proved; sets
// *better when the attempt met a grasp above the level (the search missed it).
using PatternProver = std::function<bool(const Assignment&, std::array<std::shared_ptr<ProofNode>, 2>&, bool* better)>;

struct CertificateOutcome {
  bool ok = false;
  bool better = false;        // a grasp above the level was met: a search error
  std::string failure;        // the assignment that could not be proved
  std::size_t nodes = 0, survivors = 0, directions = 0, proofs = 0, bytes = 0;
};

// Writes the certificate of `fingers` (quality enclosure [lo, hi]) with gap epsilon to
// path (whole or not at all: nothing is left when ok = false). `algebraic` (when not
// null): the claim that the optimum is this algebraic number (output.hpp's form).
CertificateOutcome write_certificate_file(const std::string& path, const Polygon& P, Metric metric,
                                          const Grasp& fingers, const Rational& lo, const Rational& hi,
                                          const Rational& epsilon, const ArcGeometry& G,
                                          const PatternProver& prover, unsigned threads,
                                          const nlohmann::ordered_json& algebraic = {});

}  // namespace grasp::optimizer
