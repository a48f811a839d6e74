// grasp mf-complex POLY --edges a,b,c,d [--pattern +|-] [--json] [--svg FILE] [--no-faces]
// The M_f cell complex of one assignment and sign pattern (issue 4): the four
// power diagrams, the cells with their labels, exact H-representations and
// interior points, adjacency and the skeleton.
#include <algorithm>
#include <iostream>
#include <sstream>

#include "cli.hpp"
#include "mf_svg.hpp"
#include "grasp/mf.hpp"
#include "grasp/error.hpp"

namespace grasp::cli {

// Shared with grasp mf-curve: --edges and --pattern parsing.
Assignment parse_edges(const std::string& spec, const Polygon& P) {
  std::vector<std::size_t> e;
  std::stringstream ss(spec);
  std::string tok;
  while (std::getline(ss, tok, ',')) {
    if (tok.empty() || tok.find_first_not_of("0123456789") != std::string::npos || tok.size() > 9)
      throw InputError(ErrorCode::BadOption, "--edges: '" + spec + "' is not four comma-separated edge indices");
    e.push_back(std::stoul(tok));
  }
  if (e.size() != 4) throw InputError(ErrorCode::BadOption, "--edges needs exactly four edge indices");
  std::sort(e.begin(), e.end());
  for (std::size_t x : e)
    if (x >= P.size())
      throw InputError(ErrorCode::BadOption, "--edges: edge " + std::to_string(x) + " does not exist (0.." +
                                                 std::to_string(P.size() - 1) + ")");
  if (e[0] == e[2] || e[1] == e[3])
    throw InputError(ErrorCode::BadOption, "--edges: an edge may carry at most two fingers");
  Assignment A;
  for (int j = 0; j < 4; ++j) A.edges[j] = e[j];
  return A;
}

int parse_pattern(const std::string& p) {
  if (p == "+") return +1;
  if (p == "-") return -1;
  throw InputError(ErrorCode::BadOption, "--pattern must be + or -");
}

namespace {

// The smallest span of a drawn power diagram (picture only: decides nothing).
constexpr double kMinDrawSpan = 1e-12;

void complex_text(const complex::CellComplex& X, bool faces) {
  std::cout << "assignment " << X.A.edges[0] << "," << X.A.edges[1] << "," << X.A.edges[2] << "," << X.A.edges[3]
            << ", pattern " << (X.sigma > 0 ? "+" : "-") << (X.exact ? " (exact)" : " (surrogate-exact walls)") << "\n";
  if (X.P_empty) {
    std::cout << "  the force-closure polytope P is empty: the complex is empty\n";
    return;
  }
  for (const auto& F : X.diagrams) {
    std::cout << "  facet " << F.facet << ": " << F.pd.sites.size() << " sites, " << F.pd.hidden_count()
              << " with empty cells, " << F.meets_P.size() << " meeting P:";
    for (auto v : F.meets_P) std::cout << " " << v;
    std::cout << "\n";
  }
  std::cout << "  cells: " << X.cells.size() << "\n";
  for (std::size_t c = 0; c < X.cells.size(); ++c) {
    const auto& C = X.cells[c];
    std::cout << "    cell " << c << ": labels (" << C.label[0] << ", " << C.label[1] << ", " << C.label[2] << ", "
              << C.label[3] << ")";
    if (faces) std::cout << ", " << C.facets.size() << " facets, " << C.vertices.size() << " vertices, "
                         << C.neighbours.size() << " neighbours";
    std::cout << "\n";
  }
  if (faces)
    std::cout << "  skeleton: " << X.f[0] << " vertices, " << X.f[1] << " edges, " << X.f[2] << " 2-faces, " << X.f[3]
              << " 3-faces; Euler characteristic " << X.euler << "\n";
  std::cout << "  LPs: " << X.lps << "\n";
}

std::string complex_svg(const complex::CellComplex& X) {
  const double W = 420, Hh = 420, pad = 30;
  std::ostringstream os;
  os << "<svg xmlns='http://www.w3.org/2000/svg' width='" << 2 * (W + pad) + pad << "' height='"
     << 2 * (Hh + pad + 20) + pad << "' font-family='sans-serif' font-size='11'>\n";
  os << "<rect width='100%' height='100%' fill='white'/>\n";
  for (int i = 0; i < 4; ++i) {
    const auto& F = X.diagrams[i];
    const double x0 = pad + (i % 2) * (W + pad), y0 = pad + 20 + (i / 2) * (Hh + pad + 20);
    // image of P
    std::vector<P2> img;
    for (const auto& v : X.P_vertices) img.push_back({to_double(F.H[0](v)), to_double(F.H[1](v))});
    img = convex_hull(img);
    double bx0 = 1e300, by0 = 1e300, bx1 = -1e300, by1 = -1e300;
    for (const auto& p : img) {
      bx0 = std::min(bx0, p[0]);
      bx1 = std::max(bx1, p[0]);
      by0 = std::min(by0, p[1]);
      by1 = std::max(by1, p[1]);
    }
    if (img.empty()) bx0 = by0 = -1, bx1 = by1 = 1;
    double span = std::max({bx1 - bx0, by1 - by0, kMinDrawSpan});
    const double cx = 0.5 * (bx0 + bx1), cy = 0.5 * (by0 + by1);
    span *= 1.3;
    View view{cx - span / 2, cy - span / 2, cx + span / 2, cy + span / 2, x0, y0, W, Hh};
    os << "<text x='" << x0 << "' y='" << y0 - 6 << "'>facet " << i << " (fingers " << complex::kOthers[i][0] << ","
       << complex::kOthers[i][1] << "," << complex::kOthers[i][2] << "), sgn " << (F.sign > 0 ? "+" : "-")
       << "</text>\n";
    os << "<g><rect x='" << x0 << "' y='" << y0 << "' width='" << W << "' height='" << Hh
       << "' fill='none' stroke='#888'/>\n";
    const std::vector<P2> box{{view.wx0, view.wy0}, {view.wx1, view.wy0}, {view.wx1, view.wy1}, {view.wx0, view.wy1}};
    for (const auto& s : F.pd.sites) {
      if (s.hidden || s.duplicate_of >= 0) continue;
      std::vector<P2> cell = box;
      const double qx = to_double(s.x), qy = to_double(s.y), wt = to_double(s.weight);
      for (std::size_t w : s.neighbours) {
        const auto& t = F.pd.sites[w];
        // 2 H.q_u - |q_u|^2 + w_u >= 2 H.q_w - |q_w|^2 + w_w
        const double tx = to_double(t.x), ty = to_double(t.y), tw = to_double(t.weight);
        cell = clip(cell, 2 * (qx - tx), 2 * (qy - ty), -(qx * qx + qy * qy) + wt + (tx * tx + ty * ty) - tw);
        if (cell.empty()) break;
      }
      if (cell.size() < 3) continue;
      const bool meets = std::binary_search(F.meets_P.begin(), F.meets_P.end(), s.v);
      os << "<polygon points='" << view.points(cell) << "' fill='" << color(s.v) << "' fill-opacity='"
         << (meets ? 0.9 : 0.35) << "' stroke='#333' stroke-width='0.6'/>\n";
      double mx = 0, my = 0;
      for (const auto& p : cell) mx += p[0], my += p[1];
      P2 c = view.map({mx / cell.size(), my / cell.size()});
      os << "<text x='" << num(c[0]) << "' y='" << num(c[1]) << "' text-anchor='middle'>v" << s.v
         << "</text>\n";
    }
    if (img.size() >= 3)
      os << "<polygon points='" << view.points(img)
         << "' fill='black' fill-opacity='0.12' stroke='black' stroke-width='2'/>\n";
    os << "</g>\n";
  }
  os << "<text x='" << pad << "' y='16'>M_f cell complex: assignment " << X.A.edges[0] << "," << X.A.edges[1] << ","
     << X.A.edges[2] << "," << X.A.edges[3] << " pattern " << (X.sigma > 0 ? "+" : "-") << "; " << X.cells.size()
     << " cells. Power diagrams in H = sgn_i K_xy(s); cells labelled by adversary vertex v = 2*edge + end "
        "(pale: not meeting P); black: the image of P</text>\n";
  os << "</svg>\n";
  return os.str();
}

int run(const std::vector<std::string>& args) {
  po::options_description opts("grasp mf-complex options");
  opts.add_options()("polygon", po::value<std::string>()->required(), "polygon file (text or JSON)")(
      "edges", po::value<std::string>()->required(), "the four finger edges a,b,c,d")(
      "pattern", po::value<std::string>()->default_value("+"), "sign pattern + or -")(
      "json", "print JSON instead of text")("svg", po::value<std::string>(), "write the four power diagrams to FILE")(
      "no-faces", "skip vertices, faces, adjacency (cells and H-representations only)");
  po::positional_options_description pos;
  pos.add("polygon", 1);
  po::variables_map vm;
  if (!parse_options(args, "grasp mf-complex POLY --edges a,b,c,d [--pattern +|-] [--json] [--svg FILE] [--no-faces]",
                     opts, pos, vm))
    return 0;
  const std::string path = vm["polygon"].as<std::string>();
  Polygon P = load(path, vm.count("json") > 0);
  const Assignment A = parse_edges(vm["edges"].as<std::string>(), P);
  const int sigma = parse_pattern(vm["pattern"].as<std::string>());
  const bool faces = vm.count("no-faces") == 0 || vm.count("svg") > 0;
  const complex::MfPolygon M = complex::make_mf_polygon(P);
  complex::ComplexOptions co;
  co.faces = faces;
  const complex::CellComplex X = complex::build_complex(M, A, sigma, co);
  if (vm.count("svg")) write_file_atomic(vm["svg"].as<std::string>(), complex_svg(X));
  if (vm.count("json"))
    std::cout << complex::complex_json(P, X, faces).dump(1) << "\n";
  else
    complex_text(X, faces);
  return 0;
}

Registration reg({"mf-complex", "the M_f cell complex of one assignment: power diagrams, cells, skeleton", run});

}  // namespace
}  // namespace grasp::cli
