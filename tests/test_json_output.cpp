// Item 6 of issue 2: `grasp info --json` and `grasp eval --json` parse, carry the
// documented keys, and agree with the library (exact values as p/q strings, enclosures
// as outward-rounded decimals that really enclose, floats equal to the library's).
#include <nlohmann/json.hpp>

#include "test_util.hpp"

namespace {

using namespace gt;
using json = nlohmann::json;

Rational R(const json& j) {
  EXPECT_TRUE(j.is_string()) << j.dump();
  return grasp::parse_rational(j.get<std::string>());
}

json run_json(const std::string& args) {
  CliResult r = run_cli(args);
  EXPECT_EQ(r.status, 0) << args << "\n" << r.err;
  EXPECT_EQ(r.err, "") << "--json keeps stderr quiet";
  try {
    return json::parse(r.out);
  } catch (const std::exception& e) {
    ADD_FAILURE() << "output is not JSON: " << e.what() << "\n" << r.out;
    return json();
  }
}

// Enclosure {lo, hi} of a positive number whose square is `sq`: lo^2 <= sq <= hi^2, exactly.
void expect_encloses_sqrt(const json& e, const Rational& sq) {
  ASSERT_TRUE(e.is_object());
  Rational lo = R(e["lo"]), hi = R(e["hi"]);
  EXPECT_LE(lo, hi);
  EXPECT_LE(lo * lo, sq) << e.dump();
  EXPECT_GE(hi * hi, sq) << e.dump();
}
void expect_encloses(const json& e, const Rational& x) {
  ASSERT_TRUE(e.is_object());
  EXPECT_LE(R(e["lo"]), x) << e.dump();
  EXPECT_GE(R(e["hi"]), x) << e.dump();
}

// Every path listed under "exactness" ("a", "a[].b") names a key of the output.
void expect_exactness_paths_exist(const json& out) {
  ASSERT_TRUE(out.contains("exactness"));
  int paths = 0;
  for (const char* kind : {"exact", "enclosure", "float"}) {
    ASSERT_TRUE(out["exactness"].contains(kind)) << kind;
    for (const auto& p : out["exactness"][kind]) {
      ++paths;
      const std::string s = p.get<std::string>();
      auto br = s.find("[].");
      if (br == std::string::npos) {
        EXPECT_TRUE(out.contains(s)) << s;
        continue;
      }
      const std::string arr = s.substr(0, br), key = s.substr(br + 3);
      ASSERT_TRUE(out.contains(arr) && out[arr].is_array() && !out[arr].empty()) << s;
      for (const auto& item : out[arr]) EXPECT_TRUE(item.contains(key)) << s;
    }
  }
  EXPECT_GT(paths, 5);
}

void check_info(const std::vector<Point>& input, const std::string& file_text, const std::string& name) {
  const std::string path = write_temp(name, file_text);
  json out = run_json("info --json " + shell_quote(path));
  Polygon P = Polygon::from_vertices(input);
  for (const char* k : {"vertices", "area", "centroid", "rho2", "rho", "edges", "polar_moment", "rational_normal",
                        "reversed", "warnings", "input_index", "n", "exactness"})
    ASSERT_TRUE(out.contains(k)) << k;
  EXPECT_EQ(out["file"], path);
  EXPECT_EQ(out["n"], P.size());
  ASSERT_EQ(out["vertices"].size(), P.size());
  for (std::size_t i = 0; i < P.size(); ++i) {
    EXPECT_EQ(R(out["vertices"][i][0]), P.vertices()[i].x);
    EXPECT_EQ(R(out["vertices"][i][1]), P.vertices()[i].y);
    EXPECT_EQ(out["input_index"][i], P.input_index()[i]);
  }
  EXPECT_EQ(R(out["area"]), P.area());
  EXPECT_EQ(R(out["centroid"][0]), P.centroid().x);
  EXPECT_EQ(R(out["centroid"][1]), P.centroid().y);
  EXPECT_EQ(R(out["polar_moment"]), P.polar_moment());
  EXPECT_EQ(R(out["rho2"]), P.rho2());
  EXPECT_EQ(out["rho"].get<double>(), P.rho_double());
  expect_encloses_sqrt(out["rho_enclosure"], P.rho2());
  EXPECT_EQ(out["rational_normal"], P.rational_normal());
  EXPECT_EQ(out["reversed"], P.reversed());
  ASSERT_EQ(out["warnings"].size(), P.warnings().size());
  for (std::size_t i = 0; i < P.warnings().size(); ++i) EXPECT_EQ(out["warnings"][i], P.warnings()[i]);
  ASSERT_EQ(out["edges"].size(), P.size());
  for (std::size_t i = 0; i < P.size(); ++i) {
    const json& e = out["edges"][i];
    const grasp::Edge& E = P.edge(i);
    EXPECT_EQ(e["index"], i);
    EXPECT_EQ(e["from"], i);
    EXPECT_EQ(e["to"], (i + 1) % P.size());
    EXPECT_EQ(R(e["normal_unnormalised"][0]), E.nx);
    EXPECT_EQ(R(e["normal_unnormalised"][1]), E.ny);
    EXPECT_EQ(e["normal"][0].get<double>(), E.unx);
    EXPECT_EQ(e["normal"][1].get<double>(), E.uny);
    EXPECT_EQ(R(e["L2"]), E.len2);
    if (E.rational_length) {
      EXPECT_EQ(R(e["L_exact"]), E.len);
      expect_encloses(e["L_enclosure"], E.len);
    } else {
      EXPECT_TRUE(e["L_exact"].is_null());
      expect_encloses_sqrt(e["L_enclosure"], E.len2);
    }
    EXPECT_EQ(e["L"].get<double>(), E.L);
    EXPECT_EQ(e["l"].get<double>(), E.l);
    EXPECT_EQ(e["u"].get<double>(), E.u);
    EXPECT_EQ(R(e["moment0"]), E.m0);
    // l = m0 / (L rho): its enclosure contains the float value up to the float's rounding.
    EXPECT_LE(R(e["l_enclosure"]["lo"]).get_d(), E.l + 1e-12);
    EXPECT_GE(R(e["l_enclosure"]["hi"]).get_d(), E.l - 1e-12);
  }
  expect_exactness_paths_exist(out);
}

TEST(JsonOutput, InfoHexagonText) {
  check_info(hexagon_345(), "0 0\n6 0\n9 4\n9 7\n5 10\n0 10\n", "hexagon.txt");
}
TEST(JsonOutput, InfoTriangleJsonInput) {
  check_info(triangle_345(), "{\"vertices\": [[0, 0], [\"4\", 0.0], [0, 3e0]]}", "triangle.json");
}
TEST(JsonOutput, InfoIrrationalQuad) { check_info(quad_irrational(), "0 0\n3 0\n4 2\n1 3\n", "quad.txt"); }
TEST(JsonOutput, InfoClockwiseSaysSo) {
  check_info(pts({{0, 0}, {0, 1}, {1, 1}, {1, 0}}), "0 0\n0 1\n1 1\n1 0\n", "cw.txt");
  json out = run_json("info --json " + shell_quote(write_temp("cw.txt", "0 0\n0 1\n1 1\n1 0\n")));
  EXPECT_TRUE(out["reversed"].get<bool>());
  ASSERT_EQ(out["warnings"].size(), 1u);
  EXPECT_NE(out["warnings"][0].get<std::string>().find("clockwise"), std::string::npos);
}

void check_eval(const std::vector<Point>& v, const Grasp& g, const std::string& name) {
  std::string text;
  for (const auto& p : v) text += grasp::to_string(p.x) + " " + grasp::to_string(p.y) + "\n";
  const std::string path = write_temp(name, text);
  std::string args = "eval --json " + shell_quote(path);
  for (const auto& f : g) args += " --finger " + std::to_string(f.edge) + ":" + grasp::to_string(f.s);
  json out = run_json(args);
  Polygon P = Polygon::from_vertices(v);
  auto Q = grasp::evaluate_grasp(P, g);
  for (const char* k : {"polygon", "force_closure", "mw", "mf", "fingers", "exactness", "signs", "sign_pattern",
                        "mw_enclosure", "mf_enclosure", "mw_squared_exact", "mf_exact", "facets", "precision_bits",
                        "rational_normal"})
    ASSERT_TRUE(out.contains(k)) << k;
  const bool fc = Q.closure.force_closure;
  EXPECT_EQ(out["force_closure"], fc);
  EXPECT_EQ(out["rational_normal"], P.rational_normal());
  EXPECT_EQ(out["precision_bits"], grasp::kDefaultPrecision);
  ASSERT_EQ(out["polygon"].size(), P.size());
  for (std::size_t i = 0; i < P.size(); ++i) EXPECT_EQ(R(out["polygon"][i][0]), P.vertices()[i].x);
  const char* sc[3] = {"-", "0", "+"};
  for (int i = 0; i < 4; ++i) EXPECT_EQ(out["signs"][i], sc[grasp::to_int(Q.closure.signs[i]) + 1]);
  if (fc)
    EXPECT_EQ(out["sign_pattern"], Q.closure.sigma > 0 ? "+" : "-");
  else
    EXPECT_TRUE(out["sign_pattern"].is_null());
  EXPECT_EQ(out["mw"].get<double>(), Q.mw_double());
  EXPECT_EQ(out["mf"].get<double>(), Q.mf_double());
  ASSERT_EQ(out["fingers"].size(), 4u);
  for (int j = 0; j < 4; ++j) {
    const json& f = out["fingers"][j];
    EXPECT_EQ(f["edge"], g[j].edge);
    EXPECT_EQ(R(f["s"]), g[j].s);
    EXPECT_EQ(R(f["point"][0]), Q.points[j].x);
    EXPECT_EQ(R(f["point"][1]), Q.points[j].y);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(R(f["row"][k]), Q.rows[j][k]);
      EXPECT_EQ(f["wrench"][k].get<double>(), Q.wrenches[j][k]);
    }
  }
  ASSERT_EQ(out["facets"].size(), 4u);
  for (int i = 0; i < 4; ++i) {
    const json& f = out["facets"][i];
    EXPECT_EQ(f["facet"], i);
    EXPECT_EQ(R(f["det"]), Q.det[i]);
    EXPECT_EQ(f["mw_distance"].is_null(), !fc);
    EXPECT_EQ(f["mw_distance_squared_exact"].is_null(), !(fc && Q.exact));
    if (fc) {
      EXPECT_EQ(f["mw_distance"].get<double>(), Q.mw_facet[i].mid());
      EXPECT_EQ(f["mf_vertex_wrench"]["edge"], Q.mf_vertex[i] / 2);
      EXPECT_EQ(f["mf_vertex_wrench"]["end"], Q.mf_vertex[i] % 2);
    }
    if (fc && Q.exact) {
      EXPECT_EQ(R(f["mw_distance_squared_exact"]), Q.mw_facet_sq[i]);
      EXPECT_EQ(R(f["mf_ratio_exact"]), Q.mf_facet_exact[i]);
      expect_encloses_sqrt(f["mw_distance_enclosure"], Q.mw_facet_sq[i]);
      expect_encloses(f["mf_ratio_enclosure"], Q.mf_facet_exact[i]);
    }
  }
  if (fc && Q.exact) {
    EXPECT_EQ(R(out["mw_squared_exact"]), Q.mw_sq);
    EXPECT_EQ(R(out["mf_exact"]), Q.mf_exact);
    expect_encloses_sqrt(out["mw_enclosure"], Q.mw_sq);
    expect_encloses(out["mf_enclosure"], Q.mf_exact);
  } else {
    EXPECT_TRUE(out["mw_squared_exact"].is_null());
    EXPECT_TRUE(out["mf_exact"].is_null());
  }
  if (!fc) {
    expect_encloses(out["mw_enclosure"], Rational(0));
    expect_encloses(out["mf_enclosure"], Rational(0));
  } else {
    // The float is a double near the midpoint of a 128-bit enclosure printed with 20 digits:
    // it agrees with the printed bounds to double precision (it may lie a few ulps outside).
    EXPECT_NEAR(R(out["mw_enclosure"]["lo"]).get_d(), Q.mw_double(), 4e-16 * Q.mw_double());
    EXPECT_NEAR(R(out["mw_enclosure"]["hi"]).get_d(), Q.mw_double(), 4e-16 * Q.mw_double());
    EXPECT_NEAR(R(out["mf_enclosure"]["lo"]).get_d(), Q.mf_double(), 4e-16 * Q.mf_double());
  }
  expect_exactness_paths_exist(out);
}

TEST(JsonOutput, EvalSquareCornerGrasp) {
  check_eval(unit_square(), grasp_of({{0, 1}, {1, 0}, {2, 1}, {3, 0}}), "square.txt");
  // The hand values of test_hand_values, through the CLI.
  json out = run_json("eval --json " + shell_quote(write_temp("sq.txt", "0 0\n1 0\n1 1\n0 1\n")) +
                      " --finger 0:1 --finger 1:0 --finger 2:1 --finger 3:0");
  EXPECT_EQ(out["mw_squared_exact"], "3/14");
  EXPECT_EQ(out["mf_exact"], "1/3");
  EXPECT_EQ(out["sign_pattern"], "-");
}
TEST(JsonOutput, EvalHexagonGrasp) {
  check_eval(hexagon_345(), grasp_of({{0, q(5, 6)}, {1, q(1, 2)}, {3, q(1, 2)}, {5, q(1, 2)}}), "hex.txt");
}
TEST(JsonOutput, EvalNotForceClosure) {
  check_eval(hexagon_345(), grasp_of({{0, q(1, 2)}, {1, q(1, 2)}, {3, q(1, 2)}, {5, q(1, 2)}}), "hex.txt");
}
TEST(JsonOutput, EvalIrrationalQuad) {
  check_eval(quad_irrational(), grasp_of({{0, q(1, 2)}, {1, q(1, 2)}, {2, q(1, 2)}, {3, q(1, 2)}}), "quad.txt");
}
TEST(JsonOutput, EvalRandomGrasps) {
  std::mt19937 rng(8);
  for (int k = 0; k < 6; ++k) check_eval(triangle_345(), random_grasp(rng, 3), "tri.txt");
}

}  // namespace
