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
#include "grasp/output.hpp"
#include "grasp/polygon.hpp"
#include "grasp/result_json.hpp"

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

// --threads N (default 0: every core; results never depend on it) and --quiet (no
// progress line; without it a refreshing line goes to stderr when that is a terminal
// and a run takes more than ~2 s).
// --max-memory MB (default 0: none) sets an address-space limit; running out of
// memory is then an error with exit status 2 naming the limit.
void add_run_options(po::options_description& opts);
unsigned threads_option(const po::variables_map& vm);  // 1..256; applies --max-memory
unsigned long& memory_limit_mb();                      // the limit set (0: none)
bool progress_option(const po::variables_map& vm);

// Loads and validates a polygon; warnings go to stderr unless quiet.
Polygon load(const std::string& path, bool quiet);

// JSON number forms, points, polygons and atomic writes: grasp/output.hpp.
std::string fmt_double(double d, int prec = 15);
// A float of mu*: its double, or "about 5e-20001" from the exact value when that is past
// the doubles' range.
std::string fmt_mu_float(const MuStar& m);
std::string fmt_enclosure(const Interval& x, int digits = 17);


// The optimizer's result for humans (cmd_optimize.cpp; JSON: grasp/result_json.hpp).
void result_text(const Polygon& poly, const OptimizeResult& r, const std::string& path);

}  // namespace grasp::cli
