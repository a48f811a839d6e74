// The checker's double-interval filter (certify/src/numeric.hpp) encloses the exact
// results: against GMP rationals for + - * /, against MPFI for sqrt.
#include <gtest/gtest.h>

#include <random>

#include "../certify/src/numeric.hpp"

using grasp::Rational;
using grasp::certify::DI;

namespace {
bool contains(const DI& x, const Rational& q) {
  return grasp::certify::make_di(q).lo >= x.lo && grasp::certify::make_di(q).hi <= x.hi;
}
Rational random_rational(std::mt19937_64& rng) {
  std::uniform_int_distribution<long> num(-1000000007L, 1000000007L), den(1, 999983L), ex(-40, 40);
  Rational q(num(rng), den(rng));
  const long e = ex(rng);
  if (e > 0) {
    mpq_mul_2exp(q.get_mpq_t(), q.get_mpq_t(), e);
  } else {
    mpq_div_2exp(q.get_mpq_t(), q.get_mpq_t(), -e);
  }
  return q;
}
}  // namespace

TEST(CertifyNumeric, DoubleIntervalsEncloseExactResults) {
  std::mt19937_64 rng(42);
  using grasp::certify::make_di;
  for (int t = 0; t < 20000; ++t) {
    const Rational a = random_rational(rng), b = random_rational(rng);
    const DI x = make_di(a), y = make_di(b);
    ASSERT_TRUE(contains(x, a));
    ASSERT_TRUE(contains(x + y, Rational(a + b)));
    ASSERT_TRUE(contains(x - y, Rational(a - b)));
    ASSERT_TRUE(contains(x * y, Rational(a * b)));
    ASSERT_TRUE(contains(-x, Rational(-a)));
    if (b > 0) {
      ASSERT_TRUE(contains(x / y, Rational(a / b)));
    }
    const Rational c = abs(a);
    const DI r = sqrt(make_di(c));
    const grasp::Interval e = sqrt(grasp::Interval(c, 256));
    ASSERT_LE(r.lo, e.lower());
    ASSERT_GE(r.hi, e.upper());
  }
}

TEST(CertifyNumeric, OutwardStepsAndOverflow) {
  using grasp::certify::dn;
  using grasp::certify::up;
  const double inf = grasp::certify::kInf, tiny = std::numeric_limits<double>::denorm_min();
  for (double x : {0.0, -0.0, 1.0, -1.0, tiny, -tiny, 1e308, -1e308, DBL_MAX, -DBL_MAX, 3.5e-310, -inf}) {
    EXPECT_EQ(up(x), std::nextafter(x, inf)) << x;
    EXPECT_EQ(dn(-x), std::nextafter(-x, -inf)) << x;
  }
  EXPECT_EQ(up(inf), inf);
  EXPECT_EQ(dn(-inf), -inf);
  const DI big = grasp::certify::make_di(Rational(mpz_class("1" + std::string(400, '0'))));
  EXPECT_EQ(big.hi, inf);
  const DI p = big * big;  // stays a valid (if useless) enclosure
  EXPECT_GE(p.lo, DBL_MAX);
  EXPECT_FALSE(grasp::certify::lt0(p - p));
  EXPECT_FALSE(grasp::certify::ge0(p - p));
  const DI z{0, 0};
  EXPECT_FALSE(grasp::certify::lt0(z * p));  // 0 * inf: the whole line
  EXPECT_FALSE(grasp::certify::ge0(z * p));
}
