// M_f, method discrete (paper §4): K equally spaced boundary points plus the
// vertices are the candidate finger positions; every edge quadruple whose normals
// positively span the force plane is tried with every placement (two fingers on
// one edge at distinct points), scored by fast_mf. The best placement is then
// evaluated exactly by the kernel.
#include <algorithm>
#include <cmath>

#include "complex/mf_data.hpp"
#include "optimize/fast_eval.hpp"
#include "optimize/internal.hpp"
#include "optimize/mf_common.hpp"

namespace grasp::optimizer {

namespace {

// May decide (floats, a note only): that the exact quality of the best discrete grasp
// differs from its float score enough to say so in the result's notes.
constexpr double kScoreNoteRelative = 1e-9;

// The paper's quick check: do the (distinct) edge normals positively span the plane?
bool normals_span(const complex::MfPolygon& M, const Assignment& A) {
  return complex::cheap_bound(M, A).force > 0;
}

}  // namespace

OptimizeResult optimize_mf_discrete(const Polygon& P, const OptimizeOptions& o) {
  Stopwatch sw;
  OptimizeResult r;
  const complex::MfPolygon M = complex::make_mf_polygon(P);
  const FastPolygon F(P);
  const std::size_t n = P.size();
  // candidate s per edge: the vertices (s = 0, 1) and the K points by arc length
  double per = 0;
  for (std::size_t j = 0; j < n; ++j) per += P.edge(j).L;
  std::vector<std::vector<double>> cand(n);
  double start = 0;
  for (std::size_t j = 0; j < n; ++j) {
    const double L = P.edge(j).L;
    cand[j].push_back(0.0);
    const int K = o.resolution;
    for (int k = 0; k < K; ++k) {
      const double pos = per * k / K;
      if (pos > start && pos < start + L) cand[j].push_back((pos - start) / L);
    }
    cand[j].push_back(1.0);
    start += L;
  }
  double best = 0;
  Assignment bestA;
  std::array<double, 4> bestS{};
  std::size_t evals = 0, pruned = 0;
  const auto all = all_assignments(n);
  for (const Assignment& A : all) {
    if (!normals_span(M, A)) {
      ++pruned;
      continue;
    }
    std::array<std::vector<W3>, 4> w;
    for (int j = 0; j < 4; ++j)
      for (double s : cand[A.edges[j]]) w[j].push_back(F.wrench(A.edges[j], s));
    std::array<W3, 4> g;
    std::array<std::size_t, 4> idx;
    for (idx[0] = 0; idx[0] < w[0].size(); ++idx[0]) {
      g[0] = w[0][idx[0]];
      for (idx[1] = (A.edges[1] == A.edges[0] ? idx[0] + 1 : 0); idx[1] < w[1].size(); ++idx[1]) {
        g[1] = w[1][idx[1]];
        for (idx[2] = (A.edges[2] == A.edges[1] ? idx[1] + 1 : 0); idx[2] < w[2].size(); ++idx[2]) {
          g[2] = w[2][idx[2]];
          for (idx[3] = (A.edges[3] == A.edges[2] ? idx[2] + 1 : 0); idx[3] < w[3].size(); ++idx[3]) {
            g[3] = w[3][idx[3]];
            ++evals;
            const double q = fast_mf(g, F.adversary);
            if (q > best) {
              best = q;
              bestA = A;
              for (int j = 0; j < 4; ++j) bestS[j] = cand[A.edges[j]][idx[j]];
            }
          }
        }
      }
    }
  }
  r.assignments = all.size();
  r.pruned = pruned;
  r.evaluations = evals;
  if (best > 0) {
    r.fingers = fingers_from(bestA, bestS);
  } else {
    r.fingers = fingers_from(all.front(), std::array<double, 4>{0, 0, 0, 0});
  }
  finish_result(P, o, r);
  if (best > 0 && r.value < best * (1 - kScoreNoteRelative))
    r.notes.push_back("the exact quality of the best discrete grasp differs from its float score");
  r.notes.push_back("discrete: K = " + std::to_string(o.resolution) +
                    " boundary points plus the vertices; a lower bound on the optimum");
  r.seconds = sw.seconds();
  return r;
}

}  // namespace grasp::optimizer
