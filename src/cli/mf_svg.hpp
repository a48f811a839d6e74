// Tiny SVG helpers for the M_f commands (floats; drawing only).
#pragma once

#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace grasp::cli {

using P2 = std::array<double, 2>;

// Keeps the part of poly where a.x + b.y + c >= 0 (Sutherland-Hodgman).
inline std::vector<P2> clip(const std::vector<P2>& poly, double a, double b, double c) {
  std::vector<P2> out;
  const std::size_t n = poly.size();
  for (std::size_t k = 0; k < n; ++k) {
    const P2 &p = poly[k], &q = poly[(k + 1) % n];
    const double fp = a * p[0] + b * p[1] + c, fq = a * q[0] + b * q[1] + c;
    if (fp >= 0) out.push_back(p);
    if ((fp >= 0) != (fq >= 0)) {
      const double t = fp / (fp - fq);
      out.push_back({p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])});
    }
  }
  return out;
}

inline std::vector<P2> convex_hull(std::vector<P2> pts) {
  std::sort(pts.begin(), pts.end());
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return pts;
  auto cr = [](const P2& o, const P2& a, const P2& b) {
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  };
  std::vector<P2> h(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cr(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cr(h[k - 2], h[k - 1], pts[i - 1]) <= 0) --k;
    h[k++] = pts[i - 1];
  }
  h.resize(k - 1);
  return h;
}

inline std::string color(std::size_t k) {
  const double hue = std::fmod(k * 0.618033988749895, 1.0) * 360.0;
  char buf[64];
  std::snprintf(buf, sizeof buf, "hsl(%.0f,65%%,72%%)", hue);
  return buf;
}

inline std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

// Maps a world box to a panel [x0, x0 + w] x [y0, y0 + h] (y up).
struct View {
  double wx0, wy0, wx1, wy1, x0, y0, w, h;
  P2 map(const P2& p) const {
    return {x0 + (p[0] - wx0) / (wx1 - wx0) * w, y0 + h - (p[1] - wy0) / (wy1 - wy0) * h};
  }
  std::string points(const std::vector<P2>& poly) const {
    std::string s;
    for (const auto& p : poly) {
      P2 q = map(p);
      s += num(q[0]) + "," + num(q[1]) + " ";
    }
    return s;
  }
};

}  // namespace grasp::cli
