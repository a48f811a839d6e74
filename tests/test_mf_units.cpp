// Units of the M_f machinery: the small LP, polynomials and algebraic numbers,
// power diagrams. Expected values derived by hand in the comments.
#include <gtest/gtest.h>

#include <random>

#include "grasp/mf.hpp"
#include "complex/small_lp.hpp"
#include "grasp/algebraic.hpp"

using namespace grasp;
using namespace grasp::complex;

TEST(MfSmallLp, TentOptimumExact) {
  // max z: z <= s0, z <= 1 - s0, z <= 2 s1 + 1/4 -> z* = 1/2 at s0 = 1/2 (the third row allows it for s1 >= 1/8)
  std::vector<Aff<Rational>> rows{Aff<Rational>::variable(0, Rational(1), Rational(0)),
                                  Aff<Rational>::variable(0, Rational(-1), Rational(1)),
                                  Aff<Rational>::variable(1, Rational(2), Rational(1, 4))};
  const std::array<Rational, 4> lo{0, 0, 0, 0}, hi{1, 1, 1, 1};
  auto r = SmallLp<Rational>::solve(rows, lo, hi, {1, 1, 1, 1});
  ASSERT_EQ(r.status, LpStatus::Optimal);
  EXPECT_EQ(r.z, Rational(1, 2));
  EXPECT_EQ(r.s[0], Rational(1, 2));
  // the duals are Farkas weights: sum over rows = 1, and sum y_r f_r has max z* over the box
  Aff<Rational> g;
  Rational sum = 0;
  for (int c = 0; c < 5; ++c)
    if (r.basis[c] < 3) {
      EXPECT_GE(r.y[c], 0);
      g += rows[r.basis[c]] * r.y[c];
      sum += r.y[c];
    }
  EXPECT_EQ(sum, 1);
  EXPECT_EQ(g.max_over_box(lo, hi), Rational(1, 2));
}

TEST(MfSmallLp, InfeasibleLevelGivesNegativeOptimum) {
  // z <= s0 - 1 and z <= -s0: best is s0 = 1/2, z = -1/2
  std::vector<Aff<double>> rows{Aff<double>::variable(0, 1, -1), Aff<double>::variable(0, -1, 0)};
  auto r = SmallLp<double>::solve(rows, {0, 0, 0, 0}, {1, 1, 1, 1}, {0, 0, 0, 0});
  ASSERT_EQ(r.status, LpStatus::Optimal);
  EXPECT_NEAR(r.z, -0.5, 1e-15);
}

TEST(MfPoly, RootsAndSigns) {
  // x^2 - 2: roots -sqrt 2, sqrt 2
  Poly p({Rational(-2), Rational(0), Rational(1)});
  auto roots = real_roots(p);
  ASSERT_EQ(roots.size(), 2u);
  EXPECT_NEAR(roots[1].to_double(), std::sqrt(2.0), 1e-15);
  // sign of x - 3/2 at sqrt 2 is negative, of x - 7/5 positive
  EXPECT_EQ(roots[1].sign_at(Poly({Rational(-3, 2), Rational(1)})), -1);
  EXPECT_EQ(roots[1].sign_at(Poly({Rational(-7, 5), Rational(1)})), 1);
  // (x^2 - 2) vanishes at sqrt 2, as does (x^2 - 2)(x + 5)
  EXPECT_EQ(roots[1].sign_at(p * Poly({Rational(5), Rational(1)})), 0);
  // equality through different polynomials: sqrt 2 from x^4 - 4 (= (x^2-2)(x^2+2))
  auto r2 = real_roots(Poly({Rational(-4), 0, 0, 0, Rational(1)}));
  ASSERT_EQ(r2.size(), 2u);
  EXPECT_EQ(compare(roots[1], r2[1]), 0);
  EXPECT_EQ(compare(roots[0], r2[1]), -1);
  // a rational root is recognised: 6x^2 - x - 1 = (3x + 1)(2x - 1)
  auto r3 = real_roots(Poly({Rational(-1), Rational(-1), Rational(6)}));
  ASSERT_EQ(r3.size(), 2u);
  Algebraic half = r3[1];
  EXPECT_TRUE(half.detect_rational());
  EXPECT_EQ(half.value, Rational(1, 2));
}

// Issue 10's campaign (eleventh session): a root just above a rational root that ends an
// interval of the bisection, or just below one that ends it, was lost. The bisection of
// (-B, B] splits at 0; for x (x - 1/4)(x + 300) (B = 300.75) the half (0, B] holds 1/4 and
// starts at the root 0, whose open end was moved up by B / 1024 = 0.29, past 1/4; for
// x (x + 1/10)(x - 300) the half (-B, 0] ends at the root 0 and the rest of it was cut to
// (-B, -B / 1024], without -1/10. Each root must be found, with an interval that holds it.
TEST(MfPoly, Issue10RootsNextToARationalRootAreKept) {
  const std::vector<std::vector<Rational>> cases = {{Rational(-300), Rational(0), Rational(1, 4)},
                                                    {Rational(-1, 10), Rational(0), Rational(300)},
                                                    {Rational(-1, 100000), Rational(0), Rational(1, 100000)}};
  for (const auto& want : cases) {
    Poly p({Rational(1)});
    for (const Rational& r : want) p = p * Poly({-r, Rational(1)});
    const std::vector<Algebraic> roots = real_roots(p);
    ASSERT_EQ(roots.size(), want.size());
    for (std::size_t i = 0; i < want.size(); ++i) {
      Algebraic r = roots[i];
      r.refine(Rational(1, 1000000000));
      EXPECT_TRUE(r.is_rational ? r.value == want[i] : (r.lo < want[i] && want[i] < r.hi))
          << "root " << i << " of " << want.size() << ": [" << r.lo << ", " << r.hi << "], want " << want[i];
      EXPECT_EQ(r.sign_at(Poly({-want[i], Rational(1)})), 0) << i;
    }
  }
}

TEST(MfPoly, SimplestRationalAndInterpolation) {
  EXPECT_EQ(simplest_rational(Rational(3, 10), Rational(4, 10)), Rational(1, 3));
  EXPECT_EQ(simplest_rational(Rational(-7, 3), Rational(-2)), Rational(-2));
  // through (0, 1), (1, 2), (2, 5): x^2 + 1
  Poly q = interpolate({0, 1, 2}, {1, 2, 5});
  EXPECT_EQ(q, Poly({Rational(1), Rational(0), Rational(1)}));
}

// Fifteenth session: simplest_rational walks the shared continued fraction on integers.
// Against two independent methods: the smallest denominator found by counting (small
// answers), and the recursive form on rationals it replaced (128-bit ends, as the M_f data
// and the exact M_w finish use it). Hand values first.
namespace {
Rational simplest_by_recursion(const Rational& a, const Rational& b) {  // the former code
  if (a <= 0 && b >= 0) return Rational(0);
  if (b < 0) return -simplest_by_recursion(-b, -a);
  Integer fa;
  mpz_fdiv_q(fa.get_mpz_t(), a.get_num_mpz_t(), a.get_den_mpz_t());
  if (Rational(fa) == a) return a;
  if (Rational(fa + 1) <= b) return Rational(fa + 1);
  const Rational k(fa);
  return k + 1 / simplest_by_recursion(1 / (b - k), 1 / (a - k));
}
Rational simplest_by_counting(const Rational& a, const Rational& b) {  // 0 < a <= b
  for (long q = 1;; ++q) {
    Integer p;
    const Rational aq = a * q;
    mpz_cdiv_q(p.get_mpz_t(), aq.get_num_mpz_t(), aq.get_den_mpz_t());  // ceil(a q)
    if (Rational(p) <= b * q) {
      Rational r(p, q);
      r.canonicalize();
      return r;
    }
  }
}
}  // namespace

TEST(MfPoly, Issue11SimplestRationalByIntegerContinuedFraction) {
  EXPECT_EQ(simplest_rational(Rational(3, 10), Rational(4, 10)), Rational(1, 3));
  EXPECT_EQ(simplest_rational(Rational(1, 3), Rational(1, 3)), Rational(1, 3));
  EXPECT_EQ(simplest_rational(Rational(31, 10), Rational(32, 10)), Rational(16, 5));  // 3.2 = [3; 5]
  EXPECT_EQ(simplest_rational(Rational(7, 2), Rational(4)), Rational(4));  // an integer end
  EXPECT_EQ(simplest_rational(Rational(-1, 2), Rational(1, 3)), Rational(0));
  EXPECT_EQ(simplest_rational(Rational(-22, 7), Rational(-3)), Rational(-3));
  EXPECT_EQ(simplest_rational(Rational(314, 100), Rational(3143, 1000)), Rational(22, 7));  // 22/7 = 3.1428...
  EXPECT_EQ(simplest_rational(Rational(314, 100), Rational(3142, 1000)), Rational(157, 50));  // (22/7 is outside)
  std::mt19937_64 rng(15);
  for (int t = 0; t < 4000; ++t) {
    const long d1 = 1 + long(rng() % 5000), d2 = 1 + long(rng() % 5000);
    Rational a(long(rng() % 20000) - 10000, d1), b(long(rng() % 20000) - 10000, d2);
    a.canonicalize(), b.canonicalize();
    if (a > b) std::swap(a, b);
    const Rational s = simplest_rational(a, b);
    EXPECT_EQ(s, simplest_by_recursion(a, b)) << a << " " << b;
    Rational reduced = s;
    reduced.canonicalize();
    EXPECT_TRUE(s.get_num() == reduced.get_num() && s.get_den() == reduced.get_den()) << s;  // in lowest terms
    if (a > 0) {
      EXPECT_EQ(s, simplest_by_counting(a, b)) << a << " " << b;
    }
    EXPECT_TRUE(a <= s && s <= b) << a << " " << s << " " << b;
  }
  gmp_randclass big(gmp_randinit_default);
  big.seed(15);
  for (int t = 0; t < 300; ++t) {  // 128-bit ends a relative 2^-50 apart
    const Integer x = big.get_z_bits(128), w = big.get_z_bits(78);
    const Rational lo(x + 1, Integer(1) << 127), hi(x + 1 + w, Integer(1) << 127);
    Rational l = lo, h = hi;
    l.canonicalize(), h.canonicalize();
    EXPECT_EQ(simplest_rational(l, h), simplest_by_recursion(l, h)) << l << " " << h;
    EXPECT_EQ(simplest_rational(-h, -l), -simplest_by_recursion(l, h));
  }
}

TEST(MfPowerDiagram, HiddenAndDuplicateSites) {
  // sites (0,0) w 0, (1,0) w 0, (1/2,0) w -1: the middle one's power |x - m|^2 + 1
  // exceeds min(|x|^2, |x - e1|^2) everywhere (at x = (1/2, y): y^2 + 1 > y^2 + 1/4),
  // so its cell is empty; (0,1) w 0 makes the triangulation 2-D; a copy of (1,0)
  // with weight 0 is a duplicate.
  std::vector<std::array<Rational, 3>> s{{0, 0, 0}, {1, 0, 0}, {Rational(1, 2), 0, -1}, {0, 1, 0}, {1, 0, 0}};
  PowerDiagram D = build_power_diagram(s);
  EXPECT_EQ(D.dimension, 2);
  EXPECT_FALSE(D.sites[0].hidden);
  EXPECT_TRUE(D.sites[2].hidden);
  EXPECT_EQ(D.sites[4].duplicate_of, 1);
  // the three visible sites are pairwise neighbours
  EXPECT_EQ(D.sites[0].neighbours, (std::vector<std::size_t>{1, 3}));
  EXPECT_EQ(D.hidden_count(), 2u);
}
