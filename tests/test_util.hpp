// Helpers shared by the kernel tests. Everything here is written independently of
// the kernel's own formulas (rows, determinants, square roots), so that a test
// comparing the kernel with these helpers compares two separate computations.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "grasp/error.hpp"
#include "grasp/grasp.hpp"
#include "grasp/number.hpp"
#include "grasp/polygon.hpp"
#include "cli_util.hpp"

namespace gt {

using grasp::Finger;
using grasp::Grasp;
using grasp::Point;
using grasp::Polygon;
using grasp::Rational;
using grasp::Row;

inline Rational q(long p, long d = 1) {
  Rational r(p, d);
  r.canonicalize();
  return r;
}
inline Point pt(const Rational& x, const Rational& y) { return Point{x, y}; }
inline Point pt(long x, long y) { return Point{Rational(x), Rational(y)}; }

inline std::vector<Point> pts(std::initializer_list<std::array<long, 2>> l) {
  std::vector<Point> v;
  for (const auto& a : l) v.push_back(pt(a[0], a[1]));
  return v;
}

inline Grasp grasp_of(std::initializer_list<std::pair<std::size_t, Rational>> l) {
  Grasp g;
  std::size_t j = 0;
  for (const auto& f : l) g[j++] = Finger{f.first, f.second};
  return g;
}

// ---- shapes used across the suite (all counter-clockwise) -------------------
inline std::vector<Point> unit_square() { return pts({{0, 0}, {1, 0}, {1, 1}, {0, 1}}); }
inline std::vector<Point> rect_2x1() { return pts({{0, 0}, {2, 0}, {2, 1}, {0, 1}}); }
inline std::vector<Point> triangle_345() { return pts({{0, 0}, {4, 0}, {0, 3}}); }
// Hexagon with edges (6,0), (3,4), (0,3), (-4,3), (-5,0), (0,-10): lengths 6,5,3,5,5,10.
inline std::vector<Point> hexagon_345() { return pts({{0, 0}, {6, 0}, {9, 4}, {9, 7}, {5, 10}, {0, 10}}); }
// A non-convex rational-normal polygon (an L).
inline std::vector<Point> l_shape() { return pts({{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 3}, {0, 3}}); }
// Not rational-normal: edge lengths 3, sqrt 5, sqrt 10, sqrt 10.
inline std::vector<Point> quad_irrational() { return pts({{0, 0}, {3, 0}, {4, 2}, {1, 3}}); }

// ---- independent exact arithmetic --------------------------------------------
// Exact square root of a non-negative rational, when it is rational.
inline bool exact_sqrt(const Rational& x, Rational* r) {
  if (x < 0) return false;
  mpz_class n = x.get_num(), d = x.get_den(), rn, rd, remn, remd;
  mpz_sqrtrem(rn.get_mpz_t(), remn.get_mpz_t(), n.get_mpz_t());
  mpz_sqrtrem(rd.get_mpz_t(), remd.get_mpz_t(), d.get_mpz_t());
  if (remn != 0 || remd != 0) return false;
  *r = Rational(rn, rd);
  r->canonicalize();
  return true;
}

// Determinant by the rule of Sarrus (the kernel expands along the first row).
inline Rational det_sarrus(const Row& a, const Row& b, const Row& c) {
  return a[0] * b[1] * c[2] + a[1] * b[2] * c[0] + a[2] * b[0] * c[1] - a[2] * b[1] * c[0] -
         a[0] * b[2] * c[1] - a[1] * b[0] * c[2];
}

// Mass properties by a triangle fan from the origin (a different formula from the
// kernel's shoelace sums): triangle (0, a, b) has signed area cross(a, b)/2, centroid
// (a + b)/3 and second moment about the origin A/6 (|a|^2 + |b|^2 + a.b).
struct Mass {
  Rational A, cx, cy, J, rho2;
};
inline Mass indep_mass(const std::vector<Point>& v) {
  Mass m;
  Rational Mx = 0, My = 0, JO = 0;
  m.A = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Point& a = v[i];
    const Point& b = v[(i + 1) % v.size()];
    Rational At = (a.x * b.y - a.y * b.x) / 2;
    m.A += At;
    Mx += At * (a.x + b.x) / 3;
    My += At * (a.y + b.y) / 3;
    JO += At / 6 * (a.x * a.x + a.y * a.y + b.x * b.x + b.y * b.y + a.x * b.x + a.y * b.y);
  }
  m.cx = Mx / m.A;
  m.cy = My / m.A;
  m.J = JO - m.A * (m.cx * m.cx + m.cy * m.cy);
  m.rho2 = m.J / m.A;
  return m;
}

// The row (N.x, N.y, M) of a finger on edge e of the vertex list v at parameter s,
// with the torque origin o: N = (-d.y, d.x) and M = cross(p - o, N), which for this N
// equals (p - o) . d.
inline Row indep_row(const std::vector<Point>& v, std::size_t e, const Rational& s, const Point& o) {
  const Point& a = v[e];
  const Point& b = v[(e + 1) % v.size()];
  Rational dx = b.x - a.x, dy = b.y - a.y;
  Rational px = a.x + s * dx, py = a.y + s * dy;
  return Row{Rational(-dy), dx, Rational((px - o.x) * dx + (py - o.y) * dy)};
}

inline Rational edge_len_exact(const std::vector<Point>& v, std::size_t e) {
  const Point& a = v[e];
  const Point& b = v[(e + 1) % v.size()];
  Rational L2 = (b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y), L;
  if (!exact_sqrt(L2, &L)) ADD_FAILURE() << "edge " << e << " has irrational length";
  return L;
}

// (-1)^i det of the three rows other than i, with Sarrus.
inline std::array<Rational, 4> alt_dets(const std::array<Row, 4>& r) {
  static const int o[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};
  std::array<Rational, 4> d;
  for (int i = 0; i < 4; ++i) {
    d[i] = det_sarrus(r[o[i][0]], r[o[i][1]], r[o[i][2]]);
    if (i % 2) d[i] = -d[i];
  }
  return d;
}

// ---- an independent floating-point evaluation (long double) -------------------
// Straight from MATH.md §1-§3 in wrench coordinates: mass properties by the shoelace
// formulas, unit wrenches w = (n, cross(p - c, n) / rho), facet planes through three
// wrenches, M_w = min |D_i| / |N_i|, M_f = min |D_i| / max_q sgn(D_i) N_i . q over q = -W_v.
struct FloatQuality {
  bool fc = false;
  long double mw = 0, mf = 0;
};
inline FloatQuality float_quality(const std::vector<Point>& v, const Grasp& g) {
  using LD = long double;
  const std::size_t n = v.size();
  std::vector<LD> x(n), y(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = v[i].x.get_d();
    y[i] = v[i].y.get_d();
  }
  LD A2 = 0, cx = 0, cy = 0, J = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t k = (i + 1) % n;
    LD cr = x[i] * y[k] - x[k] * y[i];
    A2 += cr;
    cx += (x[i] + x[k]) * cr;
    cy += (y[i] + y[k]) * cr;
    J += cr * (x[i] * x[i] + x[i] * x[k] + x[k] * x[k] + y[i] * y[i] + y[i] * y[k] + y[k] * y[k]);
  }
  const LD A = A2 / 2;
  cx /= 3 * A2;
  cy /= 3 * A2;
  J = J / 12 - A * (cx * cx + cy * cy);
  const LD rho = std::sqrt(J / A);
  using W = std::array<LD, 3>;
  auto wrench = [&](std::size_t e, LD s) {
    std::size_t k = (e + 1) % n;
    LD dx = x[k] - x[e], dy = y[k] - y[e], L = std::sqrt(dx * dx + dy * dy);
    LD nx = -dy / L, ny = dx / L, px = x[e] + s * dx - cx, py = y[e] + s * dy - cy;
    return W{nx, ny, (px * ny - py * nx) / rho};
  };
  auto cr3 = [](const W& a, const W& b) {
    return W{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  };
  auto dot3 = [](const W& a, const W& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  std::array<W, 4> w;
  for (int j = 0; j < 4; ++j) w[j] = wrench(g[j].edge, g[j].s.get_d());
  static const int o[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};
  std::array<LD, 4> D;
  std::array<W, 4> N;
  for (int i = 0; i < 4; ++i) {
    const W &a = w[o[i][0]], &b = w[o[i][1]], &c = w[o[i][2]];
    D[i] = dot3(a, cr3(b, c));
    W ab = cr3(a, b), bc = cr3(b, c), ca = cr3(c, a);
    for (int k = 0; k < 3; ++k) N[i][k] = ab[k] + bc[k] + ca[k];
  }
  FloatQuality r;
  bool pos = true, neg = true;
  for (int i = 0; i < 4; ++i) {
    LD s = (i % 2) ? -D[i] : D[i];
    pos = pos && s > 0;
    neg = neg && s < 0;
  }
  r.fc = pos || neg;
  if (!r.fc) return r;
  r.mw = r.mf = 1e300L;
  for (int i = 0; i < 4; ++i) {
    r.mw = std::min(r.mw, std::fabs(D[i]) / std::sqrt(dot3(N[i], N[i])));
    LD best = -1e300L, sd = D[i] > 0 ? 1 : -1;
    for (std::size_t e = 0; e < n; ++e)
      for (int end = 0; end < 2; ++end) {
        W qv = wrench(e, end);
        for (auto& t : qv) t = -t;
        best = std::max(best, sd * dot3(N[i], qv));
      }
    r.mf = std::min(r.mf, std::fabs(D[i]) / best);
  }
  return r;
}

// ---- random rational-normal convex polygons ----------------------------------
// Edge directions are Pythagorean unit vectors; lengths are small rationals, the last
// two solved from the closing condition (a 2x2 linear system with rational data).
inline std::vector<Point> random_rational_normal_polygon(std::mt19937& rng) {
  static const long dirs[][3] = {{1, 0, 1},   {3, 4, 5},   {4, 3, 5},   {5, 12, 13}, {12, 5, 13},
                                 {0, 1, 1},   {-3, 4, 5},  {-4, 3, 5},  {-5, 12, 13}, {-12, 5, 13},
                                 {-1, 0, 1},  {-3, -4, 5}, {-4, -3, 5}, {-5, -12, 13}, {-12, -5, 13},
                                 {0, -1, 1},  {3, -4, 5},  {4, -3, 5},  {5, -12, 13}, {12, -5, 13}};
  const int nd = sizeof dirs / sizeof dirs[0];
  for (;;) {
    std::vector<int> pick;
    for (int k = 0; k < nd; ++k)
      if (std::uniform_int_distribution<int>(0, 3)(rng) == 0) pick.push_back(k);
    if (pick.size() < 3 || pick.size() > 9) continue;
    std::vector<std::pair<double, int>> byangle;
    for (int k : pick) byangle.push_back({std::atan2(double(dirs[k][1]), double(dirs[k][0])), k});
    std::sort(byangle.begin(), byangle.end());
    const std::size_t m = byangle.size();
    bool ok = true;  // consecutive directions less than pi apart (strictly convex turn)
    for (std::size_t k = 0; k < m && ok; ++k) {
      double a = byangle[k].first, b = byangle[(k + 1) % m].first + (k + 1 == m ? 2 * M_PI : 0);
      if (b - a >= M_PI - 1e-9) ok = false;
    }
    if (!ok) continue;
    std::vector<Rational> ux(m), uy(m), len(m);
    for (std::size_t k = 0; k < m; ++k) {
      const long* d = dirs[byangle[k].second];
      ux[k] = q(d[0], d[2]);
      uy[k] = q(d[1], d[2]);
    }
    Rational sx = 0, sy = 0;
    for (std::size_t k = 0; k + 2 < m; ++k) {
      len[k] = q(std::uniform_int_distribution<long>(1, 12)(rng), std::uniform_int_distribution<long>(1, 3)(rng));
      sx += len[k] * ux[k];
      sy += len[k] * uy[k];
    }
    // len[m-2] u[m-2] + len[m-1] u[m-1] = -(sx, sy)
    Rational det = ux[m - 2] * uy[m - 1] - uy[m - 2] * ux[m - 1];
    if (det == 0) continue;
    len[m - 2] = (-sx * uy[m - 1] + sy * ux[m - 1]) / det;
    len[m - 1] = (-ux[m - 2] * sy + uy[m - 2] * sx) / det;
    if (len[m - 2] <= 0 || len[m - 1] <= 0) continue;
    std::vector<Point> v;
    Rational x = 0, y = 0;
    for (std::size_t k = 0; k < m; ++k) {
      v.push_back(pt(x, y));
      x += len[k] * ux[k];
      y += len[k] * uy[k];
    }
    if (x != 0 || y != 0) continue;  // cannot happen; guards the algebra above
    return v;
  }
}

inline Rational random_s(std::mt19937& rng) {
  long d = std::uniform_int_distribution<long>(1, 8)(rng);
  return q(std::uniform_int_distribution<long>(0, d)(rng), d);
}

inline Grasp random_grasp(std::mt19937& rng, std::size_t n) {
  Grasp g;
  for (auto& f : g) f = Finger{std::uniform_int_distribution<std::size_t>(0, n - 1)(rng), random_s(rng)};
  return g;
}

// ---- files and the command line ----------------------------------------------
// Temporary files, unique per process, removed when the test program exits.

}  // namespace gt
