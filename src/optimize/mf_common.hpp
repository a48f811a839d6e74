// Helpers shared by the M_f methods (issue 4).
#pragma once

#include <array>
#include <chrono>
#include <cmath>

#include "grasp/optimize.hpp"

namespace grasp::optimizer {

// A float finger parameter as an exact rational: snapped to 0 or 1 within 1e-13,
// else the double itself (exact binary fraction).
inline Rational snap_s(double s) {
  if (!(s > 1e-13)) return Rational(0);
  if (!(s < 1 - 1e-13)) return Rational(1);
  return Rational(s);
}

inline Grasp fingers_from(const Assignment& A, const std::array<double, 4>& s) {
  Grasp g;
  for (int j = 0; j < 4; ++j) g[j] = Finger{A.edges[j], snap_s(s[j])};
  return g;
}

inline Grasp fingers_from(const Assignment& A, const std::array<Rational, 4>& s) {
  Grasp g;
  for (int j = 0; j < 4; ++j) g[j] = Finger{A.edges[j], s[j]};
  return g;
}

struct Stopwatch {
  std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
};

}  // namespace grasp::optimizer
