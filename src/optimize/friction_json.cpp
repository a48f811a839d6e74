// The JSON of a frictional optimum (grasp optimize --friction --json; the Python
// module's FrictionOptimum.to_dict() is the same object).
#include <nlohmann/json.hpp>

#include "grasp/friction_optimize.hpp"
#include "grasp/output.hpp"

namespace grasp {

nlohmann::ordered_json friction_optimum_json(const Polygon& P, const FrictionOptimizeOptions& fo,
                                             const FrictionOptimizeResult& r) {
  using json = nlohmann::ordered_json;
  const FrictionQuality& q = r.quality;
  json fingers = json::array();
  for (std::size_t j = 0; j < r.fingers.size(); ++j)
    fingers.push_back(json{{"edge", r.fingers[j].edge}, {"s", exact_json(r.fingers[j].s)}, {"point", point_json(q.points[j])}});
  const MuStar& m = q.mu_star;
  json poly = nullptr;
  if (r.found && !m.infinite && !m.is_rational) {
    json c = json::array();
    for (const auto& z : m.polynomial) c.push_back(z.get_str());
    poly = json{{"coefficients", c}, {"isolating_interval", {{"lo", exact_json(m.lo)}, {"hi", exact_json(m.hi)}}}};
  }
  json out{{"polygon", polygon_json(P)},
           {"objective", "eps"},
           {"mu", exact_json(fo.mu)},
           {"fingers_count", fo.fingers},
           {"found", r.found},
           {"quality", r.found ? q.eps_double() : 0.0},
           {"quality_enclosure", enclosure_json(q.eps)},
           {"eps_squared_exact", r.found && q.exact ? exact_json(q.eps_sq) : json(nullptr)},
           {"search_value", r.float_value},
           {"search_upper_bound", r.upper_bound},
           {"fingers", fingers},
           {"force_closure", q.force_closure},
           {"optimum_mu_star", !r.found ? json(nullptr) : (m.infinite ? json("inf") : json(m.approx))},
           {"optimum_mu_star_exact", r.found && !m.infinite && m.is_rational ? exact_json(m.value) : json(nullptr)},
           {"optimum_mu_star_polynomial", poly},
           {"optimum_mu_star_attained", r.found && m.attained},
           {"certified", r.certificate.written},
           {"certificate", !r.certificate.written ? json(nullptr)
                                                  : json{{"path", fo.certificate_path},
                                                         {"lo", exact_json(r.certificate.lo)},
                                                         {"k", exact_json(r.certificate.k)},
                                                         {"nodes", r.certificate.nodes},
                                                         {"direction_leaves", r.certificate.leaves},
                                                         {"bytes", r.certificate.bytes}}},
           {"nodes", r.nodes},
           {"rounds", r.rounds},
           {"assignments_reaching_hull_bound", r.singles},
           {"leaf_boxes", r.leaf_boxes},
           {"seconds", r.seconds},
           {"notes", r.notes},
           {"exactness",
            {{"exact", {"polygon", "mu", "fingers[].s", "fingers[].point", "force_closure", "eps_squared_exact",
                        "optimum_mu_star_exact", "optimum_mu_star_polynomial", "optimum_mu_star_attained"}},
             {"enclosure", {"quality_enclosure"}},
             {"float", {"quality", "search_value", "search_upper_bound", "optimum_mu_star", "seconds"}}}}};
  if (r.certificate.written)
    for (const char* key : {"certificate.lo", "certificate.k"}) out["exactness"]["exact"].push_back(key);
  return out;
}

}  // namespace grasp
