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
