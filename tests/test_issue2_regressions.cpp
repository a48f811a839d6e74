// Regression tests for kernel and CLI bugs found while writing the issue 2 test suite.
#include <nlohmann/json.hpp>

#include "test_util.hpp"

namespace {

using namespace gt;

// boost::program_options reads an unsigned long through lexical_cast, which accepts a
// leading '-' and wraps modulo 2^64: "--precision -18446744073709551552" became 64 and was
// accepted. A negative precision must be rejected like any other bad precision (exit 2).
TEST(Issue2Regression, NegativePrecisionDoesNotWrapAround) {
  const std::string sq = write_temp("square.txt", "0 0\n1 0\n1 1\n0 1\n");
  const std::string f = " --finger 0:1 --finger 1:0 --finger 2:1 --finger 3:0";
  for (const char* p : {"-18446744073709551552", "-18446744073709551584", "-0", "-64", "64x", "1e2", ""}) {
    CliResult r = run_cli("eval " + shell_quote(sq) + f + " --precision " + shell_quote(p));
    EXPECT_EQ(r.status, 2) << "--precision '" << p << "' accepted: " << r.out;
    EXPECT_EQ(r.err.rfind("grasp eval: error: ", 0), 0u) << r.err;
  }
  for (const char* p : {"64", "+64", "32", "65536"}) {
    CliResult ok = run_cli("eval " + shell_quote(sq) + f + " --precision " + p + " --json");
    EXPECT_EQ(ok.status, 0) << p << ": " << ok.err;
    EXPECT_NE(ok.out.find("\"precision_bits\": " + std::string(p[0] == '+' ? p + 1 : p)), std::string::npos) << ok.out;
  }
}

// `grasp eval --json` lists under "exactness" the paths facets[].mw_distance_squared_exact
// and facets[].mf_ratio_exact (and the float and enclosure facet keys), but omitted those
// keys for a polygon that is not rational-normal (and all of them when the grasp is not
// force closure), while the top-level exact keys were null. Every listed key is now present,
// null where it does not apply.
TEST(Issue2Regression, EvalJsonHasEveryFacetKeyListedUnderExactness) {
  const std::string quad = write_temp("quad.txt", "0 0\n3 0\n4 2\n1 3\n");
  for (const char* fingers : {" --finger 0:1/2 --finger 1:1/2 --finger 2:1/2 --finger 3:1/2",  // force closure
                              " --finger 0:0 --finger 0:1/2 --finger 0:1 --finger 2:1/2"}) {   // not
    CliResult r = run_cli("eval --json " + shell_quote(quad) + fingers);
    ASSERT_EQ(r.status, 0) << r.err;
    auto out = nlohmann::json::parse(r.out);
    for (const char* kind : {"exact", "enclosure", "float"})
      for (const auto& p : out["exactness"][kind]) {
        const std::string s = p.get<std::string>();
        if (s.rfind("facets[].", 0) != 0) continue;
        for (const auto& f : out["facets"]) EXPECT_TRUE(f.contains(s.substr(9))) << s << fingers;
      }
    EXPECT_TRUE(out["facets"][0]["mw_distance_squared_exact"].is_null());
  }
}

// nlohmann's parser converts every JSON number to a double and rejects the ones beyond
// the double range ("number overflow"), so {"vertices": [[1e400, 0], ...]} was reported as
// "invalid JSON" although it is valid JSON, 1e400 is within the reader's exponent bound
// (10^10000), the plain-text reader accepts it, and numbers are documented to be read
// exactly. Bare numbers are now read from their source text without any double.
TEST(Issue2Regression, JsonNumbersBeyondTheDoubleRangeAreReadExactly) {
  mpz_class p400;
  mpz_ui_pow_ui(p400.get_mpz_t(), 10, 400);
  auto v = grasp::parse_vertices_json("{\"vertices\": [[0, 0], [1e400, 0], [0, -2.5E+400], [1" +
                                      std::string(400, '0') + ", 1e-400]]}");
  ASSERT_EQ(v.size(), 4u);
  EXPECT_EQ(v[1].x, Rational(p400));
  EXPECT_EQ(v[2].y, Rational(-5 * p400 / 2));
  EXPECT_EQ(v[3].x, Rational(p400));  // "1" followed by 400 zeros
  EXPECT_EQ(v[3].y, Rational(mpz_class(1), p400));
  // An exponent beyond the bound is the same bad number as in a text file.
  try {
    grasp::parse_vertices_json("{\"vertices\": [[0, 0], [1e99999999, 0], [0, 1]]}");
    ADD_FAILURE() << "accepted 1e99999999";
  } catch (const grasp::InputError& e) {
    EXPECT_EQ(e.code(), grasp::ErrorCode::BadNumber) << e.what();
    EXPECT_NE(std::string(e.what()).find("vertices[1]: invalid x '1e99999999': exponent out of range"),
              std::string::npos)
        << e.what();
  }
  // Invalid JSON is still invalid JSON, at the same byte offsets of the input as before.
  const std::pair<const char*, const char*> bad[] = {
      {"{\"vertices\": [[0, 0], [1, 0],", "near byte 30"},
      {"{\"vertices\": [[01, 0]]}", "near byte 17"},
      {"{\"vertices\": [[0, 0], [1.5, 2.25], [3, x]]}", "near byte 40"},
      {"{\"vertices\": [[1, 2] [3, 4]]}", "near byte 22"},
      {"{\"vertices\": [[-, 0]]}", "invalid JSON"},
      {"{\"vertices\": [[1., 0]]}", "invalid JSON"},
      {"{\"vertices\": [[1e, 0]]}", "invalid JSON"},
      {"{\"vertices\": [[-01, 0]]}", "invalid JSON"},
      {"{\"vertices\": [[1-2, 0]]}", "invalid JSON"},
      {"{\"vertices\": [[+1, 0]]}", "invalid JSON"}};
  for (const auto& b : bad) {
    try {
      grasp::parse_vertices_json(b.first);
      ADD_FAILURE() << "accepted " << b.first;
    } catch (const grasp::InputError& e) {
      EXPECT_EQ(e.code(), grasp::ErrorCode::BadSyntax) << b.first << ": " << e.what();
      EXPECT_NE(std::string(e.what()).find(b.second), std::string::npos) << b.first << ": " << e.what();
    }
  }
  // Strings are left alone, escapes included; digits inside them are not numbers.
  auto w = grasp::parse_vertices_json("{\"a\\\"1\": \"2 \\\\\", \"vertices\": [[\"1/3\", 0]], \"b\": [1, 2]}");
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].x, q(1, 3));
}

}  // namespace

namespace {

// The issue says a clockwise input is reversed "and the output says so": eval --json
// carried no such field (only info --json did).
TEST(Issue2Regression, EvalJsonSaysTheInputWasReversed) {
  const std::string cw = gt::write_temp("cw_square.txt", "0 0\n0 1\n1 1\n1 0\n");
  gt::CliResult r = gt::run_cli("eval --json " + gt::shell_quote(cw) +
                                " --finger 0:1/2 --finger 1:1/2 --finger 2:1/2 --finger 3:1/2");
  ASSERT_EQ(r.status, 0) << r.err;
  auto out = nlohmann::json::parse(r.out);
  EXPECT_EQ(out.at("reversed"), true);
  ASSERT_EQ(out.at("warnings").size(), 1u);
  EXPECT_NE(out["warnings"][0].get<std::string>().find("clockwise"), std::string::npos);
}

// A directory was reported as "no such file".
TEST(Issue2Regression, DirectoryIsNamedAsSuch) {
  try {
    grasp::read_vertices(GRASP_SOURCE_DIR "/datasets");
    FAIL() << "a directory was accepted";
  } catch (const grasp::InputError& e) {
    EXPECT_EQ(e.code(), grasp::ErrorCode::FileNotFound);
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos) << e.what();
  }
}

// p/q was capped at 100000 digits but a plain decimal was not.
TEST(Issue2Regression, LongDecimalsAreRejected) {
  const std::string big(100001, '7');
  EXPECT_THROW(grasp::parse_rational(big), grasp::InputError);
  EXPECT_THROW(grasp::parse_rational("0." + big), grasp::InputError);
  EXPECT_EQ(grasp::parse_rational(std::string(1000, '9')), grasp::Rational(grasp::Integer(std::string(1000, '9'))));
}

}  // namespace
