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

json exact(const Rational& q) { return to_string(q); }

json enclosure(const Interval& x, int digits) {
  return json{{"lo", x.lower_string(digits)}, {"hi", x.upper_string(digits)}};
}

json point_json(const Point& p) { return json::array({exact(p.x), exact(p.y)}); }

std::string fmt_double(double d, int prec) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", prec, d);
  return buf;
}

std::string fmt_enclosure(const Interval& x, int digits) {
  return "[" + x.lower_string(digits) + ", " + x.upper_string(digits) + "]";
}

void write_file_atomic(const std::string& path, const std::string& content) {
  std::string tmp = path + ".tmp~";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw InputError(ErrorCode::FileNotFound, "cannot write '" + path + "'");
    f << content;
    f.flush();
    if (!f) {
      std::remove(tmp.c_str());
      throw InputError(ErrorCode::FileNotFound, "cannot write '" + path + "'");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw InputError(ErrorCode::FileNotFound, "cannot write '" + path + "'");
  }
}

json polygon_json(const Polygon& poly) {
  json v = json::array();
  for (const auto& p : poly.vertices()) v.push_back(point_json(p));
  return v;
}

}  // namespace grasp::cli
