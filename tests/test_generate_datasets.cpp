// The shipped data sets: shapes/ (hand-made) and exactness/ (grasps next to the
// force-closure boundary, re-checked with the exact predicate; the naive double test
// is shown to be wrong on some).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>

#include "datasets_test_util.hpp"
#include "grasp/generate.hpp"
#include "grasp/grasp.hpp"

using namespace grasp;
using grasp::testing::read_file;
using grasp::testing::source_path;
namespace fs = std::filesystem;

namespace {

std::vector<fs::path> files_in(const std::string& rel, const std::string& ext) {
  std::vector<fs::path> v;
  for (const auto& e : fs::directory_iterator(source_path(rel)))
    if (e.path().extension() == ext) v.push_back(e.path());
  std::sort(v.begin(), v.end());
  return v;
}

std::string signs_of(const ClosureVerdict& v) {
  std::string s;
  for (Sign x : v.signs) s += x == Sign::Positive ? '+' : (x == Sign::Negative ? '-' : '0');
  return s;
}

}  // namespace

TEST(DatasetShapes, LoadCleanlyAndRationalNormalAsClaimed) {
  const auto files = files_in("datasets/shapes", ".txt");
  ASSERT_GE(files.size(), 15u);
  std::set<std::string> names;
  for (const auto& f : files) {
    names.insert(f.filename().string());
    Polygon P = load_polygon(f.string());
    const std::string text = read_file(f.string());
    // A file may be given clockwise on purpose (it then says so); nothing else may warn.
    const bool clockwise = text.find("given clockwise") != std::string::npos;
    EXPECT_EQ(P.reversed(), clockwise) << f;
    EXPECT_EQ(P.warnings().size(), clockwise ? 1u : 0u) << f;
    const bool claim_yes = text.find("# rational-normal: yes") != std::string::npos;
    const bool claim_no = text.find("# rational-normal: no") != std::string::npos;
    ASSERT_TRUE(claim_yes != claim_no) << f << " must say '# rational-normal: yes' or 'no'";
    EXPECT_EQ(P.rational_normal(), claim_yes) << f;
  }
  for (const char* must : {"square.txt", "triangle_345.txt", "L.txt", "T.txt", "U.txt", "star5.txt",
                           "hexagon_parallel.txt", "sliver_triangle.txt", "octagon_20_21_29.txt", "octagon_345.txt"})
    EXPECT_TRUE(names.count(must)) << must;
}

TEST(DatasetExactness, EveryCaseHasItsExactVerdictAndTheNaiveTestFails) {
  const auto files = files_in("datasets/exactness", ".json");
  ASSERT_GE(files.size(), 50u);
  std::size_t naive_wrong = 0, closure_yes = 0, closure_no = 0;
  std::string table;
  for (const auto& f : files) {
    SCOPED_TRACE(f.filename().string());
    const auto j = nlohmann::json::parse(read_file(f.string()));
    ASSERT_EQ(j["format"], "grasp-exactness-case-1");
    // The case file is also a polygon file (grasp eval reads it).
    Polygon P = load_polygon(f.string());
    ASSERT_TRUE(P.warnings().empty());
    Grasp g;
    for (int m = 0; m < 4; ++m)
      g[m] = Finger{j["fingers"][m]["edge"].get<std::size_t>(), parse_rational(j["fingers"][m]["s"].get<std::string>())};
    // The construction: D_i(s*) = 0 exactly, and s = s* + nudge.
    const int jf = j["construction"]["moved_finger"], zi = j["construction"]["zero_facet"];
    const Rational sstar = parse_rational(j["construction"]["boundary_s"].get<std::string>());
    Grasp at = g;
    at[jf].s = sstar;
    const ClosureVerdict vb = force_closure(P, at);
    EXPECT_EQ(vb.signs[zi], Sign::Zero) << "D_" << zi << " vanishes at s*";
    const std::string nudge = j["construction"]["nudge"];
    const Rational expect_s =
        nudge == "0" ? sstar : sstar + parse_rational(nudge[0] == '+' ? nudge.substr(1) : nudge);
    EXPECT_EQ(g[jf].s, expect_s);
    // The exact verdict.
    const ClosureVerdict v = force_closure(P, g);
    EXPECT_EQ(v.force_closure, j["expected"]["force_closure"].get<bool>());
    EXPECT_EQ(signs_of(v), j["expected"]["signs"].get<std::string>());
    (v.force_closure ? closure_yes : closure_no)++;
    // The naive double test: recorded as computed by this build.
    const bool naive = force_closure_naive_double(P, g);
    EXPECT_EQ(naive, j["naive_double"]["force_closure"].get<bool>());
    if (naive != v.force_closure) {
      ++naive_wrong;
      table += "  " + f.filename().string() + ": exact " + (v.force_closure ? "yes" : "no") + ", naive " +
               (naive ? "yes" : "no") + "\n";
    }
  }
  std::cout << "[exactness] " << files.size() << " cases (" << closure_yes << " force closure, " << closure_no
            << " not); the naive double test is wrong on " << naive_wrong << ":\n"
            << table;
  EXPECT_GT(closure_yes, 0u);
  EXPECT_GT(closure_no, 0u);
  EXPECT_GT(naive_wrong, 0u) << "the suite must show where the naive double test is wrong";
}

TEST(DatasetExactness, RegeneratesFromItsPolygons) {
  // The polygons named in index.tsv, in order, give the same cases again.
  std::ifstream idx(source_path("datasets/exactness/index.tsv"));
  ASSERT_TRUE(idx);
  std::string line;
  std::getline(idx, line);  // header
  std::vector<std::string> order;
  std::size_t rows = 0;
  while (std::getline(idx, line)) {
    ++rows;
    const auto a = line.find('\t'), b = line.find('\t', a + 1);
    const std::string poly = line.substr(a + 1, b - a - 1);
    if (order.empty() || order.back() != poly) order.push_back(poly);
  }
  std::vector<std::pair<std::string, Polygon>> polys;
  for (const auto& p : order) polys.emplace_back(p, load_polygon(source_path("datasets/" + p)));
  const auto cases = make_exactness_cases(polys);
  ASSERT_EQ(cases.size(), rows);
  EXPECT_EQ(exactness_index_tsv(cases), read_file(source_path("datasets/exactness/index.tsv")));
  for (const auto& c : cases)
    EXPECT_EQ(exactness_case_json(c), read_file(source_path("datasets/exactness/" + c.name + ".json"))) << c.name;
}
