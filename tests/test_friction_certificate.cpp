// Issue 12: frictional certificates (grasp-friction-certificate-1, docs/CERTIFICATE.md
// "Frictional certificates"): written by optimize --friction --certificate, accepted by the
// independent checker, consistent with independent methods (a dense discrete search, the
// certified frictionless M_w optimum), and every kind of tampering rejected by name.
#include <gtest/gtest.h>

#include <functional>

#include "cert2_testutil.hpp"
#include "cli_util.hpp"
#include "friction_testutil.hpp"
#include "grasp/certify.hpp"
#include "grasp/friction_optimize.hpp"
#include "grasp/optimize.hpp"
#include "polygons.hpp"

using namespace gt;
using cert2::json;
using grasp::to_double;

namespace {

struct Case {
  Polygon P;
  grasp::FrictionOptimizeResult r;
  cert2::File file;
  std::string path;
};

Case make(const std::vector<Point>& v, const Rational& mu, int K) {
  Case c{Polygon::from_vertices(v), grasp::FrictionOptimizeResult(), cert2::File(), temp_path("issue12-friction.cert")};
  grasp::FrictionOptimizeOptions o;
  o.mu = mu;
  o.fingers = K;
  o.certificate_path = c.path;
  c.r = grasp::optimize_friction(c.P, o);
  EXPECT_TRUE(c.r.certificate.written);
  c.file = cert2::read(o.certificate_path);
  return c;
}
const Case& square3() {
  static const Case c = make(unit_square(), q(1, 2), 3);
  return c;
}

grasp::certify::Result check(const cert2::File& f) {
  const std::string path = temp_path("issue12-friction-tampered.cert");
  cert2::write(path, f);
  return grasp::certify::certify_file(path);
}
grasp::certify::Result tampered(const std::function<void(cert2::File&)>& edit) {
  cert2::File f = square3().file;
  edit(f);
  return check(f);
}
std::string rat(const Rational& x) { return x.get_str(); }

}  // namespace

// Every certificate written certifies, its interval [lo, k) holds the exact quality of the
// reported grasp, and no grasp of a dense discrete search reaches k.
TEST(Issue12FrictionCertificate, WrittenCertificatesCertifyAndBoundTheDenseSearch) {
  struct Shape {
    std::vector<Point> v;
    Rational mu;
    int K, grid;
  };
  const std::vector<Shape> shapes = {{unit_square(), q(1, 2), 2, 24},  {unit_square(), q(1, 2), 3, 8},
                                     {l_shape(), q(1, 2), 3, 6},       {triangle_345(), q(1), 2, 24},
                                     {pts({{0, 0}, {3, 0}, {3, 2}, {2, 2}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}), q(1, 3), 2, 16},
                                     {hexagon_345(), q(1), 3, 5}};
  for (const Shape& s : shapes) {
    const Case c = make(s.v, s.mu, s.K);
    ASSERT_TRUE(c.r.found);
    const auto v = grasp::certify::certify_file(c.path);
    EXPECT_TRUE(v.certified) << v.summary();
    EXPECT_EQ(v.lo, c.r.certificate.lo);
    EXPECT_EQ(v.hi + v.epsilon, c.r.certificate.k);
    // the reported grasp is inside the certified interval
    EXPECT_LE(to_double(c.r.certificate.lo), c.r.quality.eps.lower());
    EXPECT_LT(c.r.quality.eps.upper(), to_double(c.r.certificate.k));
    // an independent lower bound on the optimum stays below the certified k
    const double d = discrete_best(c.P, to_double(s.mu), s.K, s.grid);
    EXPECT_GT(d, 0);
    EXPECT_LT(d, to_double(c.r.certificate.k));
    // and k is the search's upper bound raised by at most the writer's largest step (1e-3)
    EXPECT_LE(to_double(c.r.certificate.k), c.r.upper_bound * (1 + 1e-3) * (1 + 1e-11));
    EXPECT_GE(to_double(c.r.certificate.k), c.r.upper_bound);
  }
}

// With mu = 0 and four fingers eps_mu is M_w: the frictional certificate's interval and
// the certified M_w optimum (format 2, another writer and checker path) must overlap.
TEST(Issue12FrictionCertificate, FrictionlessFourFingersAgreesWithCertifiedMw) {
  for (const auto& shape : {unit_square(), hexagon_345()}) {
    const Case c = make(shape, q(0), 4);
    ASSERT_TRUE(grasp::certify::certify_file(c.path).certified);
    grasp::OptimizeOptions o;
    o.metric = grasp::Metric::W;
    o.certificate_path = temp_path("issue12-mw.cert");
    const auto w = grasp::optimize(c.P, o);
    const auto vw = grasp::certify::certify_file(o.certificate_path);
    ASSERT_TRUE(vw.certified);
    EXPECT_LT(vw.lo, c.r.certificate.k);
    EXPECT_LT(c.r.certificate.lo, vw.hi + vw.epsilon);
  }
}

TEST(Issue12FrictionCertificate, TamperedQualityClaim) {
  const Rational lo = cert2::q(square3().file.header["quality"]["lo"]);
  // lo above the grasp's eps_mu (the grasp itself cannot hold it)
  auto r = tampered([&](cert2::File& f) { f.header["quality"]["lo"] = rat(lo * Rational(11, 10)); });
  EXPECT_FALSE(r.certified);
  EXPECT_EQ(r.check, "quality") << r.summary();
  // a finger moved to another edge: the grasp is no longer that good
  r = tampered([&](cert2::File& f) { f.header["fingers"][2]["edge"] = 1; });
  EXPECT_EQ(r.check, "quality") << r.summary();
  r = tampered([&](cert2::File& f) { f.header["fingers"][0]["edge"] = 7; });
  EXPECT_EQ(r.check, "fingers") << r.summary();
  r = tampered([&](cert2::File& f) { f.header["fingers"].erase(2); f.header["fingers"].erase(1); });
  EXPECT_EQ(r.check, "fingers") << r.summary();
  r = tampered([&](cert2::File& f) { f.header["quality"]["lo"] = "0"; });
  EXPECT_EQ(r.check, "quality") << r.summary();
  r = tampered([&](cert2::File& f) { f.header["metric"] = "w"; });
  EXPECT_EQ(r.check, "metric") << r.summary();
  r = tampered([&](cert2::File& f) { f.header["friction"] = "-1/2"; });
  EXPECT_EQ(r.check, "friction") << r.summary();
}

// Claims the tree cannot prove: a level below the optimum (the grasp itself reaches it),
// more friction than the tree was built for (a larger wrench hull).
TEST(Issue12FrictionCertificate, TamperedLevelOrFriction) {
  const Rational lo = cert2::q(square3().file.header["quality"]["lo"]);
  auto r = tampered([&](cert2::File& f) {
    f.header["quality"]["lo"] = rat(lo * Rational(999, 1000));
    f.header["quality"]["hi"] = rat(lo * Rational(9995, 10000));
    f.header["epsilon"] = "0";
  });
  EXPECT_FALSE(r.certified);
  EXPECT_EQ(r.check, "record") << r.summary();
  r = tampered([&](cert2::File& f) { f.header["friction"] = "3/5"; });
  EXPECT_FALSE(r.certified);
  EXPECT_EQ(r.check, "record") << r.summary();
}

TEST(Issue12FrictionCertificate, TamperedTree) {
  const cert2::File& f0 = square3().file;
  const std::size_t d = cert2::first_with(f0, "direction"), s = cert2::first_with(f0, "split");
  // a direction shortened below length 1, or turned away
  auto r = tampered([&](cert2::File& f) {
    for (auto& x : f.records[d]["direction"]) x = rat(cert2::q(x) / 2);
  });
  EXPECT_EQ(r.check, "record") << r.summary();
  r = tampered([&](cert2::File& f) {
    for (auto& x : f.records[d]["direction"]) x = rat(-cert2::q(x));
  });
  EXPECT_EQ(r.check, "record") << r.summary();
  // a line removed: the tree no longer matches its nodes
  r = tampered([&](cert2::File& f) { f.records.erase(f.records.begin() + long(d)); });
  EXPECT_FALSE(r.certified);
  EXPECT_TRUE(r.check == "coverage" || r.check == "record" || r.check == "tree") << r.summary();
  // a split moved outside its arc, or to a finger that does not exist
  r = tampered([&](cert2::File& f) { f.records[s]["at"] = "99"; });
  EXPECT_EQ(r.check, "tree") << r.summary();
  r = tampered([&](cert2::File& f) { f.records[s]["split"] = 3; });
  EXPECT_EQ(r.check, "tree") << r.summary();
  // a split turned into a leaf: half of the tree's nodes are then never refuted
  r = tampered([&](cert2::File& f) { f.records[s] = f.records[d]; });
  EXPECT_FALSE(r.certified);
  // the end count, a truncated file, content after the end
  r = tampered([&](cert2::File& f) { f.end["end"] = f.end["end"].get<long>() + 1; });
  EXPECT_EQ(r.check, "coverage") << r.summary();
  r = tampered([&](cert2::File& f) { f.records.pop_back(); });
  EXPECT_FALSE(r.certified);
  r = tampered([&](cert2::File& f) { f.records.push_back(f.records.back()); });
  EXPECT_EQ(r.check, "coverage") << r.summary();
}

TEST(Issue12FrictionCertificate, CliWritesAndCertifies) {
  const std::string poly = write_temp("issue12-square.txt", "0 0\n1 0\n1 1\n0 1\n");
  const std::string cert = temp_path("issue12-cli.cert");
  std::remove(cert.c_str());
  auto r = run_cli("optimize " + shell_quote(poly) + " --friction 1/2 --fingers 2 --json --certificate " + shell_quote(cert));
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_TRUE(j["certified"].get<bool>());
  EXPECT_EQ(j["certificate"]["path"], cert);
  r = run_cli("certify " + shell_quote(cert));
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_EQ(r.out.rfind("CERTIFIED", 0), 0u) << r.out;
  EXPECT_NE(r.out.find(grasp::parse_rational(j["certificate"]["lo"].get<std::string>()).get_str()), std::string::npos);
  // --certificate with the least-friction objective is refused, nothing written
  const std::string none = temp_path("issue12-none.cert");
  std::remove(none.c_str());
  r = run_cli("optimize " + shell_quote(poly) + " --objective mustar --fingers 2 --certificate " + shell_quote(none));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(std::ifstream(none).good());
}
