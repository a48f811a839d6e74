// Test and benchmark polygons made in code: random star-shaped n-gons with
// rational vertices (simple by construction: strictly increasing angles around
// the origin, radii in [1/2, 1]). Not rational-normal in general.
#pragma once

#include <cmath>
#include <random>
#include <vector>

#include "grasp/polygon.hpp"

namespace grasp::testing {

inline Polygon star_polygon(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> rad(500, 1000), jit(-300, 300);
  std::vector<Point> v;
  for (std::size_t i = 0; i < n; ++i) {
    // angle (i + jitter)/n of a turn, approximated by a rational point on the ray
    double a = 2 * M_PI * (static_cast<double>(i) + jit(rng) / 1000.0) / static_cast<double>(n);
    Rational r(rad(rng), 1000);
    Rational x(static_cast<long>(std::lround(std::cos(a) * 1e6)), 1000000);
    Rational y(static_cast<long>(std::lround(std::sin(a) * 1e6)), 1000000);
    v.push_back(Point{r * x, r * y});
  }
  return Polygon::from_vertices(v);
}

}  // namespace grasp::testing
