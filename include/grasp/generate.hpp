// Random polygons for experiments (issue 6): closed walks on an arrangement of random
// lines, and the exactness cases (grasps next to the force-closure boundary).
//
// The rule, "face-union-1" (docs in datasets/paper30/README.md):
//  1. Lines. `lines` random lines, each through an integer point drawn uniformly from
//     [1, box-1]^2, with a direction drawn uniformly from a fixed list: with
//     Pythagorean directions the list is (1,0), (0,1) and (+-a, b), (+-b, a) for every
//     primitive triple a^2 + b^2 = c^2 with c <= 200 (so every edge on such a line has
//     rational length); with general directions (a, b) is drawn with a uniform in
//     [-100, 100], b uniform in [0, 100] ((0,0) and duplicates redrawn). A line equal to
//     an earlier one is redrawn. Each line is clipped to the box [0, box]^2.
//  2. The arrangement of the clipped segments (CGAL Arrangement_2, exact rationals).
//     Its bounded faces are the cells of the line arrangement that lie inside the box.
//  3. A polygon is the boundary of a union of faces grown from a random face: draw a
//     target vertex count uniformly in [min_vertices, max_vertices]; start from a face
//     drawn uniformly; repeatedly draw a face uniformly among those adjacent (across a
//     boundary edge) to the union and add it, provided the new union's boundary is still
//     one simple closed walk (every boundary vertex of degree 2, one cycle) and has at
//     most max_vertices corners (collinear walk vertices merged). Stop at the first union
//     whose corner count lies in [target, max_vertices]. Restart from a new random face
//     when no neighbour can be added or after 64 faces. A polygon equal to an earlier
//     one is discarded and drawn again.
// Everything is drawn from std::mt19937_64 through the integer distribution below (not
// the std:: distributions, whose output differs between library versions), so a seed
// gives the same files everywhere. The lines come from mt19937_64(seed); polygon k from
// mt19937_64(mix(seed, k)), so polygon k does not depend on --count.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "grasp/grasp.hpp"
#include "grasp/polygon.hpp"

namespace grasp {

// Portable uniform integers from a std::mt19937_64 (whose output the standard fixes).
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : g_(seed) {}
  std::uint64_t next() { return g_(); }
  // Uniform in [0, n), n >= 1, by rejection (no modulo bias).
  std::uint64_t below(std::uint64_t n);
  // Uniform in [lo, hi], lo <= hi.
  std::int64_t uniform(std::int64_t lo, std::int64_t hi);

 private:
  std::mt19937_64 g_;
};

// SplitMix64 finaliser of seed and k: the seed of polygon k's generator.
std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t k);

// Primitive Pythagorean triples (a, b, c), a < b, a^2 + b^2 = c^2, c <= max_c, sorted by (c, a).
struct Triple {
  long a, b, c;
};
std::vector<Triple> pythagorean_triples(long max_c);

enum class LineDirections { Pythagorean, General };

struct GenerateOptions {
  int lines = 100;
  int count = 30;
  std::uint64_t seed = 1;
  LineDirections directions = LineDirections::Pythagorean;
  int min_vertices = 6;
  int max_vertices = 14;
  long box = 1000;  // the bounding box [0, box]^2
};

struct RandomLine {
  long px, py;  // an integer point on the line
  long dx, dy;  // its direction
};

struct GeneratedPolygon {
  std::vector<Point> vertices;  // counter-clockwise, no collinear vertices
  std::size_t faces = 0;        // arrangement faces in the union
  std::size_t restarts = 0;     // restarts before this polygon was found
};

struct GenerateResult {
  std::vector<RandomLine> lines;
  std::size_t arrangement_vertices = 0, arrangement_edges = 0, bounded_faces = 0;
  std::vector<GeneratedPolygon> polygons;
};

// Throws InputError(BadOption) for options out of range. Every polygon returned has
// passed Polygon::from_vertices without a warning and, with Pythagorean directions,
// is rational-normal (checked; a failure is a std::logic_error).
GenerateResult generate_polygons(const GenerateOptions& o);

const char* directions_name(LineDirections d);

// The text file for polygon `index`: header comments (tool, seed, rule, index), then
// one "x y" line per vertex with exact rationals.
std::string generated_polygon_text(const GenerateOptions& o, const GeneratedPolygon& p, std::size_t index);

// "poly_007.txt"
std::string generated_polygon_name(std::size_t index);

// ---- exactness cases -----------------------------------------------------------

struct ExactnessCase {
  std::string name;          // file stem, e.g. "rect_2x1_f1_D0_plus20"
  std::string polygon_name;  // where the polygon came from
  std::vector<Point> vertices;
  std::array<std::size_t, 4> edges{};
  std::array<Rational, 4> s;
  std::string construction;  // how s was made, human-readable
  int moved_finger = -1;     // the finger whose s was solved for
  int zero_facet = -1;       // the facet i with D_i = 0 at s*
  Rational boundary_s;       // s* (D_zero_facet = 0 there)
  int nudge_exponent = 0;    // s = s* + sign * 10^-nudge_exponent (0: s = s*)
  int nudge_sign = 0;
  // Verdicts
  bool force_closure = false;  // exact
  std::string signs;           // exact signs of (-1)^i D_i, e.g. "++0+"
  bool naive_double = false;   // the naive double test
};

// Builds the cases on the given polygons: for each, a force-closure base grasp with
// fingers at small-denominator positions, then for one finger and one facet the exact
// s* with D_i = 0, and s* itself and s* +- 10^-k for k in {20, 30} (and 10 for contrast).
std::vector<ExactnessCase> make_exactness_cases(const std::vector<std::pair<std::string, Polygon>>& polys);

// One case as JSON text ({"vertices": ...} at the top, so `grasp eval` reads it as a polygon).
std::string exactness_case_json(const ExactnessCase& c);
// The index: one line per case (name, verdict, signs, naive verdict, agreement).
std::string exactness_index_tsv(const std::vector<ExactnessCase>& cases);

// ---- frictional exactness cases (issue 12) ---------------------------------------
// Two contacts whose contact line is exactly an edge of the first contact's friction cone
// at mu: p = the midpoint of edge i, q where the ray p + t (N_i + sigma mu E_i) meets edge j
// (rational), kept when the grasp's exact mu* is mu (so no closure at mu, closure just
// above) and finger 1 is strictly inside its own cone (moving it closes on one side
// only); then q moved along edge j by +-10^-k (k = 10, 20, 30): one side closes, the other
// not. Verdicts: exact (friction_force_closure) and the float path (friction_eps_double > 0).
//
// K = 3, 4 fingers (make_friction_exactness_cases(..., K)): fingers 0..K-2 fixed on distinct
// edges (s = 1/2, 1/3, 2/5), the last finger on another edge at a root s* of a determinant
// of three primitive rows at mu (each is affine in that finger's s: only the torques move,
// all at the rate cross(E, N)) where force closure at mu switches (exact verdicts on both
// sides); kept when the grasp's exact mu* is mu and each nudge +-10^-k closes on one side
// only.
struct FrictionExactnessCase {
  std::string name, polygon_name;
  std::vector<Point> vertices;
  Rational mu;
  std::vector<Finger> fingers;
  std::size_t moved_finger = 1; // the finger on the boundary (the last one)
  Rational boundary_s;          // the moved finger's s on the boundary
  int nudge_exponent = 0, nudge_sign = 0;
  bool force_closure = false;   // exact
  bool float_path = false;      // friction_eps_double > 0
};
// fingers: K = 2, 3 or 4 (else InputError BadOption).
std::vector<FrictionExactnessCase> make_friction_exactness_cases(const std::vector<std::pair<std::string, Polygon>>& polys,
                                                                 const Rational& mu, int fingers = 2);
std::string friction_exactness_case_json(const FrictionExactnessCase& c);
std::string friction_exactness_index_tsv(const std::vector<FrictionExactnessCase>& cases);

}  // namespace grasp
