// Upper-bound proofs of one assignment and sign pattern in the certificate's form
// (docs/CERTIFICATE.md, proof nodes): built by the provers of mw_certificate.cpp and
// mf_certify.cpp, written by certificate.cpp. Private to the optimizer library.
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <vector>

#include "grasp/number.hpp"

namespace grasp::optimizer {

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

}  // namespace grasp::optimizer
