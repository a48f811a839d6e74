// 2-D power diagrams of the adversary sites, one per facet (MATH.md §8), built by
// CGAL's Regular_triangulation_2 over exact rationals (power_diagram_cgal.cpp is
// the only translation unit that includes CGAL for them).
//
// For facet i of an assignment and pattern, with H(s) = sgn_i K_xy,i(s) (a linear
// map of the three other fingers' parameters) and the constant C = sgn_i K_z,i,
//   g_iv(s) = H(s) . q_xy(v) + C q_tau(v),   q(v) = -r_v / L_v (the adversary wrench),
// so the vertex v maximising g_iv is the site whose power cell contains H(s): the
// sites are q_xy(v), the weights |q_xy(v)|^2 + 2 C q_tau(v) (the power distance
// |H - q_xy|^2 - weight is |H|^2 - 2 g_iv). Both ends of an edge share a site with
// different weights, so at least n of the 2n sites are hidden (empty cells).
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "grasp/number.hpp"

namespace grasp::complex {

struct PowerSite {
  std::size_t v = 0;            // adversary vertex 2j + e
  Rational x, y, weight;        // site q_xy and weight
  bool hidden = false;          // empty power cell
  long duplicate_of = -1;       // same weighted point as an earlier site (shares its cell)
  std::vector<std::size_t> neighbours;  // sites whose cells share an edge with this one
};

struct PowerDiagram {
  int dimension = -1;  // of the regular triangulation of the visible sites
  std::vector<PowerSite> sites;
  std::size_t hidden_count() const {
    std::size_t h = 0;
    for (const auto& s : sites) h += s.hidden || s.duplicate_of >= 0;
    return h;
  }
};

// sites[k] = (x, y, weight); the result's sites are in the same order (v = k).
PowerDiagram build_power_diagram(const std::vector<std::array<Rational, 3>>& sites);

}  // namespace grasp::complex
