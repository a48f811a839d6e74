// Integration hooks: every certificate shipped under datasets/ must certify, and the
// checker's sources obey the dependency rule (kernel types only, no grasp evaluation,
// no optimizer). Drop optimizer outputs as datasets/**/*.certificate.json.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "grasp/certify.hpp"

namespace fs = std::filesystem;

TEST(CertifyDatasets, EveryShippedCertificateCertifies) {
  std::vector<fs::path> files;
  const fs::path root = fs::path(GRASP_SOURCE_DIR) / "datasets";
  if (fs::exists(root))
    for (const auto& e : fs::recursive_directory_iterator(root)) {
      const std::string name = e.path().filename().string();
      if (e.is_regular_file() && name.size() > 17 && name.substr(name.size() - 17) == ".certificate.json")
        files.push_back(e.path());
    }
  if (files.empty()) GTEST_SKIP() << "no datasets/**/*.certificate.json yet";
  for (const auto& f : files) {
    const grasp::certify::Result r = grasp::certify::certify_file(f.string());
    EXPECT_TRUE(r.certified) << f << ": " << r.summary();
    std::printf("%s: %s (%.3f s, %zu proofs, %zu cheap)\n", f.filename().c_str(), r.summary().c_str(), r.seconds,
                r.refuted_by_proof, r.refuted_by_cheap_bound);
  }
}

TEST(CertifyDatasets, CheckerUsesOnlyKernelTypes) {
  const std::regex include("#include\\s*[<\"]([^>\"]+)[>\"]");
  const std::vector<std::string> allowed = {"grasp/number.hpp", "grasp/interval.hpp", "grasp/polygon.hpp",
                                            "grasp/error.hpp",  "grasp/certify.hpp",  "certificate.hpp",
                                            "numeric.hpp",      "nlohmann/json.hpp",  "mpfr.h"};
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
