// The M_f cell complex (issue 4): structure checks and the degenerate cases.
#include <gtest/gtest.h>

#include "complex/mf_data.hpp"
#include "grasp/mf.hpp"
#include "grasp/optimize.hpp"
#include "mf_test_polygons.hpp"

using namespace grasp;
using namespace grasp::complex;

namespace {

void check_complex(const MfPolygon& M, const CellComplex& X, const std::string& name) {
  ASSERT_FALSE(X.P_empty) << name;
  ASSERT_FALSE(X.cells.empty()) << name;
  // the cells tile P: a polyhedral complex whose support is a 4-ball
  EXPECT_EQ(X.euler, 1) << name;
  const AssignData<Rational> E = build_exact(M, X.A);
  for (std::size_t c = 0; c < X.cells.size(); ++c) {
    const Cell& C = X.cells[c];
    for (const auto& h : C.H) EXPECT_GT(h.f(C.interior), 0) << name << " cell " << c;
    // at the interior point each label is the unique maximiser of g_iv (up to sites with
    // the same function or the same weighted point)
    for (int i = 0; i < 4; ++i) {
      const Rational sg(facet_sign(X.sigma, i));
      const Rational gl = -sg * E.Kw[i][C.label[i]](C.interior);
      for (std::size_t v = 0; v < 2 * M.n; ++v) {
        const Rational gv = -sg * E.Kw[i][v](C.interior);
        if (E.Kw[i][v].c == E.Kw[i][C.label[i]].c) continue;
        EXPECT_LT(gv, gl) << name << " cell " << c << " facet " << i << " vertex " << v;
      }
    }
    for (std::size_t d : C.neighbours) {
      const auto& nb = X.cells[d].neighbours;
      EXPECT_TRUE(std::find(nb.begin(), nb.end(), c) != nb.end()) << name;
    }
  }
  for (const Face& F : X.faces) {
    EXPECT_GE(F.dim, 0);
    EXPECT_LE(F.dim, 3);
    if (F.dim == 3) {
      EXPECT_TRUE(F.cells.size() == 1 || F.cells.size() == 2) << name;
    }
  }
}

}  // namespace

TEST(MfComplexStructure, SquareAndRationalNormalPolygons) {
  for (const auto& [name, P] : mftest::rational_normal_polygons()) {
    const MfPolygon M = make_mf_polygon(P);
    int checked = 0;
    for (const Assignment& A : all_assignments(P.size())) {
      for (int sigma : {+1, -1}) {
        const CellComplex X = build_complex(M, A, sigma);
        if (X.P_empty) continue;
        check_complex(M, X, name);
        ++checked;
      }
      if (checked >= 6) break;
    }
    EXPECT_GT(checked, 0) << name;
  }
}

TEST(MfComplexStructure, StarPolygonSurrogate) {
  const Polygon P = grasp::testing::star_polygon(6, 1);
  const MfPolygon M = make_mf_polygon(P);
  const CellComplex X = build_complex(M, Assignment{{0, 2, 3, 5}}, +1);
  EXPECT_FALSE(X.exact);
  check_complex(M, X, "star6");
}

TEST(MfComplexDegenerate, EmptyComplexWithoutForceClosure) {
  // pentagon345, edges 0,1,3,4: unit normals (0,1), (-4/5,3/5), (4/5,-3/5), (1,0); the
  // second and third are opposite, so all four lie in a closed half-plane (angular gap
  // of exactly pi): no force closure, P is empty for both patterns, and the force-plane
  // bound is 0.
  const Polygon P = mftest::rational_normal_polygons()[2].poly;
  const MfPolygon M = make_mf_polygon(P);
  const Assignment A{{0, 1, 3, 4}};
  EXPECT_EQ(cheap_bound(M, A).force, 0.0);
  for (int sigma : {+1, -1}) {
    const CellComplex X = build_complex(M, A, sigma);
    EXPECT_TRUE(X.P_empty);
    EXPECT_TRUE(X.cells.empty());
    EXPECT_EQ(X.f[4], 0u);
  }
}

TEST(MfComplexDegenerate, EmptyPowerCellsAndTies) {
  const Polygon P = mftest::rational_normal_polygons()[2].poly;  // pentagon345
  const MfPolygon M = make_mf_polygon(P);
  {
    // Both ends of edge j give the site q_xy = -n_j with weights 1 + 2 C q_tau: for C != 0
    // the smaller weight is hidden (an empty power cell), exactly one per edge.
    const CellComplex X = build_complex(M, Assignment{{0, 1, 2, 4}}, +1);
    for (const auto& F : X.diagrams) {
      ASSERT_NE(F.C, 0);
      for (std::size_t j = 0; j < M.n; ++j) {
        const PowerSite &a = F.pd.sites[2 * j], &b = F.pd.sites[2 * j + 1];
        ASSERT_NE(a.weight, b.weight);
        EXPECT_NE(a.hidden, b.hidden);
        EXPECT_EQ(a.hidden, a.weight < b.weight);
      }
      EXPECT_GE(F.pd.hidden_count(), M.n);
    }
  }
  {
    // Edges 0,2,2,4: facet 0 has fingers 1, 2 on edge 2, so K_0 = (s_2 - s_1) V with a
    // constant V proportional to (1, -2) and C = 0 (K_z = L (N x N3) - L (N x N3) = 0).
    // Then both ends of every edge are the same weighted point (duplicates), and the
    // sites (0,-1) (edge 0) and (4/5,-3/5) (edge 1) tie for every s: V.q = 2 for both.
    const CellComplex X = build_complex(M, Assignment{{0, 2, 2, 4}}, -1);
    const FacetDiagram& F = X.diagrams[0];
    EXPECT_EQ(F.C, 0);
    for (std::size_t j = 0; j < M.n; ++j) EXPECT_EQ(F.pd.sites[2 * j + 1].duplicate_of, static_cast<long>(2 * j));
    EXPECT_EQ(F.same_as[2], 0);
    EXPECT_EQ(F.meets_P, (std::vector<std::size_t>{0}));
    EXPECT_EQ(X.euler, 1);
  }
}
