// M_w certificates of --method global (issue 3), checked by a verifier written here
// from docs/CERTIFICATE.md alone: it shares nothing with the optimizer but the
// kernel's polygon, rows and exact determinants. Leaf functions are affine, so their
// maximum over a box is the maximum over its 16 corners, each evaluated from the
// kernel's finger rows with MPFI for the edge lengths and rho.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "cert2_testutil.hpp"
#include "optimize/mw_certificate.hpp"
#include "cli_util.hpp"
#include "grasp/result_json.hpp"
#include "mw_test_util.hpp"
#include "polygons.hpp"

using namespace grasp;
using json = nlohmann::json;

namespace {

constexpr int kOthers[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};

Rational q(const json& j) { return parse_rational(j.get<std::string>()); }


std::string write_polygon(const Polygon& P, const std::string& name) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream f(path);
  for (const Point& v : P.vertices()) f << to_string(v.x) << " " << to_string(v.y) << "\n";
  return path;
}

// The certificate of the M_w optimum, as the library writes it (format 2).
cert2::File make_certificate(const std::string& poly_path) {
  const Polygon P = load_polygon(poly_path);
  OptimizeOptions o;
  o.exact_mw = false;  // the float optimum's certificate (default gap 1e-15); the exact one: Issue13Exact.*
  o.certificate_path = gt::temp_path("mw.cert");
  const OptimizeResult r = optimize(P, o);
  EXPECT_TRUE(r.certificate.written);
  return cert2::read(o.certificate_path);
}

struct Verifier {
  const Polygon& P;
  std::array<std::size_t, 4> edges;
  int sigma;
  Interval K, rho;
  std::array<Interval, 4> L;
  std::string error;

  bool leaf(const json& node, const std::array<Rational, 4>& lo, const std::array<Rational, 4>& hi) {
    if (!node.contains("mu") || !node.contains("v") || node["mu"].size() != 4 || node["v"].size() != 4) {
      error = "malformed leaf";
      return false;
    }
    std::array<Rational, 4> mu;
    std::array<std::array<Rational, 3>, 4> v;
    for (int i = 0; i < 4; ++i) {
      mu[i] = q(node["mu"][i]);
      if (mu[i] < 0) {
        error = "negative mu";
        return false;
      }
      for (int c = 0; c < 3; ++c) v[i][c] = q(node["v"][i][c]);
      if (v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2] > 1) {
        error = "|v| > 1";
        return false;
      }
    }
    for (int corner = 0; corner < 16; ++corner) {
      std::array<Row, 4> r;
      for (int j = 0; j < 4; ++j) r[j] = finger_row(P, Finger{edges[j], (corner >> j) & 1 ? hi[j] : lo[j]});
      Interval g(0L, 256);
      for (int i = 0; i < 4; ++i) {
        if (mu[i] == 0) continue;
        const int a = kOthers[i][0], b = kOthers[i][1], c = kOthers[i][2];
        const Rational det = det3(r[a], r[b], r[c]);
        auto cr = [&](const Row& x, const Row& y, int k) {
          const Row z{x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]};
          return Interval(z[k], 256);
        };
        std::array<Interval, 3> Kv;
        for (int k = 0; k < 3; ++k) Kv[k] = L[c] * cr(r[a], r[b], k) + L[a] * cr(r[b], r[c], k) + L[b] * cr(r[c], r[a], k);
        const int sg = sigma * ((i % 2) ? -1 : 1);
        const Interval term = Interval(Rational(sg * det), 256) -
                              K * (Interval(v[i][0], 256) * Kv[0] + Interval(v[i][1], 256) * Kv[1] +
                                   rho * Interval(v[i][2], 256) * Kv[2]);
        g += Interval(mu[i], 256) * term;
      }
      if (!g.negative()) {
        error = "leaf function not negative at a corner";
        return false;
      }
    }
    return true;
  }

  bool tree(const json& node, std::array<Rational, 4> lo, std::array<Rational, 4> hi) {
    if (node.contains("split")) {
      const int j = node["split"]["finger"].get<int>();
      const Rational at = q(node["split"]["at"]);
      if (j < 0 || j > 3 || !(at > lo[j] && at < hi[j])) {
        error = "bad split";
        return false;
      }
      std::array<Rational, 4> h1 = hi, l2 = lo;
      h1[j] = at;
      l2[j] = at;
      return tree(node["low"], lo, h1) && tree(node["high"], l2, hi);
    }
    return leaf(node, lo, hi);
  }
};

// "" when the certificate holds for polygon P, else the first failure.
std::string verify(const cert2::File& f) {
  const json& c = f.header;
  if (c.value("format", "") != "grasp-certificate-2") return "format";
  std::vector<Point> v;
  for (const auto& p : c["vertices"]) v.push_back(Point{q(p[0]), q(p[1])});
  const Polygon P = Polygon::from_vertices(v);
  if (P.vertices() != v) return "vertices not stored unchanged";
  if (c["metric"] != "w") return "metric";
  Grasp G;
  if (c["fingers"].size() != 4) return "fingers";
  for (int j = 0; j < 4; ++j) {
    G[j] = Finger{c["fingers"][j]["edge"].get<std::size_t>(), q(c["fingers"][j]["s"])};
    if (G[j].edge >= P.size() || G[j].s < 0 || G[j].s > 1) return "finger out of range";
  }
  const GraspQuality gq = evaluate_grasp(P, G, 256);
  if (!gq.closure.force_closure) return "not force closure";
  const Rational lo = q(c["quality"]["lo"]), hi = q(c["quality"]["hi"]), eps = q(c["epsilon"]);
  if (gq.mw.lower_rational() < lo || gq.mw.upper_rational() > hi || lo > hi || eps < 0) return "quality";
  const Rational K = hi + eps;
  return cert2::coverage(P, true, f, [&](const json& rec) -> std::string {
    std::array<std::size_t, 4> e;
    for (int j = 0; j < 4; ++j) e[j] = rec["edges"][j].get<std::size_t>();
    if (rec.contains("direction")) return cert2::direction_refutes(P, true, K, rec) ? "" : "direction record";
    for (const char* pat : {"+", "-"}) {
      Verifier vf{P, e, pat[0] == '+' ? 1 : -1, Interval(K, 256), P.rho(256),
                  {Interval(256), Interval(256), Interval(256), Interval(256)}, ""};
      for (int j = 0; j < 4; ++j) vf.L[j] = P.length(e[j], 256);
      std::array<Rational, 4> l0, h0;
      for (int j = 0; j < 4; ++j) {
        l0[j] = 0;
        h0[j] = 1;
      }
      if (!vf.tree(rec["proofs"][pat], l0, h0)) return std::string("proof: ") + vf.error;
    }
    return "";
  });
}

std::vector<std::pair<std::string, std::string>> cases() {
  std::vector<std::pair<std::string, std::string>> out;
  for (const char* f : {"square.txt", "triangle_345.txt", "triangle_isosceles_556.txt", "l_shape.txt", "u_shape.txt",
                        "star_5.txt", "nonconvex_7.txt"})
    out.push_back({mwtest::shape(f), f});
  out.push_back({write_polygon(grasp::testing::star_polygon(10, 1), "star10.txt"), "star10"});
  out.push_back({write_polygon(grasp::testing::star_polygon(12, 3), "star12.txt"), "star12"});
  return out;
}

}  // namespace

// The first record with proofs (every case below has one: the optimum's own
// assignment cannot be refuted by a direction, its hull contains the optimal ball).
json* first_proofs(cert2::File& f) {
  for (auto& r : f.records)
    if (r.contains("proofs")) return &r;
  return nullptr;
}

TEST(MwCertificate, IndependentVerifierAccepts) {
  for (const auto& [path, tag] : cases()) {
    SCOPED_TRACE(tag);
    cert2::File c = make_certificate(path);
    EXPECT_EQ(verify(c), "");
    // epsilon is the default gap, 1e-15 of the value (issue 13), or a little less
    const double e = to_double(q(c.header["epsilon"])), hi = to_double(q(c.header["quality"]["hi"]));
    EXPECT_GT(e, 0.95e-15 * hi);
    EXPECT_LE(e, 1e-15 * hi);
    // the optimum's own assignment needs (and has) a proof record
    std::array<std::size_t, 4> e0;
    for (int j = 0; j < 4; ++j) e0[j] = c.header["fingers"][j]["edge"].get<std::size_t>();
    std::sort(e0.begin(), e0.end());
    bool found = false;
    for (const auto& a : c.records) {
      std::array<std::size_t, 4> e1;
      for (int j = 0; j < 4; ++j) e1[j] = a["edges"][j].get<std::size_t>();
      found = found || (e1 == e0 && a.contains("proofs"));
    }
    EXPECT_TRUE(found);
  }
}

TEST(MwCertificate, IndependentVerifierRejectsTampering) {
  cert2::File c = make_certificate(mwtest::shape("l_shape.txt"));
  ASSERT_EQ(verify(c), "");
  ASSERT_NE(first_proofs(c), nullptr);
  {  // a record removed: its assignment is not refuted by the table
    cert2::File t = c;
    t.records.erase(t.records.begin());
    t.end["end"] = t.records.size();
    EXPECT_NE(verify(t), "");
  }
  {  // a leaf's v made longer than 1
    cert2::File t = c;
    json* node = &(*first_proofs(t))["proofs"]["+"];
    while (node->contains("split")) node = &(*node)["low"];
    (*node)["v"][0] = json::array({"1", "1", "0"});
    EXPECT_NE(verify(t), "");
  }
  {  // a leaf's multipliers replaced: facet 0 alone does not refute the level
    cert2::File t = c;
    json* node = &(*first_proofs(t))["proofs"]["+"];
    while (node->contains("split")) node = &(*node)["low"];
    (*node)["mu"] = json::array({"1", "0", "0", "0"});
    EXPECT_NE(verify(t), "");
  }
  {  // no gap at all and a level below the optimum: the claimed hi is wrong
    cert2::File t = c;
    t.header["quality"]["hi"] = t.header["quality"]["lo"];
    t.header["quality"]["lo"] = "0";
    EXPECT_NE(verify(t), "");
  }
}

// The flat pairs of a leaf check come from LeafEdges::direction (a canonical integer
// vector per normal): two edges share a class exactly when their normals are parallel
// and point the same way, as the rational cross and dot products say (issue 11: the
// classes replaced those products in every LeafChecker).
TEST(MwCertificate, Issue11DirectionClassesAreParallelSameWayNormals) {
  int pairs = 0;
  for (const char* name : {"comb_parallel", "hexagon_parallel", "rectangle_5x2", "rectangle_rotated_345", "U", "T",
                           "octagon_345", "star5", "sliver_quad"}) {
    const Polygon P = load_polygon(gt::source_path(std::string("datasets/shapes/") + name + ".txt"));
    const optimizer::mw::LeafEdges E(P);
    ASSERT_EQ(E.direction.size(), P.size());
    for (std::size_t i = 0; i < P.size(); ++i)
      for (std::size_t j = i + 1; j < P.size(); ++j) {
        const Edge &a = P.edge(i), &b = P.edge(j);
        const bool same_way = a.nx * b.ny == a.ny * b.nx && a.nx * b.nx + a.ny * b.ny > 0;
        EXPECT_EQ(E.direction[i] == E.direction[j], same_way) << name << " edges " << i << ", " << j;
        pairs += same_way;
      }
  }
  EXPECT_GT(pairs, 10);
}
