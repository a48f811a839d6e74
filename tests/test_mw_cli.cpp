// `grasp optimize --metric w` from the command line: its JSON agrees with `grasp eval`
// of the reported fingers, for every M_w method.
#include <gtest/gtest.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "mw_test_util.hpp"

using json = nlohmann::json;

namespace {

std::string run_cmd(const std::string& cmd, int* status) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return out;
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  *status = pclose(p);
  return out;
}

}  // namespace

TEST(MwCli, OptimizeAgreesWithEval) {
  for (const char* f : {"l_shape.txt", "star_5.txt", "triangle_345.txt", "rectangle_5x2.txt"})
    for (const char* m : {"global", "paper", "discrete"}) {
      SCOPED_TRACE(std::string(f) + " " + m);
      const std::string poly = grasp::mwtest::shape(f);
      int st = 0;
      const std::string out = run_cmd(std::string(GRASP_EXE) + " optimize " + poly + " --metric w --method " + m +
                                          (std::string(m) == "discrete" ? " --resolution 25" : "") + " --json 2>/dev/null",
                                      &st);
      ASSERT_EQ(st, 0);
      const json r = json::parse(out);
      EXPECT_EQ(r["method"], m);
      EXPECT_TRUE(r["found"].get<bool>());
      ASSERT_EQ(r["fingers"].size(), 4u);
      std::string cmd = std::string(GRASP_EXE) + " eval " + poly + " --json";
      for (const auto& fi : r["fingers"])
        cmd += " --finger " + std::to_string(fi["edge"].get<int>()) + ":" + fi["s"].get<std::string>();
      const json e = json::parse(run_cmd(cmd + " 2>/dev/null", &st));
      ASSERT_EQ(st, 0);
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
