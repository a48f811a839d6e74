// Private to src/generate: the arrangement of segments as plain data, so that only
// arrangement.cpp includes CGAL.
#pragma once

#include <cstddef>
#include <vector>

#include "grasp/polygon.hpp"

namespace grasp::generate {

struct Segment {
  Point a, b;
};

// The bounded faces of an arrangement, each as its outer boundary: vertex indices in
// counter-clockwise order, starting at the smallest index. Vertices are sorted
// lexicographically by (x, y) and faces by their index sequence, so the result does
// not depend on CGAL's internal order. Faces with holes or with an antenna (an edge
// with the face on both sides) are left out.
struct PlanarMap {
  std::vector<Point> vertices;
  std::vector<std::vector<std::size_t>> faces;
  std::size_t edges = 0;
};

PlanarMap segment_arrangement(const std::vector<Segment>& segments);

}  // namespace grasp::generate
