// Issue 11 (certify's and every command's set-up): Polygon::from_vertices computes its
// exact data over one common denominator in integers, and tests simplicity in doubles
// where the scaled coordinates are exact doubles. Every field must equal the rational
// formulas' (from_vertices_rational), and every bad input must fail alike; the checker's
// build without floats has the same exact data.
#include <dirent.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

#include "test_util.hpp"

namespace {

using grasp::Point;
using grasp::Polygon;
using grasp::Rational;

void expect_same(const Polygon& a, const Polygon& b, const std::string& what, bool floats = true) {
  SCOPED_TRACE(what);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.vertices(), b.vertices());
  EXPECT_EQ(a.warnings(), b.warnings());
  EXPECT_EQ(a.reversed(), b.reversed());
  EXPECT_EQ(a.input_index(), b.input_index());
  EXPECT_EQ(a.area(), b.area());
  EXPECT_EQ(a.centroid(), b.centroid());
  EXPECT_EQ(a.polar_moment(), b.polar_moment());
  EXPECT_EQ(a.rho2(), b.rho2());
  if (floats) EXPECT_EQ(a.rho_double(), b.rho_double());
  else EXPECT_TRUE(std::isnan(a.rho_double()));
  EXPECT_EQ(a.rational_normal(), b.rational_normal());
  for (std::size_t i = 0; i < a.size(); ++i) {
    const grasp::Edge &x = a.edge(i), &y = b.edge(i);
    EXPECT_TRUE(x.a == y.a && x.b == y.b) << "edge " << i;
    EXPECT_TRUE(x.dx == y.dx && x.dy == y.dy && x.nx == y.nx && x.ny == y.ny) << "edge " << i;
    EXPECT_TRUE(x.len2 == y.len2 && x.rational_length == y.rational_length && x.len == y.len) << "edge " << i;
    EXPECT_EQ(x.m0, y.m0) << "edge " << i;
    // every operand canonical (the integer path builds its rationals from num / den)
    for (const Rational* q : {&x.dx, &x.dy, &x.nx, &x.ny, &x.len2, &x.len, &x.m0}) {
      Rational c = *q;
      c.canonicalize();
      EXPECT_TRUE(c.get_num() == q->get_num() && c.get_den() == q->get_den()) << "edge " << i;
    }
    if (!floats) {  // a polygon built without its floats has none
      EXPECT_TRUE(std::isnan(x.L) && std::isnan(x.unx) && std::isnan(x.uny) && std::isnan(x.l) && std::isnan(x.u));
      continue;
    }
    EXPECT_EQ(x.L, y.L);
    EXPECT_EQ(x.unx, y.unx);
    EXPECT_EQ(x.uny, y.uny);
    EXPECT_EQ(x.l, y.l);
    EXPECT_EQ(x.u, y.u);
  }
}

// Both builds of v: the same polygon, or the same error (code and message).
void compare(const std::vector<Point>& v, const std::string& what, std::size_t* built, std::size_t* refused) {
  std::string ea, eb;
  std::unique_ptr<Polygon> a, b;
  try {
    a = std::make_unique<Polygon>(Polygon::from_vertices(v));
  } catch (const grasp::InputError& e) {
    ea = std::string(grasp::error_code_name(e.code())) + ": " + e.what();
  }
  try {
    b = std::make_unique<Polygon>(Polygon::from_vertices_rational(v));
  } catch (const grasp::InputError& e) {
    eb = std::string(grasp::error_code_name(e.code())) + ": " + e.what();
  }
  EXPECT_EQ(ea, eb) << what;
  ASSERT_EQ(bool(a), bool(b)) << what;
  if (a) {
    expect_same(*a, *b, what);
    expect_same(Polygon::from_vertices(v, false), *b, what + " (exact data only)", false);
    ++*built;
  } else {
    ++*refused;
  }
}

std::vector<std::string> files_in(const std::string& dir) {
  std::vector<std::string> out;
  if (DIR* d = opendir(dir.c_str())) {
    while (dirent* e = readdir(d)) {
      const std::string f = e->d_name;
      if (f.size() > 4 && (f.substr(f.size() - 4) == ".txt" || f.substr(f.size() - 5) == ".json")) out.push_back(dir + "/" + f);
    }
    closedir(d);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST(PolygonBuild, Issue11CommonDenominatorEqualsRationalFormulas) {
  std::size_t built = 0, refused = 0;
  std::vector<std::vector<Point>> shapes;
  for (const char* dir : {"datasets/shapes", "datasets/paper30", "datasets/exactness"})
    for (const std::string& f : files_in(std::string(GRASP_SOURCE_DIR) + "/" + dir)) {
      std::vector<Point> v;
      try {
        v = grasp::read_vertices(f);
      } catch (const grasp::InputError&) {
        continue;  // not a polygon file
      }
      compare(v, f, &built, &refused);
      shapes.push_back(v);
    }
  ASSERT_GE(shapes.size(), 20u);
  // every bad file that parses: the same refusal (or the same polygon)
  for (const std::string& f : files_in(std::string(GRASP_SOURCE_DIR) + "/datasets/bad")) {
    try {
      compare(grasp::read_vertices(f), f, &built, &refused);
    } catch (const grasp::InputError&) {
    }
  }
  // similar copies: scaled by 10^+-80 and 10^+-3000, translated by 10^50, clockwise, with a
  // collinear vertex in the middle of edge 0 (merged), and over denominators that are
  // distinct primes (their lcm is their product: the rational formulas are used)
  std::mt19937 rng(11);
  const std::vector<Rational> scales{Rational(1), Rational(1, 3), Rational(grasp::Integer("1" + std::string(80, '0'))),
                                     Rational(1, grasp::Integer("1" + std::string(3000, '0')))};
  const std::vector<long> primes{1000003, 1000033, 1000037, 1000039, 1000081, 1000099, 1000117, 1000121};
  for (std::size_t s = 0; s < shapes.size(); s += 3)
    for (const Rational& k : scales) {
      std::vector<Point> v;
      for (const Point& p : shapes[s]) v.push_back({p.x * k + Rational(grasp::Integer("1" + std::string(50, '0'))), p.y * k});
      compare(v, "scaled shape " + std::to_string(s), &built, &refused);
      std::vector<Point> cw(v.rbegin(), v.rend());
      compare(cw, "clockwise", &built, &refused);
      std::vector<Point> mid = v;
      mid.insert(mid.begin() + 1, Point{(v[0].x + v[1].x) / 2, (v[0].y + v[1].y) / 2});
      compare(mid, "with a collinear vertex", &built, &refused);
      std::vector<Point> pr;
      for (std::size_t i = 0; i < v.size(); ++i) {
        const long q = primes[i % primes.size()] * (1 + long(rng() % 5));
        pr.push_back({Rational(grasp::Integer(v[i].x * q), q), Rational(grasp::Integer(v[i].y * q), q)});
        pr.back().x.canonicalize();
        pr.back().y.canonicalize();
      }
      compare(pr, "prime denominators", &built, &refused);
    }
  // random star polygons of decimal coordinates (the benchmarks' kind), and bow ties
  for (int t = 0; t < 40; ++t) {
    const std::size_t n = 3 + rng() % 40;
    std::vector<Point> v;
    for (std::size_t i = 0; i < n; ++i) {
      const double a = 2 * M_PI * (double(i) + 0.3 * double(rng() % 1000) / 1000) / double(n);
      const long r = 500 + long(rng() % 500);
      v.push_back({Rational(long(std::lround(r * std::cos(a) * 1000)), 1000000), Rational(long(std::lround(r * std::sin(a) * 1000)), 1000000)});
      v.back().x.canonicalize();
      v.back().y.canonicalize();
    }
    compare(v, "star " + std::to_string(t), &built, &refused);
    if (n >= 4) std::swap(v[1], v[2]);  // often self-intersecting
    compare(v, "swapped star " + std::to_string(t), &built, &refused);
  }
  EXPECT_GE(built, 100u);
  EXPECT_GE(refused, 10u);
}
