// grasp eval POLY --finger i:s (x4) [--json] [--precision BITS]
// grasp eval POLY --friction MU --finger i:s (x2..6) [--json] [--precision BITS]
#include <cmath>
#include <iostream>

#include "cli.hpp"
#include "grasp/error.hpp"
#include "grasp/friction.hpp"

namespace grasp::cli {
namespace {

const char* sign_char(Sign s) { return s == Sign::Positive ? "+" : (s == Sign::Negative ? "-" : "0"); }

void eval_text(const Polygon& P, const GraspQuality& q) {
  for (int j = 0; j < 4; ++j) {
    const auto& w = q.wrenches[j];
    std::cout << "finger " << j << ": edge " << q.fingers[j].edge << ", s = " << to_string(q.fingers[j].s)
              << ", point (" << to_string(q.points[j].x) << ", " << to_string(q.points[j].y) << "), wrench ("
              << fmt_double(w[0], 6) << ", " << fmt_double(w[1], 6) << ", " << fmt_double(w[2], 6) << ")\n";
  }
  const bool fc = q.closure.force_closure;
  std::cout << "force closure (exact): " << (fc ? "yes" : "no") << ", signs of (-1)^i D_i: "
            << sign_char(q.closure.signs[0]) << sign_char(q.closure.signs[1]) << sign_char(q.closure.signs[2])
            << sign_char(q.closure.signs[3]);
  if (fc) std::cout << ", sign pattern " << (q.closure.sigma > 0 ? "+" : "-");
  std::cout << "\n";
  std::cout << "M_w = " << fmt_double(q.mw_double()) << "  enclosure " << fmt_enclosure(q.mw);
  if (fc && q.exact) std::cout << "  exact M_w^2 = " << to_string(q.mw_sq);
  std::cout << "\n";
  std::cout << "M_f = " << fmt_double(q.mf_double()) << "  enclosure " << fmt_enclosure(q.mf);
  if (fc && q.exact) std::cout << "  exact M_f = " << to_string(q.mf_exact);
  std::cout << "\n";
  if (fc) {
    std::cout << "facet  M_w distance       M_f ratio          det' (exact)\n";
    for (int i = 0; i < 4; ++i)
      std::cout << "  " << i << "    " << fmt_double(q.mw_facet[i].mid(), 12) << "  "
                << fmt_double(q.mf_facet[i].mid(), 12) << "  " << to_string(q.det[i]) << "\n";
  }
  std::cout << (P.rational_normal() ? "polygon is rational-normal: exact values given\n"
                                    : "polygon is not rational-normal: enclosures at " +
                                          std::to_string(q.precision) + " bits\n");
}

// ---- frictional grasps (issue 12, MATH.md §9) ----

std::string mu_star_text(const MuStar& m) {
  if (m.infinite) return "mu* = inf (no friction coefficient gives force closure)";
  std::string s = "mu* = ";
  if (m.is_rational)
    s += to_string(m.value) + " (exact)";
  else {
    s += fmt_mu_float(m) + ", the root in (" + to_string(m.lo) + ", " + to_string(m.hi) + ") of";
    const int d = static_cast<int>(m.polynomial.size()) - 1;
    for (int k = 0; k <= d; ++k) s += " " + m.polynomial[k].get_str() + (d - k > 0 ? " x^" + std::to_string(d - k) + " +" : "");
    s += " (exact algebraic)";
  }
  s += m.attained ? "; attained: force closure already without friction"
                  : "; not attained: force closure for every mu > mu*, not at mu*";
  return s;
}

void friction_text(const Polygon& P, const FrictionQuality& q) {
  std::cout << "friction mu = " << to_string(q.mu) << " (exact), " << q.fingers.size() << " contacts, "
            << q.prim.rows.size() << " primitive wrenches\n";
  for (std::size_t i = 0; i < q.prim.rows.size(); ++i) {
    const auto& w = q.wrenches[i];
    const std::size_t j = q.prim.contact[i];
    std::cout << "wrench " << i << ": finger " << j << " (edge " << q.fingers[j].edge << ", s = " << to_string(q.fingers[j].s)
              << ") " << (q.prim.side[i] > 0 ? "n + mu t" : (q.prim.side[i] < 0 ? "n - mu t" : "n")) << " = ("
              << fmt_double(w[0], 6) << ", " << fmt_double(w[1], 6) << ", " << fmt_double(w[2], 6) << ")\n";
  }
  std::cout << "force closure (exact): " << (q.force_closure ? "yes" : "no") << "\n";
  std::cout << "eps_mu = " << fmt_double(q.eps_double()) << "  enclosure " << fmt_enclosure(q.eps);
  if (q.force_closure && q.exact) std::cout << "  exact eps_mu^2 = " << to_string(q.eps_sq);
  std::cout << "\n" << mu_star_text(q.mu_star) << "\n";
  if (q.force_closure) {
    std::cout << "facets of the wrench hull: " << q.facets.size() << "\n";
    for (const auto& f : q.facets) {
      std::cout << "  wrenches";
      for (auto i : f.wrenches) std::cout << " " << i;
      std::cout << ": distance " << fmt_double(f.distance.mid(), 12);
      if (f.exact) std::cout << ", squared " << to_string(f.distance_sq) << " (exact)";
      std::cout << "\n";
    }
  }
  std::cout << (P.rational_normal() ? "polygon is rational-normal: exact squared distances given\n"
                                    : "polygon is not rational-normal: enclosures at " +
                                          std::to_string(q.precision) + " bits\n");
}

int run(const std::vector<std::string>& args) {
  po::options_description opts("grasp eval options");
  opts.add_options()("polygon", po::value<std::string>()->required(), "polygon file (text or JSON)")(
      "finger", po::value<std::vector<std::string>>()->required()->composing(),
      "a finger EDGE:S (S a decimal or p/q in [0,1]); give exactly four")(
      "precision", po::value<std::string>()->default_value(std::to_string(kDefaultPrecision)),
      "MPFR precision in bits for the enclosures (32..65536)")("json", "print JSON instead of text")(
      "friction", po::value<std::string>(),
      "Coulomb friction coefficient MU >= 0 (decimal or p/q): frictional evaluation with 2..6 fingers");
  po::positional_options_description pos;
  pos.add("polygon", 1);
  po::variables_map vm;
  if (!parse_options(args, "grasp eval POLY --finger i:s --finger i:s --finger i:s --finger i:s [--json]",
                     opts, pos, vm))
    return 0;
  // Read as text: an unsigned option would accept "-N" and wrap it modulo 2^64.
  std::string ptext = vm["precision"].as<std::string>();
  if (!ptext.empty() && ptext[0] == '+') ptext = ptext.substr(1);
  if (ptext.empty() || ptext.size() > 9 || ptext.find_first_not_of("0123456789") != std::string::npos)
    throw InputError(ErrorCode::BadOption, "--precision must lie in 32..65536");
  const unsigned long prec = std::stoul(ptext);
  if (prec < 32 || prec > 65536) throw InputError(ErrorCode::BadOption, "--precision must lie in 32..65536");
  Polygon P = load(vm["polygon"].as<std::string>(), vm.count("json") > 0);
  const auto& specs = vm["finger"].as<std::vector<std::string>>();
  if (vm.count("friction")) {
    const Rational mu = parse_rational(vm["friction"].as<std::string>(), "friction coefficient --friction");
    if (sgn(mu) < 0)
      throw InputError(ErrorCode::BadOption, "--friction must be >= 0, got " + vm["friction"].as<std::string>());
    if (specs.size() < kMinFrictionFingers || specs.size() > kMaxFrictionFingers)
      throw InputError(ErrorCode::BadFinger, "--friction needs 2..6 --finger options, got " + std::to_string(specs.size()));
    std::vector<Finger> fs;
    for (const auto& sp : specs) fs.push_back(parse_finger(sp, P));
    FrictionQuality fq = evaluate_friction(P, fs, mu, prec);
    if (vm.count("json"))
      std::cout << friction_json(P, fq).dump(2) << "\n";
    else
      friction_text(P, fq);
    return 0;
  }
  if (specs.size() != 4)
    throw InputError(ErrorCode::BadFinger, "exactly four --finger options are needed, got " +
                                               std::to_string(specs.size()));
  Grasp g;
  for (int j = 0; j < 4; ++j) g[j] = parse_finger(specs[j], P);
  GraspQuality q = evaluate_grasp(P, g, prec);
  if (vm.count("json"))
    std::cout << eval_json(P, q).dump(2) << "\n";
  else
    eval_text(P, q);
  return 0;
}

Registration reg({"eval", "quality of a given grasp: force closure, M_w, M_f; with --friction: eps_mu, mu*", run});

}  // namespace
}  // namespace grasp::cli
