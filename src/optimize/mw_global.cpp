// --method global for M_w: the optimum over every edge assignment and both sign
// patterns (docs/MW.md, docs/SEARCH.md).
//
//  1. The branch and bound over boundary arcs (arc_search.hpp) visits only the
//     assignments that its arc bounds and their own hull bound cannot refute.
//  2. The leaf step, per pattern: the solver of mw_solver.cpp at the prune level. It
//     either refutes the level with an affine Lagrangian bound or optimises the
//     assignment to the requested relative accuracy (quasi-concavity: its local
//     optimum is global).
//  3. The finishing block (issue 13, mw_exact.cpp): the near-tied optima are solved
//     exactly (rational-normal polygons: M_w^2 algebraic, compared exactly) or
//     polished in 512-bit floats; the reported fingers are rational within 2^-110
//     of the optimal point, evaluated exactly.
//  4. With a certificate (mw_certificate.cpp, certificate.cpp): level K = hi +
//     epsilon, epsilon the requested gap (1e-15 relative by default, 2^-100 with an
//     exact optimum), and a record for every survivor of the checker's traversal.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <sstream>

#include "optimize/arc_search.hpp"
#include "optimize/internal.hpp"
#include "optimize/mw_certificate.hpp"
#include "optimize/mw_exact.hpp"
#include "optimize/mw_problem.hpp"

namespace grasp::optimizer {

namespace {

using namespace mw;

// How often a better grasp met by the certificate's proofs is adopted before giving up.
constexpr int kCertificateRetries = 3;

bool has_repeated_edge(const Assignment& a) {
  return a.edges[0] == a.edges[1] || a.edges[1] == a.edges[2] || a.edges[2] == a.edges[3];
}

}  // namespace

OptimizeResult optimize_mw_global(const Polygon& poly, const OptimizeOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  OptimizeResult r;
  const FastPolygon F(poly);
  r.assignments = assignment_count(poly.size());

  // The leaf step: per sign pattern the quasi-concave solver at the prune level; it
  // refutes the level with an affine Lagrangian bound or optimises the assignment.
  const Box box;
  std::atomic<std::size_t> unresolved{0};
  const LeafFn leaf = [&](const Assignment& a, double level, std::vector<Finding>& out, LeafCounts& c) {
    // Swapping two fingers on one edge maps one sign pattern onto the other, so with
    // a repeated edge one pattern has the same optimum as the other.
    const int npat = has_repeated_edge(a) ? 1 : 2;
    for (int pi = 0; pi < npat; ++pi) {
      const int sigma = pi == 0 ? 1 : -1;
      const Problem p = make_problem(F, a, sigma);
      SolveOptions so;
      so.rel_tol = 0.1 * o.rel_accuracy;
      so.prune_level = level;
      SolveResult res = solve(p, box, so);
      ++c.solves;
      // A hint for the search's next level: the best grasp seen, and the box corners
      // (optima often have fingers at vertices).
      c.primal = std::max(c.primal, res.lower);
      for (int m = 0; m < 16 && want_hint(c, level); ++m)
        c.primal = std::max(c.primal, quality(p, Vec4{double(m & 1), double(m >> 1 & 1), double(m >> 2 & 1), double(m >> 3 & 1)}));
      if (res.pruned) {
        ++c.refuted;
        continue;
      }
      Finding f{res.lower, a, sigma, res.s};
      if (!res.converged && res.upper > res.lower * (1 + o.rel_accuracy)) {
        // Not closed: try to refute a level just above this value outright.
        SolveOptions ro = so;
        ro.prune_level = std::max(level, res.lower) * (1 + o.rel_accuracy);
        ro.refute_only = true;
        ro.max_steps = 1000;
        const SolveResult q = solve(p, box, ro);
        ++c.solves;
        if (q.lower > f.value) {
          f.value = q.lower;
          f.s = q.s;
        }
        if (!q.pruned) ++unresolved;
      }
      out.push_back(f);
    }
  };
  ArcSearchOptions ao;
  ao.threads = o.threads;
  ao.progress = o.progress;
  ao.cancel = o.cancel;
  ao.label = "grasp optimize --metric w";
  const ArcSearchResult S = arc_search(mw_geometry(F), leaf, ao);
  r.evaluations = S.leaf.solves;
  r.pruned = r.assignments - std::min(r.assignments, S.last_singles - S.last_hull_pruned);
  r.nodes = S.nodes;
  r.rounds = S.rounds;

  double best = 0;
  Vec4 best_s{};
  Assignment best_a;
  int best_sigma = 0;
  std::vector<NearOptimum> near;  // optimised problems near the best: candidates for ties
  for (const Finding& f : S.near) {
    near.push_back({f.value, f.a, f.sigma, f.s});
    if (f.value > best) {
      best = f.value;
      best_s = f.s;
      best_a = f.a;
      best_sigma = f.sigma;
    }
  }
  const std::size_t refuted = S.leaf.refuted, optimised = S.leaf.solves - S.leaf.refuted;
  if (best_sigma == 0) {
    // No force-closure grasp at all (cannot happen for a simple polygon, whose
    // optimum is positive, but keep the result well formed).
    r.found = false;
    r.notes.push_back("no force-closure grasp found");
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
  }
  // The paper's type is the most facets tied over all optimal grasps (a triangle's
  // optimum, for one, is not unique): search every problem whose optimum is within
  // the accuracy of the best. The reported grasp is the one with the best exact
  // quality, the tied one on exact ties; its own active facets may be fewer.
  int ties = 0;
  Vec4 tied_s = best_s;
  Assignment tied_a = best_a;
  {
    const Problem p = make_problem(F, best_a, best_sigma);
    for (int i = 0; i < 4; ++i) ties += facet_value(p, i, best_s) <= best * (1 + kMwTieRelative);
    ties = most_tied_candidate(F, near, best, o.rel_accuracy, ties, &tied_s, &tied_a);
  }
  const Grasp float_grasp = float_optimum_grasp(poly, best_a, best_s, tied_a, tied_s, o.precision);
  {
    std::ostringstream os;
    os << "per-pattern problems: " << refuted << " refuted by a Lagrangian bound, " << optimised << " optimised";
    r.notes.push_back(os.str());
  }
  if (unresolved.load())
    r.notes.push_back(std::to_string(unresolved.load()) + " problem(s) ended with a gap above the requested accuracy");

  // ==== finishing block (issue 13): exact optimum, reported grasp, certificate ====
  MwFinish fin = finish_mw_exact(poly, o, F, near, best, float_grasp);
  r.fingers = fin.fingers;
  const std::vector<std::string> search_notes = r.notes;
  finish_result(poly, o, r);
  r.type = std::max(r.type, ties);
  set_mw_algebraic(poly, fin, r);
  // A proof that meets a better grasp (exactly above the level) hands it back: it is
  // finished like the search's optimum and the certificate written for it, at most
  // kCertificateRetries times; the last attempt then widens the gap instead.
  for (int retry = 0; !o.certificate_path.empty() && r.found; ++retry) {
    try {
      mw_certificate_gap(poly, o, F, fin, r, retry < kCertificateRetries);
      break;
    } catch (const BetterGrasp& b) {
      const Grasp g = rational_grasp(poly, b.a, b.s, o.precision);
      fin = finish_mw_exact(poly, o, F, {NearOptimum{b.value, b.a, b.sigma, b.s}}, b.value,
                            better_grasp(poly, g, r.fingers, o.precision));
      r.fingers = fin.fingers;
      r.notes = search_notes;
      finish_result(poly, o, r);
      r.type = std::max(r.type, ties);
      set_mw_algebraic(poly, fin, r);
      r.notes.push_back("the certificate's proof search met a grasp above the float optimum (by its exact M_w) on " +
                        b.where + ": adopted, and the certificate written for it");
    }
  }
  // ==== end of the finishing block ====
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace grasp::optimizer
