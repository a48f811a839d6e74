// grasp info POLY [--json]
#include <iostream>

#include "cli.hpp"

namespace grasp::cli {
namespace {

json info_json(const Polygon& P, const std::string& path) {
  const Interval rho = P.rho(128);
  json edges = json::array();
  for (std::size_t i = 0; i < P.size(); ++i) {
    const Edge& e = P.edge(i);
    const Interval L = P.length(i, 128);
    Interval l = Interval(e.m0, 128) / (L * rho);
    Interval u = l + L / rho;
    json je{{"index", i},
            {"from", i},
            {"to", (i + 1) % P.size()},
            {"normal", json::array({e.unx, e.uny})},
            {"normal_unnormalised", json::array({exact_json(e.nx), exact_json(e.ny)})},
            {"L2", exact_json(e.len2)},
            {"L", e.L},
            {"L_exact", e.rational_length ? exact_json(e.len) : json(nullptr)},
            {"L_enclosure", enclosure_json(L)},
            {"l", e.l},
            {"u", e.u},
            {"l_enclosure", enclosure_json(l)},
            {"u_enclosure", enclosure_json(u)},
            {"moment0", exact_json(e.m0)}};
    edges.push_back(je);
  }
  json w = json::array();
  for (const auto& s : P.warnings()) w.push_back(s);
  return json{
      {"file", path},
      {"n", P.size()},
      {"vertices", polygon_json(P)},
      {"input_index", P.input_index()},
      {"reversed", P.reversed()},
      {"warnings", w},
      {"area", exact_json(P.area())},
      {"centroid", point_json(P.centroid())},
      {"polar_moment", exact_json(P.polar_moment())},
      {"rho2", exact_json(P.rho2())},
      {"rho", P.rho_double()},
      {"rho_enclosure", enclosure_json(rho)},
      {"rational_normal", P.rational_normal()},
      {"edges", edges},
      {"exactness",
       {{"exact", {"vertices", "area", "centroid", "polar_moment", "rho2", "edges[].normal_unnormalised",
                   "edges[].L2", "edges[].L_exact", "edges[].moment0"}},
        {"enclosure", {"rho_enclosure", "edges[].L_enclosure", "edges[].l_enclosure", "edges[].u_enclosure"}},
        {"float", {"rho", "edges[].normal", "edges[].L", "edges[].l", "edges[].u"}}}}};
}

void info_text(const Polygon& P, const std::string& path) {
  std::cout << "polygon " << path << ": " << P.size() << " vertices, counter-clockwise"
            << (P.reversed() ? " (input was clockwise and has been reversed)" : "") << "\n";
  std::cout << "vertices (exact):\n";
  for (std::size_t i = 0; i < P.size(); ++i)
    std::cout << "  " << i << ": (" << to_string(P.vertices()[i].x) << ", " << to_string(P.vertices()[i].y) << ")\n";
  std::cout << "area (exact):           " << to_string(P.area()) << "\n";
  std::cout << "centroid (exact):       (" << to_string(P.centroid().x) << ", " << to_string(P.centroid().y) << ")\n";
  std::cout << "polar moment J (exact): " << to_string(P.polar_moment()) << "\n";
  std::cout << "rho^2 (exact):          " << to_string(P.rho2()) << "\n";
  std::cout << "rho (enclosure):        " << fmt_enclosure(P.rho(128)) << "  ~ " << fmt_double(P.rho_double()) << "\n";
  std::cout << "rational-normal:        " << (P.rational_normal() ? "yes (every edge length is rational)" : "no")
            << "\n";
  std::cout << "edges (floats; l, u are the torque range of the wrench segment):\n";
  std::cout << "  edge  normal                      L             l             u\n";
  for (std::size_t i = 0; i < P.size(); ++i) {
    const Edge& e = P.edge(i);
    char buf[256];
    std::snprintf(buf, sizeof buf, "  %4zu  (% .6f, % .6f)  %12.6g  % 12.6g  % 12.6g\n", i, e.unx, e.uny, e.L, e.l, e.u);
    std::cout << buf;
  }
}

int run(const std::vector<std::string>& args) {
  po::options_description opts("grasp info options");
  opts.add_options()("polygon", po::value<std::string>()->required(), "polygon file (text or JSON)")(
      "json", "print JSON instead of text");
  po::positional_options_description pos;
  pos.add("polygon", 1);
  po::variables_map vm;
  if (!parse_options(args, "grasp info POLY [--json]", opts, pos, vm)) return 0;
  const std::string path = vm["polygon"].as<std::string>();
  Polygon P = load(path, vm.count("json") > 0);
  if (vm.count("json"))
    std::cout << info_json(P, path).dump(2) << "\n";
  else
    info_text(P, path);
  return 0;
}

Registration reg({"info", "the polygon used: vertices, exact mass properties, wrench segments", run});

}  // namespace
}  // namespace grasp::cli
