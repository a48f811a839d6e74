// Helpers shared by the M_f methods (issue 4).
#pragma once

#include <array>
#include <chrono>
#include <cmath>

#include "grasp/optimize.hpp"

namespace grasp::optimizer {

// May decide (floats, which grasp is reported): that a float finger parameter this close
// to 0 or 1 is the vertex exactly. The grasp is then evaluated exactly, so a wrong snap
// moves the reported fingers by at most this much, never gives a wrong exact value.
constexpr double kSnapToVertex = 1e-13;
// May decide (floats, search only): which float candidates count as near-tied with the
// best (relative) and are solved and compared exactly in exact mode. A candidate left
// out is one the float search puts 1e-9 below the best; the certificate is the rigorous
// statement that none exceeds the optimum.
constexpr double kMfNearTie = 1e-9;

// A float finger parameter as an exact rational: snapped to 0 or 1 within kSnapToVertex,
// else the double itself (exact binary fraction).
inline Rational snap_s(double s) {
  if (!(s > kSnapToVertex)) return Rational(0);
  if (!(s < 1 - kSnapToVertex)) return Rational(1);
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
