// Exact numbers: rationals are GMP's mpq_class. Parsing accepts integers, exact
// decimals (with optional exponent: "0.1" is 1/10, "1e-20" is 1/10^20) and "p/q".
#pragma once

#include <gmpxx.h>

#include <string>
#include <string_view>

namespace grasp {

using Rational = mpq_class;
using Integer = mpz_class;

// Parses s exactly; throws InputError(BadNumber) naming `what` on failure
// (empty, garbage, "inf", "nan", zero denominator).
Rational parse_rational(const std::string& s, const std::string& what = "number");
// The same into `out`, whose memory is reused (no allocation for the short numbers of
// certificates); on failure `out` is unspecified.
void parse_rational(const std::string& s, const std::string& what, Rational& out);
// The same without an exception or an allocation for the message: nullptr on success,
// else why s is not a number (a static string, e.g. "zero denominator").
const char* read_rational(std::string_view s, Rational& out);
// parse_rational's InputError for s, named `what`, with read_rational's reason `why`, its
// message after `prefix` (the checker's "certificate: ").
[[noreturn]] void throw_bad_number(std::string_view s, const std::string& what, const char* why, const char* prefix = "");

// "p/q" or "p" (canonical form).
std::string to_string(const Rational& q);

// Nearest double (round to nearest; exact for dyadic rationals in range).
double to_double(const Rational& q);

// True when q = r^2 for a rational r; then r (>= 0) is stored in *root.
bool rational_sqrt(const Rational& q, Rational* root);

// The exponent e by which the checker (and the float search's frame) scales a polygon:
// its numbers times 2^-e, e = size_exponent(rho^2), put rho in [1, 2). Each check is
// homogeneous in the size, so its sign is unchanged, and doubles neither overflow nor
// underflow at any input scale. Exact and equivariant: size_exponent(rho^2 4^k) =
// size_exponent(rho^2) + k. (Estimated from the bit lengths: floor(E / 2) for E their
// difference.)
inline long size_exponent(const Rational& rho2) {
  const long E = static_cast<long>(mpz_sizeinbase(rho2.get_num_mpz_t(), 2)) -
                 static_cast<long>(mpz_sizeinbase(rho2.get_den_mpz_t(), 2));
  return E >= 0 ? E / 2 : -((1 - E) / 2);  // floor(E / 2)
}

// Sign as -1, 0, +1.
inline int sign(const Rational& q) { return sgn(q); }

}  // namespace grasp
