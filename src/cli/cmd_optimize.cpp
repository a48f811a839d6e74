// grasp optimize POLY [--metric w|f] [--method M] [--resolution K] [--json]
//                     [--certificate FILE] [--precision BITS]
#include <chrono>
#include <cmath>
#include <iostream>

#include "cli.hpp"
#include "grasp/error.hpp"
#include "grasp/friction_optimize.hpp"
#include "grasp/optimize.hpp"

namespace grasp::cli {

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
  if (r.has_algebraic) {
    std::cout << "  exact optimum: M_" << metric_name(r.metric) << " is the root of a degree-" << r.algebraic_coeffs.size() - 1
              << " integer polynomial isolated in an interval of width "
              << Interval(Rational(r.iso_hi - r.iso_lo), 64).upper_string(3) << " (--json prints both)\n";
    if (r.has_squared)
      std::cout << "  and M_w^2 the root of a degree-" << r.squared_coeffs.size() - 1 << " integer polynomial ("
                << (r.algebraic_irreducible ? "proven irreducible" : "squarefree; irreducibility not proven") << ")\n";
  }
  if (r.cert_gap > 0) std::cout << "  certified gap: relative " << fmt_double(r.cert_gap, 3) << "\n";
  for (const auto& n : r.notes) std::cout << "  note: " << n << "\n";
}

namespace {

// ---- frictional grasps (issue 12): --friction MU --fingers K ----
int run_mustar(const po::variables_map& vm, int K);

int run_friction(const po::variables_map& vm) {
  FrictionOptimizeOptions fo;
  const std::string objective0 = vm["objective"].as<std::string>();
  if (objective0 == "mustar" && vm.count("certificate"))
    throw InputError(ErrorCode::BadOption, "--certificate is not available with --objective mustar (only for --objective eps)");
  if (objective0 == "mustar" && !vm.count("friction")) return run_mustar(vm, vm["fingers"].as<int>());
  if (!vm.count("friction")) throw InputError(ErrorCode::BadOption, "--fingers needs --friction (or --objective mustar)");
  fo.mu = parse_rational(vm["friction"].as<std::string>(), "friction coefficient --friction");
  if (sgn(fo.mu) < 0) throw InputError(ErrorCode::BadOption, "--friction must be >= 0, got " + vm["friction"].as<std::string>());
  fo.fingers = vm["fingers"].as<int>();
  if (fo.fingers < 2 || fo.fingers > 4)
    throw InputError(ErrorCode::BadOption, "--fingers must lie in 2..4, got " + std::to_string(fo.fingers));
  const std::string objective = vm["objective"].as<std::string>();
  if (objective != "eps" && objective != "mustar")
    throw InputError(ErrorCode::BadOption, "--objective must be eps or mustar");
  if (objective == "mustar" && fo.fingers == 4)
    throw InputError(ErrorCode::BadOption, "--objective mustar needs --fingers 2 or 3");
  if (objective == "mustar") return run_mustar(vm, fo.fingers);
  if (vm.count("certificate")) fo.certificate_path = vm["certificate"].as<std::string>();
  fo.precision = vm["precision"].as<unsigned long>();
  if (fo.precision < 32 || fo.precision > 65536) throw InputError(ErrorCode::BadOption, "--precision must lie in 32..65536");
  fo.threads = threads_option(vm);
  fo.progress = progress_option(vm);
  const std::string path = vm["polygon"].as<std::string>();
  Polygon P = load(path, vm.count("json") > 0);
  const FrictionOptimizeResult r = optimize_friction(P, fo);
  const FrictionQuality& q = r.quality;
  if (vm.count("json")) {
    std::cout << friction_optimum_json(P, fo, r).dump(2) << "\n";
    return 0;
  }
  std::cout << "polygon " << path << " (" << P.size() << " vertices" << (P.reversed() ? ", reversed to counter-clockwise" : "")
            << "): eps_mu-optimal " << fo.fingers << "-finger grasp at friction mu = " << to_string(fo.mu) << "\n";
  if (!r.found) {
    std::cout << "  no force-closure grasp found\n";
    for (const auto& n : r.notes) std::cout << "  note: " << n << "\n";
    return 0;
  }
  std::cout << "  quality eps_mu = " << fmt_double(q.eps_double()) << "  enclosure " << fmt_enclosure(q.eps);
  if (q.exact) std::cout << "\n  exact, for these rational fingers: eps_mu^2 = " << short_rational(q.eps_sq);
  std::cout << "\n";
  for (std::size_t j = 0; j < r.fingers.size(); ++j)
    std::cout << "  finger " << j << ": edge " << r.fingers[j].edge << ", s = " << short_rational(r.fingers[j].s) << " (~"
              << fmt_double(to_double(r.fingers[j].s), 10) << ")\n";
  const MuStar& m = q.mu_star;
  std::cout << "  this grasp needs mu* = "
            << (m.infinite ? std::string("inf") : (m.is_rational ? to_string(m.value) : fmt_mu_float(m)))
            << (m.attained ? " (closure without friction)" : "") << "\n";
  if (r.certificate.written)
    std::cout << "  certificate " << fo.certificate_path << ": the optimum lies in [" << fmt_double(to_double(r.certificate.lo))
              << ", " << fmt_double(to_double(r.certificate.k)) << ") (exact rationals in the file; " << r.certificate.nodes
              << " tree nodes, " << r.certificate.bytes << " bytes; check it with grasp certify)\n";
  else
    std::cout << "  search: float upper bound " << fmt_double(r.upper_bound) << " (not certified)\n";
  std::cout << "  nodes " << r.nodes << ", rounds " << r.rounds << ", leaf boxes " << r.leaf_boxes << ", "
            << fmt_double(r.seconds, 4) << " s\n";
  for (const auto& n : r.notes) std::cout << "  note: " << n << "\n";
  return 0;
}

json mu_star_polynomial_json(const MuStar& m) {
  if (m.infinite || m.is_rational) return nullptr;
  json c = json::array();
  for (const auto& z : m.polynomial) c.push_back(z.get_str());
  return json{{"coefficients", c}, {"isolating_interval", {{"lo", exact_json(m.lo)}, {"hi", exact_json(m.hi)}}}};
}

// --objective mustar --fingers 3: the best grasp found (its mu* exact) and the search's
// float lower bound on the infimum.
int run_mustar3(const po::variables_map& vm) {
  const std::string path = vm["polygon"].as<std::string>();
  Polygon P = load(path, vm.count("json") > 0);
  const LeastFrictionThree r = optimize_least_friction_three(P);
  const MuStar& m = r.value;
  if (vm.count("json")) {
    json fingers = json::array();
    for (const auto& f : r.fingers)
      fingers.push_back(json{{"edge", f.edge}, {"s", exact_json(f.s)}, {"point", point_json(P.point(f.edge, f.s))}});
    json out{{"polygon", polygon_json(P)},
             {"objective", "mustar"},
             {"fingers_count", 3},
             {"found", r.found},
             {"mu_star", r.found ? json(m.approx) : json("inf")},
             {"mu_star_exact", r.found && m.is_rational ? exact_json(m.value) : json(nullptr)},
             {"mu_star_polynomial", r.found ? mu_star_polynomial_json(m) : json(nullptr)},
             {"search_lower_bound", std::isfinite(r.lower_bound) ? json(r.lower_bound) : json("inf")},
             {"infimum_attained_by_a_grasp", r.infimum_reached ? json(true) : json(nullptr)},
             {"closure_at_infimum", false},
             {"fingers", fingers},
             {"method", r.how},
             {"certified", false},
             {"edge_triples", r.triples},
             {"edge_triples_pruned", r.triples_pruned},
             {"boxes", r.boxes},
             {"box_cap_reached", r.capped},
             {"seconds", r.seconds},
             {"notes", r.notes},
             {"exactness",
              {{"exact", {"polygon", "found", "mu_star_exact", "mu_star_polynomial", "infimum_attained_by_a_grasp",
                          "closure_at_infimum", "fingers"}},
               {"enclosure", json::array()},
               {"float", {"mu_star", "search_lower_bound", "seconds"}}}}};
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  std::cout << "polygon " << path << " (" << P.size() << " vertices): the 3-finger grasp needing the least friction\n";
  if (!r.found) {
    std::cout << "  no 3-finger grasp closes for any mu <= 1e6 (search lower bound "
              << (std::isfinite(r.lower_bound) ? fmt_double(r.lower_bound) : std::string("inf")) << ")\n";
    return 0;
  }
  std::cout << "  best grasp found: mu* = "
            << (m.is_rational ? to_string(m.value) + " (exact)" : fmt_mu_float(m) + " (exact algebraic, --json)")
            << " (" << r.how << ")\n";
  for (std::size_t j = 0; j < r.fingers.size(); ++j)
    std::cout << "  finger " << j << ": edge " << r.fingers[j].edge << ", s = " << short_rational(r.fingers[j].s) << "\n";
  if (r.infimum_reached)
    std::cout << "  the infimum over 3-finger grasps is 0, reached as this grasp's mu*; not attained as closure: three "
                 "frictionless wrenches never positively span R^3\n";
  else
    std::cout << "  the infimum lies in [" << fmt_double(r.lower_bound) << ", " << fmt_double(m.approx)
              << "] (float search bound, not certified); no grasp closes at the infimum itself\n";
  std::cout << "  edge triples " << r.triples << " (pruned at the root " << r.triples_pruned << "), boxes " << r.boxes
            << (r.capped ? " (cap reached)" : "") << ", " << fmt_double(r.seconds, 4) << " s\n";
  for (const auto& n : r.notes) std::cout << "  note: " << n << "\n";
  return 0;
}

// --objective mustar: the grasp needing the least friction (K = 2 exact, K = 3 search).
int run_mustar(const po::variables_map& vm, int K) {
  if (K < 2 || K > 4) throw InputError(ErrorCode::BadOption, "--fingers must lie in 2..4, got " + std::to_string(K));
  if (K == 4) throw InputError(ErrorCode::BadOption, "--objective mustar needs --fingers 2 or 3");
  if (K == 3) return run_mustar3(vm);
  const std::string path = vm["polygon"].as<std::string>();
  Polygon P = load(path, vm.count("json") > 0);
  const LeastFriction lf = least_friction_two_fingers(P);
  const MuStar& m = lf.value;
  MuStar own;
  if (lf.found) own = minimal_friction(P, lf.fingers);
  if (vm.count("json")) {
    json fingers = json::array();
    for (const auto& f : lf.fingers)
      fingers.push_back(json{{"edge", f.edge}, {"s", exact_json(f.s)}, {"point", point_json(P.point(f.edge, f.s))}});
    json poly = nullptr;
    if (lf.found && !m.is_rational) {
      json c = json::array();
      for (const auto& z : m.polynomial) c.push_back(z.get_str());
      poly = json{{"coefficients", c}, {"isolating_interval", {{"lo", exact_json(m.lo)}, {"hi", exact_json(m.hi)}}}};
    }
    json out{{"polygon", polygon_json(P)},
             {"objective", "mustar"},
             {"fingers_count", 2},
             {"found", lf.found},
             {"mu_star", lf.found ? json(m.approx) : json("inf")},
             {"mu_star_exact", lf.found && m.is_rational ? exact_json(m.value) : json(nullptr)},
             {"mu_star_polynomial", poly},
             {"infimum_attained_by_a_grasp", lf.found},
             {"closure_at_infimum", false},
             {"mode", lf.squeeze ? "squeeze" : "push apart"},
             {"fingers", fingers},
             {"fingers_exact", lf.fingers_exact},
             {"fingers_mu_star_exact", lf.found && own.is_rational ? exact_json(own.value) : json(nullptr)},
             {"fingers_mu_star", lf.found ? json(own.approx) : json(nullptr)},
             {"exactness",
              {{"exact", {"polygon", "found", "mu_star_exact", "mu_star_polynomial", "infimum_attained_by_a_grasp",
                          "closure_at_infimum", "fingers", "fingers_exact", "fingers_mu_star_exact"}},
               {"enclosure", json::array()},
               {"float", {"mu_star", "fingers_mu_star"}}}}};
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  std::cout << "polygon " << path << " (" << P.size() << " vertices): the 2-finger grasp needing the least friction\n";
  if (!lf.found) {
    std::cout << "  no pair of contacts closes for any mu (mu* = inf)\n";
    return 0;
  }
  std::cout << "  least mu* = " << (m.is_rational ? to_string(m.value) + " (exact)" : fmt_mu_float(m) + " (exact algebraic, --json)")
            << ", an infimum over grasps reached by the grasp below, which closes for every mu > it, not at it ("
            << (lf.squeeze ? "squeezing" : "pushing apart") << ")\n";
  for (std::size_t j = 0; j < lf.fingers.size(); ++j)
    std::cout << "  finger " << j << ": edge " << lf.fingers[j].edge << ", s = " << short_rational(lf.fingers[j].s) << "\n";
  if (!lf.fingers_exact)
    std::cout << "  (the optimal contact line has an irrational slope: these rational fingers need mu* = "
              << fmt_mu_float(own) << ")\n";
  return 0;
}

int run(const std::vector<std::string>& args) {
  po::options_description opts("grasp optimize options");
  opts.add_options()("polygon", po::value<std::string>()->required(), "polygon file (text or JSON)")(
      "metric", po::value<std::string>()->default_value("w"), "w (M_w, wrench ball) or f (M_f, adversary finger)")(
      "method", po::value<std::string>()->default_value("global"),
      "w: discrete | paper | global;  f: discrete | global | complex")(
      "resolution", po::value<int>()->default_value(50), "discrete: K boundary points (2..2000), plus the vertices")(
      "precision", po::value<unsigned long>()->default_value(kDefaultPrecision), "MPFR bits for enclosures (32..65536)")(
      "certificate", po::value<std::string>(), "write an optimality certificate (docs/CERTIFICATE.md) to FILE")(
      "gap", po::value<double>(),
      "M_w certificate: relative gap epsilon/value (1e-30..1e-3; default 1e-15, 2^-100 with an exact optimum)")(
      "exact", "M_w on a rational-normal polygon: the optimum as an exact algebraic number (the default, docs/MW.md)")(
      "no-exact", "M_w: the float optimum only, without the exact algebraic number")(
      "json", "print JSON instead of text")(
      "friction", po::value<std::string>(), "frictional grasps: Coulomb coefficient MU >= 0 (decimal or p/q)")(
      "fingers", po::value<int>()->default_value(3), "with --friction: number of fingers K (2..4)")(
      "objective", po::value<std::string>()->default_value("eps"), "with --friction: eps (maximise eps_mu) | mustar");
  add_run_options(opts);
  po::positional_options_description pos;
  pos.add("polygon", 1);
  po::variables_map vm;
  if (!parse_options(args, "grasp optimize POLY [--metric w|f] [--method M] [--resolution K] [--json] [--certificate FILE] [--threads N]",
                     opts, pos, vm))
    return 0;
  if (vm.count("friction") || vm["objective"].as<std::string>() == "mustar") return run_friction(vm);
  if (!vm["fingers"].defaulted() || !vm["objective"].defaulted())
    throw InputError(ErrorCode::BadOption, "--fingers and --objective need --friction");
  OptimizeOptions o;
  const std::string metric = vm["metric"].as<std::string>();
  if (metric != "w" && metric != "f") throw InputError(ErrorCode::BadOption, "--metric must be w or f");
  o.metric = metric == "w" ? Metric::W : Metric::F;
  o.method = vm["method"].as<std::string>();
  o.resolution = vm["resolution"].as<int>();
  if (o.resolution < 2 || o.resolution > 2000) throw InputError(ErrorCode::BadOption, "--resolution must lie in 2..2000");
  o.precision = vm["precision"].as<unsigned long>();
  if (o.precision < 32 || o.precision > 65536) throw InputError(ErrorCode::BadOption, "--precision must lie in 32..65536");
  if (vm.count("exact") && vm.count("no-exact")) throw InputError(ErrorCode::BadOption, "--exact and --no-exact exclude each other");
  if ((vm.count("exact") || vm.count("no-exact")) && o.metric != Metric::W)
    throw InputError(ErrorCode::BadOption, std::string(vm.count("exact") ? "--exact" : "--no-exact") + " applies to --metric w");
  o.exact_mw = o.metric == Metric::W && !vm.count("no-exact");
  o.threads = threads_option(vm);
  o.progress = progress_option(vm);
  if (vm.count("certificate")) o.certificate_path = vm["certificate"].as<std::string>();
  if (vm.count("gap")) {
    o.gap = vm["gap"].as<double>();
    if (!(o.gap >= 1e-30 && o.gap <= 1e-3)) throw InputError(ErrorCode::BadOption, "--gap must lie in 1e-30..1e-3");
    if (o.metric != Metric::W) throw InputError(ErrorCode::BadOption, "--gap applies to --metric w only");
  }
  if (!o.certificate_path.empty() && o.method != "global")
    throw InputError(ErrorCode::BadOption, "--certificate needs --method global");
  const std::string path = vm["polygon"].as<std::string>();
  Polygon P = load(path, vm.count("json") > 0);
  OptimizeResult r = optimize(P, o);
  if (vm.count("json"))
    std::cout << to_json(P, r).dump(2) << "\n";
  else
    result_text(P, r, path);
  if (!r.found) {  // only the discrete method answers so (optimize() throws otherwise)
    std::cerr << "grasp optimize: " << (r.notes.empty() ? "no force-closure grasp found" : r.notes.back()) << "\n";
    return 1;
  }
  return 0;
}

Registration reg({"optimize", "the optimal grasp under M_w or M_f (discrete, paper, global, complex)", run});

}  // namespace
}  // namespace grasp::cli
