#include "cli.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <thread>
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

void add_run_options(po::options_description& opts) {
  opts.add_options()("threads", po::value<unsigned>()->default_value(0), "worker threads (0: every core)")(
      "quiet", "no progress line on stderr")(
      "max-memory", po::value<unsigned long>()->default_value(0),
      "address-space limit in MB (0: none); reaching it is an error with exit status 2");
}

unsigned threads_option(const po::variables_map& vm) {
  if (const unsigned long mb = vm["max-memory"].as<unsigned long>()) {
    if (mb < 64) throw InputError(ErrorCode::BadOption, "--max-memory must be at least 64 (MB)");
    const rlim_t bytes = static_cast<rlim_t>(mb) << 20;
    rlimit lim{bytes, bytes};
    setrlimit(RLIMIT_AS, &lim);
    memory_limit_mb() = mb;
  }
  const unsigned t = vm["threads"].as<unsigned>();
  if (t > 256) throw InputError(ErrorCode::BadOption, "--threads must lie in 0..256");
  return t ? t : std::max(1u, std::thread::hardware_concurrency());
}

unsigned long& memory_limit_mb() {
  static unsigned long mb = 0;
  return mb;
}

bool progress_option(const po::variables_map& vm) { return !vm.count("quiet") && isatty(2); }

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

std::string fmt_mu_float(const MuStar& m) {
  if (m.infinite) return "inf";
  const bool zero = m.is_rational && sgn(m.value) == 0;
  if ((m.approx != 0 || zero) && std::isfinite(m.approx)) return fmt_double(m.approx);
  // Past the doubles' range (a sliver of 10^10000, issue 10): 6 significant digits of the
  // exact value (of its isolating interval's lower end, of relative width 2^-64, when
  // irrational), rounded to nearest in exact arithmetic.
  const Rational q = abs(m.is_rational ? m.value : m.lo);
  if (sgn(q) == 0) return fmt_double(m.approx);
  const long bits = static_cast<long>(mpz_sizeinbase(q.get_num_mpz_t(), 2)) -
                    static_cast<long>(mpz_sizeinbase(q.get_den_mpz_t(), 2));
  long e = static_cast<long>(std::floor(static_cast<double>(bits) * 0.30102999566398120));  // near log10(q)
  Integer ten_e;
  mpz_ui_pow_ui(ten_e.get_mpz_t(), 10, static_cast<unsigned long>(std::labs(e - 5)));
  Rational scaled = e - 5 >= 0 ? Rational(q / Rational(ten_e)) : Rational(q * Rational(ten_e));  // q 10^(5 - e)
  Integer d;
  for (;;) {
    Rational r = scaled + Rational(1, 2);
    mpz_fdiv_q(d.get_mpz_t(), r.get_num_mpz_t(), r.get_den_mpz_t());
    if (d >= 1000000) scaled /= 10, ++e;
    else if (d < 100000) scaled *= 10, --e;
    else break;
  }
  std::string digits = d.get_str();
  while (digits.size() > 1 && digits.back() == '0') digits.pop_back();
  const std::string mant = digits.substr(0, 1) + (digits.size() > 1 ? "." + digits.substr(1) : std::string());
  return "about " + mant + "e" + (e < 0 ? "-" : "+") + std::to_string(std::labs(e));
}

std::string fmt_enclosure(const Interval& x, int digits) {
  return "[" + x.lower_string(digits) + ", " + x.upper_string(digits) + "]";
}

}  // namespace grasp::cli
