// M_f, method global: per assignment and sign pattern the generalized
// linear-fractional program of MATH.md §6 (docs/MF.md, docs/SEARCH.md):
//  1. the branch and bound over boundary arcs (arc_search.hpp) hands over only the
//     assignments that its arc bounds and their own hull bound cannot refute;
//  2. per pattern, an LP feasibility test at the prune level (is there any s
//     with M_f(s) > level?) refutes it, or
//  3. the Dinkelbach-type iteration (glfp.hpp) solves it.
// On a rational-normal polygon the best candidates are then solved exactly
// (parametric.hpp): the optimum is reported as an algebraic number.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "grasp/error.hpp"
#include "optimize/arc_search.hpp"
#include "optimize/fast_eval.hpp"
#include "optimize/internal.hpp"
#include "optimize/mf_common.hpp"
#include "optimize/mf_internal.hpp"

namespace grasp::optimizer {

MfExact mf_exact_optimum(const complex::MfPolygon& M, const MfCandidate& c) {
  MfExact e;
  e.A = c.A;
  e.sigma = c.sigma;
  const complex::AssignData<Rational> D = complex::build_exact(M, c.A);
  const std::size_t nv = 2 * M.n;
  std::vector<complex::ParamRow> rows(4 * nv);
  std::vector<complex::Aff<Rational>> positive(4);
  for (int i = 0; i < 4; ++i) {
    const Rational sg(complex::facet_sign(c.sigma, i));
    positive[i] = D.det[i] * sg;
    for (std::size_t v = 0; v < nv; ++v) {
      rows[i * nv + v].p = positive[i];
      rows[i * nv + v].q = D.Kw[i][v] * sg;
    }
  }
  e.param = complex::solve_parametric(rows, positive, c.value, &c.basis);
  e.ok = e.param.ok;
  return e;
}

void set_algebraic(OptimizeResult& r, const complex::Algebraic& root) {
  r.has_algebraic = true;
  r.algebraic_coeffs = root.integer_coeffs();
  if (root.is_rational) {
    Rational w(1);
    w /= Rational(Integer(1) << 110);
    r.iso_lo = root.value - w;
    r.iso_hi = root.value + w;
  } else {
    r.iso_lo = root.lo;
    r.iso_hi = root.hi;
  }
}

MfTheoryCheck mf_theory_check(const complex::MfPolygon& M, const MfExact& e) {
  MfTheoryCheck t;
  const int m = static_cast<int>(8 * M.n);
  const std::size_t nv = 2 * M.n;
  for (int q : e.param.active) {
    if (q >= m) {
      const int j = (q - m) / 2;
      if (std::find(t.fingers_at_vertices.begin(), t.fingers_at_vertices.end(), j) == t.fingers_at_vertices.end())
        t.fingers_at_vertices.push_back(j);
    } else {
      t.active_vertices[q / nv].push_back(q % nv);
    }
  }
  std::sort(t.fingers_at_vertices.begin(), t.fingers_at_vertices.end());
  t.interior = t.fingers_at_vertices.empty();
  const complex::AssignData<Rational> E = complex::build_exact(M, e.A);
  for (int i = 0; i < 4; ++i) {
    const auto& act = t.active_vertices[i];
    if (!act.empty()) ++t.active_facet_count;
    // a wall: two active sites whose functions g_iv differ (identical functions,
    // e.g. both ends of an edge when K_z = 0, are one site)
    for (std::size_t x = 0; x < act.size() && !t.on_skeleton; ++x)
      for (std::size_t y = x + 1; y < act.size(); ++y)
        if (E.Kw[i][act[x]].c != E.Kw[i][act[y]].c) {
          t.on_skeleton = true;
          break;
        }
  }
  t.theorem5_ok = !t.interior || t.active_facet_count == 4;
  t.theorem6_ok = !t.interior || t.on_skeleton;
  t.text = std::string(t.interior ? "interior" : "on the boundary of P") + " (" +
           std::to_string(t.fingers_at_vertices.size()) + " finger(s) at vertices), " + std::to_string(t.active_facet_count) +
           " facet(s) active, " + (t.on_skeleton ? "on" : "not on") + " the skeleton of C";
  return t;
}

MfGlobalDetail mf_global_detail(const Polygon& P, const OptimizeOptions& o, const Point* origin) {
  Stopwatch sw;
  MfGlobalDetail out;
  OptimizeResult& r = out.result;
  const complex::MfPolygon M = complex::make_mf_polygon(P, origin);
  const bool exact_mode = P.rational_normal();
  const double rel = o.rel_accuracy;
  const complex::S4 center{0.5, 0.5, 0.5, 0.5};
  // The leaf step per sign pattern: an LP at the prune level (is there s with
  // M_f(s) > level?) refutes it, or the generalized linear-fractional program is solved.
  const LeafFn leaf = [&](const Assignment& A, double level, std::vector<Finding>& out, LeafCounts& c) {
    // per thread, reused: fresh vectors of 8n affine functions per leaf cost page faults
    thread_local complex::AssignData<double> D, scaled;
    // Kw (8n affine functions) is filled only where a step needs it: the level test
    // builds the few rows it uses itself, and most leaves end there, refuted.
    complex::build_double(M, A, D, false);
    // A sliver's optimum can be 1e-20 of the LP's absolute tolerances (issue 10): below
    // kRescaleBelow the numerators and the level are scaled by a power of two (exact),
    // the values scaled back; a basis and finger parameters do not change. The copy is
    // made only then (this is the search's hot path).
    const int e = level > 0 && level < kRescaleBelow ? std::ilogb(level) : 0;
    if (e) {
      scaled = D;
      for (auto& a : scaled.det)
        for (double& x : a.c) x = std::ldexp(x, -e);
    }
    const complex::AssignData<double>& Ds = e ? scaled : D;
    const double slevel = std::ldexp(level, -e);
    bool kw = false;
    auto need_kw = [&] {
      if (kw) return;
      complex::fill_kw(M, D);
      if (e) scaled.Kw = D.Kw;  // Kw does not scale (only the numerators det do)
      kw = true;
    };
    for (int sigma : complex::search_patterns(A)) {
      // a hint for the next level: the box corners (optima often have fingers at vertices)
      if (want_hint(c, level)) {
        need_kw();
        c.primal = std::max(c.primal, complex::mf_corner_best(D, sigma));
      }
      complex::LevelTest t = complex::level_feasible(Ds, M, sigma, slevel, center);
      ++c.solves;
      if (!t.feasible) {
        ++c.refuted;
        continue;
      }
      need_kw();
      complex::GlfpResult g = complex::solve_glfp(Ds, sigma, t.s, rel);
      c.solves += g.lps;
      if (!g.found) continue;
      g.value = std::ldexp(g.value, e);
      c.primal = std::max(c.primal, g.value);
      Finding f{g.value, A, sigma, g.s};
      f.basis = g.last_lp.basis;
      out.push_back(f);
    }
  };
  ArcSearchOptions ao;
  ao.threads = o.threads;
  ao.progress = o.progress;
  ao.cancel = o.cancel;
  ao.label = "grasp optimize --metric f";
  // In exact mode near-ties are kept (their exact values are compared below).
  ao.tie = exact_mode ? kMfNearTie : 0.0;
  const ArcSearchResult S = arc_search(mf_geometry(FastPolygon(P)), leaf, ao);
  double inc = 0;
  MfCandidate best;
  std::vector<MfCandidate> cands;
  for (const Finding& f : S.near) {
    cands.push_back(MfCandidate{f.a, f.sigma, f.value, f.s, f.basis});
    if (f.value > inc) {
      inc = f.value;
      best = cands.back();
    }
  }
  r.assignments = assignment_count(P.size());
  r.pruned = r.assignments - std::min(r.assignments, S.last_singles - S.last_hull_pruned);
  r.evaluations = S.leaf.solves;
  r.nodes = S.nodes;
  r.rounds = S.rounds;
  if (inc <= 0) {
    r.fingers = fingers_from(Assignment{{0, 0, 1, 1}}, std::array<double, 4>{0, 0, 0, 0});
    finish_result(P, o, r);
    r.notes.push_back("no force-closure grasp exists");
    r.seconds = sw.seconds();
    return out;
  }
  for (const auto& c : cands)
    if (c.value >= inc * (1 - kMfNearTie)) out.candidates.push_back(c);
  std::sort(out.candidates.begin(), out.candidates.end(),
            [](const MfCandidate& x, const MfCandidate& y) { return x.value > y.value; });
  r.fingers = fingers_from(best.A, best.s);

  if (exact_mode) {
    // exact optima of the near-best candidates; the largest wins (exact comparison)
    bool have = false;
    std::size_t failed = 0;
    for (const auto& c : out.candidates) {
      MfExact e = mf_exact_optimum(M, c);
      if (!e.ok) {
        ++failed;
        continue;
      }
      if (!have || complex::compare(e.param.root, out.optimum.param.root) > 0) {
        out.optimum = e;
        have = true;
      }
    }
    if (have) {
      out.exact = true;
      r.fingers = fingers_from(out.optimum.A, out.optimum.param.point);
      set_algebraic(r, out.optimum.param.root);
      if (failed)
        r.notes.push_back(std::to_string(failed) + " near-tied candidate(s) could not be solved exactly");
    } else {
      r.notes.push_back("the exact solution failed; the float optimum is reported");
    }
  }
  finish_result(P, o, r);
  if (out.exact) {
    r.notes.push_back(std::string("exact optimum (rational-normal polygon): ") +
                      (out.optimum.param.root.is_rational ? "a rational number" : "an algebraic number") +
                      "; the fingers are a rational point within 2^-110 of the optimal point");
  } else if (!P.rational_normal()) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", rel);
    r.notes.push_back(std::string("polygon is not rational-normal: the optimum is a float (relative accuracy ") + buf +
                      "); the quality enclosure of the reported grasp is rigorous");
  }
  if (!o.certificate_path.empty()) mf_certificates(P, M, o, r);
  r.seconds = sw.seconds();
  return out;
}

OptimizeResult optimize_mf_global(const Polygon& P, const OptimizeOptions& o) {
  return mf_global_detail(P, o).result;
}

MfTheoremCheck check_mf_theorems_on(const Polygon& P) {
  OptimizeOptions o;
  o.metric = Metric::F;
  MfGlobalDetail g = mf_global_detail(P, o);
  const complex::MfPolygon M = complex::make_mf_polygon(P);
  MfExact e = g.optimum;
  if (!g.exact && !g.candidates.empty()) e = mf_exact_optimum(M, g.candidates.front());
  MfTheoremCheck c;
  c.optimum = g.result.value;
  if (!e.ok) return c;
  const MfTheoryCheck t = mf_theory_check(M, e);
  c.checked = true;
  c.exact_for_polygon = P.rational_normal();
  c.assignment = e.A;
  c.sigma = e.sigma;
  c.polynomial = e.param.root.integer_coeffs();
  c.rational = e.param.root.is_rational;
  c.interior = t.interior;
  c.fingers_at_vertices = t.fingers_at_vertices;
  c.active_vertices = t.active_vertices;
  c.active_facets = t.active_facet_count;
  c.on_skeleton = t.on_skeleton;
  c.theorem5 = t.theorem5_ok;
  c.theorem6 = t.theorem6_ok;
  c.text = t.text;
  return c;
}

}  // namespace grasp::optimizer
