// Helpers shared by the M_w optimizer tests (issue 3).
#pragma once

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "grasp/grasp.hpp"
#include "grasp/optimize.hpp"
#include "grasp/polygon.hpp"

namespace grasp::mwtest {

inline std::string shape(const std::string& name) { return std::string(GRASP_SOURCE_DIR) + "/datasets/shapes/" + name; }

// Every *.txt polygon under datasets/shapes and datasets/paper30 (when present), sorted.
inline std::vector<std::string> dataset_files() {
  std::vector<std::string> out;
  for (const char* dir : {"datasets/shapes", "datasets/paper30"}) {
    const std::filesystem::path p = std::filesystem::path(GRASP_SOURCE_DIR) / dir;
    if (!std::filesystem::is_directory(p)) continue;
    for (const auto& e : std::filesystem::directory_iterator(p))
      if (e.is_regular_file() && e.path().extension() == ".txt") out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

inline OptimizeResult run(const Polygon& P, const std::string& method, int K = 50) {
  OptimizeOptions o;
  o.metric = Metric::W;
  o.method = method;
  o.resolution = K;
  return optimize(P, o);
}

// Exact similarity: rotation by the 3-4-5 angle, scaling by `scale`, translation.
inline Polygon similar(const Polygon& P, const Rational& scale, const Rational& tx, const Rational& ty) {
  std::vector<Point> v;
  for (const Point& p : P.vertices())
    v.push_back(Point{scale * (3 * p.x - 4 * p.y) / 5 + tx, scale * (4 * p.x + 3 * p.y) / 5 + ty});
  return Polygon::from_vertices(v);
}

inline Polygon relabelled(const Polygon& P, std::size_t shift, bool reverse) {
  std::vector<Point> v = P.vertices();
  std::rotate(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(shift % v.size()), v.end());
  if (reverse) std::reverse(v.begin(), v.end());
  return Polygon::from_vertices(v);
}

inline bool repeated_edge(const Assignment& a) {
  return a.edges[0] == a.edges[1] || a.edges[1] == a.edges[2] || a.edges[2] == a.edges[3];
}

}  // namespace grasp::mwtest
