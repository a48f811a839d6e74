// The canonical assignments as a list, for tests (the checker walks them one at a time,
// grasp::certify::for_each_canonical; the list stays out of the trusted base).
#pragma once

#include <array>
#include <vector>

#include "grasp/certify.hpp"

namespace gt {

inline std::vector<std::array<std::size_t, 4>> canonical_assignments(std::size_t n) {
  std::vector<std::array<std::size_t, 4>> out;
  grasp::certify::for_each_canonical(n, [&](const std::array<std::size_t, 4>& e) { out.push_back(e); });
  return out;
}

}  // namespace gt
