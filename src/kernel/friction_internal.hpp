// Kernel-internal helpers shared by friction.cpp and friction_least.cpp (not public).
#pragma once

#include "grasp/number.hpp"

namespace grasp {

// The rational with the smallest denominator in [a, b], a <= b (exact).
Rational simplest_in(const Rational& a, const Rational& b);

}  // namespace grasp
