#include "cli.hpp"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "grasp/error.hpp"

namespace grasp::cli {

std::vector<Command>& commands() {
  static std::vector<Command> c;
  return c;
}

bool parse_options(const std::vector<std::string>& args, const std::string& usage,
                   po::options_description& opts, const po::positional_options_description& pos,
                   po::variables_map& vm) {
  opts.add_options()("help,h", "show this help");
  try {
    po::store(po::command_line_parser(args).options(opts).positional(pos).run(), vm);
    if (vm.count("help")) {
      std::cout << "usage: " << usage << "\n\n" << opts << "\n";
      return false;
    }
    po::notify(vm);
  } catch (const po::error& e) {
    throw InputError(ErrorCode::BadOption, std::string(e.what()) + " (see --help)");
  }
  return true;
}

Polygon load(const std::string& path, bool quiet) {
  Polygon p = load_polygon(path);
  if (!quiet)
    for (const auto& w : p.warnings()) std::cerr << "grasp: warning: " << w << "\n";
  return p;
}

std::string fmt_double(double d, int prec) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", prec, d);
  return buf;
}

std::string fmt_enclosure(const Interval& x, int digits) {
  return "[" + x.lower_string(digits) + ", " + x.upper_string(digits) + "]";
}

}  // namespace grasp::cli
