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

}  // namespace
