// Private to src/draw: a small SVG text builder.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

#include "grasp/draw.hpp"

namespace grasp::draw {

// A coordinate or length with two decimals ("0" for non-finite values, never "nan").
inline std::string num(double v) {
  if (!std::isfinite(v)) v = 0;
  char b[48];
  std::snprintf(b, sizeof b, "%.2f", v);
  std::string s = b;
  if (s == "-0.00") s = "0.00";
  return s;
}

inline std::string fmt(double v, int digits = 4) {
  if (!std::isfinite(v)) return "n/a";
  char b[48];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

// An attribute list builder: attr("x", 1.5) -> ` x="1.50"`.
inline std::string attr(const char* name, double v) { return std::string(" ") + name + "=\"" + num(v) + "\""; }
inline std::string attr(const char* name, const std::string& v) {
  return std::string(" ") + name + "=\"" + xml_escape(v) + "\"";
}
inline std::string attr(const char* name, const char* v) { return attr(name, std::string(v)); }

inline std::string line(double x1, double y1, double x2, double y2, const std::string& cls, const std::string& style) {
  return "<line" + attr("class", cls) + attr("x1", x1) + attr("y1", y1) + attr("x2", x2) + attr("y2", y2) +
         attr("style", style) + "/>\n";
}

inline std::string circle(double cx, double cy, double r, const std::string& cls, const std::string& style,
                          const std::string& extra = "") {
  return "<circle" + attr("class", cls) + attr("cx", cx) + attr("cy", cy) + attr("r", r) + attr("style", style) + extra +
         "/>\n";
}

inline std::string text(double x, double y, const std::string& t, const std::string& style = "font-size:12px",
                        const char* anchor = "start") {
  return "<text" + attr("x", x) + attr("y", y) + attr("text-anchor", anchor) + attr("style", style) + ">" +
         xml_escape(t) + "</text>\n";
}

inline std::string header(double w, double h) {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\"" +
         attr("width", w) + attr("height", h) + " viewBox=\"0 0 " + num(w) + " " + num(h) +
         "\" style=\"font-family:Helvetica,Arial,sans-serif\">\n" + "<rect" + attr("x", 0.0) + attr("y", 0.0) +
         attr("width", w) + attr("height", h) + " style=\"fill:#ffffff\"/>\n";
}

// Maps a data box onto a screen box, y up; equal scales when `equal`.
struct Frame {
  double sx0, sy0, sw, sh;          // screen box
  double minx, maxx, miny, maxy;    // data box
  double kx = 1, ky = 1, ox = 0, oy = 0;
  Frame(double sx0_, double sy0_, double sw_, double sh_, double minx_, double maxx_, double miny_, double maxy_,
        bool equal)
      : sx0(sx0_), sy0(sy0_), sw(sw_), sh(sh_), minx(minx_), maxx(maxx_), miny(miny_), maxy(maxy_) {
    double dx = maxx - minx, dy = maxy - miny;
    if (!(dx > 0)) dx = 1;
    if (!(dy > 0)) dy = 1;
    kx = sw / dx;
    ky = sh / dy;
    if (equal) kx = ky = std::min(kx, ky);
    ox = sx0 + (sw - kx * dx) / 2;
    oy = sy0 + (sh - ky * dy) / 2;
  }
  double X(double x) const { return ox + (x - minx) * kx; }
  double Y(double y) const { return oy + (maxy - y) * ky; }
};

}  // namespace grasp::draw
