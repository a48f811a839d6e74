// The only translation unit of src/generate that includes CGAL: the arrangement of
// the clipped random lines, with exact rational arithmetic.
#include "generate/arrangement.hpp"

#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/mpq_class.h>

#include <algorithm>
#include <map>
#include <stdexcept>

namespace grasp::generate {

namespace {
using K = CGAL::Simple_cartesian<mpq_class>;
using Traits = CGAL::Arr_segment_traits_2<K>;
using Arr = CGAL::Arrangement_2<Traits>;

struct PointLess {
  bool operator()(const K::Point_2& p, const K::Point_2& q) const {
    return p.x() < q.x() || (p.x() == q.x() && p.y() < q.y());
  }
};
}  // namespace

PlanarMap segment_arrangement(const std::vector<Segment>& segments) {
  std::vector<Traits::Curve_2> curves;
  curves.reserve(segments.size());
  for (const Segment& s : segments) curves.emplace_back(K::Point_2(s.a.x, s.a.y), K::Point_2(s.b.x, s.b.y));
  Arr arr;
  CGAL::insert(arr, curves.begin(), curves.end());

  PlanarMap out;
  std::map<K::Point_2, std::size_t, PointLess> index;
  for (auto v = arr.vertices_begin(); v != arr.vertices_end(); ++v) index.emplace(v->point(), 0);
  out.vertices.reserve(index.size());
  for (auto& [p, i] : index) {
    i = out.vertices.size();
    out.vertices.push_back(Point{p.x(), p.y()});
  }
  out.edges = arr.number_of_edges();

  for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f) {
    if (f->is_unbounded() || f->number_of_holes() > 0 || f->number_of_isolated_vertices() > 0) continue;
    std::vector<std::size_t> cycle;
    bool antenna = false;
    auto first = f->outer_ccb();
    auto h = first;
    do {
      if (h->twin()->face() == h->face()) antenna = true;
      cycle.push_back(index.at(h->source()->point()));
    } while (++h != first);
    if (antenna || cycle.size() < 3) continue;
    std::rotate(cycle.begin(), std::min_element(cycle.begin(), cycle.end()), cycle.end());
    out.faces.push_back(std::move(cycle));
  }
  std::sort(out.faces.begin(), out.faces.end());
  return out;
}

}  // namespace grasp::generate
