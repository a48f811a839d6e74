// The one JSON schema of an optimizer result (include/grasp/result_json.hpp).
#include "grasp/result_json.hpp"

#include "grasp/output.hpp"

namespace grasp {

using json = nlohmann::ordered_json;

json to_json(const Polygon& P, const OptimizeResult& r, bool with_polygon) {
  const GraspQuality& q = r.quality;
  const bool w = r.metric == Metric::W;
  json fingers = json::array();
  for (int j = 0; j < 4; ++j)
    fingers.push_back(json{{"edge", r.fingers[j].edge}, {"s", exact_json(r.fingers[j].s)},
                           {"s_float", to_double(r.fingers[j].s)}, {"point", point_json(q.points[j])}});
  json out;
  if (with_polygon) {
    out["polygon"] = polygon_json(P);
    out["reversed"] = P.reversed();
  }
  out.update(json{{"metric", metric_name(r.metric)},
           {"method", r.method},
           {"found", r.found},
           {"quality", r.value},
           {"quality_enclosure", enclosure_json(w ? q.mw : q.mf)},
           {"quality_exact", !q.exact || !r.found ? json(nullptr)
                                                 : json{{w ? "squared" : "value", exact_json(w ? q.mw_sq : q.mf_exact)}}},
           {"other_metric", w ? q.mf_double() : q.mw_double()},
           {"fingers", fingers},
           {"assignment", r.assignment.edges},
           {"sign_pattern", r.sign_pattern > 0 ? json("+") : (r.sign_pattern < 0 ? json("-") : json(nullptr))},
           {"type", r.type ? json(r.type) : json(nullptr)},
           {"active_facets", r.active_facets},
           {"fingers_at_vertices", r.fingers_at_vertices},
           {"counts", {{"assignments", r.assignments}, {"pruned", r.pruned}, {"evaluations", r.evaluations},
                       {"nodes", r.nodes}, {"rounds", r.rounds}}},
           {"seconds", r.seconds}});
  if (r.has_algebraic) {
    out["quality_algebraic"] = algebraic_json(r.algebraic_coeffs, r.iso_lo, r.iso_hi);
    if (r.has_squared) out["quality_algebraic"]["squared"] = algebraic_json(r.squared_coeffs, r.squared_lo, r.squared_hi);
    out["quality_algebraic"]["irreducible"] = r.algebraic_irreducible;
  } else if (!r.algebraic_missing.empty()) {
    out["quality_algebraic_missing"] = r.algebraic_missing;
  }
  if (r.certificate.written)
    out["certificate"] = json{{"epsilon", exact_json(r.cert_epsilon)},
                              {"bytes", r.certificate.bytes},
                              {"survivors", r.certificate.survivors},
                              {"direction_records", r.certificate.direction_records},
                              {"proof_records", r.certificate.proof_records},
                              {"nodes", r.certificate.nodes}};
  if (r.cert_gap > 0) out["certificate_gap"] = r.cert_gap;
  if (!r.notes.empty()) out["notes"] = r.notes;
  out["exactness"] = json{
      {"exact", {"polygon", "fingers[].s", "fingers[].point", "quality_exact", "quality_algebraic", "sign_pattern"}},
      {"enclosure", {"quality_enclosure"}},
      {"float", {"quality", "other_metric", "fingers[].s_float", "certificate_gap", "seconds"}}};
  return out;
}

}  // namespace grasp
