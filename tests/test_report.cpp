// grasp report (the main job of ./run): both optima, their cross qualities and their
// certificates must agree with grasp optimize and with the checker run separately.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "test_util.hpp"

namespace {

using nlohmann::json;

TEST(Report, AgreesWithOptimizeAndIsCertified) {
  for (const char* rel : {"datasets/default.txt", "datasets/shapes/L.txt", "datasets/shapes/pentagon_general.txt"}) {
    SCOPED_TRACE(rel);
    const std::string poly = gt::source_path(rel);
    gt::CliResult r = gt::run_cli("report --json " + gt::shell_quote(poly));
    ASSERT_EQ(r.status, 0) << r.err;
    const json j = json::parse(r.out);
    EXPECT_TRUE(j.at("certified").get<bool>());
    for (const char* m : {"w", "f"}) {
      gt::CliResult o = gt::run_cli(std::string("optimize --json --metric ") + m + " " + gt::shell_quote(poly));
      ASSERT_EQ(o.status, 0) << o.err;
      const json oj = json::parse(o.out);
      const json& rj = j.at(std::string("m") + m + "_optimum");
      EXPECT_EQ(rj.at("fingers"), oj.at("fingers"));
      EXPECT_EQ(rj.at("quality_enclosure"), oj.at("quality_enclosure"));
      EXPECT_EQ(rj.at("certificate").at("verdict"), "CERTIFIED");
    }
    // Each optimum is at least as good as the other optimum under its own metric, so
    // both cross ratios lie in (0, 1] (up to the 1e-12 accuracy of the floats).
    const double a = j["cross"]["mf_of_mw_optimum_over_mf_optimum"], b = j["cross"]["mw_of_mf_optimum_over_mw_optimum"];
    EXPECT_GT(a, 0);
    EXPECT_LE(a, 1 + 1e-12);
    EXPECT_GT(b, 0);
    EXPECT_LE(b, 1 + 1e-12);
    // Issue 10: the cross qualities against an independent evaluation of each optimum's
    // fingers by `grasp eval` (not the CLI's own division of its own numbers).
    auto eval_of = [&](const json& opt) {
      std::string args = "eval --json " + gt::shell_quote(poly);
      for (const json& f : opt.at("fingers"))
        args += " --finger " + std::to_string(f.at("edge").get<int>()) + ":" + f.at("s").get<std::string>();
      const gt::CliResult e = gt::run_cli(args);
      EXPECT_EQ(e.status, 0) << e.err;
      return json::parse(e.out);
    };
    const json ew = eval_of(j["mw_optimum"]), ef = eval_of(j["mf_optimum"]);
    const double mw_w = ew.at("mw"), mf_w = ew.at("mf"), mf_f = ef.at("mf"), mw_f = ef.at("mw");
    EXPECT_NEAR(j["mw_optimum"]["quality"].get<double>(), mw_w, 1e-15 * mw_w);
    EXPECT_NEAR(j["mf_optimum"]["quality"].get<double>(), mf_f, 1e-15 * mf_f);
    EXPECT_NEAR(a, mf_w / mf_f, 4e-16 * a);
    EXPECT_NEAR(b, mw_f / mw_w, 4e-16 * b);
  }
}

TEST(Report, BadInputExitsTwo) {
  gt::CliResult r = gt::run_cli("report " + gt::shell_quote(gt::source_path("datasets/bad/bow_tie.txt")));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err.rfind("grasp report: error: ", 0), 0u) << r.err;
  gt::CliResult u = gt::run_cli("report --frobnicate " + gt::shell_quote(gt::source_path("datasets/default.txt")));
  EXPECT_EQ(u.status, 2);
}

}  // namespace

namespace {

// Determinism: the same input gives the same output, byte for byte apart from the
// measured time, for every method of both metrics (and the same certificate file).
TEST(Determinism, OptimizeTwiceGivesTheSameOutput) {
  const std::string poly = gt::source_path("datasets/paper30/poly_003.txt");
  for (const char* mm : {"w --method global", "w --method paper", "w --method discrete", "f --method global",
                         "f --method discrete"}) {
    SCOPED_TRACE(mm);
    std::string outs[2], certs[2];
    for (int k = 0; k < 2; ++k) {
      const std::string cert = gt::temp_path("det_" + std::to_string(k) + ".json");
      const bool global = std::string(mm).find("global") != std::string::npos;
      gt::CliResult r = gt::run_cli("optimize --json --metric " + std::string(mm) + " " + gt::shell_quote(poly) +
                                    (global ? " --certificate " + gt::shell_quote(cert) : std::string()));
      ASSERT_EQ(r.status, 0) << r.err;
      json j = json::parse(r.out);
      j.erase("seconds");
      outs[k] = j.dump();
      if (global) certs[k] = gt::read_file(cert);
    }
    EXPECT_EQ(outs[0], outs[1]);
    EXPECT_EQ(certs[0], certs[1]);
  }
}

}  // namespace
