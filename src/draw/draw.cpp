// The figures: polygon with grasps, wrench space, histograms.
#include "grasp/draw.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "draw/svg.hpp"

namespace grasp {

std::string xml_escape(const std::string& s) {
  std::string o;
  o.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      case '\'': o += "&apos;"; break;
      default:
        // Control characters other than tab and newline are not allowed in XML 1.0.
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n') o += ' ';
        else o += c;
    }
  }
  return o;
}

namespace {

using draw::attr;
using draw::num;
using V3 = std::array<double, 3>;

struct GraspStyle {
  const char* fill;
  const char* stroke;
  const char* color;  // arrows and wrench-space lines
  const char* name;
};

GraspStyle style_of(FingerStyle s) {
  switch (s) {
    case FingerStyle::White: return {"#ffffff", "#000000", "#1f5fbf", "white"};
    case FingerStyle::Black: return {"#000000", "#000000", "#b03020", "black"};
    default: return {"#9a9a9a", "#303030", "#2a8f4b", "gray"};
  }
}

std::string marker_id(FingerStyle s) { return std::string("arrow-") + style_of(s).name; }

std::string defs() {
  std::string d = "<defs>\n";
  for (FingerStyle s : {FingerStyle::White, FingerStyle::Black, FingerStyle::Gray}) {
    d += "<marker" + attr("id", marker_id(s)) +
         " viewBox=\"0 0 10 10\" refX=\"9\" refY=\"5\" markerWidth=\"7\" markerHeight=\"7\" orient=\"auto\">"
         "<path d=\"M0,0 L10,5 L0,10 z\"" +
         attr("style", std::string("fill:") + style_of(s).color) + "/></marker>\n";
  }
  d += "</defs>\n";
  return d;
}

struct Evaluated {
  const DrawnGrasp* g;
  GraspQuality q;
  std::array<V3, 4> w;  // unit-force wrenches (n.x, n.y, t)
};

std::string panel_frame(double x, double y, double w, double h, const std::string& title) {
  return "<rect" + attr("x", x) + attr("y", y) + attr("width", w) + attr("height", h) +
         " style=\"fill:none;stroke:#d0d0d0\"/>\n" + draw::text(x + 8, y + 18, title, "font-size:13px;font-weight:bold");
}

// Panel 1: the polygon, its centroid, the fingers with their force arrows.
std::string polygon_panel(const Polygon& P, const std::vector<Evaluated>& ev, double x0, double y0, double S,
                          const DrawOptions& o) {
  std::string s = "<g class=\"polygon-panel\">\n";
  s += panel_frame(x0, y0, S, S, o.title.empty() ? "polygon" : o.title);
  double minx = 1e300, maxx = -1e300, miny = 1e300, maxy = -1e300;
  for (const Point& v : P.vertices()) {
    double x = to_double(v.x), y = to_double(v.y);
    minx = std::min(minx, x), maxx = std::max(maxx, x), miny = std::min(miny, y), maxy = std::max(maxy, y);
  }
  const double pad = 0.14 * std::max(maxx - minx, maxy - miny);
  draw::Frame F(x0 + 10, y0 + 28, S - 20, S - 38, minx - pad, maxx + pad, miny - pad, maxy + pad, true);
  std::string d;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const Point& v = P.vertices()[i];
    d += (i ? " L" : "M") + num(F.X(to_double(v.x))) + " " + num(F.Y(to_double(v.y)));
  }
  d += " Z";
  s += "<path class=\"polygon\"" + attr("d", d) + " style=\"fill:#e6edf6;stroke:#1c2b3a;stroke-width:1.5\"/>\n";
  if (o.edge_labels) {
    for (std::size_t i = 0; i < P.size(); ++i) {
      const Edge& e = P.edge(i);
      double mx = (to_double(e.a.x) + to_double(e.b.x)) / 2, my = (to_double(e.a.y) + to_double(e.b.y)) / 2;
      // Outside the edge: against the inward normal (screen y is flipped).
      double X = F.X(mx) - 11 * e.unx, Y = F.Y(my) + 11 * e.uny + 4;
      s += draw::text(X, Y, std::to_string(i), "font-size:10px;fill:#6a7a8a", "middle");
    }
  }
  const Point& c = P.centroid();
  const double cx = F.X(to_double(c.x)), cy = F.Y(to_double(c.y));
  s += draw::circle(cx, cy, 3.5, "centroid", "fill:#ffffff;stroke:#c00000;stroke-width:1.5");
  s += draw::line(cx - 6, cy, cx + 6, cy, "centroid-cross", "stroke:#c00000");
  s += draw::line(cx, cy - 6, cx, cy + 6, "centroid-cross", "stroke:#c00000");
  const double arrow = 0.11 * S;
  for (std::size_t gi = 0; gi < ev.size(); ++gi) {
    const Evaluated& E = ev[gi];
    const GraspStyle st = style_of(E.g->style);
    const double r = std::max(3.5, 7.0 - 1.5 * static_cast<double>(gi));
    for (int j = 0; j < 4; ++j) {
      const Edge& e = P.edge(E.g->fingers[j].edge);
      const double px = F.X(to_double(E.q.points[j].x)), py = F.Y(to_double(E.q.points[j].y));
      const double nx = e.unx, ny = -e.uny;  // screen coordinates
      s += "<line class=\"force\"" + attr("x1", px) + attr("y1", py) + attr("x2", px + arrow * nx) +
           attr("y2", py + arrow * ny) + attr("style", std::string("stroke:") + st.color + ";stroke-width:1.6") +
           " marker-end=\"url(#" + marker_id(E.g->style) + ")\"/>\n";
      s += draw::circle(px - (r + 1) * nx, py - (r + 1) * ny, r, "finger",
                       std::string("fill:") + st.fill + ";stroke:" + st.stroke + ";stroke-width:1.2",
                       attr("data-grasp", std::to_string(gi)) + attr("data-finger", std::to_string(j)) +
                           attr("data-edge", std::to_string(E.g->fingers[j].edge)));
    }
  }
  s += "</g>\n";
  return s;
}

double mw_of(const Evaluated& E) { return E.q.mw_double(); }
double mf_of(const Evaluated& E) { return E.q.mf_double(); }

// Orthographic view of (f_x, f_y, tau): azimuth and elevation.
struct View3 {
  double ca, sa, ce, se;
  View3(double az_deg, double el_deg) {
    const double a = az_deg * M_PI / 180, e = el_deg * M_PI / 180;
    ca = std::cos(a), sa = std::sin(a), ce = std::cos(e), se = std::sin(e);
  }
  double x(const V3& w) const { return -sa * w[0] + ca * w[1]; }
  double y(const V3& w) const { return -se * ca * w[0] - se * sa * w[1] + ce * w[2]; }
};

std::string wrench_panels(const Polygon& P, const std::vector<Evaluated>& ev, double S) {
  std::string s = "<g class=\"wrench-space\">\n";
  const std::size_t n = P.size();
  std::vector<std::array<V3, 2>> seg(n);  // W(e): (n, l) .. (n, u)
  double tmin = 0, tmax = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Edge& e = P.edge(i);
    seg[i] = {V3{e.unx, e.uny, e.l}, V3{e.unx, e.uny, e.u}};
    tmin = std::min(tmin, e.l), tmax = std::max(tmax, e.u);
  }
  const Evaluated* prim = ev.empty() ? nullptr : &ev[0];
  const bool fc = prim && prim->q.closure.force_closure;
  const double kw = fc ? mw_of(*prim) : 0, kf = fc ? mf_of(*prim) : 0;
  static const int tet[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};

  // (a) wrench space, oblique view.
  {
    const double x0 = S, y0 = 0;
    s += panel_frame(x0, y0, S, S, "wrench space (f_x, f_y, tau)");
    View3 V(35, 22);
    double minx = 1e300, maxx = -1e300, miny = 1e300, maxy = -1e300;
    auto grow = [&](const V3& w) {
      minx = std::min(minx, V.x(w)), maxx = std::max(maxx, V.x(w));
      miny = std::min(miny, V.y(w)), maxy = std::max(maxy, V.y(w));
    };
    for (const auto& sg : seg) grow(sg[0]), grow(sg[1]);
    const double ax = 1.25, at = std::max(std::fabs(tmin), std::fabs(tmax)) * 1.1 + 0.1;
    for (const V3& w : {V3{ax, 0, 0}, V3{-ax, 0, 0}, V3{0, ax, 0}, V3{0, -ax, 0}, V3{0, 0, at}, V3{0, 0, -at}}) grow(w);
    draw::Frame F(x0 + 10, y0 + 28, S - 20, S - 38, minx, maxx, miny, maxy, true);
    auto L = [&](const V3& a, const V3& b, const std::string& cls, const std::string& st) {
      return draw::line(F.X(V.x(a)), F.Y(V.y(a)), F.X(V.x(b)), F.Y(V.y(b)), cls, st);
    };
    s += L(V3{-ax, 0, 0}, V3{ax, 0, 0}, "axis", "stroke:#b0b0b0");
    s += L(V3{0, -ax, 0}, V3{0, ax, 0}, "axis", "stroke:#b0b0b0");
    s += L(V3{0, 0, -at}, V3{0, 0, at}, "axis", "stroke:#b0b0b0");
    s += draw::text(F.X(V.x(V3{ax, 0, 0})), F.Y(V.y(V3{ax, 0, 0})) + 12, "f_x", "font-size:11px;fill:#707070");
    s += draw::text(F.X(V.x(V3{0, ax, 0})), F.Y(V.y(V3{0, ax, 0})) + 12, "f_y", "font-size:11px;fill:#707070");
    s += draw::text(F.X(V.x(V3{0, 0, at})) + 4, F.Y(V.y(V3{0, 0, at})) + 4, "tau", "font-size:11px;fill:#707070");
    // The cylinder's equator, for depth.
    std::string d;
    for (int k = 0; k <= 72; ++k) {
      const double a = 2 * M_PI * k / 72;
      const V3 w{std::cos(a), std::sin(a), 0};
      d += (k ? " L" : "M") + num(F.X(V.x(w))) + " " + num(F.Y(V.y(w)));
    }
    s += "<path class=\"equator\"" + attr("d", d) + " style=\"fill:none;stroke:#e0e0e0;stroke-dasharray:3,3\"/>\n";
    for (std::size_t i = 0; i < n; ++i) s += L(seg[i][0], seg[i][1], "wrench-segment", "stroke:#7a7a7a;stroke-width:2");
    if (fc) {
      // -W(P) scaled by M_f (Fig. 6) and the ball of radius M_w (Fig. 2): a sphere's
      // orthographic image is a circle of the same radius.
      for (std::size_t i = 0; i < n; ++i) {
        const V3 a{-kf * seg[i][0][0], -kf * seg[i][0][1], -kf * seg[i][0][2]};
        const V3 b{-kf * seg[i][1][0], -kf * seg[i][1][1], -kf * seg[i][1][2]};
        s += L(a, b, "mf-adversary", "stroke:#b03020;stroke-width:1.2;stroke-dasharray:4,3");
      }
      s += draw::circle(F.X(0), F.Y(0), kw * F.kx, "mw-ball", "fill:#1f5fbf;fill-opacity:0.12;stroke:#1f5fbf");
    }
    for (const Evaluated& E : ev) {
      const GraspStyle st = style_of(E.g->style);
      for (const auto& t : tet) s += L(E.w[t[0]], E.w[t[1]], "tetrahedron-edge", std::string("stroke:") + st.color + ";stroke-width:1.3");
      for (int j = 0; j < 4; ++j)
        s += draw::circle(F.X(V.x(E.w[j])), F.Y(V.y(E.w[j])), 3.5, "wrench", std::string("fill:") + st.fill + ";stroke:" + st.stroke);
    }
    s += draw::circle(F.X(0), F.Y(0), 2, "origin", "fill:#000000");
  }

  // (b) the force plane: normals on the unit circle, the tetrahedron's projection.
  {
    const double x0 = 0, y0 = S;
    s += panel_frame(x0, y0, S, S, "force plane (f_x, f_y); tau out of the page");
    draw::Frame F(x0 + 10, y0 + 28, S - 20, S - 38, -1.3, 1.3, -1.3, 1.3, true);
    s += draw::line(F.X(-1.25), F.Y(0), F.X(1.25), F.Y(0), "axis", "stroke:#b0b0b0");
    s += draw::line(F.X(0), F.Y(-1.25), F.X(0), F.Y(1.25), "axis", "stroke:#b0b0b0");
    s += draw::circle(F.X(0), F.Y(0), F.kx, "unit-circle", "fill:none;stroke:#c8c8c8;stroke-dasharray:3,3");
    // Parallel edges share a normal: one label "i,j" for them.
    std::vector<bool> labelled(n, false);
    for (std::size_t i = 0; i < n; ++i) {
      const Edge& e = P.edge(i);
      s += draw::circle(F.X(e.unx), F.Y(e.uny), 2.5, "edge-normal", "fill:#7a7a7a");
      if (labelled[i]) continue;
      std::string label = std::to_string(i);
      for (std::size_t k = i + 1; k < n; ++k) {
        const Edge& f = P.edge(k);
        if (!labelled[k] && e.nx * f.ny == e.ny * f.nx && e.nx * f.nx + e.ny * f.ny > 0) {
          labelled[k] = true;
          label += "," + std::to_string(k);
        }
      }
      s += draw::text(F.X(1.12 * e.unx), F.Y(1.12 * e.uny) + 4, label, "font-size:10px;fill:#6a7a8a", "middle");
    }
    if (fc) {
      for (std::size_t i = 0; i < n; ++i) {
        const Edge& e = P.edge(i);
        const double X = F.X(-kf * e.unx), Y = F.Y(-kf * e.uny);
        s += draw::line(X - 3, Y - 3, X + 3, Y + 3, "mf-adversary", "stroke:#b03020");
        s += draw::line(X - 3, Y + 3, X + 3, Y - 3, "mf-adversary", "stroke:#b03020");
      }
      s += draw::circle(F.X(0), F.Y(0), kw * F.kx, "mw-ball", "fill:#1f5fbf;fill-opacity:0.12;stroke:#1f5fbf");
    }
    for (const Evaluated& E : ev) {
      const GraspStyle st = style_of(E.g->style);
      for (const auto& t : tet)
        s += draw::line(F.X(E.w[t[0]][0]), F.Y(E.w[t[0]][1]), F.X(E.w[t[1]][0]), F.Y(E.w[t[1]][1]), "tetrahedron-edge",
                       std::string("stroke:") + st.color + ";stroke-opacity:0.6");
      for (int j = 0; j < 4; ++j)
        s += "<line class=\"force\"" + attr("x1", F.X(0)) + attr("y1", F.Y(0)) + attr("x2", F.X(E.w[j][0])) +
             attr("y2", F.Y(E.w[j][1])) + attr("style", std::string("stroke:") + st.color + ";stroke-width:1.4") +
             " marker-end=\"url(#" + marker_id(E.g->style) + ")\"/>\n";
    }
  }

  // (c) the torque axis: the cylinder f_x^2 + f_y^2 = 1 unrolled (angle of n, tau).
  {
    const double x0 = S, y0 = S;
    s += panel_frame(x0, y0, S, S, "torque axis: angle of n (deg) vs tau");
    const double pad = 0.08 * (tmax - tmin) + 0.05;
    draw::Frame F(x0 + 40, y0 + 28, S - 55, S - 60, -180, 180, tmin - pad, tmax + pad, false);
    s += draw::line(F.X(-180), F.Y(0), F.X(180), F.Y(0), "axis", "stroke:#b0b0b0");
    for (int a = -180; a <= 180; a += 90) {
      s += draw::line(F.X(a), F.Y(tmin - pad), F.X(a), F.Y(tmin - pad) + 4, "tick", "stroke:#808080");
      s += draw::text(F.X(a), F.Y(tmin - pad) + 16, std::to_string(a), "font-size:10px;fill:#707070", "middle");
    }
    for (double t : {tmin, 0.0, tmax}) s += draw::text(F.X(-180) - 4, F.Y(t) + 4, draw::fmt(t, 2), "font-size:10px;fill:#707070", "end");
    for (std::size_t i = 0; i < n; ++i) {
      const Edge& e = P.edge(i);
      const double a = std::atan2(e.uny, e.unx) * 180 / M_PI;
      s += draw::line(F.X(a), F.Y(e.l), F.X(a), F.Y(e.u), "wrench-segment", "stroke:#7a7a7a;stroke-width:2");
      s += draw::text(F.X(a), F.Y(e.u) - 4, std::to_string(i), "font-size:10px;fill:#6a7a8a", "middle");
    }
    if (fc) {
      s += draw::line(F.X(-180), F.Y(kw), F.X(180), F.Y(kw), "mw-ball-extent", "stroke:#1f5fbf;stroke-dasharray:4,3");
      s += draw::line(F.X(-180), F.Y(-kw), F.X(180), F.Y(-kw), "mw-ball-extent", "stroke:#1f5fbf;stroke-dasharray:4,3");
    }
    for (const Evaluated& E : ev) {
      const GraspStyle st = style_of(E.g->style);
      for (int j = 0; j < 4; ++j) {
        const double a = std::atan2(E.w[j][1], E.w[j][0]) * 180 / M_PI;
        s += draw::circle(F.X(a), F.Y(E.w[j][2]), 4, "wrench", std::string("fill:") + st.fill + ";stroke:" + st.stroke);
      }
    }
  }
  s += "</g>\n";
  return s;
}

}  // namespace

std::string draw_svg(const Polygon& P, const std::vector<DrawnGrasp>& grasps, const DrawOptions& o) {
  std::vector<Evaluated> ev;
  for (const DrawnGrasp& g : grasps) {
    Evaluated E{&g, evaluate_grasp(P, g.fingers), {}};
    for (int j = 0; j < 4; ++j) E.w[j] = finger_wrench_double(P, g.fingers[j]);
    ev.push_back(std::move(E));
  }
  const double S = o.panel;
  const double W = o.wrench_space ? 2 * S : S;
  const double legend = 12 + 16.0 * static_cast<double>(1 + ev.size() + (o.wrench_space ? 1 : 0));
  const double H = (o.wrench_space ? 2 * S : S) + legend;
  std::string s = draw::header(W, H);
  s += defs();
  s += polygon_panel(P, ev, 0, 0, S, o);
  if (o.wrench_space) s += wrench_panels(P, ev, S);
  // Legend.
  double y = (o.wrench_space ? 2 * S : S) + 16;
  s += "<g class=\"legend\">\n";
  s += draw::text(8, y, std::to_string(P.size()) + "-gon; centroid (red) is the torque origin; rho = " +
                           draw::fmt(P.rho_double(), 4) + (P.rational_normal() ? "; rational-normal" : ""),
                 "font-size:11px;fill:#404040");
  for (const Evaluated& E : ev) {
    y += 16;
    const GraspStyle st = style_of(E.g->style);
    std::string t = (E.g->label.empty() ? std::string("grasp") : E.g->label) + " (" + st.name + " fingers): ";
    if (E.q.closure.force_closure)
      t += "M_w = " + draw::fmt(mw_of(E)) + ", M_f = " + draw::fmt(mf_of(E));
    else
      t += "not force closure (M_w = M_f = 0)";
    s += draw::circle(14, y - 4, 5, "legend-finger", std::string("fill:") + st.fill + ";stroke:" + st.stroke);
    s += draw::text(26, y, t, "font-size:12px");
  }
  if (o.wrench_space) {
    y += 16;
    s += draw::text(8, y,
                   ev.empty() || !ev[0].q.closure.force_closure
                       ? "wrench segments W(e) in gray"
                       : "wrench segments W(e) gray; blue: ball of radius M_w; red dashed: -W(P) scaled by M_f (first grasp)",
                   "font-size:11px;fill:#404040");
  }
  s += "</g>\n</svg>\n";
  return s;
}

std::string histogram_svg(const std::vector<double>& values, const HistogramOptions& o) {
  const int bins = std::max(1, o.bins);
  std::vector<int> count(static_cast<std::size_t>(bins), 0);
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    int b = static_cast<int>(std::floor(std::clamp(v, 0.0, 1.0) * bins));
    if (b >= bins) b = bins - 1;
    ++count[static_cast<std::size_t>(b)];
  }
  const int maxc = std::max(1, *std::max_element(count.begin(), count.end()));
  const double W = 520, H = 320, L = 50, R = 20, T = 40, B = 50;
  std::string s = draw::header(W, H);
  s += draw::text(W / 2, 22, o.title, "font-size:14px;font-weight:bold", "middle");
  draw::Frame F(L, T, W - L - R, H - T - B, 0, 1, 0, maxc, false);
  if (o.band_lo >= 0 && o.band_hi > o.band_lo) {
    s += "<rect class=\"band\"" + attr("x", F.X(o.band_lo)) + attr("y", F.Y(maxc)) +
         attr("width", F.X(o.band_hi) - F.X(o.band_lo)) + attr("height", F.Y(0) - F.Y(maxc)) +
         " style=\"fill:#f3d9a0;fill-opacity:0.5\"/>\n";
    s += draw::text((F.X(o.band_lo) + F.X(o.band_hi)) / 2, F.Y(maxc) - 4, o.band_label, "font-size:10px;fill:#806020", "middle");
  }
  for (int b = 0; b < bins; ++b) {
    const double x0 = F.X(static_cast<double>(b) / bins), x1 = F.X(static_cast<double>(b + 1) / bins);
    const int c = count[static_cast<std::size_t>(b)];
    s += "<rect class=\"bar\"" + attr("x", x0 + 1) + attr("y", F.Y(c)) + attr("width", x1 - x0 - 2) +
         attr("height", F.Y(0) - F.Y(c)) + attr("data-count", std::to_string(c)) +
         " style=\"fill:#4a78b0;stroke:#2a4870\"/>\n";
  }
  s += draw::line(F.X(0), F.Y(0), F.X(1), F.Y(0), "axis", "stroke:#000000");
  s += draw::line(F.X(0), F.Y(0), F.X(0), F.Y(maxc), "axis", "stroke:#000000");
  for (int k = 0; k <= 4; ++k) {
    const double x = k / 4.0;
    s += draw::line(F.X(x), F.Y(0), F.X(x), F.Y(0) + 4, "tick", "stroke:#000000");
    s += draw::text(F.X(x), F.Y(0) + 16, std::to_string(25 * k) + "%", "font-size:11px", "middle");
  }
  const int step = std::max(1, maxc / 5);
  for (int c = 0; c <= maxc; c += step) s += draw::text(F.X(0) - 6, F.Y(c) + 4, std::to_string(c), "font-size:11px", "end");
  s += draw::text(W / 2, H - 12, o.xlabel + " (" + std::to_string(values.size()) + " polygons)", "font-size:12px", "middle");
  s += "</svg>\n";
  return s;
}

}  // namespace grasp
