// The polygon: simple, rational vertices, stored counter-clockwise (MATH.md §1),
// with its exact mass properties and the per-edge data that wrenches are made of.
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "grasp/interval.hpp"
#include "grasp/number.hpp"

namespace grasp {

struct Point {
  Rational x, y;
};
inline bool operator==(const Point& a, const Point& b) { return a.x == b.x && a.y == b.y; }
inline bool operator!=(const Point& a, const Point& b) { return !(a == b); }

// cross(a, b) = a.x b.y - a.y b.x
inline Rational cross(const Rational& ax, const Rational& ay, const Rational& bx, const Rational& by) {
  return ax * by - ay * bx;
}

// The float fields of a polygon built without them (Polygon::from_vertices(v, false)).
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Edge i runs from v_i to v_{i+1}. With d = v_{i+1} - v_i and the unnormalised inward
// normal N = (-d.y, d.x) (so n = N / L), the rational moment of a finger at
// p = v_i + s d is M(s) = cross(p - c, N) = m0 + s * L^2, and its torque is
// t(s) = M(s) / (L rho), increasing in s from l to u = l + L / rho.
struct Edge {
  Point a, b;           // v_i, v_{i+1}
  Rational dx, dy;      // d = b - a
  Rational nx, ny;      // N = (-dy, dx), exact
  Rational len2;        // L^2, exact
  bool rational_length; // L is rational (Pythagorean direction)
  Rational len;         // L when rational_length, else 0
  Rational m0;          // cross(a - c, N), exact
  // Floats (for optimizer fast paths; never for a sign decision).
  double L = kNaN, unx = kNaN, uny = kNaN;  // L and the unit inward normal n
  double l = kNaN, u = kNaN;                // torque range [l, u]
};

class Polygon {
 public:
  // Validates and builds. Throws InputError (see error.hpp) on any invalid input.
  // Consecutive collinear vertices are merged (each merge adds a warning);
  // clockwise input is reversed (reversed() tells, and a warning says so).
  // floats = false: only the exact data; the edges' float fields and rho_double() are NaN
  // (for the checker, which reads only exact data: a third of the work at n = 30).
  static Polygon from_vertices(std::vector<Point> vertices, bool floats = true);
  // The same polygon (every field equal) by the rational formulas alone, without the
  // common-denominator integers from_vertices uses where it can: for tests.
  static Polygon from_vertices_rational(std::vector<Point> vertices);

  std::size_t size() const { return v_.size(); }
  const std::vector<Point>& vertices() const { return v_; }
  const std::vector<Edge>& edges() const { return e_; }
  const Edge& edge(std::size_t i) const { return e_[i]; }
  const std::vector<std::string>& warnings() const { return warnings_; }
  bool reversed() const { return reversed_; }
  // Original input index of each stored vertex (after reversal and merging).
  const std::vector<std::size_t>& input_index() const { return input_index_; }

  const Rational& area() const { return area_; }
  const Point& centroid() const { return c_; }
  const Rational& polar_moment() const { return j_; }  // J about the centroid
  const Rational& rho2() const { return rho2_; }       // J / A
  Interval rho(unsigned long prec = kDefaultPrecision) const;
  // Enclosure of edge i's length L: a point when L is rational, else sqrt(L^2).
  Interval length(std::size_t i, unsigned long prec = kDefaultPrecision) const;
  double rho_double() const { return rho_d_; }
  // Every edge has rational length (MATH.md §4).
  bool rational_normal() const { return rational_normal_; }

  // Finger point p = v_i + s d_i.
  Point point(std::size_t edge, const Rational& s) const;

 private:
  static Polygon build(std::vector<Point> vertices, bool integers, bool floats);
  std::vector<Point> v_;
  std::vector<Edge> e_;
  std::vector<std::string> warnings_;
  std::vector<std::size_t> input_index_;
  bool reversed_ = false;
  Rational area_, j_, rho2_;
  Point c_;
  double rho_d_ = kNaN;
  bool rational_normal_ = false;
};

// Per edge its normal's direction class, exact: edges i and j share a class iff their
// normals are parallel and point the same way. Classes are numbered 0, 1, ... in the order
// of their first edge. O(n log n): each normal (a/b, c/d) is reduced to the primitive
// integer vector of (a d, c b).
std::vector<int> normal_direction_classes(const Polygon& P);

// Reader limits (README, "Limits"): past them a file is refused with
// InputError(TooLarge), exit 2, before any work proportional to it.
constexpr std::size_t kMaxPolygonVertices = 1000000;
constexpr std::size_t kMaxNumberChars = 20000;          // characters of one coordinate
constexpr std::size_t kMaxTextLineChars = 100000;       // one line of a text polygon
constexpr int kMaxPolygonJsonDepth = 16;                // nesting of a JSON polygon
constexpr std::size_t kMaxPolygonFileBytes = 256u << 20;

// Reads a polygon file: plain text (one "x y" or "x, y" per line, '#' comments,
// blank lines) or JSON ({"vertices": [[x, y], ...]}, numbers or strings); JSON is
// recognised by a first non-blank character '{'. Numbers are read exactly.
std::vector<Point> read_vertices(const std::string& path);
std::vector<Point> parse_vertices_text(const std::string& text);
std::vector<Point> parse_vertices_json(const std::string& text);
Polygon load_polygon(const std::string& path);

// Exact simplicity test (CGAL, exact rational predicates). Returns true when the
// closed polygonal chain is simple. Assumes no repeated consecutive vertices.
bool is_simple_exact(const std::vector<Point>& v);

}  // namespace grasp
