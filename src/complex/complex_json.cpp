// The cell complex as JSON (include/grasp/mf.hpp): what `grasp mf-complex --json` prints
// and the Python module's MfComplex.to_dict() returns.
#include <algorithm>

#include "grasp/mf.hpp"
#include "grasp/output.hpp"

namespace grasp::complex {

using json = nlohmann::ordered_json;

namespace {

json aff_json(const Aff<Rational>& f) {
  return json{{"coefficients", json::array({exact_json(f.c[0]), exact_json(f.c[1]), exact_json(f.c[2]), exact_json(f.c[3])})},
              {"constant", exact_json(f.c[4])}};
}

json q4_json(const Q4& q) { return json::array({exact_json(q[0]), exact_json(q[1]), exact_json(q[2]), exact_json(q[3])}); }

json halfspace_json(const HalfSpace& h) {
  json j = aff_json(h.f);
  j["kind"] = hkind_name(h.kind);
  if (h.kind == HKind::Wall) {
    j["facet"] = h.index;
    j["between"] = json::array({h.v, h.w});
  } else if (h.kind == HKind::Closure) {
    j["facet"] = h.index;
  } else {
    j["finger"] = h.index;
  }
  return j;
}

}  // namespace

json complex_json(const Polygon& P, const CellComplex& X, bool faces) {
  json diagrams = json::array();
  for (const auto& F : X.diagrams) {
    json sites = json::array();
    json hidden = json::array();
    for (const auto& s : F.pd.sites) {
      const bool meets = std::binary_search(F.meets_P.begin(), F.meets_P.end(), s.v);
      sites.push_back(json{{"vertex", s.v},
                           {"edge", s.v / 2},
                           {"end", s.v % 2},
                           {"site", json::array({exact_json(s.x), exact_json(s.y)})},
                           {"weight", exact_json(s.weight)},
                           {"hidden", s.hidden},
                           {"duplicate_of", s.duplicate_of >= 0 ? json(s.duplicate_of) : json(nullptr)},
                           {"same_function_as", F.same_as[s.v] >= 0 ? json(F.same_as[s.v]) : json(nullptr)},
                           {"neighbours", s.neighbours},
                           {"meets_P", meets}});
      if (s.hidden || s.duplicate_of >= 0 || F.same_as[s.v] >= 0) hidden.push_back(s.v);
    }
    json fingers = json::array();
    for (int k = 0; k < 3; ++k) fingers.push_back(kOthers[F.facet][k]);
    diagrams.push_back(json{{"facet", F.facet},
                            {"fingers", fingers},
                            {"sign", F.sign},
                            {"C", exact_json(F.C)},
                            {"H", json::array({aff_json(F.H[0]), aff_json(F.H[1])})},
                            {"triangulation_dimension", F.pd.dimension},
                            {"empty_cells", hidden},
                            {"sites_meeting_P", F.meets_P},
                            {"sites", sites}});
  }
  json cells = json::array();
  for (std::size_t c = 0; c < X.cells.size(); ++c) {
    const Cell& C = X.cells[c];
    json H = json::array();
    if (faces)
      for (int t : C.facets) H.push_back(halfspace_json(C.H[t]));
    else
      for (const auto& h : C.H) H.push_back(halfspace_json(h));
    json cj{{"id", c},
            {"labels", C.label},
            {"interior_point", q4_json(C.interior)},
            {"interior_depth", exact_json(C.depth)},
            {faces ? "H" : "H_with_redundancy", H}};
    if (faces) {
      cj["vertices"] = C.vertices;
      cj["neighbours"] = C.neighbours;
    }
    cells.push_back(cj);
  }
  json Pj = json::array();
  for (const auto& h : X.P) Pj.push_back(halfspace_json(h));
  json out{{"polygon", polygon_json(P)},
           {"rational_normal", X.exact},
           {"assignment", X.A.edges},
           {"pattern", X.sigma > 0 ? "+" : "-"},
           {"space", "s = (s_0..s_3), finger j at v_e + s_j d_e on edge e = assignment[j]"},
           {"P", {{"empty", X.P_empty},
                  {"H", Pj},
                  {"interior_point", X.P_empty ? json(nullptr) : q4_json(X.P_interior)}}},
           {"diagrams", diagrams},
           {"cells", cells},
           {"lps", X.lps}};
  if (faces && !X.P_empty) {
    json pv = json::array();
    for (const auto& v : X.P_vertices) pv.push_back(q4_json(v));
    out["P"]["vertices"] = pv;
    json vs = json::array();
    for (const auto& v : X.vertices) vs.push_back(q4_json(v));
    json fs = json::array();
    for (const auto& F : X.faces) fs.push_back(json{{"dim", F.dim}, {"vertices", F.vertices}, {"cells", F.cells}});
    out["vertices"] = vs;
    out["skeleton"] = json{{"counts", {{"0", X.f[0]}, {"1", X.f[1]}, {"2", X.f[2]}, {"3", X.f[3]}}},
                           {"cells", X.f[4]},
                           {"euler_characteristic", X.euler},
                           {"faces", fs}};
  }
  out["exactness"] =
      X.exact ? json{{"exact", "everything (rational-normal polygon)"}}
              : json{{"exact", "P (closure constraints det'_i are rational)"},
                     {"surrogate",
                      "sites, weights, walls, cells and vertices are exact for rational approximations L~ of the edge "
                      "lengths (|L~ - L| <= 2^-50 L)"}};
  return out;
}

}  // namespace grasp::complex
