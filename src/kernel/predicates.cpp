// The exact sign of a 3x3 rational determinant: a float interval filter with
// certified outward rounding (CGAL::Interval_nt), then exact GMP arithmetic.
#include <CGAL/Interval_nt.h>

#include <cmath>

#include "grasp/grasp.hpp"

namespace grasp {

namespace {

using I = CGAL::Interval_nt<false>;

// An interval of doubles containing q. mpq_get_d truncates toward zero, so q lies
// between d and the next double away from zero. Returns false when q does not fit.
bool to_interval(const Rational& q, I* out) {
  double d = mpq_get_d(q.get_mpq_t());
  if (!std::isfinite(d)) return false;
  int s = sgn(q);
  if (s == 0) {
    *out = I(0.0);
    return true;
  }
  double e = std::nextafter(d, s > 0 ? HUGE_VAL : -HUGE_VAL);
  if (!std::isfinite(e)) return false;
  *out = s > 0 ? I(d, e) : I(e, d);
  return true;
}

}  // namespace

Rational det3(const Row& a, const Row& b, const Row& c) {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
         a[2] * (b[0] * c[1] - b[1] * c[0]);
}

Sign det3_sign(const Row& a, const Row& b, const Row& c, bool* filtered) {
  I m[3][3];
  bool ok = true;
  const Row* rows[3] = {&a, &b, &c};
  for (int i = 0; i < 3 && ok; ++i)  // conversions in the default rounding mode
    for (int j = 0; j < 3 && ok; ++j) ok = to_interval((*rows[i])[j], &m[i][j]);
  if (ok) {
    int s = 0;
    {
      CGAL::Protect_FPU_rounding<true> guard;  // round upward while the filter runs
      I d = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
            m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
            m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
      s = d.inf() > 0 ? 1 : (d.sup() < 0 ? -1 : 0);
    }
    if (s != 0) {
      if (filtered) *filtered = true;
      return s > 0 ? Sign::Positive : Sign::Negative;
    }
  }
  if (filtered) *filtered = false;
  int s = sgn(det3(a, b, c));
  return s > 0 ? Sign::Positive : (s < 0 ? Sign::Negative : Sign::Zero);
}

}  // namespace grasp
