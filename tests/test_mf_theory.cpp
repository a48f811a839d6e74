// The paper's M_f theory, tested (issue 4): Theorems 5 and 6 at the optimum of
// every dataset polygon (and more), and the equal-ratio set of the §3 conjecture.
#include <gtest/gtest.h>

#include "grasp/mf.hpp"
#include "complex/small_lp.hpp"
#include "mf_test_polygons.hpp"
#include "optimize/mf_internal.hpp"

using namespace grasp;

TEST(MfTheory, Theorems5And6AtTheOptimum) {
  std::vector<mftest::Named> polys = mftest::dataset_polygons(30);
  for (auto& p : mftest::rational_normal_polygons()) polys.push_back(p);
  for (auto& p : mftest::star_polygons(15)) polys.push_back(p);
  OptimizeOptions o;
  o.metric = Metric::F;
  int interior = 0;
  for (const auto& [name, P] : polys) {
    const optimizer::MfGlobalDetail g = optimizer::mf_global_detail(P, o);
    const complex::MfPolygon M = complex::make_mf_polygon(P);
    optimizer::MfExact e = g.exact ? g.optimum : optimizer::mf_exact_optimum(M, g.candidates.front());
    ASSERT_TRUE(e.ok) << name;
    const optimizer::MfTheoryCheck t = optimizer::mf_theory_check(M, e);
    EXPECT_TRUE(t.theorem5_ok) << name << ": " << t.text;
    EXPECT_TRUE(t.theorem6_ok) << name << ": " << t.text;
    interior += t.interior;
    // the active facets are those whose ratio equals the optimum at the reported grasp
    if (g.exact) {
      const GraspQuality q = evaluate_grasp(P, g.result.fingers);
      for (int i = 0; i < 4; ++i) {
        if (!t.active_vertices[i].empty()) {
          EXPECT_LT(to_double(q.mf_facet_exact[i] - q.mf_exact), 1e-25) << name << " facet " << i;
        }
      }
    }
  }
  // a finding, not a theorem: so far every optimum lies on the boundary of P
  ::testing::Test::RecordProperty("interior_optima", interior);
}

namespace {

// checks with the kernel that the four facet ratios at s equal k
void expect_equal_ratios(const Polygon& P, const Assignment& A, const std::array<double, 4>& s, double k,
                         const std::string& what) {
  Grasp g;
  for (int j = 0; j < 4; ++j) g[j] = Finger{A.edges[j], Rational(std::min(1.0, std::max(0.0, s[j])))};
  const GraspQuality q = evaluate_grasp(P, g);
  ASSERT_TRUE(q.closure.force_closure) << what;
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(q.mf_facet[i].mid(), k, 1e-8 * (1 + k)) << what << " facet " << i;
}

}  // namespace

TEST(MfTheory, EqualRatioSetOfTheLShape) {
  // L-shape, edges 0,2,3,5, pattern -: the optimum (7 - sqrt 41)/2 lies on the set; the
  // set branches at k = 1/7 (three arcs meet) and has a two-dimensional piece (two
  // pairs of opposite normals).
  const Polygon P = mftest::rational_normal_polygons()[3].poly;
  const complex::MfPolygon M = complex::make_mf_polygon(P);
  const Assignment A{{0, 2, 3, 5}};
  const complex::CellComplex X = complex::build_complex(M, A, -1);
  const complex::Curve C = complex::trace_equal_ratio_set(M, X, 12, 0.3);
  EXPECT_NEAR(C.k_max, (7 - std::sqrt(41.0)) / 2, 1e-14);
  EXPECT_EQ(C.components, 1);
  EXPECT_EQ(C.branch_points, 1);
  bool seven = false;
  for (const auto& a : C.arcs) {
    seven = seven || std::fabs(a.hi - 1.0 / 7) < 1e-15;
    for (const auto& smp : a.samples)
      if (smp[0] > 1e-6) expect_equal_ratios(P, A, {smp[1], smp[2], smp[3], smp[4]}, smp[0], "L arc");
  }
  EXPECT_TRUE(seven);
  // the two-dimensional piece: two exact points with equal ratios at the same rational k
  const complex::DegenerateCell* piece = nullptr;
  for (const auto& d : C.degenerate_cells)
    if (d.meets_cell) piece = &d;
  ASSERT_NE(piece, nullptr);
  const complex::Cell& cell = X.cells[piece->cell];
  const Rational k(1, 20);
  const auto E = complex::build_exact(M, A);
  std::vector<complex::Aff<Rational>> eq;
  for (int i = 0; i < 4; ++i)
    eq.push_back((E.det[i] + E.Kw[i][cell.label[i]] * k) * Rational(complex::facet_sign(-1, i)));
  std::vector<complex::Aff<Rational>> rows;
  for (const auto& h : cell.H) rows.push_back(h.f);
  for (const auto& e : eq) {  // equalities as two rows each: z* = 0 iff the slice meets the cell
    rows.push_back(e);
    rows.push_back(-e);
  }
  const std::array<Rational, 4> lo{0, 0, 0, 0}, hi{1, 1, 1, 1};
  std::vector<std::array<Rational, 4>> found;
  auto lp0 = complex::SmallLp<Rational>::solve(rows, lo, hi, {0, 0, 0, 0});
  ASSERT_TRUE(lp0.status == complex::LpStatus::Optimal && lp0.z == 0);
  found.push_back(lp0.s);
  for (int j = 0; j < 4 && found.size() < 2; ++j)
    for (int dir : {+1, -1}) {
      // another point of the slice, away from the first in s_j
      std::array<Rational, 4> l2 = lo, h2 = hi;
      if (dir > 0)
        l2[j] = found[0][j] + Rational(1, 1000);
      else
        h2[j] = found[0][j] - Rational(1, 1000);
      if (l2[j] > h2[j]) continue;
      auto lp = complex::SmallLp<Rational>::solve(rows, l2, h2, {0, 0, 0, 0});
      if (lp.status == complex::LpStatus::Optimal && lp.z == 0) {
        found.push_back(lp.s);
        break;
      }
    }
  ASSERT_EQ(found.size(), 2u);
  EXPECT_NE(found[0], found[1]);
  for (const auto& s : found) {
    Grasp g;
    for (int j = 0; j < 4; ++j) g[j] = Finger{A.edges[j], s[j]};
    const GraspQuality q = evaluate_grasp(P, g);
    ASSERT_TRUE(q.exact && q.closure.force_closure);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(q.mf_facet_exact[i], k);
  }
}

TEST(MfTheory, EqualRatioSetOfAStarPolygon) {
  // generic polygon: a rational arc and a constant-k segment, one curve from the
  // boundary of P to the boundary of P
  const Polygon P = grasp::testing::star_polygon(6, 1);
  const complex::MfPolygon M = complex::make_mf_polygon(P);
  const Assignment A{{0, 2, 3, 5}};
  const complex::CellComplex X = complex::build_complex(M, A, +1);
  const complex::Curve C = complex::trace_equal_ratio_set(M, X, 8, 0.3);
  EXPECT_EQ(C.components, 1);
  EXPECT_EQ(C.branch_points, 0);
  EXPECT_EQ(C.loose_ends, 2);
  bool segment = false;
  for (const auto& a : C.arcs) {
    segment = segment || a.constant_k;
    for (const auto& smp : a.samples) expect_equal_ratios(P, A, {smp[1], smp[2], smp[3], smp[4]}, smp[0], "star6");
  }
  EXPECT_TRUE(segment);
  for (const auto& d : C.degenerate_cells) EXPECT_FALSE(d.meets_cell);
}
