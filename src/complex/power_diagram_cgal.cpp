// The only CGAL translation unit of the cell complex: regular triangulations.
#include <CGAL/Regular_triangulation_2.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/mpq_class.h>

#include <algorithm>
#include <limits>

#include "complex/mf_data.hpp"
#include "grasp/mf.hpp"

namespace grasp::complex {

namespace {
using K = CGAL::Simple_cartesian<mpq_class>;
using Vbb = CGAL::Regular_triangulation_vertex_base_2<K>;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::size_t, K, Vbb>;
using Fb = CGAL::Regular_triangulation_face_base_2<K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using RT = CGAL::Regular_triangulation_2<K, Tds>;
}  // namespace

PowerDiagram build_power_diagram(const std::vector<std::array<Rational, 3>>& in) {
  PowerDiagram D;
  D.sites.resize(in.size());
  RT rt;
  std::vector<RT::Vertex_handle> handle(in.size());
  for (std::size_t k = 0; k < in.size(); ++k) {
    PowerSite& s = D.sites[k];
    s.v = k;
    s.x = in[k][0];
    s.y = in[k][1];
    s.weight = in[k][2];
    // an identical weighted point: CGAL keeps one vertex for both
    for (std::size_t j = 0; j < k; ++j)
      if (in[j] == in[k]) {
        s.duplicate_of = static_cast<long>(D.sites[j].duplicate_of >= 0 ? D.sites[j].duplicate_of : j);
        break;
      }
    if (s.duplicate_of >= 0) continue;
    RT::Weighted_point wp(K::Point_2(s.x, s.y), K::FT(s.weight));
    RT::Vertex_handle h = rt.insert(wp);
    if (h != RT::Vertex_handle()) h->info() = k;
  }
  D.dimension = rt.dimension();
  // visible vertices carry their site index; everything else is hidden
  std::vector<char> visible(in.size(), 0);
  for (auto v = rt.finite_vertices_begin(); v != rt.finite_vertices_end(); ++v) visible[v->info()] = 1;
  for (std::size_t k = 0; k < in.size(); ++k)
    if (D.sites[k].duplicate_of < 0 && !visible[k]) D.sites[k].hidden = true;
  auto link = [&](std::size_t a, std::size_t b) {
    if (a == b) return;
    auto& na = D.sites[a].neighbours;
    if (std::find(na.begin(), na.end(), b) == na.end()) na.push_back(b);
    auto& nb = D.sites[b].neighbours;
    if (std::find(nb.begin(), nb.end(), a) == nb.end()) nb.push_back(a);
  };
  if (rt.dimension() >= 1) {
    for (auto e = rt.finite_edges_begin(); e != rt.finite_edges_end(); ++e) {
      auto f = e->first;
      const int i = e->second;
      link(f->vertex(RT::cw(i))->info(), f->vertex(RT::ccw(i))->info());
    }
  }
  for (auto& s : D.sites) std::sort(s.neighbours.begin(), s.neighbours.end());
  return D;
}

}  // namespace grasp::complex
