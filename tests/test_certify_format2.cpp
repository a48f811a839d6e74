// Issue 11: certificates of format grasp-certificate-2 written by the optimizers are
// accepted, and each kind of tampering is rejected by the name of the failing check
// (docs/CERTIFICATE.md): a record's bound data changed, a record removed, a record
// for the wrong arcs (part of the tuples uncovered), a record repeated (overlapping
// nodes), a wrong claimed level, a table direction too short, a truncated file.
#include <gtest/gtest.h>

#include <fstream>
#include <functional>

#include "../certify/src/certificate.hpp"
#include "cert2_testutil.hpp"
#include "cli_util.hpp"
#include "grasp/certify.hpp"
#include "grasp/error.hpp"
#include "grasp/optimize.hpp"
#include "polygons.hpp"

using namespace grasp;
using cert2::json;

namespace {

struct Case {
  Polygon P;
  Metric metric;
  cert2::File file;
};

Case make(const Polygon& P, Metric m) {
  OptimizeOptions o;
  o.metric = m;
  o.certificate_path = gt::temp_path("issue11.cert");
  const OptimizeResult r = optimize(P, o);
  EXPECT_TRUE(r.certificate.written);
  return Case{P, m, cert2::read(o.certificate_path)};
}

const Case& star_w() {
  static const Case c = make(grasp::testing::star_polygon(14, 5), Metric::W);
  return c;
}
const Case& star_f() {
  static const Case c = make(grasp::testing::star_polygon(14, 5), Metric::F);
  return c;
}

certify::Result check(const cert2::File& f) {
  const std::string path = gt::temp_path("issue11-tampered.cert");
  cert2::write(path, f);
  return certify::certify_file(path);
}

certify::Result tampered(const Case& c, const std::function<void(cert2::File&)>& edit) {
  cert2::File f = c.file;
  edit(f);
  return check(f);
}

#define EXPECT_REJECTED_BY(result, name)                                          \
  do {                                                                            \
    const certify::Result r_ = (result);                                          \
    EXPECT_FALSE(r_.certified);                                                   \
    EXPECT_EQ(r_.check, name) << r_.summary();                                    \
  } while (0)

}  // namespace

TEST(Issue11Format2, WrittenCertificatesCertify) {
  for (const Case* c : {&star_w(), &star_f()}) {
    const certify::Result r = check(c->file);
    EXPECT_TRUE(r.certified) << r.summary();
    EXPECT_EQ(r.assignments_checked, c->file.records.size());
    EXPECT_EQ(r.direction_records + r.refuted_by_proof, c->file.records.size());
    EXPECT_GT(r.nodes, r.assignments_checked);
    // the records mean what they say, by the tests' own reading (cert2_testutil.hpp)
    const bool mw = c->metric == Metric::W;
    const Rational k = cert2::q(c->file.header["quality"]["hi"]) + cert2::q(c->file.header["epsilon"]);
    EXPECT_EQ(cert2::coverage(c->P, mw, c->file,
                              [&](const json& rec) -> std::string {
                                if (!rec.contains("direction")) return "";
                                return cert2::direction_refutes(c->P, mw, k, rec) ? "" : "direction record";
                              }),
              "");
  }
}

TEST(Issue11Format2, DirectionChanged) {
  const std::size_t i = cert2::first_with(star_w().file, "direction");
  EXPECT_REJECTED_BY(tampered(star_w(), [&](cert2::File& f) { f.records[i]["direction"] = {"0", "0", "1"}; }), "record");
  const std::size_t j = cert2::first_with(star_f().file, "direction");
  EXPECT_REJECTED_BY(tampered(star_f(), [&](cert2::File& f) { f.records[j]["direction"] = {"0", "0", "1"}; }), "record");
}

TEST(Issue11Format2, AdversaryVertexChanged) {
  const std::size_t j = cert2::first_with(star_f().file, "direction");
  const std::size_t v = star_f().file.records[j]["vertex"].get<std::size_t>();
  EXPECT_REJECTED_BY(tampered(star_f(), [&](cert2::File& f) { f.records[j]["vertex"] = (v + 3) % 28; }), "record");
}

TEST(Issue11Format2, ProofLeafChanged) {
  const std::size_t i = cert2::first_with(star_w().file, "proofs");
  EXPECT_REJECTED_BY(tampered(star_w(),
                              [&](cert2::File& f) {
                                json* n = &f.records[i]["proofs"]["-"];
                                while (n->contains("split")) n = &(*n)["high"];
                                (*n)["mu"] = {"1", "0", "0", "0"};
                              }),
                     "proof");
}

TEST(Issue11Format2, RecordRemoved) {
  for (const Case* c : {&star_w(), &star_f()}) {
    EXPECT_REJECTED_BY(tampered(*c,
                                [](cert2::File& f) {
                                  f.records.erase(f.records.begin() + long(f.records.size() / 2));
                                  f.end["end"] = f.records.size();
                                }),
                       "coverage");
  }
}

TEST(Issue11Format2, RecordForOtherArcsLeavesTuplesUncovered) {
  EXPECT_REJECTED_BY(tampered(star_w(),
                              [](cert2::File& f) {
                                json& e = f.records.back()["edges"];
                                e = {0, 1, 2, 3};
                              }),
                     "coverage");
}

TEST(Issue11Format2, RecordRepeatedOverlaps) {
  EXPECT_REJECTED_BY(tampered(star_w(),
                              [](cert2::File& f) {
                                f.records.insert(f.records.begin() + 1, f.records.front());
                                f.end["end"] = f.records.size();
                              }),
                     "coverage");
}

TEST(Issue11Format2, WrongClaimedLevel) {
  // a level below the optimum: the grasp's quality is not within the claim
  EXPECT_REJECTED_BY(tampered(star_w(),
                              [](cert2::File& f) {
                                f.header["quality"] = {{"lo", "0"}, {"hi", "1/100"}};
                              }),
                     "quality");
  // the level lowered by a negative gap
  EXPECT_REJECTED_BY(tampered(star_f(), [](cert2::File& f) { f.header["epsilon"] = "-1/1000"; }), "quality");
}

TEST(Issue11Format2, ShortTableDirection) {
  EXPECT_REJECTED_BY(tampered(star_w(), [](cert2::File& f) { f.header["directions"][7] = {"1/2", "0", "0"}; }),
                     "directions");
}

TEST(Issue11Format2, TruncatedOrExtended) {
  EXPECT_REJECTED_BY(tampered(star_w(), [](cert2::File& f) { f.end = json{{"end", 0}}; }), "coverage");
  cert2::File f = star_w().file;
  const std::string path = gt::temp_path("issue11-truncated.cert");
  {
    std::ofstream out(path);
    out << f.header.dump() << "\n";
    for (std::size_t i = 0; i + 1 < f.records.size(); ++i) out << f.records[i].dump() << "\n";
  }
  EXPECT_REJECTED_BY(certify::certify_file(path), "coverage");
}

// (Format-1 certificates that certify: test_certify.cpp, built by certify_testkit.hpp.)
TEST(Issue11Format2, FormatOneIsStillJudged) {
  // a format-1 certificate (the unit square: only the four-edge assignment is not
  // refuted by the cheap bounds; its proof is one leaf per pattern, docs/CERTIFICATE.md)
  const std::string text = R"({"format": "grasp-certificate-1",
    "vertices": [["0","0"],["1","0"],["1","1"],["0","1"]], "metric": "f",
    "fingers": [{"edge":0,"s":"1"},{"edge":1,"s":"0"},{"edge":2,"s":"1"},{"edge":3,"s":"0"}],
    "quality": {"lo": "1/3", "hi": "1/3"}, "epsilon": "1/1000", "assignments": []})";
  const certify::Result r = certify::certify_text(text);
  // without the listed proof the coverage check fails: format 1 is read and judged
  EXPECT_FALSE(r.certified);
  EXPECT_EQ(r.check, "coverage") << r.summary();
}

// Tenth session: on a polygon that is not rational-normal the checker decides the grasp's
// M_f against [lo, hi] in double intervals first and sends only the comparisons they leave
// open to MPFI. The writer's claim is the kernel's 128-bit enclosure [lo + w, hi - w] of
// the quality widened by w = 2^-96 hi (certificate.cpp). Claims a few w off it (past the
// doubles, decided at 128 bits) and the kernel's bounds themselves (decided at 256 bits)
// must get the right verdict, each rejection by its own comparison.
TEST(Issue11Format2, QualityClaimsNearTheTrueValue) {
  const Rational lo = cert2::q(star_f().file.header["quality"]["lo"]);
  const Rational hi = cert2::q(star_f().file.header["quality"]["hi"]);
  const Rational eps = cert2::q(star_f().file.header["epsilon"]);
  const Rational w = hi / Rational(grasp::Integer(1) << 96);
  auto claim = [&](const Rational& l, const Rational& h) {
    return tampered(star_f(), [&](cert2::File& f) {
      f.header["quality"] = {{"lo", grasp::to_string(l)}, {"hi", grasp::to_string(h)}};
      f.header["epsilon"] = grasp::to_string(hi + eps - h);  // the same level
    });
  };
  EXPECT_TRUE(claim(lo + w, hi - w).certified);          // the kernel's bounds
  EXPECT_TRUE(claim(lo - 4 * w, hi + 4 * w).certified);  // wider
  const certify::Result above = claim(hi + 2 * w, hi + 6 * w);  // the whole claim above the quality
  EXPECT_REJECTED_BY(above, "quality");
  EXPECT_NE(above.summary().find("is below lo"), std::string::npos) << above.summary();
  const certify::Result below = claim(lo - 5 * w, lo - w);  // the whole claim below it
  EXPECT_REJECTED_BY(below, "quality");
  EXPECT_NE(below.summary().find("is above hi"), std::string::npos) << below.summary();
}

// Issue 11 (certificate size): proof leaves are written with 4 decimals and direction
// records with 5 where that refutes, each number in its shortest "Me-K" form (the least K,
// so M has no trailing zero); the certificate still certifies.
TEST(Issue11Format2, ShortNumbersWhereTheySuffice) {
  const Case c = make(grasp::testing::star_polygon(40, 3), Metric::W);
  std::size_t numbers = 0, short_leaf = 0, leaf = 0, short_dir = 0, dirs = 0;
  std::function<void(const json&, bool)> scan = [&](const json& j, bool in_leaf) {
    if (j.is_string()) {
      const std::string s = j.get<std::string>();
      const auto e = s.find("e-");
      if (e != std::string::npos) {
        ++numbers;
        const std::string m = s.substr(0, e);
        EXPECT_TRUE(m == "0" || m.back() != '0' || std::stoi(s.substr(e + 2)) == 0) << s;  // least K
      }
      if (in_leaf) {
        ++leaf;
        if (e != std::string::npos && std::stoi(s.substr(e + 2)) <= 4) ++short_leaf;
      }
      return;
    }
    if (j.is_object() || j.is_array())
      for (const auto& x : j) scan(x, in_leaf);
  };
  for (const json& r : c.file.records) {
    if (r.contains("direction")) {
      ++dirs;
      const std::string x = r["direction"][0].get<std::string>();
      if (x.size() > 3 && x.substr(x.size() - 3) == "e-5") ++short_dir;
      continue;
    }
    for (const char* p : {"+", "-"}) scan(r["proofs"][p], true);
  }
  EXPECT_GT(numbers, 100u);
  EXPECT_GT(leaf, 100u);
  EXPECT_GT(dirs, 20u);
  EXPECT_GE(2 * short_leaf, leaf) << short_leaf << " of " << leaf << " leaf numbers with at most 4 decimals";
  EXPECT_GE(2 * short_dir, dirs) << short_dir << " of " << dirs << " directions to 5 decimals";
  EXPECT_TRUE(check(c.file).certified);
}

// ---- the reader (fourteenth session: simdjson, records parsed into a reused Record) ----
namespace {
// The indices of the records with `key`, in order.
std::vector<std::size_t> all_with(const cert2::File& f, const char* key) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < f.records.size(); ++i)
    if (f.records[i].contains(key)) out.push_back(i);
  return out;
}
// A leaf of the tree at *n (the high side of every split).
json* some_leaf(json* n) {
  while (n->contains("split")) n = &(*n)["high"];
  return n;
}
}  // namespace

// Each thread parses its records into one Record that it reuses. Nothing of an earlier
// record may survive into a later one: each tampering below would be accepted if it did.
TEST(Issue11Format2, ReusedRecordsCarryNothingOver) {
  // M_f: a direction record without its adversary vertex, after one with a vertex.
  const std::vector<std::size_t> dirs = all_with(star_f().file, "direction");
  ASSERT_GE(dirs.size(), 2u);
  EXPECT_REJECTED_BY(tampered(star_f(), [&](cert2::File& f) { f.records[dirs[1]].erase("vertex"); }), "record");
  // M_f: an empty lambda (which never refutes) after a proof record with weights.
  const std::vector<std::size_t> fproofs = all_with(star_f().file, "proofs");
  ASSERT_GE(fproofs.size(), 2u);
  EXPECT_REJECTED_BY(tampered(star_f(),
                              [&](cert2::File& f) {
                                (*some_leaf(&f.records[fproofs[1]]["proofs"]["+"]))["lambda"] = json::array();
                              }),
                     "proof");
  // M_w: a wrong leaf (mu = 0: g = 0 is never < 0) after a record whose tree has a split.
  // The split (finger 0 at 1/2, the same leaf on both sides) is valid: the leaf refutes
  // on the whole box.
  const std::vector<std::size_t> wproofs = all_with(star_w().file, "proofs");
  ASSERT_GE(wproofs.size(), 2u);
  auto split_first = [&](cert2::File& f) {
    json& t = f.records[wproofs[0]]["proofs"]["+"];
    t = json{{"split", {{"finger", 0}, {"at", "1/2"}}}, {"low", t}, {"high", t}};
  };
  const certify::Result with_split = tampered(star_w(), split_first);
  EXPECT_TRUE(with_split.certified) << with_split.summary();
  EXPECT_REJECTED_BY(tampered(star_w(),
                              [&](cert2::File& f) {
                                split_first(f);
                                (*some_leaf(&f.records[wproofs[1]]["proofs"]["+"]))["mu"] = {"0", "0", "0", "0"};
                              }),
                     "proof");
}

// Strict JSON inside records too: a key twice in any object of a record is malformed.
TEST(Issue11Format2, DuplicateKeysInRecordsAreMalformed) {
  const cert2::File& f = star_w().file;
  const std::size_t d = cert2::first_with(f, "direction"), p = cert2::first_with(f, "proofs");
  auto write_with = [&](std::size_t i, const std::string& after, const std::string& insert) {
    const std::string path = gt::temp_path("issue11-dup.cert");
    std::ofstream out(path);
    out << f.header.dump() << "\n";
    for (std::size_t r = 0; r < f.records.size(); ++r) {
      std::string line = f.records[r].dump();
      if (r == i) {
        const std::size_t at = line.find(after);
        EXPECT_NE(at, std::string::npos) << line;
        line.insert(at + after.size(), insert);
      }
      out << line << "\n";
    }
    out << f.end.dump() << "\n";
    return path;
  };
  for (const std::string& path : {write_with(d, "{", "\"edges\":[0,0,0,0],"), write_with(p, "\"proofs\":{", "\"-\":{},")}) {
    try {
      certify::certify_file(path);
      ADD_FAILURE() << "a duplicate key was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("duplicate key"), std::string::npos) << e.what();
    }
  }
  // the same lines without the duplicates certify (the edit itself is not what fails)
  const certify::Result r = check(f);
  EXPECT_TRUE(r.certified) << r.summary();
}

// The same, one level down: parse_record into one Record, reused over lines of every kind
// in turn, gives what a fresh Record gets, field by field.
namespace {
bool same(const certify::Node& a, const certify::Node& b) {
  if (a.split != b.split || a.mw_leaf != b.mw_leaf) return false;
  if (a.split) return a.finger == b.finger && a.at == b.at && same(*a.low, *b.low) && same(*a.high, *b.high);
  if (a.mw_leaf) return a.mu == b.mu && a.v == b.v;
  if (a.lambda.size() != b.lambda.size()) return false;
  for (std::size_t i = 0; i < a.lambda.size(); ++i)
    if (a.lambda[i].facet != b.lambda[i].facet || a.lambda[i].vertex != b.lambda[i].vertex || a.lambda[i].weight != b.lambda[i].weight)
      return false;
  return true;
}
bool same(const certify::Record& a, const certify::Record& b) {
  if (a.edges != b.edges || a.direction != b.direction) return false;
  if (a.direction) return a.d == b.d && a.vertex == b.vertex;
  return same(a.proof[0], b.proof[0]) && same(a.proof[1], b.proof[1]);
}
}  // namespace

TEST(Issue11Format2, ParseRecordIntoAReusedRecordEqualsAFreshOne) {
  const std::string lambda2 = R"({"edges":[0,1,2,3],"proofs":{"+":{"lambda":[{"facet":0,"vertex":1,"weight":"1/2"},{"facet":2,"vertex":5,"weight":"3"}]},"-":{"lambda":[{"facet":1,"vertex":0,"weight":"1"}]}}})";
  const std::string lambda0 = R"({"edges":[0,1,2,4],"proofs":{"+":{"lambda":[]},"-":{"lambda":[{"facet":3,"vertex":2,"weight":"-2e-3"}]}}})";
  const std::string leaf = R"({"edges":[0,1,2,5],"proofs":{"+":{"mu":["1","2","3","4"],"v":[["1","0","0"],["0","1","0"],["0","0","1"],["-1/2","0","0"]]},"-":{"mu":["0","0","0","0"],"v":[["0","0","0"],["0","0","0"],["0","0","0"],["0","0","0"]]}}})";
  const std::string split = R"({"edges":[0,1,2,6],"proofs":{"+":{"split":{"finger":2,"at":"1/3"},"low":{"lambda":[]},"high":{"mu":["1","1","1","1"],"v":[["0","0","0"],["0","0","0"],["0","0","0"],["0","0","0"]]}},"-":{"lambda":[]}}})";
  const std::string nested = R"({"edges":[0,1,3,6],"proofs":{"+":{"split":{"finger":0,"at":"1/2"},"low":{"split":{"finger":1,"at":"1/4"},"low":{"lambda":[]},"high":{"mu":["1","2","3","4"],"v":[["1","0","0"],["0","1","0"],["0","0","1"],["-1/2","0","0"]]}},"high":{"lambda":[{"facet":1,"vertex":2,"weight":"5"}]}},"-":{"split":{"finger":3,"at":"2/3"},"low":{"lambda":[]},"high":{"lambda":[]}}}})";
  const std::string with_vertex = R"({"edges":[1,1,2,3],"direction":["1","-2","3/7"],"vertex":7})";
  const std::string without_vertex = R"({"edges":[1,1,2,4],"direction":["5","6","7"]})";
  std::string long_lambda = R"({"edges":[0,1,2,7],"proofs":{"-":{"lambda":[]},"+":{"lambda":[)";  // past 64 KB: its own parser
  for (int t = 0; t < 2000; ++t) long_lambda += std::string(t ? "," : "") + R"({"facet":1,"vertex":3,"weight":")" + std::to_string(t) + "/7\"}";
  long_lambda += "]}}}";
  ASSERT_GT(long_lambda.size(), 65536u);
  const std::vector<std::string> lines = {lambda2, lambda0, split, leaf, with_vertex, without_vertex, split, lambda2, long_lambda,
                                          leaf, lambda0, with_vertex, long_lambda, leaf, without_vertex, lambda2,
                                          nested, split, nested, leaf, nested, lambda0, split};  // (trees reuse their nodes)
  certify::Record reused;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    certify::Record fresh;
    certify::parse_record(lines[i], "line", &fresh);
    certify::parse_record(lines[i], "line", &reused);
    EXPECT_TRUE(same(fresh, reused)) << "line " << i << ": " << lines[i];
  }
  // and the fields mean what the lines say
  certify::Record r;
  certify::parse_record(without_vertex, "line", &r);
  EXPECT_TRUE(r.direction);
  EXPECT_EQ(r.vertex, -1);
  certify::parse_record(lambda0, "line", &r);
  EXPECT_FALSE(r.direction);
  EXPECT_TRUE(r.proof[0].lambda.empty());
  EXPECT_EQ(r.proof[1].lambda.size(), 1u);
  EXPECT_EQ(r.proof[1].lambda[0].weight, Rational(-1, 500));
  certify::parse_record(long_lambda, "line", &r);
  ASSERT_EQ(r.proof[0].lambda.size(), 2000u);
  EXPECT_EQ(r.proof[0].lambda[1999].weight, Rational(1999, 7));
  EXPECT_TRUE(r.proof[1].lambda.empty());
}

// Fifteenth session: the reader names places lazily (a chain of keys and indices spelled out
// only for an error). Each malformed line names the same place the eager names did.
TEST(Issue11Format2, MalformedRecordsNameThePlace) {
  const std::string v4 = R"([["1","0","0"],["0","1","0"],["0","0","1"],["0","0","0"]])";
  const std::string leaf = R"({"mu":["1","1","1","1"],"v":)" + v4 + "}";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"({"edges":[0,1,2],"direction":["1","0","0"]})", "rec 7.edges: expected an array of 4"},
      {R"({"edges":[0,1,2,"3"],"direction":["1","0","0"]})", "rec 7.edges: expected a non-negative integer"},
      {R"({"direction":["1","0","0"]})", "rec 7: missing \"edges\""},
      {R"({"edges":[0,1,2,3],"direction":["1","0"]})", "rec 7.direction: expected an array of 3"},
      {R"({"edges":[0,1,2,3],"direction":["1","1/0","0"]})", "invalid rec 7.direction '1/0': zero denominator"},
      {R"({"edges":[0,1,2,3],"direction":["1","0","0"],"vertex":-1})", "rec 7.vertex: expected a non-negative integer"},
      {R"({"edges":[0,1,2,3],"proofs":{"+":)" + leaf + "}}", "rec 7.proofs: missing \"-\""},
      {R"({"edges":[0,1,2,3],"proofs":{"+":{"mu":["1","1","x","1"],"v":)" + v4 + R"(},"-":)" + leaf + "}}",
       "invalid rec 7.proofs.+.mu[2] 'x': not a finite decimal or p/q"},
      {R"({"edges":[0,1,2,3],"proofs":{"+":)" + leaf + R"(,"-":{"mu":["1","1","1","1"],"v":[["1","0","0"],["0","1"],["0","0","1"],["0","0","0"]]}}})",
       "rec 7.proofs.-.v[1]: expected an array of 3"},
      {R"({"edges":[0,1,2,3],"proofs":{"+":)" + leaf + R"(,"-":{"mu":["1","1","1","1"],"v":[["1","0","0"],["0","1","0"],["0","0","1"],["0","1e","0"]]}}})",
       "invalid rec 7.proofs.-.v[3] '1e': missing exponent digits"},
      {R"({"edges":[0,1,2,3],"proofs":{"+":{"split":{"finger":1,"at":"1/2"},"low":)" + leaf + R"(,"high":{"split":{"finger":"a","at":"1"},"low":)" +
           leaf + R"(,"high":)" + leaf + R"(}},"-":)" + leaf + "}}",
       "rec 7.proofs.+.high.split.finger: expected a non-negative integer"},
      {R"({"edges":[0,1,2,3],"proofs":{"+":{"split":{"finger":1,"at":"1//2"},"low":)" + leaf + R"(,"high":)" + leaf + R"(},"-":)" + leaf + "}}",
       "invalid rec 7.proofs.+.split.at '1//2': p/q needs integers p and q"},
      {R"({"edges":[0,1,2,3],"proofs":{"+":{"split":{"finger":1,"at":"1/2"},"high":)" + leaf + R"(},"-":)" + leaf + "}}",
       "rec 7.proofs.+: missing \"low\""},
      {R"({"edges":[0,1,2,3],"proofs":{"+":{"split":{"finger":1,"at":"1/2"},"low":{"mu":["0","0","0","-"],"v":)" + v4 + R"(},"high":)" + leaf +
           R"(},"-":)" + leaf + "}}",
       "invalid rec 7.proofs.+.low.mu[3] '-': not a finite decimal or p/q"},
      {R"({"edges":[0,1,2,3],"proofs":{"+":{"lambda":[]},"-":{"lambda":[{"facet":0,"vertex":1,"weight":"1"},{"facet":0,"vertex":1,"weight":"w"}]}}})",
       "invalid rec 7.proofs.-.lambda[1].weight 'w': not a finite decimal or p/q"},
      {R"({"edges":[0,1,2,3],"proofs":{"+":{"lambda":[]},"-":{"lambda":[{"vertex":1,"weight":"1"}]}}})", "rec 7.proofs.-.lambda[0]: missing \"facet\""},
      {R"({"edges":[0,1,2,3],"proofs":{"+":{"lambda":[],"mu":["1","1","1","1"]},"-":{"lambda":[]}}})",
       "rec 7.proofs.+: a node has exactly one of \"split\", \"mu\", \"lambda\""},
      {R"({"edges":[0,1,2,3],"proofs":{"+":{"lambda":{}},"-":{"lambda":[]}}})", "rec 7.proofs.+.lambda: expected an array"}};
  for (const auto& [line, message] : cases) {
    certify::Record r;
    try {
      certify::parse_record(line, "rec 7", &r);
      ADD_FAILURE() << line << " parsed";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), "certificate: " + message) << line;
    }
  }
  // the header's places too (format 2, then format 1's assignments)
  json h = star_w().file.header;
  auto header_error = [](const json& j) {
    try {
      certify::Certificate c;
      std::string format;
      certify::parse_certificate(j.dump(), &c, &format);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("parsed");
  };
  json bad = h;
  bad["vertices"][1][0] = "1/0";
  EXPECT_EQ(header_error(bad), "certificate: invalid vertices[1] '1/0': zero denominator");
  bad = h;
  bad["fingers"][2]["edge"] = "2";
  EXPECT_EQ(header_error(bad), "certificate: fingers[2].edge: expected a non-negative integer");
  bad = h;
  bad["directions"][5] = json::array({"1", "0"});
  EXPECT_EQ(header_error(bad), "certificate: directions[5]: expected an array of 3");
  bad = h;
  bad["algebraic"] = {{"polynomial", {"1", "-1"}}, {"isolating_interval", {"0"}}};
  EXPECT_EQ(header_error(bad), "certificate: algebraic.isolating_interval: expected an array of 2");
  bad = h;
  bad["format"] = "grasp-certificate-1";
  bad.erase("directions");
  bad["assignments"] = json::array({{{"edges", {0, 1, 2, 3}}, {"pattern", "+"}, {"proof", {{"lambda", json::array()}}}},
                                    {{"edges", {0, 1, 2, 4}}, {"pattern", "*"}, {"proof", {{"lambda", json::array()}}}}});
  EXPECT_EQ(header_error(bad), "certificate: assignments[1].pattern: expected \"+\" or \"-\"");
  bad["assignments"][1]["pattern"] = "-";
  bad["assignments"][1]["edges"] = {0, 1, 2};
  EXPECT_EQ(header_error(bad), "certificate: assignments[1].edges: expected an array of 4");
}

// Fifteenth session: a proof record on a line past 64 KB (here padded with JSON
// whitespace) gets a parser of its own and its proof tree is not kept for the next record;
// records after it reuse the thread's record as before. Long lines among short ones, in
// every position of a chunk, certify on one and two threads, and a tampered one is still
// rejected.
TEST(Issue11Format2, LongProofLinesAmongShortOnesCertify) {
  const cert2::File& f = star_w().file;
  std::vector<std::size_t> proofs;
  for (std::size_t i = 0; i < f.records.size(); ++i)
    if (f.records[i].contains("proofs")) proofs.push_back(i);
  ASSERT_GE(proofs.size(), 3u);
  auto write_padded = [&](const std::vector<std::size_t>& longs, bool tamper) {
    const std::string path = gt::temp_path("issue11-long.cert");
    std::ofstream out(path);
    out << f.header.dump() << "\n";
    for (std::size_t r = 0; r < f.records.size(); ++r) {
      json rec = f.records[r];
      const bool is_long = std::find(longs.begin(), longs.end(), r) != longs.end();
      if (is_long && tamper) rec["proofs"]["+"] = {{"lambda", json::array()}};  // an empty leaf proves nothing
      std::string line = rec.dump();
      if (is_long) line.insert(1, std::string(70000, ' '));
      out << line << "\n";
    }
    out << f.end.dump() << "\n";
    return path;
  };
  const std::vector<std::size_t> longs = {proofs.front(), proofs[1], proofs.back()};
  for (unsigned threads : {1u, 2u}) {
    const certify::Result r = certify::certify_file(write_padded(longs, false), threads);
    EXPECT_TRUE(r.certified) << r.summary();
    EXPECT_EQ(r.refuted_by_proof, proofs.size());
    const certify::Result bad = certify::certify_file(write_padded({proofs[1]}, true), threads);
    EXPECT_FALSE(bad.certified);
    EXPECT_EQ(bad.check, "proof") << bad.summary();
  }
}
