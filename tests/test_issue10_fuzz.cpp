// Issue 10: the fuzz corpora (tests/fuzz/corpus/<target>/) replayed through the same
// entry points as the libFuzzer programs (tests/fuzz/entry.hpp), in the normal build.
// Every crash or wrong verdict the fuzzers find is kept there as a regression case.
#include <dirent.h>

#include "fuzz/entry.hpp"
#include "test_util.hpp"

namespace {

using namespace gt;

std::size_t replay(const std::string& target, int (*entry)(const std::uint8_t*, std::size_t)) {
  const std::string dir = source_path("tests/fuzz/corpus/" + target);
  DIR* d = opendir(dir.c_str());
  if (!d) return 0;
  std::size_t n = 0;
  for (dirent* e; (e = readdir(d));) {
    if (e->d_name[0] == '.') continue;
    const std::string text = read_file(dir + "/" + e->d_name);
    SCOPED_TRACE(target + "/" + e->d_name);
    EXPECT_EQ(entry(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()), 0);
    ++n;
  }
  closedir(d);
  return n;
}

TEST(Issue10FuzzReplay, PolygonText) { EXPECT_GE(replay("polygon_text", grasp::fuzz::polygon_text), 5u); }
TEST(Issue10FuzzReplay, PolygonJson) { EXPECT_GE(replay("polygon_json", grasp::fuzz::polygon_json), 5u); }
TEST(Issue10FuzzReplay, Finger) { EXPECT_GE(replay("finger", grasp::fuzz::finger), 5u); }
TEST(Issue10FuzzReplay, Certificate) { EXPECT_GE(replay("certificate", grasp::fuzz::certificate), 3u); }

// The corpus's own certificates certify (the entry point would accept a rejection).
TEST(Issue10FuzzReplay, CorpusCertificatesCertify) {
  for (const char* f : {"square_w.jsonl", "square_f.jsonl"}) {
    const grasp::certify::Result r = grasp::certify::certify_file(source_path(std::string("tests/fuzz/corpus/certificate/") + f));
    EXPECT_TRUE(r.certified) << f << ": " << r.summary();
  }
  const grasp::certify::Result bad = grasp::certify::certify_file(source_path("tests/fuzz/corpus/certificate/bad_format.jsonl"));
  EXPECT_FALSE(bad.certified);
  EXPECT_EQ(bad.summary().find('\n'), std::string::npos) << bad.summary();
}

}  // namespace
