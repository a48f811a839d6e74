// `grasp optimize --metric w` from the command line: its JSON agrees with `grasp eval`
// of the reported fingers, for every M_w method.
#include <gtest/gtest.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_util.hpp"
#include "mw_test_util.hpp"

using json = nlohmann::json;

TEST(MwCli, OptimizeAgreesWithEval) {
  for (const char* f : {"l_shape.txt", "star_5.txt", "triangle_345.txt", "rectangle_5x2.txt"})
    for (const char* m : {"global", "paper", "discrete"}) {
      SCOPED_TRACE(std::string(f) + " " + m);
      const std::string poly = grasp::mwtest::shape(f);
      const gt::CliResult o = gt::run_cli("optimize " + gt::shell_quote(poly) + " --metric w --method " + m +
                                          (std::string(m) == "discrete" ? " --resolution 25" : "") + " --json");
      ASSERT_EQ(o.status, 0) << o.err;
      const json r = json::parse(o.out);
      EXPECT_EQ(r["method"], m);
      EXPECT_TRUE(r["found"].get<bool>());
      ASSERT_EQ(r["fingers"].size(), 4u);
      std::string args = "eval " + gt::shell_quote(poly) + " --json";
      for (const auto& fi : r["fingers"])
        args += " --finger " + std::to_string(fi["edge"].get<int>()) + ":" + fi["s"].get<std::string>();
      const gt::CliResult ev = gt::run_cli(args);
      ASSERT_EQ(ev.status, 0) << ev.err;
      const json e = json::parse(ev.out);
      EXPECT_TRUE(e["force_closure"].get<bool>());
      EXPECT_EQ(e["mw"].get<double>(), r["quality"].get<double>());
      EXPECT_EQ(e["mw_enclosure"], r["quality_enclosure"]);
      if (!r["quality_exact"].is_null()) {
        EXPECT_EQ(e["mw_squared_exact"], r["quality_exact"]["squared"]);
      }
      EXPECT_EQ(e["sign_pattern"], r["sign_pattern"]);
      const int type = r["type"].get<int>();
      EXPECT_GE(type, 1);
      EXPECT_LE(type, 4);
      // the reported grasp's own ties; the type counts the most over all optima
      EXPECT_GE(r["active_facets"].size(), 1u);
      EXPECT_LE(r["active_facets"].size(), static_cast<std::size_t>(type));
      EXPECT_GT(r["counts"]["assignments"].get<int>(), 0);
    }
}
