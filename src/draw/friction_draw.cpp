// grasp draw --friction MU (issue 12): the polygon with the friction cones at the fingers,
// and the wrench space with the 2K primitive wrenches and the edges of their hull (an
// oblique projection of (f_x, f_y, torque)). Values in the legend come from the kernel's
// exact evaluation (grasp/friction.hpp).
#include <algorithm>
#include <cmath>

#include "draw/svg.hpp"
#include "grasp/friction.hpp"

namespace grasp {

using draw::attr;
using draw::num;

std::string draw_friction_svg(const Polygon& P, const std::vector<Finger>& fingers, const Rational& mu,
                              const DrawOptions& o) {
  const FrictionQuality Q = evaluate_friction(P, fingers, mu, kDefaultPrecision, true);
  const double S = o.panel;
  const double W = 2 * S + 30, H = S + 90;
  std::string s = draw::header(W, H);
  // Panel 1: polygon, centroid, cones.
  s += "<g class=\"polygon-panel\">\n";
  s += "<rect" + attr("x", 10.0) + attr("y", 10.0) + attr("width", S) + attr("height", S) +
       " style=\"fill:none;stroke:#d0d0d0\"/>\n" +
       draw::text(18, 28, o.title.empty() ? "polygon" : o.title, "font-size:13px;font-weight:bold");
  double minx = 1e300, maxx = -1e300, miny = 1e300, maxy = -1e300;
  for (const Point& v : P.vertices()) {
    const double x = to_double(v.x), y = to_double(v.y);
    minx = std::min(minx, x), maxx = std::max(maxx, x), miny = std::min(miny, y), maxy = std::max(maxy, y);
  }
  const double pad = 0.14 * std::max(maxx - minx, maxy - miny);
  draw::Frame F(20, 38, S - 20, S - 38, minx - pad, maxx + pad, miny - pad, maxy + pad, true);
  std::string d;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const Point& v = P.vertices()[i];
    d += (i ? " L" : "M") + num(F.X(to_double(v.x))) + " " + num(F.Y(to_double(v.y)));
  }
  s += "<path class=\"polygon\"" + attr("d", d + " Z") + " style=\"fill:#e6edf6;stroke:#1c2b3a;stroke-width:1.5\"/>\n";
  if (o.edge_labels)
    for (std::size_t i = 0; i < P.size(); ++i) {
      const Edge& e = P.edge(i);
      const double mx = (to_double(e.a.x) + to_double(e.b.x)) / 2, my = (to_double(e.a.y) + to_double(e.b.y)) / 2;
      s += draw::text(F.X(mx) - 11 * e.unx, F.Y(my) + 11 * e.uny + 4, std::to_string(i), "font-size:10px;fill:#6a7a8a",
                      "middle");
    }
  const Point& c = P.centroid();
  s += draw::circle(F.X(to_double(c.x)), F.Y(to_double(c.y)), 3.5, "centroid", "fill:#ffffff;stroke:#c00000;stroke-width:1.5");
  const double len = 0.16 * S, m = to_double(mu);
  for (std::size_t j = 0; j < fingers.size(); ++j) {
    const Edge& e = P.edge(fingers[j].edge);
    const double px = F.X(to_double(Q.points[j].x)), py = F.Y(to_double(Q.points[j].y));
    const double nx = e.unx, ny = -e.uny, tx = e.uny, ty = e.unx;  // screen coordinates (y down)
    const double ax = nx + m * tx, ay = ny + m * ty, bx = nx - m * tx, by = ny - m * ty;
    const double na = std::hypot(ax, ay), nb = std::hypot(bx, by);
    const std::string cone = "M" + num(px) + " " + num(py) + " L" + num(px + len * ax / na) + " " +
                             num(py + len * ay / na) + " L" + num(px + len * bx / nb) + " " + num(py + len * by / nb) + " Z";
    s += "<path class=\"friction-cone\"" + attr("d", cone) + attr("data-finger", std::to_string(j)) +
         " style=\"fill:#f4b183;fill-opacity:0.45;stroke:#c55a11;stroke-width:1\"/>\n";
    s += draw::line(px, py, px + len * 0.8 * nx, py + len * 0.8 * ny, "force", "stroke:#1c2b3a;stroke-width:1.4");
    s += draw::circle(px, py, 4.5, "finger", "fill:#808080;stroke:#000000;stroke-width:1",
                      attr("data-finger", std::to_string(j)) + attr("data-edge", std::to_string(fingers[j].edge)));
  }
  s += "</g>\n";
  // Panel 2: the wrench space, oblique projection X = f_x + 0.45 tau, Y = f_y + 0.3 tau.
  s += "<g class=\"wrench-space\">\n";
  const double x0 = S + 20;
  s += "<rect" + attr("x", x0) + attr("y", 10.0) + attr("width", S) + attr("height", S) +
       " style=\"fill:none;stroke:#d0d0d0\"/>\n" +
       draw::text(x0 + 8, 28, "wrench space (f_x, f_y, torque/rho), oblique", "font-size:13px;font-weight:bold");
  auto proj = [](const std::array<double, 3>& w) { return std::array<double, 2>{w[0] + 0.45 * w[2], w[1] + 0.3 * w[2]}; };
  double lo = -1, hi = 1;
  for (const auto& w : Q.wrenches) {
    const auto p = proj(w);
    lo = std::min({lo, p[0], p[1]}), hi = std::max({hi, p[0], p[1]});
  }
  draw::Frame G(x0 + 10, 38, S - 20, S - 38, lo * 1.1, hi * 1.1, lo * 1.1, hi * 1.1, true);
  // Axes through the origin.
  const std::array<double, 3> ex{1, 0, 0}, ey{0, 1, 0}, ez{0, 0, 1}, o0{0, 0, 0};
  for (const auto& a : {ex, ey, ez}) {
    const auto p0 = proj(o0), p1 = proj(a);
    s += draw::line(G.X(p0[0]), G.Y(p0[1]), G.X(p1[0]), G.Y(p1[1]), "axis", "stroke:#a0a0a0;stroke-dasharray:3,3");
  }
  // Hull edges: consecutive wrenches of each facet in angular order around its centre.
  for (const auto& f : Q.facets) {
    std::vector<std::size_t> v = f.wrenches;
    std::array<double, 3> cen{0, 0, 0};
    for (auto i : v)
      for (int k = 0; k < 3; ++k) cen[k] += Q.wrenches[i][k] / static_cast<double>(v.size());
    const auto& a = Q.wrenches[v[0]];
    const auto& b = Q.wrenches[v[1]];
    const auto& cc = Q.wrenches[v[2]];
    const std::array<double, 3> u{a[0] - cen[0], a[1] - cen[1], a[2] - cen[2]};
    const std::array<double, 3> p{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, q{cc[0] - a[0], cc[1] - a[1], cc[2] - a[2]};
    const std::array<double, 3> n{p[1] * q[2] - p[2] * q[1], p[2] * q[0] - p[0] * q[2], p[0] * q[1] - p[1] * q[0]};
    const std::array<double, 3> w{n[1] * u[2] - n[2] * u[1], n[2] * u[0] - n[0] * u[2], n[0] * u[1] - n[1] * u[0]};
    auto ang = [&](std::size_t i) {
      const auto& x = Q.wrenches[i];
      const double dx = x[0] - cen[0], dy = x[1] - cen[1], dz = x[2] - cen[2];
      return std::atan2(dx * w[0] + dy * w[1] + dz * w[2], dx * u[0] + dy * u[1] + dz * u[2]);
    };
    std::sort(v.begin(), v.end(), [&](std::size_t i, std::size_t k) { return ang(i) < ang(k); });
    for (std::size_t t = 0; t < v.size(); ++t) {
      const auto p0 = proj(Q.wrenches[v[t]]), p1 = proj(Q.wrenches[v[(t + 1) % v.size()]]);
      s += draw::line(G.X(p0[0]), G.Y(p0[1]), G.X(p1[0]), G.Y(p1[1]), "hull-edge", "stroke:#2f5597;stroke-width:1");
    }
  }
  for (std::size_t i = 0; i < Q.wrenches.size(); ++i) {
    const auto p = proj(Q.wrenches[i]);
    s += draw::circle(G.X(p[0]), G.Y(p[1]), 3.5, "primitive-wrench", "fill:#c55a11;stroke:#000000;stroke-width:0.8",
                      attr("data-wrench", std::to_string(i)) + attr("data-finger", std::to_string(Q.prim.contact[i])));
    s += draw::text(G.X(p[0]) + 5, G.Y(p[1]) - 4, std::to_string(i), "font-size:9px;fill:#404040");
  }
  const auto po = proj(o0);
  s += draw::circle(G.X(po[0]), G.Y(po[1]), 2.5, "origin", "fill:#000000;stroke:none");
  s += "</g>\n";
  // Legend: exact verdicts.
  const MuStar& ms = Q.mu_star;
  std::string l = "mu = " + to_string(mu) + ": force closure (exact) " + (Q.force_closure ? "yes" : "no") +
                  ", eps_mu = " + draw::fmt(Q.eps_double(), 6) + (Q.exact && Q.force_closure ? " (eps^2 = " + to_string(Q.eps_sq) + " exact)" : "");
  std::string l2 = "minimal friction mu* = " +
                   (ms.infinite ? std::string("inf") : (ms.is_rational ? to_string(ms.value) : draw::fmt(ms.approx, 9))) +
                   (ms.attained ? " (attained: closure without friction)" : (ms.infinite ? "" : " (not attained)"));
  s += draw::text(18, S + 40, l, "font-size:12px");
  s += draw::text(18, S + 60, l2, "font-size:12px");
  s += "</svg>\n";
  return s;
}

}  // namespace grasp
