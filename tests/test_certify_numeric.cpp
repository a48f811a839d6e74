// The checker's double-interval filter (certify/src/numeric.hpp) encloses the exact
// results: against GMP rationals for + - * /, against MPFI for sqrt.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <random>
#include <vector>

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

// Issue 11 (sixth session): DI multiplication picks the two extreme endpoint products by
// the signs. It must give the same doubles as the minimum and maximum of all four, on
// every sign pattern, zeros of either sign, tiny, huge and infinite endpoints.
TEST(CertifyNumeric, Issue11ProductBySignsIsTheFourProductMinMax) {
  using grasp::dn;
  using grasp::kInf;
  using grasp::up;
  auto reference = [](DI a, DI b) {
    const double p[4] = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
    double lo = p[0], hi = p[0];
    for (double x : p) {
      if (std::isnan(x)) return DI{-kInf, kInf};
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
    return DI{dn(lo), up(hi)};
  };
  const double M = std::numeric_limits<double>::max(), t = std::numeric_limits<double>::denorm_min();
  const std::vector<double> special{0.0, -0.0, t, -t, 1e-300, -1e-300, 0.5, -0.5, 1, -1, 3, -7, 1e300, -1e300, M, -M, kInf, -kInf};
  std::mt19937 rng(1111);
  std::uniform_int_distribution<std::size_t> pick(0, special.size() - 1);
  std::uniform_real_distribution<double> u(-4, 4);
  std::bernoulli_distribution use_special(0.5);
  auto value = [&] { return use_special(rng) ? special[pick(rng)] : u(rng); };
  std::array<int, 9> patterns{};  // sign pattern of (a, b): below, straddling, above zero
  auto side = [](DI x) { return x.lo >= 0 ? 2 : x.hi <= 0 ? 0 : 1; };
  for (int i = 0; i < 200000; ++i) {
    double a0 = value(), a1 = value(), b0 = value(), b1 = value();
    if (a0 > a1) std::swap(a0, a1);
    if (b0 > b1) std::swap(b0, b1);
    const DI a{a0, a1}, b{b0, b1};
    if (a.lo == kInf || a.hi == -kInf || b.lo == kInf || b.hi == -kInf) continue;  // not a DI
    const DI p = a * b, q = reference(a, b);
    ASSERT_EQ(std::memcmp(&p, &q, sizeof p), 0) << "[" << a.lo << ", " << a.hi << "] * [" << b.lo << ", " << b.hi << "]: ["
                                                << p.lo << ", " << p.hi << "] vs [" << q.lo << ", " << q.hi << "]";
    ++patterns[3 * side(a) + side(b)];
  }
  for (int c : patterns) EXPECT_GT(c, 1000);
}

// Issue 11 (twelfth session): the direction table's branch-free upper ends of d . w_u
// (grasp::DIDotColumns, vectorized) are bit for bit those of operator* and operator+ on every
// sign pattern, zeros of either sign, tiny and denormal endpoints, point intervals; past
// kBound (or at inf) it declines, and the caller uses the operators.
TEST(CertifyNumeric, Issue11BranchFreeDotUpperEndsAreTheOperators) {
  const double t = std::numeric_limits<double>::denorm_min();
  const std::vector<double> special{0.0, -0.0, t, -t, 3 * t, 1e-310, -1e-310, 1e-300, -1e-300, 0.5, -0.5, 1, -1, 3, -7,
                                    0x1p399, -0x1p399};
  std::mt19937 rng(2026);
  std::uniform_int_distribution<std::size_t> pick(0, special.size() - 1);
  std::uniform_real_distribution<double> u(-4, 4);
  std::bernoulli_distribution use_special(0.4), point(0.2);
  auto value = [&] { return use_special(rng) ? special[pick(rng)] : u(rng); };
  auto interval = [&] {
    double a = value(), b = point(rng) ? a : value();
    if (a > b) std::swap(a, b);
    return DI{a, b};
  };
  std::size_t compared = 0, straddling = 0;
  for (int round = 0; round < 300; ++round) {
    std::vector<std::array<DI, 3>> w(1 + rng() % 37);  // lengths around the vector width
    for (auto& x : w) x = {interval(), interval(), interval()};
    const grasp::DIDotColumns cols(w);
    for (int r = 0; r < 20; ++r) {
      const std::array<DI, 3> d{interval(), interval(), interval()};
      std::vector<double> out(w.size(), 12345);
      ASSERT_TRUE(cols.upper(d, out.data()));
      for (std::size_t k = 0; k < w.size(); ++k) {
        const double ref = (d[0] * w[k][0] + d[1] * w[k][1] + d[2] * w[k][2]).hi;
        ASSERT_EQ(std::memcmp(&ref, &out[k], sizeof ref), 0) << round << " " << r << " " << k << ": " << out[k] << " vs " << ref;
        ++compared;
        straddling += d[0].lo < 0 && d[0].hi > 0;
      }
    }
  }
  EXPECT_GT(compared, 50000u);
  EXPECT_GT(straddling, 5000u);
  // beyond the bound, in d or in some w_u: declined, the output untouched
  const DI big{-0x1p401, 1}, inf{0, grasp::kInf};
  std::vector<double> out(2, 7);
  const grasp::DIDotColumns fine({{DI{1, 2}, DI{-1, 0}, DI{0, 0}}, {DI{0, 0}, DI{0, 0}, DI{3, 3}}});
  EXPECT_FALSE(fine.upper({big, DI{1, 1}, DI{1, 1}}, out.data()));
  EXPECT_FALSE(fine.upper({DI{1, 1}, DI{1, 1}, inf}, out.data()));
  EXPECT_TRUE(fine.upper({DI{1, 1}, DI{1, 1}, DI{1, 1}}, out.data()));
  // by hand: the products' upper ends up(0) = denorm_min, denorm_min and up(3); the sums
  // up(2 denorm_min) = 3 denorm_min, then up(3 denorm_min + up(3)) = up(up(3))
  EXPECT_EQ(out[1], grasp::up(grasp::up(3)));
  const grasp::DIDotColumns wide({{DI{1, 2}, big, DI{0, 0}}});
  out.assign(1, 7);
  EXPECT_FALSE(wide.upper({DI{1, 1}, DI{1, 1}, DI{1, 1}}, out.data()));
  EXPECT_EQ(out[0], 7);
}

// Issue 11: the facet algebra skips the entries its formulas make 0 (the M_p's have only a
// constant and an s_p term; facet i has no s_i; K_z is constant). Exactly (T = Rational, a
// polygon of rational edge lengths), at random parameters, every facet's det'_i(s) and
// K_i(s) are the determinant and cross products of the rows r_j = (N_j, m0_j + s_j L_j^2)
// computed here directly, so a wrongly skipped entry fails.
TEST(CertifyNumeric, Issue11SparseFacetAlgebraIsExact) {
  using grasp::Point;
  using R3 = std::array<Rational, 3>;
  const auto P = grasp::Polygon::from_vertices(
      {Point{Rational(0), Rational(0)}, Point{Rational(4), Rational(0)}, Point{Rational(8), Rational(3)},
       Point{Rational(0), Rational(3)}});
  const grasp::certify::Field<Rational> F(P, Rational(1, 7));
  auto cross = [](const R3& a, const R3& b) -> R3 {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  };
  std::mt19937 rng(11);
  for (const grasp::certify::Edges ed : {grasp::certify::Edges{0, 1, 2, 3}, {0, 0, 1, 2}, {1, 2, 3, 3}, {0, 1, 1, 3}}) {
    const auto fc = grasp::certify::facets(F, ed, true);
    for (int i = 0; i < 4; ++i) {  // the entries leaf_max skips
      EXPECT_EQ(fc.det[i][1 + i], 0);
      EXPECT_EQ(fc.K[i][0][1 + i], 0);
      EXPECT_EQ(fc.K[i][1][1 + i], 0);
      for (int t = 1; t < 5; ++t) EXPECT_EQ(fc.K[i][2][t], 0);
    }
    for (int trial = 0; trial < 20; ++trial) {
      std::array<Rational, 4> s;
      std::array<R3, 4> r;
      for (int j = 0; j < 4; ++j) {
        s[j] = Rational(long(rng() % 1001), 1000);
        s[j].canonicalize();
        const auto& e = F.e[ed[j]];
        r[j] = {e.nx, e.ny, e.m0 + s[j] * e.len2};
      }
      for (int i = 0; i < 4; ++i) {
        const int a = grasp::certify::kOthers[i][0], b = grasp::certify::kOthers[i][1], c = grasp::certify::kOthers[i][2];
        const R3 bc = cross(r[b], r[c]), ab = cross(r[a], r[b]), ca = cross(r[c], r[a]);
        EXPECT_EQ(grasp::certify::at(fc.det[i], s), r[a][0] * bc[0] + r[a][1] * bc[1] + r[a][2] * bc[2]) << i;
        for (int x = 0; x < 3; ++x) {
          const Rational k = F.e[ed[c]].L * ab[x] + F.e[ed[a]].L * bc[x] + F.e[ed[b]].L * ca[x];
          EXPECT_EQ(grasp::certify::at(fc.K[i][x], s), k) << i << " " << x;
        }
      }
    }
  }
}

// Fifteenth session: make_di reads one-limb numerators and denominators inline. Every path
// (one limb up to 2^53, past it, many limbs, negative, zero) gives the outward-rounded
// enclosure of the exact number, one ulp each side of the nearest double: checked exactly.
TEST(CertifyNumeric, Issue11MakeDiEnclosesOnEveryPath) {
  using grasp::Integer;
  const Integer p53 = Integer(1) << 53;
  std::vector<std::pair<Integer, Integer>> nd = {{0, 1}, {1, 1}, {-1, 1}, {9981, 10000}, {-9079, 10000}, {p53, 1}, {p53 + 1, 1},
                                                 {-p53, 3}, {-(p53 + 1), 3}, {1, p53}, {1, p53 + 1}, {p53 - 1, p53 + 1},
                                                 {Integer(1) << 64, 7}, {Integer(1) << 63, 1}, {3, Integer(1) << 200},
                                                 {Integer("123456789012345678901234567891"), Integer(1) << 70}};
  std::mt19937_64 rng(15);
  for (int t = 0; t < 20000; ++t) {
    const int bits = 1 + int(rng() % 70), dbits = 1 + int(rng() % 60);
    Integer n = Integer(rng() >> (64 - std::min(bits, 64))) << std::max(0, bits - 64), d = Integer(1 + (rng() >> (64 - dbits)));
    if (rng() % 2) n = -n;
    nd.push_back({n, d});
  }
  for (const auto& [n, d] : nd) {
    Rational q(n, d);
    q.canonicalize();
    const DI x = grasp::certify::make_di(q);
    ASSERT_TRUE(Rational(x.lo) <= q && q <= Rational(x.hi)) << q;
    // tight: the nearest double of q, widened by one ulp each side (at most 2 ulps apart)
    const double near = q.get_d();  // (truncates: within one ulp of q)
    EXPECT_LE(x.lo, near) << q;
    EXPECT_GE(x.hi, near) << q;
    EXPECT_LE(x.hi, std::nextafter(std::nextafter(std::nextafter(x.lo, grasp::kInf), grasp::kInf), grasp::kInf)) << q;
  }
}
