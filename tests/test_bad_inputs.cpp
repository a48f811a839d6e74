// Item 5 of issue 2: every bad input, through the library and through the CLI, driven by
// the manifest datasets/bad/expected.tsv (one test per file), plus the CLI's option errors.
#include <dirent.h>

#include <chrono>
#include <set>

#include "test_util.hpp"

namespace {

using namespace gt;

struct Case {
  std::string file, code, message;
};
// Readable test names in ctest's listing (instead of a byte dump of the parameter).
void PrintTo(const Case& c, std::ostream* os) { *os << c.file << " -> " << c.code; }

std::string bad_dir() { return source_path("datasets/bad"); }

std::vector<Case> load_manifest() {
  std::vector<Case> cases;
  std::istringstream in(read_file(bad_dir() + "/expected.tsv"));
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    Case c;
    auto t1 = line.find('\t'), t2 = line.find('\t', t1 == std::string::npos ? t1 : t1 + 1);
    if (t1 == std::string::npos || t2 == std::string::npos) {
      cases.push_back({"<malformed manifest line: " + line + ">", "", ""});
      continue;
    }
    c.file = line.substr(0, t1);
    c.code = line.substr(t1 + 1, t2 - t1 - 1);
    c.message = line.substr(t2 + 1);
    cases.push_back(c);
  }
  return cases;
}

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  std::string n;
  for (char ch : info.param.file) n += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
  return n;
}

class BadInputFile : public ::testing::TestWithParam<Case> {};

TEST_P(BadInputFile, Library) {
  const Case& c = GetParam();
  ASSERT_FALSE(c.code.empty()) << c.file;
  const std::string path = bad_dir() + "/" + c.file;
  if (c.code == "warning") {
    Polygon P = grasp::load_polygon(path);
    bool found = false;
    for (const auto& w : P.warnings()) found = found || w.find(c.message) != std::string::npos;
    EXPECT_TRUE(found) << "no warning containing '" << c.message << "'";
    return;
  }
  try {
    grasp::load_polygon(path);
    FAIL() << c.file << " was accepted";
  } catch (const grasp::InputError& e) {
    EXPECT_EQ(std::string(grasp::error_code_name(e.code())), c.code) << e.what();
    EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "message is not one line";
  }
}

TEST_P(BadInputFile, Cli) {
  const Case& c = GetParam();
  const std::string path = bad_dir() + "/" + c.file;
  CliResult r = run_cli("info " + shell_quote(path));
  if (c.code == "warning") {
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("grasp: warning: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    return;
  }
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err.rfind("grasp info: error: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "stderr is not exactly one line: " << r.err;
  // The same through eval (the polygon is loaded before the fingers are parsed).
  CliResult e = run_cli("eval " + shell_quote(path) + " --finger 0:0 --finger 1:0 --finger 2:0 --finger 0:1");
  EXPECT_EQ(e.status, 2) << e.err;
  EXPECT_EQ(e.err.rfind("grasp eval: error: ", 0), 0u) << e.err;
  EXPECT_NE(e.err.find(c.message), std::string::npos) << e.err;
}

INSTANTIATE_TEST_SUITE_P(BadInputs, BadInputFile, ::testing::ValuesIn(load_manifest()), case_name);

// The manifest, the README and the folder agree: every file of the folder is in the
// manifest and the README, every manifest file exists except missing.txt, and every
// required kind of bad input is covered.
TEST(BadInputs, ManifestReadmeAndFolderAgree) {
  const auto cases = load_manifest();
  ASSERT_GE(cases.size(), 24u);
  std::set<std::string> listed, on_disk;
  for (const auto& c : cases) {
    EXPECT_TRUE(listed.insert(c.file).second) << "listed twice: " << c.file;
    EXPECT_FALSE(c.message.empty()) << c.file;
  }
  DIR* d = opendir(bad_dir().c_str());
  ASSERT_NE(d, nullptr);
  while (dirent* e = readdir(d)) {
    std::string n = e->d_name;
    if (n == "." || n == ".." || n == "README.md" || n == "expected.tsv") continue;
    on_disk.insert(n);
  }
  closedir(d);
  const std::string readme = read_file(bad_dir() + "/README.md");
  for (const auto& f : on_disk) EXPECT_TRUE(listed.count(f)) << f << " is not in expected.tsv";
  for (const auto& c : cases) {
    EXPECT_NE(readme.find("`" + c.file + "`"), std::string::npos) << c.file << " is not in README.md";
    if (c.file == "missing.txt")
      EXPECT_FALSE(on_disk.count(c.file)) << "missing.txt must not exist";
    else
      EXPECT_TRUE(on_disk.count(c.file)) << c.file << " is listed but absent";
  }
  std::set<std::string> codes;
  for (const auto& c : cases) codes.insert(c.code);
  for (const char* need : {"file-not-found", "empty-input", "too-few-vertices", "bad-number", "bad-syntax",
                           "repeated-vertex", "zero-length-edge", "overlapping-edges", "self-intersection",
                           "zero-area", "warning"})
    EXPECT_TRUE(codes.count(need)) << "no case for " << need;
}

// Accepted-with-warning inputs, beyond the message: what the polygon becomes.
// merged_collinear: (0,0),(1,0),(2,0),(2,2),(0,2); (1,0) is merged, leaving the square of
// side 2 with input indices 0,2,3,4. clockwise: (0,0),(0,1),(1,1),(1,0) is reversed to
// (1,0),(1,1),(0,1),(0,0) (input indices 3,2,1,0), the unit square.
TEST(BadInputs, WarningsProduceTheExpectedPolygon) {
  Polygon M = grasp::load_polygon(bad_dir() + "/merged_collinear.txt");
  ASSERT_EQ(M.size(), 4u);
  EXPECT_FALSE(M.reversed());
  EXPECT_EQ(M.area(), 4);
  const std::size_t idx[4] = {0, 2, 3, 4};
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(M.input_index()[i], idx[i]);
  EXPECT_EQ(M.vertices()[1], pt(2, 0));
  Polygon C = grasp::load_polygon(bad_dir() + "/clockwise.txt");
  ASSERT_EQ(C.size(), 4u);
  EXPECT_TRUE(C.reversed());
  EXPECT_EQ(C.area(), 1);
  EXPECT_EQ(C.vertices()[0], pt(1, 0));
  EXPECT_EQ(C.vertices()[3], pt(0, 0));
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(C.input_index()[i], 3 - i);
}

// A huge exponent is rejected quickly (no 10^99999999 is ever built).
TEST(BadInputs, HugeExponentDoesNotHang) {
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_THROW(grasp::parse_rational("1e99999999"), grasp::InputError);
  EXPECT_THROW(grasp::parse_rational("1e-99999999"), grasp::InputError);
  EXPECT_THROW(grasp::parse_rational("1e10001"), grasp::InputError);
  EXPECT_THROW(grasp::load_polygon(bad_dir() + "/huge_exponent.txt"), grasp::InputError);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 2.0);
}

// ---- command-line option errors ---------------------------------------------

struct CliFixture : ::testing::Test {
  static std::string square;
  static void SetUpTestSuite() { square = write_temp("square.txt", "0 0\n1 0\n1 1\n0 1\n"); }
  static void expect_error(const std::string& args, const std::string& cmd, const std::string& substring) {
    CliResult r = run_cli(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("grasp " + cmd + ": error: ", 0), 0u) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(substring), std::string::npos) << args << "\n" << r.err;
    ASSERT_FALSE(r.err.empty());
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << args << "\n" << r.err;
  }
  static std::string fingers(const std::vector<std::string>& f) {
    std::string s;
    for (const auto& x : f) s += " --finger " + shell_quote(x);
    return s;
  }
};
std::string CliFixture::square;

TEST_F(CliFixture, ValidEvalSucceeds) {
  CliResult r = run_cli("eval " + shell_quote(square) + fingers({"0:1", "1:0", "2:1", "3:0"}));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_NE(r.out.find("force closure (exact): yes"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("exact M_w^2 = 3/14"), std::string::npos) << r.out;  // hand value, test_hand_values
  EXPECT_NE(r.out.find("exact M_f = 1/3"), std::string::npos) << r.out;
}

TEST_F(CliFixture, EvalUnknownOption) {
  expect_error("eval " + shell_quote(square) + fingers({"0:1", "1:0", "2:1", "3:0"}) + " --bogus", "eval",
               "--bogus");
}
TEST_F(CliFixture, InfoUnknownOption) { expect_error("info " + shell_quote(square) + " --bogus", "info", "--bogus"); }
TEST_F(CliFixture, InfoMissingPolygon) { expect_error("info", "info", "polygon"); }
TEST_F(CliFixture, EvalMissingFinger) { expect_error("eval " + shell_quote(square), "eval", "--finger"); }
TEST_F(CliFixture, EvalThreeFingers) {
  expect_error("eval " + shell_quote(square) + fingers({"0:1", "1:0", "2:1"}), "eval",
               "exactly four --finger options are needed, got 3");
}
TEST_F(CliFixture, EvalFiveFingers) {
  expect_error("eval " + shell_quote(square) + fingers({"0:1", "1:0", "2:1", "3:0", "3:1"}), "eval", "got 5");
}
TEST_F(CliFixture, EvalFingerEdgeOutOfRange) {
  expect_error("eval " + shell_quote(square) + fingers({"0:1", "1:0", "2:1", "4:0"}), "eval",
               "edge 4 does not exist (the polygon has edges 0..3)");
}
TEST_F(CliFixture, EvalFingerSAboveOne) {
  expect_error("eval " + shell_quote(square) + fingers({"0:3/2", "1:0", "2:1", "3:0"}), "eval",
               "s must lie in [0, 1]");
}
TEST_F(CliFixture, EvalFingerSNegative) {
  expect_error("eval " + shell_quote(square) + fingers({"0:1", "1:-0.25", "2:1", "3:0"}), "eval",
               "s must lie in [0, 1]");
}
TEST_F(CliFixture, EvalFingerMalformed) {
  expect_error("eval " + shell_quote(square) + fingers({"0-1", "1:0", "2:1", "3:0"}), "eval", "expected EDGE:S");
  expect_error("eval " + shell_quote(square) + fingers({"x:1", "1:0", "2:1", "3:0"}), "eval",
               "edge index must be a non-negative integer");
  expect_error("eval " + shell_quote(square) + fingers({"0:abc", "1:0", "2:1", "3:0"}), "eval", "invalid position s");
}
TEST_F(CliFixture, EvalPrecisionTooSmall) {
  expect_error("eval " + shell_quote(square) + fingers({"0:1", "1:0", "2:1", "3:0"}) + " --precision 8", "eval",
               "--precision must lie in 32..65536");
}
TEST_F(CliFixture, EvalPrecisionTooLarge) {
  expect_error("eval " + shell_quote(square) + fingers({"0:1", "1:0", "2:1", "3:0"}) + " --precision 100000",
               "eval", "--precision must lie in 32..65536");
}
TEST_F(CliFixture, EvalPrecisionNotANumber) {
  expect_error("eval " + shell_quote(square) + fingers({"0:1", "1:0", "2:1", "3:0"}) + " --precision abc", "eval",
               "precision");
}
TEST_F(CliFixture, EvalPrecisionNegative) {
  expect_error("eval " + shell_quote(square) + fingers({"0:1", "1:0", "2:1", "3:0"}) + " --precision -64", "eval",
               "precision");
}
TEST_F(CliFixture, UnknownCommand) {
  CliResult r = run_cli("frobnicate");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err.rfind("grasp: error: unknown command 'frobnicate'", 0), 0u) << r.err;
}

}  // namespace
