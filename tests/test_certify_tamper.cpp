// Tampered and malformed certificates: each must be REJECTED naming the right check,
// or (malformed) throw InputError, which `grasp certify` maps to exit 2.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>

#include "certify_testkit.hpp"
#include "grasp/error.hpp"

using namespace testkit;
using grasp::certify::Result;

namespace {

const json& good() {  // the square's M_w certificate, one leaf per pattern
  static const json j = build_certificate(square_mw());
  return j;
}
const json& good_split() {  // the same with every proof split once at the root
  static const json j = build_certificate(square_mw(), nullptr, 1);
  return j;
}

Result tampered(const std::function<void(json&)>& edit, const json& base = good()) {
  json j = base;
  edit(j);
  return certify(j);
}

json& listed(json& j, const std::string& pattern) {
  for (auto& a : j["assignments"])
    if (a["edges"] == json({0, 1, 2, 3}) && a["pattern"] == pattern) return a;
  throw std::runtime_error("not listed");
}

#define EXPECT_REJECTED(result, name)                              \
  do {                                                             \
    const Result r_ = (result);                                    \
    EXPECT_FALSE(r_.certified);                                    \
    EXPECT_EQ(r_.check, name) << r_.summary();                     \
  } while (0)

}  // namespace

TEST(CertifyTamper, Untampered) {
  EXPECT_TRUE(certify(good()).certified);
  const Result r = certify(good_split());
  EXPECT_TRUE(r.certified) << r.summary();
  EXPECT_EQ(r.leaves, 4u);
}

TEST(CertifyTamper, FormatUnknown) {
  EXPECT_REJECTED(tampered([](json& j) { j["format"] = "grasp-certificate-9"; }), "format");
}

TEST(CertifyTamper, FingerMoved) {
  EXPECT_REJECTED(tampered([](json& j) { j["fingers"][0]["s"] = "1/2"; }), "quality");
}

TEST(CertifyTamper, FingerMovedOutOfForceClosure) {
  EXPECT_REJECTED(tampered([](json& j) { j["fingers"][2]["edge"] = 0; }), "force-closure");
}

TEST(CertifyTamper, FingerOffThePolygon) {
  EXPECT_REJECTED(tampered([](json& j) { j["fingers"][1]["s"] = "3/2"; }), "fingers");
  EXPECT_REJECTED(tampered([](json& j) { j["fingers"][1]["edge"] = 4; }), "fingers");
  EXPECT_REJECTED(tampered([](json& j) { j["fingers"].erase(3); }), "fingers");
}

TEST(CertifyTamper, QualityInflated) {
  const Result r = tampered([](json& j) { j["quality"]["lo"] = j["quality"]["hi"] = "463/1000"; });
  EXPECT_REJECTED(r, "quality");
  EXPECT_NE(r.data.find("below lo"), std::string::npos) << r.data;
}

TEST(CertifyTamper, QualityDeflated) {
  EXPECT_REJECTED(tampered([](json& j) { j["quality"]["hi"] = "46/100"; j["quality"]["lo"] = "45/100"; }),
                  "quality");
  EXPECT_REJECTED(tampered([](json& j) { j["quality"]["lo"] = "-1"; }), "quality");
  EXPECT_REJECTED(tampered([](json& j) { j["epsilon"] = "-1/1000"; }), "quality");
}

TEST(CertifyTamper, AssignmentDropped) {
  const Result r = tampered([](json& j) {
    auto& a = j["assignments"];
    for (std::size_t t = 0; t < a.size(); ++t)
      if (a[t]["pattern"] == "+") {
        a.erase(t);
        break;
      }
  });
  EXPECT_REJECTED(r, "coverage");
  EXPECT_NE(r.data.find("[0,1,2,3] pattern +"), std::string::npos) << r.data;
}

TEST(CertifyTamper, WeightPerturbed) {
  const Result r = tampered([](json& j) {
    json& mu = listed(j, "-")["proof"]["mu"];
    mu[1] = "1/1000";  // the leaf's max moves off the optimum corner and becomes >= 0
  });
  EXPECT_REJECTED(r, "proof");
  EXPECT_NE(r.data.find("is not < 0"), std::string::npos) << r.data;
}

TEST(CertifyTamper, LeafWeightsOutOfRange) {
  EXPECT_REJECTED(tampered([](json& j) { listed(j, "+")["proof"]["mu"][0] = "-1"; }), "proof");
  EXPECT_REJECTED(tampered([](json& j) { listed(j, "+")["proof"]["v"][2] = {"1", "1/1000000", "0"}; }), "proof");
  EXPECT_REJECTED(tampered([](json& j) { listed(j, "+")["proof"] = json{{"lambda", json::array()}}; }), "proof");
}

TEST(CertifyTamper, SplitOutsideTheBox) {
  EXPECT_REJECTED(tampered([](json& j) { listed(j, "+")["proof"]["split"]["at"] = "3/2"; }, good_split()),
                  "proof");
  EXPECT_REJECTED(tampered([](json& j) { listed(j, "+")["proof"]["split"]["finger"] = 4; }, good_split()),
                  "proof");
}

TEST(CertifyTamper, SplitChildrenSwapped) {
  EXPECT_REJECTED(tampered(
                      [](json& j) {
                        json& p = listed(j, "+")["proof"];
                        std::swap(p["low"], p["high"]);
                      },
                      good_split()),
                  "proof");
}

TEST(CertifyTamper, VertexChanged) {
  // A different (valid) polygon: the grasp's quality no longer matches.
  EXPECT_REJECTED(tampered([](json& j) { j["vertices"][2] = {"11/10", "1"}; }), "quality");
  // A vertex moved onto the line of its neighbours: validation would merge it.
  EXPECT_REJECTED(tampered([](json& j) { j["vertices"][2] = {"1/2", "1/2"}; }), "polygon");
  // Two vertices swapped: the polygon is no longer simple.
  EXPECT_REJECTED(tampered([](json& j) { std::swap(j["vertices"][1], j["vertices"][2]); }), "polygon");
}

TEST(CertifyTamper, PolygonReversed) {
  EXPECT_REJECTED(tampered([](json& j) {
                    auto& v = j["vertices"];
                    std::reverse(v.begin(), v.end());
                  }),
                  "polygon");
}

TEST(CertifyTamper, MetricSwitched) {
  EXPECT_REJECTED(tampered([](json& j) { j["metric"] = "f"; }), "quality");  // M_f = 1/3 here
  EXPECT_REJECTED(tampered([](json& j) { j["metric"] = "q"; }), "metric");
}

TEST(CertifyTamper, LeafOfTheOtherMetric) {
  EXPECT_REJECTED(tampered([](json& j) {
                    listed(j, "+")["proof"] =
                        json{{"lambda", json::array({json{{"facet", 0}, {"vertex", 0}, {"weight", "1"}}})}};
                  }),
                  "proof");
}

TEST(CertifyTamper, GapZeroWhereTheOptimumIsIrrational) {
  // M_w = sqrt(3/14) is irrational: no rational lo = hi encloses it, and with a zero gap
  // the certified interval [lo, lo) would be empty.
  EXPECT_REJECTED(tampered([](json& j) {
                    j["quality"]["lo"] = j["quality"]["hi"] = "46291004988627573/100000000000000000";
                    j["epsilon"] = "0";
                  }),
                  "quality");
}

TEST(CertifyTamper, GapZeroWithProofsForALargerGap) {
  // lo < M_w < hi with epsilon = 0: k = hi is 4e-12 above the optimum, and the leaves
  // built for hi + 1/1000 do not refute it (their maximum becomes +2.6e-9).
  const Result r = tampered([](json& j) { j["epsilon"] = "0"; });
  EXPECT_REJECTED(r, "proof");
}

TEST(CertifyTamper, HugeCoordinatesCertifyAsTheUnitSquare) {
  // The square scaled by 10^100: det' and K scale by 10^400 on every term, so the same
  // weights refute the same levels. The double filter used to overflow here (2 leaves
  // went to MPFI); since issue 10 the checker's numbers are scaled by 2^-e
  // (size_exponent), so the filter decides exactly as for the unit square.
  const Result r = tampered([](json& j) {
    for (auto& v : j["vertices"])
      for (auto& x : v) x = x == "1" ? std::string("1") + std::string(100, '0') : std::string("0");
  });
  const Result plain = tampered([](json&) {});
  EXPECT_TRUE(r.certified) << r.summary();
  ASSERT_TRUE(plain.certified) << plain.summary();
  EXPECT_EQ(r.interval_fallbacks, plain.interval_fallbacks);
  EXPECT_EQ(r.leaves, plain.leaves);
  EXPECT_EQ(grasp::size_exponent(grasp::Rational(4)), 1);   // rho^2 in [4, 8): rho in [2, 2.83)
  EXPECT_EQ(grasp::size_exponent(grasp::Rational(1, 4)), -1);
  for (long k : {-3000L, -1L, 0L, 7L, 5000L}) {  // equivariant: rho^2 4^k -> e + k
    grasp::Rational q(7, 3), f = 1;
    if (k >= 0) mpq_mul_2exp(f.get_mpq_t(), f.get_mpq_t(), 2 * k);
    else mpq_div_2exp(f.get_mpq_t(), f.get_mpq_t(), -2 * k);
    EXPECT_EQ(grasp::size_exponent(q * f), grasp::size_exponent(q) + k);
  }
}

TEST(CertifyTamper, NonCanonicalOrDuplicateAssignments) {
  auto with = [](const json& edges, const std::string& pattern) {
    return tampered([&](json& j) {
      json a = j["assignments"][0];
      a["edges"] = edges;
      a["pattern"] = pattern;
      j["assignments"].push_back(a);
    });
  };
  EXPECT_REJECTED(with({1, 0, 2, 3}, "+"), "assignments");
  EXPECT_REJECTED(with({0, 0, 0, 1}, "+"), "assignments");
  EXPECT_REJECTED(with({0, 1, 2, 4}, "+"), "assignments");
  EXPECT_REJECTED(with({0, 1, 2, 3}, good()["assignments"][0]["pattern"]), "assignments");
}

// ---- malformed files: InputError (exit 2) -----------------------------------------
TEST(CertifyMalformed, ShapeErrorsThrow) {
  auto throws = [](const std::string& text) {
    EXPECT_THROW(grasp::certify::certify_text(text), grasp::InputError) << text.substr(0, 80);
  };
  throws("");
  throws("{\"format\": ");
  throws("[1, 2]");
  throws("{}");
  auto edited = [](const std::function<void(json&)>& edit) {
    json j = good();
    edit(j);
    return j.dump();
  };
  throws(edited([](json& j) { j.erase("fingers"); }));
  throws(edited([](json& j) { j["fingers"][0]["s"] = 0.5; }));      // a float, not "p/q"
  throws(edited([](json& j) { j["fingers"][0]["s"] = "abc"; }));
  throws(edited([](json& j) { j["fingers"][0]["edge"] = -1; }));
  throws(edited([](json& j) { j["quality"]["hi"] = "1/0"; }));
  throws(edited([](json& j) { j["vertices"][0] = {"0"}; }));
  throws(edited([](json& j) { j["assignments"][0]["pattern"] = "x"; }));
  throws(edited([](json& j) { j["assignments"][0]["edges"] = {0, 1, 2}; }));
  throws(edited([](json& j) { j["assignments"][0]["proof"]["mu"].erase(0); }));
  throws(edited([](json& j) { j["assignments"][0]["proof"]["split"] = {{"finger", 0}, {"at", "1/2"}}; }));
  throws(edited([](json& j) {
    const json leaf = j["assignments"][0]["proof"];
    json deep = leaf;
    for (int d = 0; d < 250; ++d) deep = json{{"split", {{"finger", 0}, {"at", "1"}}}, {"low", deep}, {"high", leaf}};
    j["assignments"][0]["proof"] = deep;
  }));
  EXPECT_THROW(grasp::certify::certify_file("/nonexistent/certificate.json"), grasp::InputError);
}

// ---- the command line ----------------------------------------------------------------
namespace {
int run_cli(const std::string& args, std::string* out) {
  const std::string tmp = (std::filesystem::temp_directory_path() / "grasp_certify_cli.out").string();
  const int st = std::system((std::string(GRASP_EXE) + " certify " + args + " > " + tmp + " 2>&1").c_str());
  std::ifstream f(tmp);
  out->assign(std::istreambuf_iterator<char>(f), {});
  std::remove(tmp.c_str());
  return WEXITSTATUS(st);
}
std::string write_tmp(const std::string& name, const std::string& text) {
  const std::string p = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(p) << text;
  return p;
}
}  // namespace

TEST(CertifyCli, ExitCodesAndOutputs) {
  std::string out;
  const std::string ok = write_tmp("grasp_cert_ok.json", good().dump());
  EXPECT_EQ(run_cli(ok, &out), 0);
  EXPECT_EQ(out.rfind("CERTIFIED [11572751247/25000000000, 46391004989/100000000000) gap 1/1000", 0), 0u) << out;
  EXPECT_EQ(run_cli(ok + " --json", &out), 0);
  const json j = json::parse(out);
  EXPECT_EQ(j["verdict"], "CERTIFIED");
  EXPECT_TRUE(j["check"].is_null());
  EXPECT_EQ(j["interval"]["hi"], "46391004989/100000000000");
  EXPECT_EQ(j["assignments_checked"], 38);
  EXPECT_EQ(j["refuted_by_proof"], 2);
  EXPECT_EQ(j["refuted_by_cheap_bound"], 36);
  EXPECT_TRUE(j["seconds"].is_number());

  json bad = good();
  bad["quality"]["lo"] = bad["quality"]["hi"] = "1/2";
  const std::string rej = write_tmp("grasp_cert_rej.json", bad.dump());
  EXPECT_EQ(run_cli(rej, &out), 1);
  EXPECT_EQ(out.rfind("REJECTED: quality: ", 0), 0u) << out;
  EXPECT_EQ(run_cli(rej + " --json", &out), 1);
  EXPECT_EQ(json::parse(out)["check"], "quality");

  const std::string mal = write_tmp("grasp_cert_mal.json", "{\"format\": \"grasp-certificate-1\"");
  EXPECT_EQ(run_cli(mal, &out), 2);
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
  EXPECT_EQ(run_cli("/nonexistent.json", &out), 2);
  for (const auto& p : {ok, rej, mal}) std::remove(p.c_str());
}
