// The one JSON schema of an optimizer result and the certificate writer
// (include/grasp/result_json.hpp).
#include "grasp/result_json.hpp"

#include "grasp/output.hpp"

namespace grasp {

using json = nlohmann::ordered_json;

namespace {

json proof_json(const ProofNode& n, Metric m) {
  if (n.split_finger >= 0)
    return json{{"split", {{"finger", n.split_finger}, {"at", exact_json(n.split_at)}}},
                {"low", proof_json(*n.low, m)},
                {"high", proof_json(*n.high, m)}};
  if (m == Metric::W) {
    json mu = json::array(), v = json::array();
    for (int i = 0; i < 4; ++i) {
      mu.push_back(exact_json(n.mu[i]));
      v.push_back(json::array({exact_json(n.v[i][0]), exact_json(n.v[i][1]), exact_json(n.v[i][2])}));
    }
    return json{{"mu", mu}, {"v", v}};
  }
  json lam = json::array();
  for (const auto& w : n.lambda) lam.push_back(json{{"facet", w.facet}, {"vertex", w.vertex}, {"weight", exact_json(w.weight)}});
  return json{{"lambda", lam}};
}

json algebraic_json(const std::vector<Integer>& coeffs, const Rational& lo, const Rational& hi) {
  json c = json::array();
  for (const auto& k : coeffs) c.push_back(k.get_str());
  return json{{"polynomial", c}, {"isolating_interval", {exact_json(lo), exact_json(hi)}}};
}

}  // namespace

json certificate_json(const Polygon& P, const OptimizeResult& r) {
  const Interval& q = r.metric == Metric::W ? r.quality.mw : r.quality.mf;
  json fingers = json::array();
  for (const auto& f : r.fingers) fingers.push_back(json{{"edge", f.edge}, {"s", exact_json(f.s)}});
  json as = json::array();
  for (const auto& c : r.certificates)
    as.push_back(json{{"edges", c.assignment.edges}, {"pattern", c.pattern > 0 ? "+" : "-"},
                      {"proof", proof_json(*c.proof, r.metric)}});
  json out{{"format", "grasp-certificate-1"},
              {"vertices", polygon_json(P)},
              {"metric", metric_name(r.metric)},
              {"fingers", fingers},
              {"quality", {{"lo", exact_json(q.lower_rational())}, {"hi", exact_json(q.upper_rational())}}},
              {"epsilon", exact_json(r.cert_epsilon)},
              {"assignments", as}};
  // the optimum as an exact algebraic number (issue 13): checked by `grasp certify`
  if (r.has_algebraic) out["algebraic"] = algebraic_json(r.algebraic_coeffs, r.iso_lo, r.iso_hi);
  return out;
}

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
           {"counts", {{"assignments", r.assignments}, {"pruned", r.pruned}, {"evaluations", r.evaluations}}},
           {"seconds", r.seconds}});
  if (r.has_algebraic) {
    out["quality_algebraic"] = algebraic_json(r.algebraic_coeffs, r.iso_lo, r.iso_hi);
    if (r.has_squared) out["quality_algebraic"]["squared"] = algebraic_json(r.squared_coeffs, r.squared_lo, r.squared_hi);
    out["quality_algebraic"]["irreducible"] = r.algebraic_irreducible;
  }
  if (r.cert_gap > 0) out["certificate_gap"] = r.cert_gap;
  if (!r.notes.empty()) out["notes"] = r.notes;
  out["exactness"] = json{
      {"exact", {"polygon", "fingers[].s", "fingers[].point", "quality_exact", "quality_algebraic", "sign_pattern"}},
      {"enclosure", {"quality_enclosure"}},
      {"float", {"quality", "other_metric", "fingers[].s_float", "certificate_gap", "seconds"}}};
  return out;
}

void write_certificate(const std::string& path, const Polygon& P, const OptimizeResult& r) {
  write_file_atomic(path, certificate_json(P, r).dump(1) + "\n");
}

}  // namespace grasp
