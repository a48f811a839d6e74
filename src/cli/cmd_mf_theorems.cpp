// grasp mf-theorems POLY... [--json]
// Checks the paper's Theorems 5 and 6 at the M_f optimum of each polygon: the
// optimum lies on the boundary of P (a finger at a vertex) or on the skeleton of
// the cell complex C; if it is interior, all four facet ratios are equal.
// The active set at the optimum is exact: on a rational-normal polygon for the
// polygon itself, otherwise for the surrogate data of mf_data.hpp (edge lengths
// rounded to rationals within 2^-50), solved at the global optimizer's best
// assignment.
#include <iostream>

#include "cli.hpp"
#include "grasp/optimize.hpp"

namespace grasp::cli {
namespace {

int run(const std::vector<std::string>& args) {
  po::options_description opts("grasp mf-theorems options");
  opts.add_options()("polygons", po::value<std::vector<std::string>>()->required(), "polygon files")(
      "json", "print JSON instead of text");
  po::positional_options_description pos;
  pos.add("polygons", -1);
  po::variables_map vm;
  if (!parse_options(args, "grasp mf-theorems POLY... [--json]", opts, pos, vm)) return 0;
  json all = json::array();
  int failures = 0;
  for (const auto& path : vm["polygons"].as<std::vector<std::string>>()) {
    Polygon P = load(path, true);
    const MfTheoremCheck t = check_mf_theorems(P);
    json j{{"file", path}, {"n", P.size()}, {"rational_normal", P.rational_normal()}, {"optimum", t.optimum}};
    if (!t.checked) {
      j["checked"] = false;
      if (!vm.count("json")) std::cout << path << ": optimum " << t.optimum << ": exact active set unavailable\n";
      all.push_back(j);
      continue;
    }
    failures += !(t.theorem5 && t.theorem6);
    json act = json::array();
    for (const auto& a : t.active_vertices) act.push_back(a);
    j["checked"] = true;
    j["exact_for"] = t.exact_for_polygon ? "the polygon" : "the surrogate (lengths within 2^-50)";
    j["assignment"] = t.assignment.edges;
    j["pattern"] = t.sigma > 0 ? "+" : "-";
    j["optimum_exact"] = json{{"polynomial", json::array()}, {"rational", t.rational}};
    for (const auto& k : t.polynomial) j["optimum_exact"]["polynomial"].push_back(k.get_str());
    j["interior"] = t.interior;
    j["fingers_at_vertices"] = t.fingers_at_vertices;
    j["active_vertices_per_facet"] = act;
    j["active_facets"] = t.active_facets;
    j["on_skeleton"] = t.on_skeleton;
    j["theorem5"] = t.theorem5;
    j["theorem6"] = t.theorem6;
    all.push_back(j);
    if (!vm.count("json"))
      std::cout << path << ": M_f* = " << fmt_double(t.optimum) << " on " << t.assignment.edges[0] << ","
                << t.assignment.edges[1] << "," << t.assignment.edges[2] << "," << t.assignment.edges[3]
                << (t.sigma > 0 ? " +" : " -") << ": " << t.text << "; Theorem 5 " << (t.theorem5 ? "holds" : "FAILS")
                << ", Theorem 6 " << (t.theorem6 ? "holds" : "FAILS") << "\n";
  }
  if (vm.count("json")) std::cout << all.dump(1) << "\n";
  return failures ? 1 : 0;
}

Registration reg({"mf-theorems", "check the paper's Theorems 5 and 6 at the M_f optimum of each polygon", run});

}  // namespace
}  // namespace grasp::cli
