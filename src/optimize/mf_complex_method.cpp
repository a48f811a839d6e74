// M_f, method complex: the optimum found a second way, through the cell complex C
// of each assignment and pattern (paper §3): in a cell with labels (q_0..q_3),
// M_f = min_i A_i(s) / g_{i,q_i}(s), four linear-fractional functions; the cell's
// maximum is a small generalized linear-fractional program whose only other rows
// are the cell's walls. The optimum is the largest cell maximum.
//
// Pruning (valid upper bounds only): the cheap bounds of docs/MF.md order and cut
// the assignments as in the global method; an assignment whose LP at the
// incumbent level is infeasible has no cell above the incumbent and is skipped
// without building its complex; a cell whose LP at the incumbent level is
// infeasible is skipped. On a rational-normal polygon the best cells are solved
// exactly (parametric.hpp on the cell's rows), which must give the same algebraic
// number as the global method.
#include <algorithm>
#include <numeric>

#include "grasp/mf.hpp"
#include "optimize/internal.hpp"
#include "optimize/mf_common.hpp"
#include "optimize/mf_internal.hpp"

namespace grasp::optimizer {

namespace {

struct CellCand {
  Assignment A;
  int sigma = 0;
  std::array<std::size_t, 4> label{};
  std::vector<complex::HalfSpace> walls;
  double value = 0;
  std::array<double, 4> s{};
  std::array<int, 5> basis{};
};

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
  const auto all = all_assignments(P.size());
  std::vector<double> bound(all.size());
  for (std::size_t a = 0; a < all.size(); ++a) bound[a] = complex::cheap_bound(M, all[a]).value();
  std::vector<std::size_t> order(all.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return bound[x] > bound[y]; });
  const double rel = o.rel_accuracy, tie = exact_mode ? 1e-9 : 0.0;
  double inc = 0;
  std::vector<CellCand> cands;
  std::size_t pruned = 0, lps = 0, complexes = 0, cells = 0;
  const complex::S4 center{0.5, 0.5, 0.5, 0.5};
  complex::ComplexOptions co;
  co.faces = false;
  for (std::size_t oi = 0; oi < order.size(); ++oi) {
    const std::size_t a = order[oi];
    const double level = exact_mode ? inc * (1 - tie) : inc * (1 + rel);
    if (inc > 0 && bound[a] <= level) {
      pruned += order.size() - oi;
      break;
    }
    const Assignment& A = all[a];
    const complex::AssignData<double> D = complex::build_double(M, A);
    bool built = false;
    for (int sigma : complex::search_patterns(A)) {
      if (inc > 0) {
        ++lps;
        if (!complex::level_feasible(D, sigma, level, center).feasible) continue;
      }
      const complex::CellComplex X = complex::build_complex(M, A, sigma, co);
      lps += X.lps;
      ++complexes;
      built = true;
      if (X.P_empty) continue;
      const complex::AssignData<Rational> E = complex::build_exact(M, A);
      for (const complex::Cell& c : X.cells) {
        ++cells;
        std::vector<complex::HalfSpace> walls;
        for (const auto& h : c.H)
          if (h.kind == complex::HKind::Wall) walls.push_back(h);
        std::vector<complex::FRow> rows;
        cell_rows(E, sigma, c.label, walls, rows, to_d);
        complex::S4 s0;
        for (int j = 0; j < 4; ++j) s0[j] = to_double(c.interior[j]);
        const double lvl = exact_mode ? inc * (1 - tie) : inc * (1 + rel);
        complex::GlfpResult g = complex::solve_param_glfp(rows, s0, rel, lvl);
        lps += g.lps;
        if (!g.found || g.value < lvl) continue;
        cands.push_back(CellCand{A, sigma, c.label, walls, g.value, g.s, g.last_lp.basis});
        inc = std::max(inc, g.value);
      }
    }
    if (!built) ++pruned;
  }
  r.assignments = all.size();
  r.pruned = pruned;
  r.evaluations = lps;
  if (cands.empty()) {
    r.fingers = fingers_from(all.front(), std::array<double, 4>{0, 0, 0, 0});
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
      if (c.value < inc * (1 - 1e-9)) break;
      const complex::AssignData<Rational> E = complex::build_exact(M, c.A);
      std::vector<complex::ParamRow> rows;
      cell_rows(E, c.sigma, c.label, c.walls, rows, [](const complex::Aff<Rational>& f) { return f; });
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
  r.notes.push_back("complex: " + std::to_string(complexes) + " cell complexes built, " + std::to_string(cells) +
                    " cells optimised");
  r.seconds = sw.seconds();
  return r;
}

}  // namespace grasp::optimizer
