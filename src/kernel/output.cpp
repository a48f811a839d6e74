#include "grasp/output.hpp"

#include <cstdio>
#include <fstream>

#include "grasp/error.hpp"
#include "grasp/friction.hpp"

namespace grasp {

using json = nlohmann::ordered_json;

json exact_json(const Rational& q) { return to_string(q); }

json enclosure_json(const Interval& x, int digits) {
  return json{{"lo", x.lower_string(digits)}, {"hi", x.upper_string(digits)}};
}

json point_json(const Point& p) { return json::array({exact_json(p.x), exact_json(p.y)}); }

json polygon_json(const Polygon& poly) {
  json v = json::array();
  for (const auto& p : poly.vertices()) v.push_back(point_json(p));
  return v;
}

json algebraic_json(const std::vector<Integer>& coeffs, const Rational& lo, const Rational& hi) {
  json c = json::array();
  for (const auto& k : coeffs) c.push_back(k.get_str());
  return json{{"polynomial", c}, {"isolating_interval", {exact_json(lo), exact_json(hi)}}};
}

namespace {
const char* sign_char(Sign s) { return s == Sign::Positive ? "+" : (s == Sign::Negative ? "-" : "0"); }
}  // namespace

json eval_json(const Polygon& P, const GraspQuality& q) {
  json fingers = json::array();
  for (int j = 0; j < 4; ++j)
    fingers.push_back(json{{"edge", q.fingers[j].edge},
                           {"s", exact_json(q.fingers[j].s)},
                           {"point", point_json(q.points[j])},
                           {"wrench", json::array({q.wrenches[j][0], q.wrenches[j][1], q.wrenches[j][2]})},
                           {"row", json::array({exact_json(q.rows[j][0]), exact_json(q.rows[j][1]), exact_json(q.rows[j][2])})}});
  json signs = json::array(), dets = json::array();
  for (int i = 0; i < 4; ++i) {
    signs.push_back(sign_char(q.closure.signs[i]));
    dets.push_back(exact_json(q.det[i]));
  }
  const bool fc = q.closure.force_closure;
  json facets = json::array();
  for (int i = 0; i < 4; ++i) {
    // Every key is present (null where it does not apply), so that each path listed under
    // "exactness" names a key of the output.
    json f{{"facet", i},
           {"det", exact_json(q.det[i])},
           {"mw_distance", nullptr},
           {"mw_distance_enclosure", nullptr},
           {"mf_ratio", nullptr},
           {"mf_ratio_enclosure", nullptr},
           {"mf_vertex_wrench", nullptr},
           {"mw_distance_squared_exact", nullptr},
           {"mf_ratio_exact", nullptr}};
    if (fc) {
      f["mw_distance"] = q.mw_facet[i].mid();
      f["mw_distance_enclosure"] = enclosure_json(q.mw_facet[i]);
      f["mf_ratio"] = q.mf_facet[i].mid();
      f["mf_ratio_enclosure"] = enclosure_json(q.mf_facet[i]);
      f["mf_vertex_wrench"] = json{{"edge", q.mf_vertex[i] / 2}, {"end", q.mf_vertex[i] % 2}};
      if (q.exact) {
        f["mw_distance_squared_exact"] = exact_json(q.mw_facet_sq[i]);
        f["mf_ratio_exact"] = exact_json(q.mf_facet_exact[i]);
      }
    }
    facets.push_back(f);
  }
  json warnings = json::array();
  for (const auto& w : P.warnings()) warnings.push_back(w);
  json out{{"polygon", polygon_json(P)},
           {"reversed", P.reversed()},
           {"warnings", warnings},
           {"rational_normal", P.rational_normal()},
           {"fingers", fingers},
           {"force_closure", fc},
           {"sign_pattern", fc ? json(q.closure.sigma > 0 ? "+" : "-") : json(nullptr)},
           {"signs", signs},
           {"mw", q.mw_double()},
           {"mf", q.mf_double()},
           {"mw_enclosure", enclosure_json(q.mw)},
           {"mf_enclosure", enclosure_json(q.mf)},
           {"mw_squared_exact", fc && q.exact ? exact_json(q.mw_sq) : json(nullptr)},
           {"mf_exact", fc && q.exact ? exact_json(q.mf_exact) : json(nullptr)},
           {"facets", facets},
           {"precision_bits", q.precision},
           {"exactness",
            {{"exact",
              {"polygon", "fingers[].s", "fingers[].point", "fingers[].row", "force_closure", "sign_pattern", "signs",
               "facets[].det", "mw_squared_exact", "mf_exact", "facets[].mw_distance_squared_exact",
               "facets[].mf_ratio_exact"}},
             {"enclosure", {"mw_enclosure", "mf_enclosure", "facets[].mw_distance_enclosure",
                            "facets[].mf_ratio_enclosure"}},
             {"float", {"mw", "mf", "fingers[].wrench", "facets[].mw_distance", "facets[].mf_ratio"}}}}};
  return out;
}

namespace {
json mu_star_float(const MuStar& m) {
  if (m.infinite) return json("inf");
  return json(m.approx);
}
}  // namespace

json friction_json(const Polygon& P, const FrictionQuality& q) {
  json fingers = json::array();
  for (std::size_t j = 0; j < q.fingers.size(); ++j)
    fingers.push_back(json{{"edge", q.fingers[j].edge}, {"s", exact_json(q.fingers[j].s)}, {"point", point_json(q.points[j])}});
  json wrenches = json::array();
  for (std::size_t i = 0; i < q.prim.rows.size(); ++i) {
    const Row& r = q.prim.rows[i];
    wrenches.push_back(json{{"index", i},
                            {"finger", q.prim.contact[i]},
                            {"side", q.prim.side[i] > 0 ? "+" : (q.prim.side[i] < 0 ? "-" : "0")},
                            {"wrench", json::array({q.wrenches[i][0], q.wrenches[i][1], q.wrenches[i][2]})},
                            {"row", json::array({exact_json(r[0]), exact_json(r[1]), exact_json(r[2])})}});
  }
  json facets = json::array();
  for (const auto& f : q.facets)
    facets.push_back(json{{"wrenches", f.wrenches},
                          {"distance", f.distance.mid()},
                          {"distance_enclosure", enclosure_json(f.distance)},
                          {"distance_squared_exact", f.exact ? exact_json(f.distance_sq) : json(nullptr)}});
  const MuStar& m = q.mu_star;
  json poly = nullptr;
  if (!m.infinite && !m.is_rational) {
    json c = json::array();
    for (const auto& z : m.polynomial) c.push_back(z.get_str());
    poly = json{{"coefficients", c}, {"isolating_interval", {{"lo", exact_json(m.lo)}, {"hi", exact_json(m.hi)}}}};
  }
  json warnings = json::array();
  for (const auto& w : P.warnings()) warnings.push_back(w);
  return json{{"polygon", polygon_json(P)},
              {"reversed", P.reversed()},
              {"warnings", warnings},
              {"rational_normal", P.rational_normal()},
              {"mu", exact_json(q.mu)},
              {"fingers", fingers},
              {"primitive_wrenches", wrenches},
              {"force_closure", q.force_closure},
              {"eps", q.eps_double()},
              {"eps_enclosure", enclosure_json(q.eps)},
              {"eps_squared_exact", q.force_closure && q.exact ? exact_json(q.eps_sq)
                                    : (q.force_closure ? json(nullptr) : exact_json(Rational(0)))},
              {"mu_star", mu_star_float(m)},
              {"mu_star_exact", !m.infinite && m.is_rational ? exact_json(m.value) : json(nullptr)},
              {"mu_star_polynomial", poly},
              {"mu_star_attained", m.attained},
              {"mu_star_infinite", m.infinite},
              {"facets", facets},
              {"precision_bits", q.precision},
              {"exactness",
               {{"exact", {"polygon", "mu", "fingers[].s", "fingers[].point", "primitive_wrenches[].row", "force_closure",
                           "eps_squared_exact", "facets[].wrenches", "facets[].distance_squared_exact", "mu_star_exact",
                           "mu_star_polynomial", "mu_star_attained", "mu_star_infinite"}},
                {"enclosure", {"eps_enclosure", "facets[].distance_enclosure"}},
                {"float", {"eps", "mu_star", "primitive_wrenches[].wrench", "facets[].distance"}}}}};
}

void write_file_atomic(const std::string& path, const std::string& content) {
  const std::string tmp = path + ".tmp~";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw InputError(ErrorCode::FileNotFound, "cannot write '" + path + "'");
    f << content;
    f.flush();
    if (!f) {
      std::remove(tmp.c_str());
      throw InputError(ErrorCode::FileNotFound, "cannot write '" + path + "'");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw InputError(ErrorCode::FileNotFound, "cannot write '" + path + "'");
  }
}

}  // namespace grasp
