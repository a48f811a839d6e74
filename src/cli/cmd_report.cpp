// grasp report POLY [--json] [--precision BITS]: the main job of ./run. Both optimal
// grasps (global, M_w and M_f), each one's quality under the other metric, and both
// optima certified by the independent checker (certify/), in one summary.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "cli.hpp"
#include "grasp/certify.hpp"
#include "grasp/error.hpp"

namespace grasp::cli {
namespace {

struct Optimum {
  OptimizeResult r;
  certify::Result cert;
};

// The certificate goes to a temporary file (it is streamed, never held whole) that the
// checker reads back and that is removed afterwards.
Optimum solve(const Polygon& P, Metric m, unsigned long prec, unsigned threads) {
  OptimizeOptions o;
  o.metric = m;
  o.precision = prec;
  o.threads = threads;
  o.certificate_path = (std::filesystem::temp_directory_path() /
                        ("grasp-report-" + std::to_string(::getpid()) + "-" + metric_name(m) + ".cert"))
                           .string();
  struct Remove {
    std::string path;
    ~Remove() { std::remove(path.c_str()); }
  } remove{o.certificate_path};
  Optimum out{optimize(P, o), {}};
  out.cert = certify::certify_file(o.certificate_path, threads);
  return out;
}

std::string fingers_text(const Grasp& g) {
  std::string s;
  for (const auto& f : g) s += (s.empty() ? "" : " ") + std::to_string(f.edge) + ":" + to_string(f.s);
  return s;
}

// The checker's verdict in decimals rounded outward (exact bounds: --json).
std::string cert_line(const certify::Result& c) {
  if (!c.certified) return "certificate REJECTED: " + c.check + ": " + c.data;
  return "CERTIFIED by the independent checker: the optimum lies in [" + Interval(c.lo, 128).lower_string(17) + ", " +
         Interval(Rational(c.hi + c.epsilon), 128).upper_string(17) + ")";
}

json optimum_json(const Polygon& P, const Optimum& o) {
  json j = to_json(P, o.r);
  j.erase("polygon");
  j["certificate"] = json::parse(o.cert.json());
  return j;
}

int run(const std::vector<std::string>& args) {
  po::options_description opts("grasp report options");
  opts.add_options()("polygon", po::value<std::string>()->required(), "polygon file (text or JSON)")(
      "precision", po::value<unsigned long>()->default_value(kDefaultPrecision), "MPFR bits for enclosures (32..65536)")(
      "json", "print JSON instead of text");
  add_run_options(opts);
  po::positional_options_description pos;
  pos.add("polygon", 1);
  po::variables_map vm;
  if (!parse_options(args, "grasp report POLY [--json]", opts, pos, vm)) return 0;
  const unsigned long prec = vm["precision"].as<unsigned long>();
  if (prec < 32 || prec > 65536) throw InputError(ErrorCode::BadOption, "--precision must lie in 32..65536");
  const std::string path = vm["polygon"].as<std::string>();
  const Polygon P = load(path, vm.count("json") > 0);
  const unsigned threads = threads_option(vm);
  const Optimum w = solve(P, Metric::W, prec, threads), f = solve(P, Metric::F, prec, threads);
  if (!w.r.found || !f.r.found) throw std::runtime_error("no force-closure grasp found");
  // Cross qualities (floats of exact/enclosed values): each optimum under the other metric.
  const double mw_w = w.r.quality.mw_double(), mf_f = f.r.quality.mf_double();
  const double mf_w = w.r.quality.mf_double(), mw_f = f.r.quality.mw_double();
  const bool same = fingers_text(w.r.fingers) == fingers_text(f.r.fingers);
  const bool certified = w.cert.certified && f.cert.certified;
  if (vm.count("json")) {
    json out{{"polygon", polygon_json(P)},
             {"rational_normal", P.rational_normal()},
             {"mw_optimum", optimum_json(P, w)},
             {"mf_optimum", optimum_json(P, f)},
             {"cross", {{"mf_of_mw_optimum_over_mf_optimum", mf_w / mf_f}, {"mw_of_mf_optimum_over_mw_optimum", mw_f / mw_w}}},
             {"same_fingers", same},
             {"certified", certified}};
    std::cout << out.dump(2) << "\n";
  } else {
    std::cout << "polygon " << path << ": " << P.size() << " vertices"
              << (P.reversed() ? " (reversed to counter-clockwise)" : "")
              << (P.rational_normal() ? ", rational-normal (exact rational qualities)" : ", not rational-normal (enclosures)")
              << "\n\n";
    result_text(P, w.r, path);
    std::cout << "  " << cert_line(w.cert) << "\n\n";
    result_text(P, f.r, path);
    std::cout << "  " << cert_line(f.cert) << "\n\n";
    std::cout << "how the two optima differ (floats):\n"
              << "  G_w* under M_f: " << fmt_double(mf_w, 10) << " = " << fmt_double(100 * mf_w / mf_f, 4)
              << "% of the M_f optimum " << fmt_double(mf_f, 10) << "\n"
              << "  G_f* under M_w: " << fmt_double(mw_f, 10) << " = " << fmt_double(100 * mw_f / mw_w, 4)
              << "% of the M_w optimum " << fmt_double(mw_w, 10) << "\n"
              << "  the two optimal grasps are " << (same ? "the same" : "different") << "\n";
  }
  return certified ? 0 : 1;
}

Registration reg({"report", "both optimal grasps, how they differ, and their certificates (the main job)", run});

}  // namespace
}  // namespace grasp::cli
