// Rigorous enclosures: a thin RAII wrapper around MPFI (interval arithmetic on
// MPFR numbers with outward rounding). Every operation returns an interval that
// contains the exact result. Precision is in bits, per value; a binary operation
// computes at the larger precision of its operands.
#pragma once

#include <mpfi.h>

#include <string>

#include "grasp/number.hpp"

namespace grasp {

constexpr unsigned long kDefaultPrecision = 128;  // bits

class Interval {
 public:
  explicit Interval(unsigned long prec = kDefaultPrecision);
  Interval(const Rational& q, unsigned long prec);
  Interval(long v, unsigned long prec);
  Interval(const Interval& o);
  Interval(Interval&& o) noexcept;
  Interval& operator=(const Interval& o);
  Interval& operator=(Interval&& o) noexcept;
  ~Interval();

  unsigned long precision() const;
  double lower() const;  // rounded down: lower() <= every member
  double upper() const;  // rounded up: upper() >= every member
  double mid() const;    // a double near the midpoint (a float, not a bound)
  bool positive() const;  // every member > 0
  bool negative() const;  // every member < 0
  bool contains_zero() const;
  bool contains(const Rational& q) const;
  // Relative width (hi-lo)/|mid|, a double upper bound; +inf when 0 is inside.
  double relative_width() const;
  // Decimal bounds with `digits` significant digits, rounded outward.
  std::string lower_string(int digits = 20) const;
  std::string upper_string(int digits = 20) const;
  // Exact rational bounds (MPFR numbers are dyadic rationals).
  Rational lower_rational() const;
  Rational upper_rational() const;

  Interval& operator+=(const Interval& o);  // at the larger precision of the two
  Interval& operator-=(const Interval& o);
  Interval& operator*=(const Interval& o);
  Interval& operator/=(const Interval& o);

  friend Interval operator+(Interval a, const Interval& b) { return a += b; }
  friend Interval operator-(Interval a, const Interval& b) { return a -= b; }
  friend Interval operator*(Interval a, const Interval& b) { return a *= b; }
  friend Interval operator/(Interval a, const Interval& b) { return a /= b; }
  Interval operator-() const;

  friend Interval sqrt(const Interval& a);
  friend Interval abs(const Interval& a);
  friend Interval min(const Interval& a, const Interval& b);  // encloses min over members
  friend Interval max(const Interval& a, const Interval& b);
  friend Interval hull(const Interval& a, const Interval& b);

  mpfi_srcptr raw() const { return v_; }
  mpfi_ptr raw() { return v_; }

 private:
  void widen_to(const Interval& o);  // raises the precision to o's when that is larger (exact)
  mpfi_t v_;
};

}  // namespace grasp
