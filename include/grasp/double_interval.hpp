// Double intervals: [lo, hi] in IEEE binary64, widened by one ulp after every
// rounded operation, so they enclose the exact result in any rounding mode (no
// contraction: the project compiles without -ffast-math / -ffp-contract=fast).
// The cheap filter in front of MPFI: the checker (certify/) and the certificate
// writer (src/optimize) use it; a decision it cannot make falls back to MPFI or GMP.
#pragma once

#include <mpfr.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "grasp/number.hpp"

namespace grasp {

struct DI {
  double lo = 0, hi = 0;
};
constexpr double kInf = std::numeric_limits<double>::infinity();
// The next double above x, as std::nextafter(x, +inf) but inlined (x not NaN).
inline double up(double x) {
  if (x == kInf) return x;
  if (x == 0) return std::numeric_limits<double>::denorm_min();
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  b = x > 0 ? b + 1 : b - 1;  // the magnitude grows for x > 0, shrinks for x < 0
  std::memcpy(&x, &b, sizeof b);
  return x;
}
inline double dn(double x) { return -up(-x); }
inline DI make_di(const Rational& q) {  // outward bounds of q
  // Numerator and denominator exact as doubles: one correctly rounded division, so q
  // lies within one ulp of the quotient. First for one-limb numbers, read inline (GMP's
  // inline mpz_size / mpz_getlimbn: the certificates' short numbers, no call into GMP).
  const mpz_srcptr num = q.get_num_mpz_t(), den = q.get_den_mpz_t();
  constexpr mp_limb_t k53 = mp_limb_t(1) << 53;
  if (mpz_size(num) <= 1 && mpz_size(den) == 1 && mpz_getlimbn(num, 0) <= k53 && mpz_getlimbn(den, 0) <= k53) {
    const double x = double(mpz_getlimbn(num, 0)) / double(mpz_getlimbn(den, 0));
    return mpz_sgn(num) < 0 ? DI{dn(-x), up(-x)} : DI{dn(x), up(x)};
  }
  if (mpz_sizeinbase(num, 2) <= 53 && mpz_sizeinbase(den, 2) <= 53) {
    const double x = mpz_get_d(q.get_num_mpz_t()) / mpz_get_d(q.get_den_mpz_t());
    return {dn(x), up(x)};
  }
  mpfr_t f;  // otherwise exactly rounded through MPFR
  mpfr_init2(f, 53);
  mpfr_set_q(f, q.get_mpq_t(), MPFR_RNDD);
  double lo = mpfr_get_d(f, MPFR_RNDD);
  mpfr_set_q(f, q.get_mpq_t(), MPFR_RNDU);
  double hi = mpfr_get_d(f, MPFR_RNDU);
  mpfr_clear(f);
  return {lo, hi};
}
// Endpoints satisfy lo < +inf and hi > -inf, so sums never form inf - inf.
inline DI operator+(DI a, DI b) { return {dn(a.lo + b.lo), up(a.hi + b.hi)}; }
inline DI operator-(DI a, DI b) { return {dn(a.lo - b.hi), up(a.hi - b.lo)}; }
inline DI operator-(DI a) { return {-a.hi, -a.lo}; }
// The product's bounds are the smallest and largest of the four endpoint products. With
// finite endpoints (no 0 * inf) the signs say which those are, and rounding is monotone, so
// the two products chosen are the same doubles as the minimum and maximum of all four.
inline DI operator*(DI a, DI b) {
  constexpr double kMax = std::numeric_limits<double>::max();
  if (a.lo >= -kMax && a.hi <= kMax && b.lo >= -kMax && b.hi <= kMax) {
    double lo, hi;
    if (a.lo >= 0) {
      if (b.lo >= 0) lo = a.lo * b.lo, hi = a.hi * b.hi;
      else if (b.hi <= 0) lo = a.hi * b.lo, hi = a.lo * b.hi;
      else lo = a.hi * b.lo, hi = a.hi * b.hi;
    } else if (a.hi <= 0) {
      if (b.lo >= 0) lo = a.lo * b.hi, hi = a.hi * b.lo;
      else if (b.hi <= 0) lo = a.hi * b.hi, hi = a.lo * b.lo;
      else lo = a.lo * b.hi, hi = a.lo * b.lo;
    } else {
      if (b.lo >= 0) lo = a.lo * b.hi, hi = a.hi * b.hi;
      else if (b.hi <= 0) lo = a.hi * b.lo, hi = a.lo * b.lo;
      else lo = std::min(a.lo * b.hi, a.hi * b.lo), hi = std::max(a.lo * b.lo, a.hi * b.hi);
    }
    return {dn(lo), up(hi)};
  }
  const double p[4] = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
  double lo = p[0], hi = p[0];
  for (double x : p) {
    if (std::isnan(x)) return {-kInf, kInf};  // 0 * inf
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  return {dn(lo), up(hi)};
}
inline DI operator/(DI a, DI b) {  // only positive divisors occur (edge lengths)
  if (!(b.lo > 0)) return {-kInf, kInf};
  const double p[4] = {a.lo / b.lo, a.lo / b.hi, a.hi / b.lo, a.hi / b.hi};
  double lo = p[0], hi = p[0];
  for (double x : p) {
    if (std::isnan(x)) return {-kInf, kInf};
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  return {dn(lo), up(hi)};
}
inline DI sqrt(DI a) { return {dn(std::sqrt(std::max(a.lo, 0.0))), up(std::sqrt(a.hi))}; }
inline DI max(DI a, DI b) { return {std::max(a.lo, b.lo), std::max(a.hi, b.hi)}; }
inline DI min(DI a, DI b) { return {std::min(a.lo, b.lo), std::min(a.hi, b.hi)}; }

// The upper ends of the double intervals d . w_u = (d[0] * w_u[0] + d[1] * w_u[1]) + d[2] *
// w_u[2] for many w_u, bit for bit as operator* and operator+ give them, but without their
// sign branches (unpredictable where the w_u's signs vary) and vectorized (AVX2 where the
// CPU has it): a product's upper end is its largest endpoint product, which operator*
// picks by the signs (rounding is monotone: the same double). The certificate checker's
// direction table (certify/src/frontier.cpp) is its user.
class DIDotColumns {
 public:
  explicit DIDotColumns(const std::vector<std::array<DI, 3>>& w);
  // out[u] = upper end of d . w_u; false (out untouched) when an endpoint of d or of some
  // w_u is beyond kBound in magnitude (then use the operators: they handle overflow and inf).
  bool upper(const std::array<DI, 3>& d, double* out) const;
  static constexpr double kBound = 0x1p400;  // no product or sum of three overflows

 private:
  std::array<std::vector<double>, 6> c_;  // c_[2m], c_[2m + 1]: the w_u's lower, upper ends of component m
  bool bounded_ = true;
};

// certain signs (false when undecided)
inline bool lt0(const DI& x) { return x.hi < 0; }
inline bool le0(const DI& x) { return x.hi <= 0; }
inline bool gt0(const DI& x) { return x.lo > 0; }
inline bool ge0(const DI& x) { return x.lo >= 0; }

}  // namespace grasp
