// grasp optimize POLY [--metric w|f] [--method M] [--resolution K] [--json]
//                     [--certificate FILE] [--precision BITS]
#include <chrono>
#include <iostream>

#include "cli.hpp"
#include "grasp/error.hpp"
#include "grasp/optimize.hpp"

namespace grasp::cli {

json proof_json(const ProofNode& n, Metric m) {
  if (n.split_finger >= 0)
    return json{{"split", {{"finger", n.split_finger}, {"at", exact(n.split_at)}}},
                {"low", proof_json(*n.low, m)},
                {"high", proof_json(*n.high, m)}};
  if (m == Metric::W) {
    json mu = json::array(), v = json::array();
    for (int i = 0; i < 4; ++i) {
      mu.push_back(exact(n.mu[i]));
      v.push_back(json::array({exact(n.v[i][0]), exact(n.v[i][1]), exact(n.v[i][2])}));
    }
    return json{{"mu", mu}, {"v", v}};
  }
  json lam = json::array();
  for (const auto& w : n.lambda) lam.push_back(json{{"facet", w.facet}, {"vertex", w.vertex}, {"weight", exact(w.weight)}});
  return json{{"lambda", lam}};
}

json certificate_json(const Polygon& P, const OptimizeResult& r) {
  const Interval& q = r.metric == Metric::W ? r.quality.mw : r.quality.mf;
  json fingers = json::array();
  for (const auto& f : r.fingers) fingers.push_back(json{{"edge", f.edge}, {"s", exact(f.s)}});
  json as = json::array();
  for (const auto& c : r.certificates)
    as.push_back(json{{"edges", c.assignment.edges}, {"pattern", c.pattern > 0 ? "+" : "-"},
                      {"proof", proof_json(*c.proof, r.metric)}});
  return json{{"format", "grasp-certificate-1"},
              {"vertices", polygon_json(P)},
              {"metric", metric_name(r.metric)},
              {"fingers", fingers},
              {"quality", {{"lo", exact(q.lower_rational())}, {"hi", exact(q.upper_rational())}}},
              {"epsilon", exact(r.cert_epsilon)},
              {"assignments", as}};
}

json result_json(const Polygon& P, const OptimizeResult& r) {
  const GraspQuality& q = r.quality;
  const bool w = r.metric == Metric::W;
  json fingers = json::array();
  for (int j = 0; j < 4; ++j)
    fingers.push_back(json{{"edge", r.fingers[j].edge}, {"s", exact(r.fingers[j].s)},
                           {"s_float", to_double(r.fingers[j].s)}, {"point", point_json(q.points[j])}});
  json out{{"polygon", polygon_json(P)},
           {"reversed", P.reversed()},
           {"metric", metric_name(r.metric)},
           {"method", r.method},
           {"found", r.found},
           {"quality", r.value},
           {"quality_enclosure", enclosure(w ? q.mw : q.mf)},
           {"quality_exact", !q.exact || !r.found ? json(nullptr)
                                                 : json{{w ? "squared" : "value", exact(w ? q.mw_sq : q.mf_exact)}}},
           {"other_metric", w ? q.mf_double() : q.mw_double()},
           {"fingers", fingers},
           {"assignment", r.assignment.edges},
           {"sign_pattern", r.sign_pattern > 0 ? json("+") : (r.sign_pattern < 0 ? json("-") : json(nullptr))},
           {"type", r.type ? json(r.type) : json(nullptr)},
           {"active_facets", r.active_facets},
           {"fingers_at_vertices", r.fingers_at_vertices},
           {"counts", {{"assignments", r.assignments}, {"pruned", r.pruned}, {"evaluations", r.evaluations}}},
           {"seconds", r.seconds}};
  if (r.has_algebraic) {
    json c = json::array();
    for (const auto& k : r.algebraic_coeffs) c.push_back(k.get_str());
    out["quality_algebraic"] = json{{"polynomial", c}, {"isolating_interval", {exact(r.iso_lo), exact(r.iso_hi)}}};
  }
  if (!r.notes.empty()) out["notes"] = r.notes;
  out["exactness"] = json{
      {"exact", {"polygon", "fingers[].s", "fingers[].point", "quality_exact", "quality_algebraic", "sign_pattern"}},
      {"enclosure", {"quality_enclosure"}},
      {"float", {"quality", "other_metric", "fingers[].s_float", "seconds"}}};
  return out;
}

// A rational for a human reader: in full when short, else its size (JSON has it all).
static std::string short_rational(const Rational& q) {
  const std::string s = to_string(q);
  if (s.size() <= 48) return s;
  return "a rational of " + std::to_string(q.get_num().get_str().size()) + "/" +
         std::to_string(q.get_den().get_str().size()) + " digits (--json prints it)";
}

void result_text(const Polygon& P, const OptimizeResult& r, const std::string& path) {
  const GraspQuality& q = r.quality;
  const bool w = r.metric == Metric::W;
  std::cout << "polygon " << path << " (" << P.size() << " vertices" << (P.reversed() ? ", reversed to counter-clockwise" : "")
            << "): M_" << metric_name(r.metric) << "-optimal grasp, method " << r.method << "\n";
  if (!r.found) {
    std::cout << "  no force-closure grasp found\n";
    return;
  }
  std::cout << "  quality M_" << metric_name(r.metric) << " = " << fmt_double(r.value) << "  enclosure "
            << fmt_enclosure(w ? q.mw : q.mf);
  if (q.exact) std::cout << "\n  exact, for these rational fingers: " << (w ? "M_w^2 = " : "M_f = ") << short_rational(w ? q.mw_sq : q.mf_exact);
  std::cout << "\n  (under M_" << (w ? "f" : "w") << " the same grasp scores " << fmt_double(w ? q.mf_double() : q.mw_double())
            << ")\n";
  for (int j = 0; j < 4; ++j)
    std::cout << "  finger " << j << ": edge " << r.fingers[j].edge << ", s = " << short_rational(r.fingers[j].s) << " (~"
              << fmt_double(to_double(r.fingers[j].s), 10) << ")\n";
  std::cout << "  sign pattern " << (r.sign_pattern > 0 ? "+" : "-");
  if (r.type) std::cout << ", type " << r.type;
  std::cout << ", active facets";
  for (int i : r.active_facets) std::cout << " " << i;
  std::cout << ", fingers at vertices";
  if (r.fingers_at_vertices.empty()) std::cout << " none";
  for (int j : r.fingers_at_vertices) std::cout << " " << j;
  std::cout << "\n  assignments " << r.assignments << ", pruned " << r.pruned << ", evaluations " << r.evaluations
            << ", " << fmt_double(r.seconds, 4) << " s\n";
  if (r.has_algebraic)
    std::cout << "  exact optimum: the root of a degree-" << r.algebraic_coeffs.size() - 1
              << " integer polynomial isolated in an interval of width "
              << Interval(Rational(r.iso_hi - r.iso_lo), 64).upper_string(3) << " (--json prints both)\n";
  for (const auto& n : r.notes) std::cout << "  note: " << n << "\n";
}

namespace {

int run(const std::vector<std::string>& args) {
  po::options_description opts("grasp optimize options");
  opts.add_options()("polygon", po::value<std::string>()->required(), "polygon file (text or JSON)")(
      "metric", po::value<std::string>()->default_value("w"), "w (M_w, wrench ball) or f (M_f, adversary finger)")(
      "method", po::value<std::string>()->default_value("global"),
      "w: discrete | paper | global;  f: discrete | global | complex")(
      "resolution", po::value<int>()->default_value(50), "discrete: K boundary points (2..2000), plus the vertices")(
      "precision", po::value<unsigned long>()->default_value(kDefaultPrecision), "MPFR bits for enclosures (32..65536)")(
      "certificate", po::value<std::string>(), "write an optimality certificate (docs/CERTIFICATE.md) to FILE")(
      "json", "print JSON instead of text");
  po::positional_options_description pos;
  pos.add("polygon", 1);
  po::variables_map vm;
  if (!parse_options(args, "grasp optimize POLY [--metric w|f] [--method M] [--resolution K] [--json] [--certificate FILE]",
                     opts, pos, vm))
    return 0;
  OptimizeOptions o;
  const std::string metric = vm["metric"].as<std::string>();
  if (metric != "w" && metric != "f") throw InputError(ErrorCode::BadOption, "--metric must be w or f");
  o.metric = metric == "w" ? Metric::W : Metric::F;
  o.method = vm["method"].as<std::string>();
  o.resolution = vm["resolution"].as<int>();
  if (o.resolution < 2 || o.resolution > 2000) throw InputError(ErrorCode::BadOption, "--resolution must lie in 2..2000");
  o.precision = vm["precision"].as<unsigned long>();
  if (o.precision < 32 || o.precision > 65536) throw InputError(ErrorCode::BadOption, "--precision must lie in 32..65536");
  o.certificate = vm.count("certificate") > 0;
  if (o.certificate && o.method != "global")
    throw InputError(ErrorCode::BadOption, "--certificate needs --method global");
  const std::string path = vm["polygon"].as<std::string>();
  Polygon P = load(path, vm.count("json") > 0);
  OptimizeResult r = optimize(P, o);
  if (o.certificate) write_file_atomic(vm["certificate"].as<std::string>(), certificate_json(P, r).dump(1) + "\n");
  if (vm.count("json"))
    std::cout << result_json(P, r).dump(2) << "\n";
  else
    result_text(P, r, path);
  return 0;
}

Registration reg({"optimize", "the optimal grasp under M_w or M_f (discrete, paper, global, complex)", run});

}  // namespace
}  // namespace grasp::cli
