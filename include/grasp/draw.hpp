// SVG figures (issue 6): a polygon with grasps (the paper's Figs. 1, 7, 8), the wrench
// space of a grasp (Figs. 2 and 6), and histograms. Plain SVG text, no library.
//
// Element classes a reader (or a test) can rely on:
//   path.polygon        the polygon (one per figure)
//   circle.centroid     the torque origin (area centroid)
//   circle.finger       one per finger (data-grasp, data-finger, data-edge attributes)
//   line.force          the force arrow of each finger (inward normal)
//   g.wrench-space      the wrench-space panels, when asked for
//   line.wrench-segment, line.tetrahedron-edge, circle.mw-ball, line.mf-adversary
//   rect.bar            histogram bars
#pragma once

#include <string>
#include <vector>

#include "grasp/grasp.hpp"
#include "grasp/polygon.hpp"

namespace grasp {

enum class FingerStyle { White, Black, Gray };

struct DrawnGrasp {
  Grasp fingers;
  std::string label;  // e.g. "G_w*"
  FingerStyle style = FingerStyle::Gray;
};

struct DrawOptions {
  bool wrench_space = false;  // add the wrench-space panels for the first grasp
  std::string title;          // printed above the polygon
  int panel = 420;            // panel size in px
  bool edge_labels = true;    // edge indices at the edge midpoints
};

// The whole SVG document. Qualities in the legend come from evaluate_grasp.
std::string draw_svg(const Polygon& P, const std::vector<DrawnGrasp>& grasps, const DrawOptions& o);

// Frictional grasps (issue 12, src/draw/friction_draw.cpp): the polygon with the friction
// cones at 2..6 fingers (path.friction-cone) and the wrench space with the primitive
// wrenches (circle.primitive-wrench) and the edges of their hull (line.hull-edge); the
// legend gives the exact force-closure verdict, eps_mu and mu*.
std::string draw_friction_svg(const Polygon& P, const std::vector<Finger>& fingers, const Rational& mu,
                              const DrawOptions& o);

// A histogram of values in [0, 1] (as percentages), `bins` equal bins; an optional
// shaded band [band_lo, band_hi] (e.g. the paper's range) with its label.
struct HistogramOptions {
  std::string title, xlabel;
  int bins = 20;
  double band_lo = -1, band_hi = -1;
  std::string band_label;
};
std::string histogram_svg(const std::vector<double>& values, const HistogramOptions& o);

// Text escaped for XML character data and attribute values.
std::string xml_escape(const std::string& s);

}  // namespace grasp
