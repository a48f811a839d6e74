// The kernel's simplicity test on integer coordinates (polygon.cpp's common-denominator
// path; simple_cgal.cpp, the only kernel file with CGAL's polygon algorithms).
#pragma once

#include <vector>

#include "grasp/number.hpp"

namespace grasp::detail {

// Exact, as is_simple_exact on (X[i], Y[i]): in doubles with CGAL's filtered exact
// predicates when every coordinate is an integer of at most 53 bits (exact as a double),
// else in GMP integers.
bool is_simple_integer(const std::vector<Integer>& X, const std::vector<Integer>& Y);

}  // namespace grasp::detail
