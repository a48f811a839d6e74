// The only kernel translation unit that includes CGAL: the exact simplicity test.
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/mpq_class.h>

#include "grasp/polygon.hpp"

namespace grasp {

bool is_simple_exact(const std::vector<Point>& v) {
  using K = CGAL::Simple_cartesian<mpq_class>;
  std::vector<K::Point_2> pts;
  pts.reserve(v.size());
  for (const Point& p : v) pts.emplace_back(p.x, p.y);
  return CGAL::is_simple_2(pts.begin(), pts.end(), K());
}

}  // namespace grasp
