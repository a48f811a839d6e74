// Polygons for the M_f tests (issue 4): hand-made rational-normal polygons (every
// edge along a Pythagorean direction), the dataset shapes and star polygons.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "grasp/polygon.hpp"
#include "polygons.hpp"

namespace grasp::mftest {

struct Named {
  std::string name;
  Polygon poly;
};

inline Polygon from_ints(const std::vector<std::pair<long, long>>& v) {
  std::vector<Point> p;
  for (auto [x, y] : v) p.push_back(Point{Rational(x), Rational(y)});
  return Polygon::from_vertices(p);
}

// Rational-normal: edges (4,0), (3,4), (-4,3), (-3,-4), (0,-3) etc.
inline std::vector<Named> rational_normal_polygons() {
  return {
      {"square", from_ints({{0, 0}, {1, 0}, {1, 1}, {0, 1}})},
      {"rectangle", from_ints({{0, 0}, {3, 0}, {3, 1}, {0, 1}})},
      {"pentagon345", from_ints({{0, 0}, {4, 0}, {7, 4}, {3, 7}, {0, 3}})},
      {"L", from_ints({{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 2}, {0, 2}})},
      {"hexagon345", from_ints({{0, 0}, {8, 0}, {11, 4}, {8, 8}, {0, 8}, {-3, 4}})},
      {"quad345", from_ints({{0, 0}, {4, -3}, {8, 0}, {8, 6}})},
  };
}

// Every datasets/shapes/*.txt (whatever is there), optionally only up to n vertices.
inline std::vector<Named> dataset_polygons(std::size_t max_n = 1000) {
  std::vector<Named> out;
  const std::filesystem::path dir = std::filesystem::path(GRASP_SOURCE_DIR) / "datasets" / "shapes";
  if (!std::filesystem::exists(dir)) return out;
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".txt") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    try {
      Polygon P = load_polygon(f.string());
      if (P.size() <= max_n) out.push_back({f.filename().string(), P});
    } catch (...) {
      // not a polygon this test can read: skipped (the dataset tests own that)
    }
  }
  return out;
}

inline std::vector<Named> star_polygons(std::size_t max_n) {
  std::vector<Named> out;
  for (std::size_t n : {5, 6, 7, 8, 10, 12, 15, 20, 30})
    if (n <= max_n)
      for (unsigned seed : {1u, 2u, 3u})
        out.push_back({"star" + std::to_string(n) + "_" + std::to_string(seed), testing::star_polygon(n, seed)});
  return out;
}

}  // namespace grasp::mftest
