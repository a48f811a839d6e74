// Shared pieces of the `grasp` command line: the subcommand table, option parsing
// with uniform errors, and formatting of exact / enclosed / float numbers.
#pragma once

#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "grasp/grasp.hpp"
#include "grasp/interval.hpp"
#include "grasp/optimize.hpp"
#include "grasp/polygon.hpp"

namespace grasp::cli {

namespace po = boost::program_options;
using json = nlohmann::ordered_json;

struct Command {
  const char* name;
  const char* summary;
  int (*run)(const std::vector<std::string>& args);  // args after the subcommand name
};

// Every subcommand registers itself with a static Registration object.
std::vector<Command>& commands();
struct Registration {
  explicit Registration(Command c) { commands().push_back(c); }
};

// Parses args against `opts` (and positionals); prints help and returns false when
// --help was given. Unknown options and malformed values throw InputError(BadOption).
bool parse_options(const std::vector<std::string>& args, const std::string& usage,
                   po::options_description& opts, const po::positional_options_description& pos,
                   po::variables_map& vm);

// Loads and validates a polygon; warnings go to stderr unless quiet.
Polygon load(const std::string& path, bool quiet);

// Numbers in JSON: exact rationals as "p/q" strings, floats as numbers, enclosures
// as {"lo": "...", "hi": "..."} decimal strings rounded outward.
json exact(const Rational& q);
json enclosure(const Interval& x, int digits = 20);
json point_json(const Point& p);
std::string fmt_double(double d, int prec = 15);
std::string fmt_enclosure(const Interval& x, int digits = 17);

// Writes a whole file or nothing: a temporary beside it, then rename.
void write_file_atomic(const std::string& path, const std::string& content);

json polygon_json(const Polygon& poly);

// The optimizer's result and certificate as JSON (cmd_optimize.cpp); shared with
// the commands that run optimizers in bulk.
json result_json(const Polygon& poly, const OptimizeResult& r);
json certificate_json(const Polygon& poly, const OptimizeResult& r);
void result_text(const Polygon& poly, const OptimizeResult& r, const std::string& path);

}  // namespace grasp::cli
