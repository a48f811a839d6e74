// grasp eval POLY --finger i:s (x4) [--json] [--precision BITS]
#include <iostream>

#include "cli.hpp"
#include "grasp/error.hpp"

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

int run(const std::vector<std::string>& args) {
  po::options_description opts("grasp eval options");
  opts.add_options()("polygon", po::value<std::string>()->required(), "polygon file (text or JSON)")(
      "finger", po::value<std::vector<std::string>>()->required()->composing(),
      "a finger EDGE:S (S a decimal or p/q in [0,1]); give exactly four")(
      "precision", po::value<std::string>()->default_value(std::to_string(kDefaultPrecision)),
      "MPFR precision in bits for the enclosures (32..65536)")("json", "print JSON instead of text");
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

Registration reg({"eval", "quality of a given four-finger grasp: force closure, M_w, M_f", run});

}  // namespace
}  // namespace grasp::cli
