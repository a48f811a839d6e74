// M_f, method complex: the optimum found a second way, through the cell complex C
// of each assignment and pattern (paper §3): in a cell with labels (q_0..q_3),
// M_f = min_i A_i(s) / g_{i,q_i}(s), four linear-fractional functions; the cell's
// maximum is a small generalized linear-fractional program whose only other rows
// are the cell's walls. The optimum is the largest cell maximum.
//
// Pruning (valid upper bounds only): the branch and bound over arcs (arc_search.hpp)
// as in the global method; an assignment whose LP at the prune level is infeasible
// has no cell above it and is skipped without building its complex; a cell whose
// program cannot reach the level is skipped. On a rational-normal polygon the best cells are solved
// exactly (parametric.hpp on the cell's rows), which must give the same algebraic
// number as the global method.
#include <algorithm>
#include <atomic>

#include "grasp/mf.hpp"
#include "optimize/arc_search.hpp"
#include "optimize/fast_eval.hpp"
#include "optimize/internal.hpp"
#include "optimize/mf_common.hpp"
#include "optimize/mf_internal.hpp"

namespace grasp::optimizer {

namespace {

struct CellCand {
  Assignment A;
  int sigma = 0;
  std::array<std::size_t, 4> label{};
  double value = 0;
  std::array<double, 4> s{};
  std::array<int, 5> basis{};
};

std::vector<complex::HalfSpace> walls_of(const complex::Cell& c) {
  std::vector<complex::HalfSpace> walls;
  for (const auto& h : c.H)
    if (h.kind == complex::HKind::Wall) walls.push_back(h);
  return walls;
}

complex::Aff<double> to_d(const complex::Aff<Rational>& f) {
  complex::Aff<double> d;
  for (int k = 0; k < 5; ++k) d.c[k] = to_double(f.c[k]);
  return d;
}

// rows of a cell: the four ratio rows sgn_i (det_i + k Kw_{i,q_i}), then the walls
template <class Rows, class Conv>
void cell_rows(const complex::AssignData<Rational>& E, int sigma, const std::array<std::size_t, 4>& label,
               const std::vector<complex::HalfSpace>& walls, Rows& out, Conv conv) {
  out.clear();
  for (int i = 0; i < 4; ++i) {
    const Rational sg(complex::facet_sign(sigma, i));
    out.push_back({conv(E.det[i] * sg), conv(E.Kw[i][label[i]] * sg)});
  }
  for (const auto& w : walls) out.push_back({conv(w.f), conv(complex::Aff<Rational>())});
}

}  // namespace

OptimizeResult optimize_mf_complex(const Polygon& P, const OptimizeOptions& o) {
  Stopwatch sw;
  OptimizeResult r;
  const complex::MfPolygon M = complex::make_mf_polygon(P);
  const bool exact_mode = P.rational_normal();
  const double rel = o.rel_accuracy, tie = exact_mode ? kMfNearTie : 0.0;
  std::atomic<std::size_t> complexes{0}, cells{0};
  const complex::S4 center{0.5, 0.5, 0.5, 0.5};
  complex::ComplexOptions co;
  co.faces = false;
  // The leaf step: an LP at the prune level skips a pattern with no cell above it;
  // otherwise its complex is built and every cell's program is solved.
  const LeafFn leaf = [&](const Assignment& A, double level, std::vector<Finding>& out, LeafCounts& c) {
    thread_local complex::AssignData<double> D;  // reused per thread (see mf_global.cpp)
    complex::build_double(M, A, D);
    for (int sigma : complex::search_patterns(A)) {
      if (want_hint(c, level)) c.primal = std::max(c.primal, complex::mf_corner_best(D, sigma));
      ++c.solves;
      if (!complex::level_feasible(D, M, sigma, level, center).feasible) {
        ++c.refuted;
        continue;
      }
      const complex::CellComplex X = complex::build_complex(M, A, sigma, co);
      c.solves += X.lps;
      ++complexes;
      if (X.P_empty) continue;
      const complex::AssignData<Rational> E = complex::build_exact(M, A);
      double lvl = level;
      for (const complex::Cell& cell : X.cells) {
        ++cells;
        std::vector<complex::FRow> rows;
        cell_rows(E, sigma, cell.label, walls_of(cell), rows, to_d);
        complex::S4 s0;
        for (int j = 0; j < 4; ++j) s0[j] = to_double(cell.interior[j]);
        complex::GlfpResult g = complex::solve_param_glfp(rows, s0, rel, lvl);
        c.solves += g.lps;
        if (!g.found || g.value < lvl) continue;
        c.primal = std::max(c.primal, g.value);
        Finding f{g.value, A, sigma, g.s};
        f.basis = g.last_lp.basis;
        f.label = cell.label;
        out.push_back(f);
        lvl = std::max(lvl, g.value * (1 - tie));
      }
    }
  };
  ArcSearchOptions ao;
  ao.threads = o.threads;
  ao.progress = o.progress;
  ao.cancel = o.cancel;
  ao.label = "grasp optimize --method complex";
  ao.tie = tie;
  const ArcSearchResult S = arc_search(mf_geometry(FastPolygon(P)), leaf, ao);
  r.assignments = assignment_count(P.size());
  r.pruned = r.assignments - std::min(r.assignments, S.last_singles - S.last_hull_pruned);
  r.evaluations = S.leaf.solves;
  r.nodes = S.nodes;
  r.rounds = S.rounds;
  std::vector<CellCand> cands;
  for (const Finding& f : S.near) cands.push_back(CellCand{f.a, f.sigma, f.label, f.value, f.s, f.basis});
  double inc = 0;
  for (const auto& c : cands) inc = std::max(inc, c.value);
  if (cands.empty()) {
    r.fingers = fingers_from(Assignment{{0, 0, 1, 1}}, std::array<double, 4>{0, 0, 0, 0});
    finish_result(P, o, r);
    r.notes.push_back("no force-closure grasp exists");
    r.seconds = sw.seconds();
    return r;
  }
  std::sort(cands.begin(), cands.end(), [](const CellCand& x, const CellCand& y) { return x.value > y.value; });
  r.fingers = fingers_from(cands.front().A, cands.front().s);
  if (exact_mode) {
    bool have = false;
    complex::ParamOutcome best;
    Assignment bestA;
    std::size_t failed = 0;
    for (const auto& c : cands) {
      if (c.value < inc * (1 - kMfNearTie)) break;
      // the cell's walls again (the search keeps only its labels)
      const complex::CellComplex X = complex::build_complex(M, c.A, c.sigma, co);
      const complex::Cell* cell = nullptr;
      for (const complex::Cell& x : X.cells)
        if (x.label == c.label) cell = &x;
      if (!cell) {
        ++failed;
        continue;
      }
      const complex::AssignData<Rational> E = complex::build_exact(M, c.A);
      std::vector<complex::ParamRow> rows;
      cell_rows(E, c.sigma, c.label, walls_of(*cell), rows, [](const complex::Aff<Rational>& f) { return f; });
      std::vector<complex::Aff<Rational>> positive;
      for (int i = 0; i < 4; ++i) positive.push_back(rows[i].p);
      complex::ParamOutcome po = complex::solve_parametric(rows, positive, c.value, &c.basis);
      if (!po.ok) {
        ++failed;
        continue;
      }
      if (!have || complex::compare(po.root, best.root) > 0) {
        best = po;
        bestA = c.A;
        have = true;
      }
    }
    if (have) {
      r.fingers = fingers_from(bestA, best.point);
      set_algebraic(r, best.root);
    } else {
      r.notes.push_back("the exact cell solution failed; the float optimum is reported");
    }
    if (failed) r.notes.push_back(std::to_string(failed) + " near-tied cell(s) could not be solved exactly");
  }
  finish_result(P, o, r);
  r.notes.push_back("complex: " + std::to_string(complexes.load()) + " cell complexes built, " + std::to_string(cells.load()) +
                    " cells optimised");
  r.seconds = sw.seconds();
  return r;
}

}  // namespace grasp::optimizer
