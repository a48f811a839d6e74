// The only kernel translation unit that includes CGAL: the exact simplicity test.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/mpq_class.h>
#include <CGAL/mpz_class.h>

#include "grasp/polygon.hpp"
#include "kernel/simple.hpp"

namespace grasp {

bool is_simple_exact(const std::vector<Point>& v) {
  using K = CGAL::Simple_cartesian<mpq_class>;
  std::vector<K::Point_2> pts;
  pts.reserve(v.size());
  for (const Point& p : v) pts.emplace_back(p.x, p.y);
  return CGAL::is_simple_2(pts.begin(), pts.end(), K());
}

namespace detail {

// The test uses predicates only (orientation, lexicographic order), which the filtered
// kernel decides exactly on exact double coordinates; no construction is made.
bool is_simple_integer(const std::vector<Integer>& X, const std::vector<Integer>& Y) {
  bool small = true;
  for (std::size_t i = 0; i < X.size() && small; ++i)
    small = mpz_sizeinbase(X[i].get_mpz_t(), 2) <= 53 && mpz_sizeinbase(Y[i].get_mpz_t(), 2) <= 53;
  if (small) {
    using K = CGAL::Exact_predicates_inexact_constructions_kernel;
    std::vector<K::Point_2> pts;
    pts.reserve(X.size());
    for (std::size_t i = 0; i < X.size(); ++i) pts.emplace_back(X[i].get_d(), Y[i].get_d());  // exact
    return CGAL::is_simple_2(pts.begin(), pts.end(), K());
  }
  using K = CGAL::Simple_cartesian<mpz_class>;
  std::vector<K::Point_2> pts;
  pts.reserve(X.size());
  for (std::size_t i = 0; i < X.size(); ++i) pts.emplace_back(X[i], Y[i]);
  return CGAL::is_simple_2(pts.begin(), pts.end(), K());
}

}  // namespace detail

}  // namespace grasp
