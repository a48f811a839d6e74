// Integration: every optimum on datasets/ certifies, and the checker's sources obey
// the dependency rule (kernel types only, no grasp evaluation, no optimizer).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <algorithm>

#include "cli_util.hpp"
#include "grasp/certify.hpp"

namespace fs = std::filesystem;

// Issue 5, item 4: every optimum of both metrics on datasets/ certifies. The whole
// path a user takes: `grasp optimize --certificate FILE --json`, then the independent
// checker on FILE. The certified interval [lo, hi + epsilon) must contain the
// optimizer's reported enclosure, and the gap must be small relative to the value.
TEST(CertifyDatasets, EveryOptimumOfBothMetricsCertifies) {
  std::vector<fs::path> files = {fs::path(GRASP_SOURCE_DIR) / "datasets" / "default.txt"};
  for (const char* dir : {"shapes", "paper30"})
    for (const auto& e : fs::directory_iterator(fs::path(GRASP_SOURCE_DIR) / "datasets" / dir))
      if (e.path().extension() == ".txt") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 50u);
  const std::string cert = gt::temp_path("issue5.cert.json");  // removed at exit
  std::size_t certified = 0;
  for (const auto& f : files)
    for (const char* metric : {"w", "f"}) {
      SCOPED_TRACE(f.filename().string() + " metric " + metric);
      const gt::CliResult o = gt::run_cli("optimize " + gt::shell_quote(f.string()) + " --metric " + metric +
                                          " --json --certificate " + gt::shell_quote(cert));
      ASSERT_EQ(o.status, 0) << o.err;
      const auto j = nlohmann::json::parse(o.out);
      const grasp::certify::Result r = grasp::certify::certify_file(cert);
      ASSERT_TRUE(r.certified) << r.summary();
      const grasp::Rational qlo = grasp::parse_rational(j["quality_enclosure"]["lo"].get<std::string>());
      const grasp::Rational qhi = grasp::parse_rational(j["quality_enclosure"]["hi"].get<std::string>());
      // The reported enclosure is decimal and rounded outward; the certified interval
      // must overlap it, and the gap must be at most the documented cap, 1e-6 of the
      // value (docs/MW.md, docs/MF.md: the gap starts far smaller and grows only when
      // an ill-conditioned polygon needs it).
      EXPECT_LE(r.lo, qhi);
      EXPECT_GE(r.hi + r.epsilon, qlo);
      EXPECT_LE(r.epsilon, r.lo / 1000000) << "gap " << r.epsilon.get_d();
      ++certified;
    }
  EXPECT_EQ(certified, 2 * files.size());
}

TEST(CertifyDatasets, CheckerUsesOnlyKernelTypes) {
  const std::regex include("#include\\s*[<\"]([^>\"]+)[>\"]");
  const std::vector<std::string> allowed = {"grasp/number.hpp", "grasp/interval.hpp", "grasp/double_interval.hpp", "grasp/polygon.hpp",
                                            "grasp/error.hpp",  "grasp/certify.hpp",  "certificate.hpp",
                                            "numeric.hpp",      "nlohmann/json.hpp",  "simdjson.h",  "mpfr.h"};
  for (const auto& e : fs::recursive_directory_iterator(fs::path(GRASP_SOURCE_DIR) / "certify")) {
    if (!e.is_regular_file() || e.path().filename() == "CMakeLists.txt") continue;
    std::ifstream in(e.path());
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    for (const char* banned : {"evaluate_grasp", "force_closure", "det3", "finger_row", "vertex_row", "optimize/"})
      EXPECT_EQ(text.find(banned), std::string::npos) << e.path() << " mentions " << banned;
    for (std::sregex_iterator it(text.begin(), text.end(), include), end; it != end; ++it) {
      const std::string h = (*it)[1];
      const bool system = h.find('/') == std::string::npos && h.find(".h") == std::string::npos;  // <vector>
      const bool ok = system || std::find(allowed.begin(), allowed.end(), h) != allowed.end();
      EXPECT_TRUE(ok) << e.path() << " includes " << h;
    }
  }
}

// Issue 11: the trusted base (certify/'s sources and its public header, comments
// included: `wc -l`, docs/CERTIFICATE.md) stays within 1,500 lines.
TEST(CertifyDatasets, Issue11TrustedBaseAtMost1500Lines) {
  std::vector<fs::path> files = {fs::path(GRASP_SOURCE_DIR) / "include" / "grasp" / "certify.hpp"};
  for (const auto& e : fs::recursive_directory_iterator(fs::path(GRASP_SOURCE_DIR) / "certify"))
    if (e.is_regular_file() && e.path().filename() != "CMakeLists.txt") files.push_back(e.path());
  std::size_t lines = 0;
  for (const auto& f : files) {
    std::ifstream in(f);
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    lines += static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
  }
  EXPECT_GE(files.size(), 8u);
  EXPECT_LE(lines, 1500u);
}
