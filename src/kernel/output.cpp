#include "grasp/output.hpp"

#include <cstdio>
#include <fstream>

#include "grasp/error.hpp"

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
