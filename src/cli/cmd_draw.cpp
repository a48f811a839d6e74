// grasp draw POLY [--finger i:s x4] [--optimum w|f ...] [--method M] [--resolution K]
//                 [--wrench-space] -o FILE.svg
#include <iostream>

#include "cli.hpp"
#include "grasp/draw.hpp"
#include "grasp/error.hpp"
#include "grasp/optimize.hpp"

namespace grasp::cli {
namespace {

int run(const std::vector<std::string>& args) {
  po::options_description opts("grasp draw options");
  opts.add_options()("polygon", po::value<std::string>()->required(), "polygon file (text or JSON)")(
      "finger", po::value<std::vector<std::string>>(), "a finger EDGE:S (give four; gray fingers)")(
      "optimum", po::value<std::vector<std::string>>(),
      "w and/or f (repeat, or 'wf'): the optimal grasp under M_w (white fingers) / M_f (black fingers)")(
      "method", po::value<std::string>()->default_value("global"), "optimizer method for --optimum")(
      "resolution", po::value<int>()->default_value(50), "boundary points for --method discrete")(
      "wrench-space", "add the wrench-space panels (Figs. 2 and 6) for the first grasp")(
      "title", po::value<std::string>(), "title above the polygon (default: the file name)")(
      "friction", po::value<std::string>(),
      "friction coefficient MU >= 0: draw the --finger grasp (2..6 fingers) with its friction cones and wrench hull")(
      "output,o", po::value<std::string>()->required(), "the SVG file to write");
  po::positional_options_description pos;
  pos.add("polygon", 1);
  po::variables_map vm;
  if (!parse_options(args,
                     "grasp draw POLY [--finger i:s (x4)] [--optimum w|f] [--wrench-space] -o FILE.svg", opts,
                     pos, vm))
    return 0;
  const std::string path = vm["polygon"].as<std::string>();
  Polygon P = load(path, false);
  if (vm.count("friction")) {
    const Rational mu = parse_rational(vm["friction"].as<std::string>(), "friction coefficient --friction");
    if (sgn(mu) < 0) throw InputError(ErrorCode::BadOption, "--friction must be >= 0, got " + vm["friction"].as<std::string>());
    if (vm.count("optimum")) throw InputError(ErrorCode::BadOption, "--friction draws a --finger grasp; --optimum does not apply");
    const std::vector<std::string> f = vm.count("finger") ? vm["finger"].as<std::vector<std::string>>() : std::vector<std::string>{};
    if (f.size() < 2 || f.size() > 6)
      throw InputError(ErrorCode::BadFinger, "--friction needs 2..6 --finger options, got " + std::to_string(f.size()));
    std::vector<Finger> fs;
    for (const auto& x : f) fs.push_back(parse_finger(x, P));
    DrawOptions o;
    o.title = vm.count("title") ? vm["title"].as<std::string>() : path;
    write_file_atomic(vm["output"].as<std::string>(), draw_friction_svg(P, fs, mu, o));
    return 0;
  }
  std::vector<DrawnGrasp> grasps;
  if (vm.count("finger")) {
    const auto& f = vm["finger"].as<std::vector<std::string>>();
    if (f.size() != 4)
      throw InputError(ErrorCode::BadFinger, "--finger must be given exactly 4 times (got " + std::to_string(f.size()) + ")");
    DrawnGrasp g;
    for (int j = 0; j < 4; ++j) g.fingers[j] = parse_finger(f[j], P);
    g.label = "G";
    g.style = FingerStyle::Gray;
    grasps.push_back(g);
  }
  bool want_w = false, want_f = false;
  if (vm.count("optimum"))
    for (const auto& m : vm["optimum"].as<std::vector<std::string>>()) {
      for (char c : m) {
        if (c == 'w') want_w = true;
        else if (c == 'f') want_f = true;
        else if (c != ',') throw InputError(ErrorCode::BadOption, "--optimum takes w, f or wf (got '" + m + "')");
      }
    }
  const int resolution = vm["resolution"].as<int>();
  if (resolution < 2 || resolution > 2000) throw InputError(ErrorCode::BadOption, "--resolution must lie in 2..2000");
  for (Metric m : {Metric::W, Metric::F}) {
    if ((m == Metric::W && !want_w) || (m == Metric::F && !want_f)) continue;
    OptimizeOptions oo;
    oo.metric = m;
    oo.method = vm["method"].as<std::string>();
    oo.resolution = resolution;
    OptimizeResult r;
    try {
      r = optimize(P, oo);
    } catch (const InputError&) {
      throw;
    } catch (const std::exception& e) {
      std::cerr << "grasp draw: error: --optimum " << metric_name(m) << " needs the M_" << metric_name(m)
                << " optimizer (method " << oo.method << "), which failed: " << e.what() << "\n";
      return 3;
    }
    if (!r.found) {
      std::cerr << "grasp draw: error: no force-closure grasp exists on this polygon (M_" << metric_name(m) << ")\n";
      return 1;
    }
    DrawnGrasp g;
    g.fingers = r.fingers;
    g.label = std::string("G_") + metric_name(m) + "*" + (oo.method == "global" ? "" : " (" + oo.method + ")");
    g.style = m == Metric::W ? FingerStyle::White : FingerStyle::Black;
    grasps.push_back(g);
  }
  DrawOptions o;
  o.wrench_space = vm.count("wrench-space") > 0;
  o.title = vm.count("title") ? vm["title"].as<std::string>() : path;
  write_file_atomic(vm["output"].as<std::string>(), draw_svg(P, grasps, o));
  return 0;
}

Registration reg({"draw", "an SVG of the polygon, fingers and forces, optionally the wrench space", run});

}  // namespace
}  // namespace grasp::cli
