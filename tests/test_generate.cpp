// grasp generate: portable randomness, determinism, simple and rational-normal output,
// and the shipped datasets/paper30 reproduces from its documented command.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <set>

#include "datasets_test_util.hpp"
#include "grasp/error.hpp"
#include "grasp/generate.hpp"

using namespace grasp;
using grasp::testing::TempDir;
using grasp::testing::read_file;
using grasp::testing::run_grasp;
using grasp::testing::RunResult;
using grasp::testing::source_path;

namespace {

GenerateOptions small_options(std::uint64_t seed) {
  GenerateOptions o;
  o.lines = 40;
  o.count = 8;
  o.seed = seed;
  o.min_vertices = 5;
  o.max_vertices = 10;
  return o;
}

std::vector<std::string> texts(const GenerateOptions& o) {
  GenerateResult r = generate_polygons(o);
  std::vector<std::string> t;
  for (std::size_t k = 0; k < r.polygons.size(); ++k) t.push_back(generated_polygon_text(o, r.polygons[k], k));
  return t;
}

}  // namespace

TEST(GenerateRng, Mt19937_64IsTheStandardEngine) {
  // The C++ standard fixes the 10000th output of a default-seeded mt19937_64.
  std::mt19937_64 g;
  g.discard(9999);
  EXPECT_EQ(g(), 9981545732273789042ULL);
}

TEST(GenerateRng, BelowIsInRangeAndRoughlyUniform) {
  Rng r(123);
  std::vector<int> c(7, 0);
  for (int i = 0; i < 70000; ++i) {
    auto v = r.below(7);
    ASSERT_LT(v, 7u);
    ++c[v];
  }
  for (int k : c) EXPECT_NEAR(k, 10000, 500);
  EXPECT_EQ(r.below(1), 0u);
  for (int i = 0; i < 1000; ++i) {
    auto v = r.uniform(-3, 3);
    ASSERT_GE(v, -3);
    ASSERT_LE(v, 3);
  }
  // The raw stream is std::mt19937_64's, whose 10000th output for the default seed
  // 5489 the C++ standard fixes ([rand.predef]): a pin independent of this code (issue
  // 10: two generators of one seed compared with each other pinned nothing).
  Rng a(5489);
  for (int i = 1; i < 10000; ++i) a.next();
  EXPECT_EQ(a.next(), 9981545732273789042ull);
  EXPECT_NE(mix_seed(1, 0), mix_seed(1, 1));
  EXPECT_NE(mix_seed(1, 0), mix_seed(2, 0));
}

TEST(GenerateRng, PinnedValues) {
  Rng r(2024);
  std::vector<std::uint64_t> v;
  for (int i = 0; i < 4; ++i) v.push_back(r.below(1000));
  Rng s(2024);
  std::mt19937_64 g(2024);
  // below(1000) rejects only the lowest 2^64 mod 1000 = 616 values: with these
  // seeds it returns the raw output mod 1000.
  for (int i = 0; i < 4; ++i) EXPECT_EQ(v[i], g() % 1000);
}

TEST(GenerateTriples, PrimitiveAndComplete) {
  auto t = pythagorean_triples(30);
  std::set<std::array<long, 3>> got;
  for (const auto& x : t) {
    EXPECT_EQ(x.a * x.a + x.b * x.b, x.c * x.c);
    EXPECT_LT(x.a, x.b);
    got.insert({x.a, x.b, x.c});
  }
  std::set<std::array<long, 3>> want{{3, 4, 5}, {5, 12, 13}, {8, 15, 17}, {7, 24, 25}, {20, 21, 29}};
  EXPECT_EQ(got, want);
  EXPECT_EQ(pythagorean_triples(200).size(), 32u);
}

TEST(Generate, DeterministicSimpleRationalNormal) {
  const GenerateOptions o = small_options(7);
  const auto a = texts(o), b = texts(o);
  ASSERT_EQ(a.size(), 8u);
  EXPECT_EQ(a, b);
  GenerateResult r = generate_polygons(o);
  std::set<std::vector<std::string>> distinct;
  for (const auto& g : r.polygons) {
    Polygon P = Polygon::from_vertices(g.vertices);
    EXPECT_TRUE(P.warnings().empty());
    EXPECT_FALSE(P.reversed());
    EXPECT_TRUE(P.rational_normal());
    EXPECT_GE(P.size(), 5u);
    EXPECT_LE(P.size(), 10u);
    EXPECT_TRUE(is_simple_exact(g.vertices));
    std::vector<std::string> key;
    for (const auto& v : g.vertices) key.push_back(to_string(v.x) + " " + to_string(v.y));
    distinct.insert(key);
  }
  EXPECT_EQ(distinct.size(), r.polygons.size()) << "no polygon is repeated";
}

TEST(Generate, DifferentSeedsDiffer) {
  EXPECT_NE(texts(small_options(1)), texts(small_options(2)));
}

TEST(Generate, PolygonKDoesNotDependOnCount) {
  GenerateOptions o = small_options(11);
  o.count = 3;
  auto a = texts(o);
  o.count = 6;
  auto b = texts(o);
  ASSERT_EQ(b.size(), 6u);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(a[k], b[k]);
}

TEST(Generate, GeneralDirections) {
  GenerateOptions o = small_options(3);
  o.directions = LineDirections::General;
  GenerateResult r = generate_polygons(o);
  int non_rn = 0;
  for (const auto& g : r.polygons) {
    Polygon P = Polygon::from_vertices(g.vertices);
    EXPECT_TRUE(P.warnings().empty());
    non_rn += !P.rational_normal();
  }
  EXPECT_GT(non_rn, 0) << "general directions give polygons that are not rational-normal";
  EXPECT_EQ(texts(o), texts(o));
}

TEST(Generate, BadOptions) {
  GenerateOptions o = small_options(1);
  o.min_vertices = 9;
  o.max_vertices = 8;
  EXPECT_THROW(generate_polygons(o), InputError);
  o = small_options(1);
  o.lines = 1;
  EXPECT_THROW(generate_polygons(o), InputError);
}

TEST(Generate, HeaderNamesSeedRuleAndIndex) {
  GenerateOptions o = small_options(99);
  GenerateResult r = generate_polygons(o);
  const std::string t = generated_polygon_text(o, r.polygons[2], 2);
  EXPECT_NE(t.find("poly_002.txt"), std::string::npos);
  EXPECT_NE(t.find("seed 99"), std::string::npos);
  EXPECT_NE(t.find("rule face-union-1"), std::string::npos);
  EXPECT_NE(t.find("pythagorean"), std::string::npos);
  EXPECT_EQ(parse_vertices_text(t).size(), r.polygons[2].vertices.size());
}

TEST(GenerateCli, SameFilesTwice) {
  TempDir a("gen-a"), b("gen-b");
  const std::string args = "--lines 30 --count 5 --seed 5 --min-vertices 4 --max-vertices 9 --quiet --outdir ";
  ASSERT_EQ(run_grasp("generate " + args + a.str()).status, 0);
  ASSERT_EQ(run_grasp("generate " + args + b.str()).status, 0);
  for (int k = 0; k < 5; ++k) {
    const std::string n = generated_polygon_name(static_cast<std::size_t>(k));
    const std::string ta = read_file(a / n);
    ASSERT_FALSE(ta.empty()) << n;
    EXPECT_EQ(ta, read_file(b / n)) << n;
    Polygon P = load_polygon(a / n);
    EXPECT_TRUE(P.rational_normal());
  }
  EXPECT_FALSE(std::filesystem::exists(a / "poly_005.txt"));
  RunResult bad = run_grasp("generate --pythagorean --general --outdir " + a.str());
  EXPECT_EQ(bad.status, 2) << bad.out;
}

TEST(GenerateCli, ShippedPaper30Reproduces) {
  // The command documented in datasets/paper30/README.md.
  TempDir d("paper30");
  RunResult r = run_grasp("generate --lines 100 --count 30 --seed 1996 --pythagorean --min-vertices 6 --max-vertices 14 --outdir " + d.str());
  ASSERT_EQ(r.status, 0) << r.out;
  std::map<std::size_t, int> hist;
  for (std::size_t k = 0; k < 30; ++k) {
    const std::string n = generated_polygon_name(k);
    const std::string shipped = read_file(source_path("datasets/paper30/" + n));
    ASSERT_FALSE(shipped.empty()) << n;
    EXPECT_EQ(read_file(d / n), shipped) << n << " differs from a fresh run of the documented command";
    Polygon P = load_polygon(source_path("datasets/paper30/" + n));
    EXPECT_TRUE(P.warnings().empty()) << n;
    EXPECT_TRUE(P.rational_normal()) << n;
    EXPECT_GE(P.size(), 6u);
    EXPECT_LE(P.size(), 14u);
    ++hist[P.size()];
  }
  // The histogram stated in datasets/paper30/README.md.
  const std::map<std::size_t, int> want{{6, 3}, {7, 3}, {8, 2}, {9, 3}, {10, 2}, {11, 6}, {12, 4}, {13, 4}, {14, 3}};
  EXPECT_EQ(hist, want);
}
