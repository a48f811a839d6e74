#include "grasp/number.hpp"

#include <cctype>
#include <cstdlib>

#include <mpfr.h>

#include "grasp/error.hpp"

namespace grasp {

namespace {

constexpr long kMaxExponent = 10000;  // |e| in "1e<e>": bounds the work per number

bool all_digits(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

[[noreturn]] void bad(const std::string& s, const std::string& what, const char* why) {
  throw InputError(ErrorCode::BadNumber, "invalid " + what + " '" + echo(s) + "': " + why);
}

Rational parse_decimal(const std::string& s, const std::string& what) {
  std::size_t i = 0;
  bool neg = false;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) neg = (s[i++] == '-');
  std::string intpart, frac;
  while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) intpart += s[i++];
  if (i < s.size() && s[i] == '.') {
    ++i;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) frac += s[i++];
  }
  if (intpart.empty() && frac.empty()) bad(s, what, "not a finite decimal or p/q");
  long exp10 = 0;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    bool eneg = false;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) eneg = (s[i++] == '-');
    std::string e;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) e += s[i++];
    if (e.empty()) bad(s, what, "missing exponent digits");
    if (e.size() > 6 || std::atol(e.c_str()) > kMaxExponent) bad(s, what, "exponent out of range");
    exp10 = std::atol(e.c_str());
    if (eneg) exp10 = -exp10;
  }
  if (i != s.size()) bad(s, what, "not a finite decimal or p/q");
  if (intpart.size() + frac.size() > 100000) bad(s, what, "too many digits");
  Integer num(intpart.empty() && frac.empty() ? std::string("0") : intpart + frac, 10);
  exp10 -= static_cast<long>(frac.size());
  Integer p10;
  mpz_ui_pow_ui(p10.get_mpz_t(), 10, static_cast<unsigned long>(exp10 < 0 ? -exp10 : exp10));
  Rational q = exp10 >= 0 ? Rational(num * p10) : Rational(num, p10);
  q.canonicalize();
  return neg ? Rational(-q) : q;
}

}  // namespace

Rational parse_rational(const std::string& raw, const std::string& what) {
  std::string s = raw;
  if (s.empty()) bad(raw, what, "empty");
  auto slash = s.find('/');
  if (slash == std::string::npos) return parse_decimal(s, what);
  std::string p = s.substr(0, slash), q = s.substr(slash + 1);
  bool neg = false;
  if (!p.empty() && (p[0] == '+' || p[0] == '-')) {
    neg = p[0] == '-';
    p = p.substr(1);
  }
  if (!all_digits(p) || !all_digits(q)) bad(raw, what, "p/q needs integers p and q");
  if (p.size() > 100000 || q.size() > 100000) bad(raw, what, "too many digits");
  Integer den(q, 10);
  if (den == 0) bad(raw, what, "zero denominator");
  Rational r(Integer(p, 10), den);
  r.canonicalize();
  return neg ? Rational(-r) : r;
}

std::string to_string(const Rational& q) { return q.get_str(10); }

double to_double(const Rational& q) {
  // Correctly rounded (to nearest). When numerator and denominator have at most 53 bits
  // both are doubles exactly, and IEEE division rounds their quotient correctly: the
  // same double as MPFR's, without its set-up.
  if (mpz_sizeinbase(q.get_num_mpz_t(), 2) <= 53 && mpz_sizeinbase(q.get_den_mpz_t(), 2) <= 53)
    return mpz_get_d(q.get_num_mpz_t()) / mpz_get_d(q.get_den_mpz_t());
  mpfr_t f;
  mpfr_init2(f, 53);
  mpfr_set_q(f, q.get_mpq_t(), MPFR_RNDN);
  double d = mpfr_get_d(f, MPFR_RNDN);
  mpfr_clear(f);
  return d;
}

bool rational_sqrt(const Rational& q, Rational* root) {
  if (q < 0) return false;
  if (!mpz_perfect_square_p(q.get_num_mpz_t()) || !mpz_perfect_square_p(q.get_den_mpz_t()))
    return false;
  if (root) {
    Integer n, d;
    mpz_sqrt(n.get_mpz_t(), q.get_num_mpz_t());
    mpz_sqrt(d.get_mpz_t(), q.get_den_mpz_t());
    *root = Rational(n, d);
    root->canonicalize();
  }
  return true;
}

}  // namespace grasp
