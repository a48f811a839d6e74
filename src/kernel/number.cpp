#include "grasp/number.hpp"

#include <numeric>

#include <mpfr.h>

#include "grasp/error.hpp"

namespace grasp {

namespace {

constexpr long kMaxExponent = 10000;  // |e| in "1e<e>": bounds the work per number

bool digit(char c) { return c >= '0' && c <= '9'; }  // (std::isdigit's set, without its table)

bool all_digits(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!digit(c)) return false;
  return true;
}

// v followed by the digits s[a, b), as an unsigned 64-bit value: at most kFastDigits digits
// in all, so no overflow.
constexpr std::size_t kFastDigits = 18;
unsigned long long digits_value(std::string_view s, std::size_t a, std::size_t b, unsigned long long v = 0) {
  for (std::size_t i = a; i < b; ++i) v = 10 * v + static_cast<unsigned long long>(s[i] - '0');
  return v;
}

// out = num / den (den > 0) canonical, negated when neg: the short numbers of certificates
// ("123e-9", "5/64") without GMP's string conversion (a sixth of certify's time, issue 11),
// in out's own limbs.
void small_quotient(bool neg, unsigned long long num, unsigned long long den, Rational& out, bool coprime = false) {
  const unsigned long long g = coprime ? 1 : std::gcd(num, den);  // den > 0, so g > 0
  mpz_set_ui(out.get_num_mpz_t(), num / g);
  mpz_set_ui(out.get_den_mpz_t(), den / g);  // canonical: coprime, den > 0
  if (neg) mpz_neg(out.get_num_mpz_t(), out.get_num_mpz_t());
}

const char* read_decimal(std::string_view s, Rational& out) {
  std::size_t i = 0;
  bool neg = false;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) neg = (s[i++] == '-');
  auto digits = [&] {
    while (i < s.size() && digit(s[i])) ++i;
  };
  const std::size_t int_a = i;
  digits();
  const std::size_t int_b = i;
  std::size_t frac_a = i, frac_b = i;
  if (i < s.size() && s[i] == '.') {
    frac_a = ++i;
    digits();
    frac_b = i;
  }
  const std::size_t n_int = int_b - int_a, n_frac = frac_b - frac_a;
  if (n_int == 0 && n_frac == 0) return "not a finite decimal or p/q";
  long exp10 = 0;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    bool eneg = false;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) eneg = (s[i++] == '-');
    const std::size_t e_a = i;
    digits();
    if (i == e_a) return "missing exponent digits";
    if (i - e_a > 6) return "exponent out of range";
    exp10 = static_cast<long>(digits_value(s, e_a, i));
    if (exp10 > kMaxExponent) return "exponent out of range";
    if (eneg) exp10 = -exp10;
  }
  if (i != s.size()) return "not a finite decimal or p/q";
  if (n_int + n_frac > 100000) return "too many digits";
  exp10 -= static_cast<long>(n_frac);
  if (n_int + n_frac <= kFastDigits && exp10 >= -static_cast<long>(kFastDigits) && exp10 <= 0) {
    // num / 10^k: the gcd is 2^a 5^b, so divide those out (cheaper than Euclid's gcd, which
    // took half of this function's time on certificates' "9981e-4")
    unsigned long long num = digits_value(s, frac_a, frac_b, digits_value(s, int_a, int_b)), den = 1;
    long twos = -exp10, fives = -exp10;
    for (; twos > 0 && num % 2 == 0; --twos) num /= 2;
    for (; fives > 0 && num % 5 == 0; --fives) num /= 5;
    for (; twos > 0; --twos) den *= 2;
    for (; fives > 0; --fives) den *= 5;
    small_quotient(neg, num, den, out, true);
    return nullptr;
  }
  std::string digits_text(s.substr(int_a, n_int));
  digits_text += s.substr(frac_a, n_frac);
  Integer num(digits_text, 10);
  Integer p10;
  mpz_ui_pow_ui(p10.get_mpz_t(), 10, static_cast<unsigned long>(exp10 < 0 ? -exp10 : exp10));
  out = exp10 >= 0 ? Rational(num * p10) : Rational(num, p10);
  out.canonicalize();
  if (neg) out = -out;
  return nullptr;
}

}  // namespace

const char* read_rational(std::string_view s, Rational& out) {
  if (s.empty()) return "empty";
  const auto slash = s.find('/');
  if (slash == std::string_view::npos) return read_decimal(s, out);
  const bool neg = s[0] == '-';
  const std::size_t p_a = (s[0] == '+' || s[0] == '-') ? 1 : 0;
  const std::string_view p = s.substr(p_a, slash - p_a), q = s.substr(slash + 1);
  if (!all_digits(p) || !all_digits(q)) return "p/q needs integers p and q";
  if (p.size() > 100000 || q.size() > 100000) return "too many digits";
  if (p.size() <= kFastDigits && q.size() <= kFastDigits) {
    const unsigned long long den = digits_value(q, 0, q.size());
    if (den == 0) return "zero denominator";
    small_quotient(neg, digits_value(p, 0, p.size()), den, out);
    return nullptr;
  }
  Integer den(std::string(q), 10);
  if (den == 0) return "zero denominator";
  out = Rational(Integer(std::string(p), 10), den);
  out.canonicalize();
  if (neg) out = -out;
  return nullptr;
}

void throw_bad_number(std::string_view s, const std::string& what, const char* why, const char* prefix) {
  throw InputError(ErrorCode::BadNumber, prefix + ("invalid " + what + " '" + echo(std::string(s)) + "': ") + why);
}

void parse_rational(const std::string& s, const std::string& what, Rational& out) {
  if (const char* why = read_rational(s, out)) throw_bad_number(s, what, why);
}

Rational parse_rational(const std::string& s, const std::string& what) {
  Rational q;
  parse_rational(s, what, q);
  return q;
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
