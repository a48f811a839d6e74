// grasp mf-curve POLY --edges a,b,c,d [--pattern +|-] [--json] [--svg FILE] [--samples K]
// The set where the four facet ratios are equal (paper §3 conjecture), traced
// exactly through the cell complex (complex/curve.hpp), with the assignment's
// optimum for comparison.
#include <iostream>
#include <sstream>

#include "cli.hpp"
#include "mf_svg.hpp"
#include "grasp/mf.hpp"
#include "grasp/error.hpp"

namespace grasp::cli {

Assignment parse_edges(const std::string& spec, const Polygon& P);
int parse_pattern(const std::string& p);

namespace {

// Keeps the k axis of the picture non-empty (picture only: decides nothing).
constexpr double kMinAxisK = 1e-9;
// May decide (floats, a printed label only): that the assignment's float optimum is
// interior (every finger farther than this from its edge's ends); the label is the
// float search's, not an exact claim.
constexpr double kInteriorMargin = 1e-12;

json algebraic_json(const complex::Algebraic& a) {
  json c = json::array();
  for (const auto& k : a.integer_coeffs()) c.push_back(k.get_str());
  return json{{"polynomial", c}, {"interval", json::array({exact_json(a.lo), exact_json(a.hi)})}, {"rational", a.is_rational}};
}

std::string curve_svg(const complex::CellComplex& X, const complex::Curve& C, const AssignmentOptimum& opt) {
  const double W = 360, H = 360, pad = 40;
  std::ostringstream os;
  os << "<svg xmlns='http://www.w3.org/2000/svg' width='" << 3 * (W + pad) + pad << "' height='" << H + 2 * pad + 30
     << "' font-family='sans-serif' font-size='11'>\n<rect width='100%' height='100%' fill='white'/>\n";
  os << "<text x='" << pad << "' y='18'>equal-ratio set {s_alpha = s_beta = s_gamma = s_delta}: assignment "
     << X.A.edges[0] << "," << X.A.edges[1] << "," << X.A.edges[2] << "," << X.A.edges[3] << " pattern "
     << (X.sigma > 0 ? "+" : "-") << ": " << C.arcs.size() << " arcs, " << C.components << " component(s), k_max "
     << num(C.k_max) << (opt.found ? ", assignment optimum " + num(opt.value) + " (red)" : "") << "</text>\n";
  const int panels[2][2] = {{0, 1}, {2, 3}};
  for (int p = 0; p < 2; ++p) {
    const double x0 = pad + p * (W + pad), y0 = pad + 20;
    View v{0, 0, 1, 1, x0, y0, W, H};
    os << "<rect x='" << x0 << "' y='" << y0 << "' width='" << W << "' height='" << H
       << "' fill='none' stroke='#888'/>\n";
    os << "<text x='" << x0 << "' y='" << y0 + H + 16 << "'>s_" << panels[p][0] << " (right) vs s_" << panels[p][1]
       << " (up); grey: projection of P</text>\n";
    std::vector<P2> proj;
    for (const auto& q : X.P_vertices) proj.push_back({to_double(q[panels[p][0]]), to_double(q[panels[p][1]])});
    proj = convex_hull(proj);
    if (proj.size() >= 3) os << "<polygon points='" << v.points(proj) << "' fill='#ddd' stroke='#aaa'/>\n";
    for (std::size_t a = 0; a < C.arcs.size(); ++a) {
      std::vector<P2> pts;
      for (const auto& smp : C.arcs[a].samples) pts.push_back({smp[1 + panels[p][0]], smp[1 + panels[p][1]]});
      os << "<polyline points='" << v.points(pts) << "' fill='none' stroke='" << color(C.component[a] * 7 + 3)
         << "' stroke-width='2'/>\n";
    }
    if (opt.found) {
      auto q = v.map({opt.s[panels[p][0]], opt.s[panels[p][1]]});
      os << "<circle cx='" << num(q[0]) << "' cy='" << num(q[1]) << "' r='4' fill='red'/>\n";
    }
  }
  // k profile
  const double x0 = pad + 2 * (W + pad), y0 = pad + 20;
  double kmax = std::max(C.k_max, opt.value) * 1.05 + kMinAxisK;
  View v{0, 0, kmax, 1, x0, y0, W, H};
  os << "<rect x='" << x0 << "' y='" << y0 << "' width='" << W << "' height='" << H
     << "' fill='none' stroke='#888'/>\n<text x='" << x0 << "' y='" << y0 + H + 16
     << "'>s_j against the common value k (s_0..s_3: blue, orange, green, purple)</text>\n";
  const char* col[4] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd"};
  for (const auto& arc : C.arcs)
    for (int j = 0; j < 4; ++j) {
      std::vector<P2> pts;
      for (const auto& smp : arc.samples) pts.push_back({smp[0], smp[1 + j]});
      os << "<polyline points='" << v.points(pts) << "' fill='none' stroke='" << col[j] << "' stroke-width='1.5'/>\n";
    }
  if (opt.found) {
    auto a = v.map({opt.value, 0}), b = v.map({opt.value, 1});
    os << "<line x1='" << num(a[0]) << "' y1='" << num(a[1]) << "' x2='" << num(b[0]) << "' y2='"
       << num(b[1]) << "' stroke='red' stroke-dasharray='4,3'/>\n";
  }
  os << "</svg>\n";
  return os.str();
}

int run(const std::vector<std::string>& args) {
  po::options_description opts("grasp mf-curve options");
  opts.add_options()("polygon", po::value<std::string>()->required(), "polygon file (text or JSON)")(
      "edges", po::value<std::string>()->required(), "the four finger edges a,b,c,d")(
      "pattern", po::value<std::string>()->default_value("+"), "sign pattern + or -")(
      "samples", po::value<int>()->default_value(24), "points per arc in the output (2..1000)")(
      "json", "print JSON instead of text")("svg", po::value<std::string>(), "write projections of the set to FILE");
  po::positional_options_description pos;
  pos.add("polygon", 1);
  po::variables_map vm;
  if (!parse_options(args, "grasp mf-curve POLY --edges a,b,c,d [--pattern +|-] [--json] [--svg FILE]", opts, pos, vm))
    return 0;
  const int samples = vm["samples"].as<int>();
  if (samples < 2 || samples > 1000) throw InputError(ErrorCode::BadOption, "--samples must lie in 2..1000");
  const std::string path = vm["polygon"].as<std::string>();
  Polygon P = load(path, vm.count("json") > 0);
  const Assignment A = parse_edges(vm["edges"].as<std::string>(), P);
  const int sigma = parse_pattern(vm["pattern"].as<std::string>());
  const complex::MfPolygon M = complex::make_mf_polygon(P);
  const complex::CellComplex X = complex::build_complex(M, A, sigma);
  const AssignmentOptimum opt = optimize_assignment(P, Metric::F, A, sigma);
  const complex::Curve C = complex::trace_equal_ratio_set(M, X, samples, opt.found ? opt.value : 1.0);
  bool opt_interior = opt.found;
  for (double v : opt.s) opt_interior = opt_interior && v > kInteriorMargin && v < 1 - kInteriorMargin;
  if (vm.count("svg")) write_file_atomic(vm["svg"].as<std::string>(), curve_svg(X, C, opt));
  if (vm.count("json")) {
    json arcs = json::array();
    for (std::size_t a = 0; a < C.arcs.size(); ++a) {
      const auto& arc = C.arcs[a];
      json smp = json::array();
      for (const auto& s : arc.samples) smp.push_back(s);
      json N = json::array();
      for (const auto& n : arc.N) {
        json c = json::array();
        for (const auto& k : n.coeffs()) c.push_back(exact_json(k));
        N.push_back(c);
      }
      json D = json::array();
      for (const auto& k : arc.D.coeffs()) D.push_back(exact_json(k));
      arcs.push_back(json{{"cell", arc.cell},
                          {"also_in_cells", arc.also_in},
                          {"labels", arc.label},
                          {"component", C.component[a]},
                          {"k", json::array({arc.lo, arc.hi})},
                          {"k_lo_exact", algebraic_json(arc.k_lo)},
                          {"k_hi_exact", algebraic_json(arc.k_hi)},
                          {"ends", json::array({arc.end_lo, arc.end_hi})},
                          {"isolated_point", arc.isolated_point},
                          {"constant_k", arc.constant_k},
                          {"s_lo", arc.s_lo},
                          {"s_hi", arc.s_hi},
                          {"parametrisation", {{"N", N}, {"D", D}, {"meaning", "s_j(k) = N_j(k) / D(k), coefficients in increasing degree"}}},
                          {"samples", smp}});
    }
    json degen = json::array();
    for (const auto& d : C.degenerate_cells)
      degen.push_back(json{{"cell", d.cell},
                           {"generic_rank", d.rank},
                           {"consistent", d.consistent},
                           {"higher_dimensional_piece", d.meets_cell},
                           {"k_with_solutions", d.k_with_solutions}});
    json out{{"polygon", polygon_json(P)},
             {"assignment", A.edges},
             {"pattern", sigma > 0 ? "+" : "-"},
             {"rational_normal", X.exact},
             {"P_empty", X.P_empty},
             {"cells", X.cells.size()},
             {"degenerate_cells", degen},
             {"arcs", arcs},
             {"summary",
              {{"arcs", C.arcs.size()},
               {"components", C.components},
               {"junctions", C.junctions},
               {"branch_points", C.branch_points},
               {"loose_ends", C.loose_ends},
               {"merged_wall_arcs", C.duplicate_arcs},
               {"k_max", C.k_max},
               {"s_at_k_max", C.s_at_max}}},
             {"assignment_optimum",
              opt.found ? json{{"value", opt.value}, {"s", opt.s}, {"interior", opt_interior}} : json(nullptr)}};
    std::cout << out.dump(1) << "\n";
  } else {
    std::cout << "equal-ratio set of assignment " << A.edges[0] << "," << A.edges[1] << "," << A.edges[2] << ","
              << A.edges[3] << " pattern " << (sigma > 0 ? "+" : "-") << ": " << X.cells.size() << " cells, "
              << C.arcs.size() << " arcs in " << C.components << " component(s), " << C.junctions << " junctions, "
              << C.branch_points << " branch points, " << C.loose_ends << " loose ends, "
              << C.degenerate_cells.size() << " degenerate cells";
    std::size_t hd = 0;
    for (const auto& d : C.degenerate_cells) hd += d.meets_cell;
    std::cout << " (" << hd << " with a higher-dimensional piece), " << C.duplicate_arcs << " arcs in walls merged\n";
    for (std::size_t a = 0; a < C.arcs.size(); ++a) {
      const auto& arc = C.arcs[a];
      std::cout << "  arc " << a << " (component " << C.component[a] << "): cell " << arc.cell << " labels ("
                << arc.label[0] << "," << arc.label[1] << "," << arc.label[2] << "," << arc.label[3] << ")"
                << (arc.constant_k ? " constant-k segment" : "") << ", k in ["
                << fmt_double(arc.lo, 10) << ", " << fmt_double(arc.hi, 10) << "], ends " << arc.end_lo << " / "
                << arc.end_hi << "\n";
    }
    std::cout << "  largest common value on the set: " << fmt_double(C.k_max, 15) << "\n";
    if (opt.found)
      std::cout << "  assignment optimum: " << fmt_double(opt.value, 15) << (opt_interior ? " (interior)" : " (on the boundary of P)")
                << "\n";
  }
  return 0;
}

Registration reg({"mf-curve", "the equal-ratio set of the paper's M_f conjecture, traced through the cell complex", run});

}  // namespace
}  // namespace grasp::cli
