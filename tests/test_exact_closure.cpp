// Item 4 of issue 2: exact force closure where the floating-point test fails, and the
// det3_sign filter against exact arithmetic.
//
// Construction of near-degenerate grasps. Take a grasp, a finger j and a facet i != j.
// The row of finger j is r_j(s) = r_j(0) + s (0, 0, L_j^2), so every determinant that
// contains it is affine in s: (-1)^k det'_k(s) = d_k(0) + s beta_k with
// beta_k = d_k(1) - d_k(0) (the determinant not containing r_j, k = j, is constant).
// Solving d_i(s*) = 0 gives s* = -d_i(0) / beta_i, rational; keep 0 < s* < 1.
// For s = s* + e with e = +-10^-20:
//   a value vanishing at s* becomes d_k(s) = beta_k (s - s*) = beta_k e, of sign
//   sgn(beta_k) sgn(e) (beta_k != 0 is required);
//   a non-vanishing one, d_k(s) = d_k(s*) + e beta_k, keeps the sign of d_k(s*) because
//   |d_k(s*)| > 10^-20 |beta_k| (asserted for each case);
// the grasp is force closure iff the four resulting signs agree. Cases are kept when one
// of the two nudges is force closure; the vanishing signs flip with e, so exactly one is.
// Both nudged s round to the same double, so the naive double test gives the same answer
// for both and is wrong for exactly one of them.
// The determinants are taken with the torque origin (0, 0): a change of torque origin
// multiplies the rows by a shear of determinant 1, so they equal the kernel's det'.
#include <cmath>

#include "test_util.hpp"

namespace {

using namespace gt;
using grasp::Sign;

std::array<Row, 4> rows_at_origin(const Polygon& P, const Grasp& g) {
  std::array<Row, 4> r;
  for (int j = 0; j < 4; ++j) r[j] = indep_row(P.vertices(), g[j].edge, g[j].s, pt(0, 0));
  return r;
}

int sgn_of(const Rational& x) { return sgn(x); }

TEST(ExactClosure, NearDegenerateGraspsWhereDoublesFail) {
  const Rational eps(mpz_class(1), mpz_class("100000000000000000000"));  // 10^-20
  std::vector<std::vector<Point>> shapes{unit_square(), rect_2x1(),      triangle_345(),
                                         hexagon_345(), l_shape(),       quad_irrational(),
                                         pts({{0, 0}, {5, 1}, {6, 4}, {2, 6}, {-1, 3}})};
  std::mt19937 rng(2718);
  int pairs = 0, naive_wrong = 0, checked = 0;
  for (const auto& v : shapes) {
    Polygon P = Polygon::from_vertices(v);
    int here = 0;
    for (int attempt = 0; attempt < 4000 && here < 12; ++attempt) {
      Grasp g = random_grasp(rng, P.size());
      const int j = std::uniform_int_distribution<int>(0, 3)(rng);
      int i = std::uniform_int_distribution<int>(0, 2)(rng);
      if (i >= j) ++i;  // i != j
      Grasp g0 = g, g1 = g;
      g0[j].s = 0;
      g1[j].s = 1;
      const auto d0 = alt_dets(rows_at_origin(P, g0)), d1 = alt_dets(rows_at_origin(P, g1));
      std::array<Rational, 4> beta;
      for (int k = 0; k < 4; ++k) beta[k] = d1[k] - d0[k];
      EXPECT_EQ(beta[j], 0);  // the facet opposite finger j does not contain it
      if (beta[i] == 0) continue;
      const Rational s_star = -d0[i] / beta[i];
      if (s_star <= 0 || s_star >= 1) continue;
      std::array<Rational, 4> ds;
      for (int k = 0; k < 4; ++k) ds[k] = d0[k] + s_star * beta[k];
      ASSERT_EQ(ds[i], 0);
      // Other values may vanish at s* too (on the square, d_0 and d_2 are both M_1 + M_3);
      // each vanishing one must move with s (beta_k != 0), and the non-vanishing ones must
      // share one sign sigma, else no nudge can be force closure.
      int sigma = 0;
      bool usable = true;
      for (int k = 0; k < 4 && usable; ++k) {
        if (ds[k] == 0) {
          if (beta[k] == 0) usable = false;
        } else if (sigma == 0) {
          sigma = sgn_of(ds[k]);
        } else if (sgn_of(ds[k]) != sigma) {
          usable = false;
        }
      }
      if (!usable) continue;
      // Expected signs at s* + e: a vanishing d_k becomes beta_k e, the others keep their sign
      // (|d_k(s*)| > 10^-20 |beta_k| is asserted below).
      std::array<std::array<int, 4>, 2> expect_signs;
      std::array<bool, 2> expect_fc;
      for (int e = 0; e < 2; ++e) {
        const int se = e == 0 ? 1 : -1;
        for (int k = 0; k < 4; ++k) expect_signs[e][k] = ds[k] == 0 ? sgn_of(beta[k]) * se : sgn_of(ds[k]);
        expect_fc[e] = true;
        for (int k = 1; k < 4; ++k) expect_fc[e] = expect_fc[e] && expect_signs[e][k] == expect_signs[e][0];
      }
      if (!expect_fc[0] && !expect_fc[1]) continue;  // not near the closure boundary
      EXPECT_NE(expect_fc[0], expect_fc[1]);         // the vanishing signs flip with e
      // On the boundary itself: not force closure, the vanishing signs are 0.
      Grasp gb = g;
      gb[j].s = s_star;
      auto vb = grasp::force_closure(P, gb);
      EXPECT_FALSE(vb.force_closure);
      for (int k = 0; k < 4; ++k) EXPECT_EQ(grasp::to_int(vb.signs[k]), sgn_of(ds[k]));
      ++here;
      ++pairs;
      bool naive_answers[2];
      for (int e = 0; e < 2; ++e) {
        const int se = e == 0 ? 1 : -1;
        Grasp gn = g;
        gn[j].s = s_star + se * eps;
        ASSERT_GE(gn[j].s, 0);
        ASSERT_LE(gn[j].s, 1);
        for (int k = 0; k < 4; ++k) {
          if (ds[k] != 0) {
            ASSERT_GT(abs(ds[k]), eps * abs(beta[k]));
          }
        }
        const bool expected = expect_fc[e];
        auto verdict = grasp::force_closure(P, gn);
        ++checked;
        EXPECT_EQ(verdict.force_closure, expected);
        EXPECT_EQ(verdict.sigma, expected ? expect_signs[e][0] : 0);
        for (int k = 0; k < 4; ++k) EXPECT_EQ(grasp::to_int(verdict.signs[k]), expect_signs[e][k]);
        // evaluate_grasp uses the same exact predicate.
        EXPECT_EQ(grasp::evaluate_grasp(P, gn).closure.force_closure, expected);
        naive_answers[e] = grasp::force_closure_naive_double(P, gn);
        if (naive_answers[e] != expected) ++naive_wrong;
      }
      // The two nudged positions are the same double: the naive test cannot tell them apart.
      EXPECT_EQ(grasp::to_double(s_star + eps), grasp::to_double(s_star - eps));
      EXPECT_EQ(naive_answers[0], naive_answers[1]);
    }
    EXPECT_GE(here, 5) << "too few near-degenerate cases on a polygon with " << P.size() << " vertices";
  }
  RecordProperty("pairs", pairs);
  RecordProperty("naive_wrong", naive_wrong);
  EXPECT_GE(pairs, 30);
  // One of each pair is wrong in doubles: the naive test is shown wrong, the exact one never.
  EXPECT_GT(naive_wrong, 0);
  EXPECT_EQ(naive_wrong, pairs);
  EXPECT_EQ(checked, 2 * pairs);
}

// ---- det3_sign ---------------------------------------------------------------

Rational rand_q(std::mt19937& rng) {
  return q(std::uniform_int_distribution<long>(-20, 20)(rng), std::uniform_int_distribution<long>(1, 9)(rng));
}
Row rand_row(std::mt19937& rng) { return Row{rand_q(rng), rand_q(rng), rand_q(rng)}; }
Row scaled(const Row& r, const Rational& k) { return Row{r[0] * k, r[1] * k, r[2] * k}; }
int to_i(Sign s) { return grasp::to_int(s); }
Rational pow10(long e) {
  mpz_class p;
  mpz_ui_pow_ui(p.get_mpz_t(), 10, static_cast<unsigned long>(e < 0 ? -e : e));
  return e >= 0 ? Rational(p) : Rational(mpz_class(1), p);
}

TEST(ExactClosure, Det3SignMatchesExactOnRandomRows) {
  std::mt19937 rng(31);
  int filtered = 0, nonzero = 0;
  for (int k = 0; k < 3000; ++k) {
    Row a = rand_row(rng), b = rand_row(rng), c = rand_row(rng);
    const Rational d = det_sarrus(a, b, c);
    EXPECT_EQ(grasp::det3(a, b, c), d);
    bool f = false;
    EXPECT_EQ(to_i(grasp::det3_sign(a, b, c, &f)), sgn(d));
    if (d != 0) ++nonzero;
    if (f) {
      ++filtered;
      EXPECT_NE(d, 0);  // the filter never claims a sign for a zero determinant
    }
  }
  // Well-conditioned small rows: the filter decides (nearly) every non-zero case.
  EXPECT_GT(filtered, nonzero * 9 / 10);
}

// Exactly singular rows c = x a + y b: det = 0, the filter cannot decide and the exact
// fallback answers Zero.
TEST(ExactClosure, Det3SignSingularRowsFallBack) {
  std::mt19937 rng(37);
  for (int k = 0; k < 500; ++k) {
    Row a = rand_row(rng), b = rand_row(rng);
    Rational x = rand_q(rng), y = rand_q(rng);
    Row c{x * a[0] + y * b[0], x * a[1] + y * b[1], x * a[2] + y * b[2]};
    bool f = true;
    EXPECT_EQ(grasp::det3_sign(a, b, c, &f), Sign::Zero);
    EXPECT_FALSE(f);
  }
}

// Nearly singular rows c = a + b + (0, 0, delta): det(a, b, c) = det(a, b, delta e_z) =
// delta (a.x b.y - a.y b.x). With |delta| = 10^-30 the filter's interval (width ~ 1e-15)
// contains 0, so it must fall back; the double determinant loses delta entirely.
TEST(ExactClosure, Det3SignNearlySingularRows) {
  std::mt19937 rng(41);
  const Rational delta = pow10(-30);
  int double_wrong = 0, cases = 0;
  for (int k = 0; k < 500; ++k) {
    Row a = rand_row(rng), b = rand_row(rng);
    const Rational cof = a[0] * b[1] - a[1] * b[0];
    if (cof == 0) continue;
    const int sd = (k % 2) ? 1 : -1;
    Row c{a[0] + b[0], a[1] + b[1], a[2] + b[2] + sd * delta};
    bool f = true;
    const int expected = sgn(cof) * sd;
    EXPECT_EQ(to_i(grasp::det3_sign(a, b, c, &f)), expected);
    EXPECT_FALSE(f);
    ++cases;
    auto D = [](const Rational& x) { return x.get_d(); };
    double dd = D(a[0]) * (D(b[1]) * D(c[2]) - D(b[2]) * D(c[1])) - D(a[1]) * (D(b[0]) * D(c[2]) - D(b[2]) * D(c[0])) +
                D(a[2]) * (D(b[0]) * D(c[1]) - D(b[1]) * D(c[0]));
    if ((dd > 0 ? 1 : (dd < 0 ? -1 : 0)) != expected) ++double_wrong;
  }
  EXPECT_GT(cases, 400);
  EXPECT_GT(double_wrong, cases / 4);  // doubles get the sign wrong (or 0) often
}

// Huge and tiny magnitudes: scaling every row by k multiplies det by k^3, scaling one row
// by k multiplies it by k, so the sign is that of the unscaled determinant. Entries beyond
// the double range (10^+-400) cannot enter the filter at all, and entries of 10^-200 have
// products that underflow, so the interval contains 0: the filter must fall back. Entries
// of 10^150 overflow in the triple products: whatever the filter does, the sign must be right.
TEST(ExactClosure, Det3SignHugeAndTinyMagnitudes) {
  std::mt19937 rng(43);
  struct Scale {
    long all, first;  // powers of ten for every row, and extra for the first row
    bool must_fall_back;
  };
  const Scale scales[] = {{400, 0, true}, {-400, 0, true}, {-200, 0, true},  {0, 400, true},
                          {0, -400, true}, {150, 0, false}, {100, -250, false}, {300, 0, false}};
  for (const auto& sc : scales) {
    const Rational k = pow10(sc.all), k1 = pow10(sc.first);
    int fell_back = 0, decided = 0;
    for (int n = 0; n < 200; ++n) {
      Row a = rand_row(rng), b = rand_row(rng), c = rand_row(rng);
      const int expected = sgn(det_sarrus(a, b, c));
      Row A = scaled(scaled(a, k), k1), B = scaled(b, k), C = scaled(c, k);
      bool f = true;
      EXPECT_EQ(to_i(grasp::det3_sign(A, B, C, &f)), expected) << "scale 10^" << sc.all << ", 10^" << sc.first;
      if (sc.must_fall_back) {
        EXPECT_FALSE(f) << "scale 10^" << sc.all << ", 10^" << sc.first;
      }
      (f ? decided : fell_back)++;
    }
    RecordProperty("decided_at_10^" + std::to_string(sc.all) + "_" + std::to_string(sc.first), decided);
  }
}

}  // namespace
