// --method global for M_w: the optimum over every edge assignment and both sign
// patterns, by branch and bound over assignments (docs/MW.md).
//
//  1. The cheap bounds of MATH.md §7 (force-plane quadrilateral distance, torque
//     range) for every canonical assignment; assignments in decreasing bound order.
//  2. For each assignment and pattern whose cheap bound beats the incumbent: the
//     solver of mw_solver.cpp at the incumbent's level. It either refutes the level
//     with an affine Lagrangian bound (pruned) or optimises the assignment to the
//     requested relative accuracy (quasi-concavity: its local optimum is global).
//     Once the bound of the next assignment is below the incumbent, every remaining
//     assignment is pruned.
//  3. The finishing block (issue 13, mw_exact.cpp): the near-tied optima are solved
//     exactly (rational-normal polygons: M_w^2 algebraic, compared exactly) or
//     polished in 512-bit floats; the reported fingers are rational within 2^-110
//     of the optimal point, evaluated exactly.
//  4. With certificates (mw_certificate.cpp): level K = hi + epsilon, epsilon the
//     requested gap (1e-15 relative by default, 2^-100 with an exact optimum), and a
//     verified proof tree for every assignment and pattern whose cheap bound is not
//     below K.
#include <algorithm>
#include <chrono>
#include <sstream>

#include "optimize/internal.hpp"
#include "optimize/mw_certificate.hpp"
#include "optimize/mw_exact.hpp"
#include "optimize/mw_problem.hpp"

namespace grasp::optimizer {

namespace {

using namespace mw;

bool has_repeated_edge(const Assignment& a) {
  return a.edges[0] == a.edges[1] || a.edges[1] == a.edges[2] || a.edges[2] == a.edges[3];
}

}  // namespace

OptimizeResult optimize_mw_global(const Polygon& poly, const OptimizeOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  OptimizeResult r;
  const FastPolygon F(poly);
  r.assignments = assignment_count(poly.size());
  const CheapBounds cheap(F);
  const std::vector<Candidate> order = cheap.sorted_candidates();

  const Box box;
  double best = 0;
  Vec4 best_s{};
  Assignment best_a;
  std::size_t refuted = 0, optimised = 0, unresolved = 0;
  int best_sigma = 0;
  std::vector<NearOptimum> near;  // optimised problems: candidates for ties with the optimum
  std::size_t pos = 0;
  for (; pos < order.size(); ++pos) {
    if (order[pos].bound <= best) break;
    const Assignment a = order[pos].assignment();
    // Swapping two fingers on one edge maps one sign pattern onto the other, so with
    // a repeated edge one pattern has the same optimum as the other.
    const int npat = has_repeated_edge(a) ? 1 : 2;
    for (int pi = 0; pi < npat; ++pi) {
      const int sigma = pi == 0 ? 1 : -1;
      const Problem p = make_problem(F, a, sigma);
      SolveOptions so;
      so.rel_tol = 0.1 * o.rel_accuracy;
      so.prune_level = best > 0 ? best : -1;
      SolveResult res = solve(p, box, so);
      ++r.evaluations;
      if (res.pruned) {
        ++refuted;
        continue;
      }
      ++optimised;
      near.push_back({res.lower, a, sigma, res.s});
      if (res.lower > best) {
        best = res.lower;
        best_s = res.s;
        best_a = a;
        best_sigma = sigma;
      }
      if (!res.converged && res.upper > best * (1 + o.rel_accuracy)) {
        // Not closed: try to refute a level just above the incumbent outright.
        SolveOptions ro = so;
        ro.prune_level = best * (1 + o.rel_accuracy);
        ro.refute_only = true;
        ro.max_steps = 1000;
        const SolveResult q = solve(p, box, ro);
        ++r.evaluations;
        if (q.lower > best) {
          best = q.lower;
          best_s = q.s;
          best_a = a;
          best_sigma = sigma;
          near.push_back({q.lower, a, sigma, q.s});
        }
        if (!q.pruned) ++unresolved;
      }
    }
  }
  r.pruned = r.assignments - pos;  // refuted by the cheap bounds alone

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
    for (int i = 0; i < 4; ++i) ties += facet_value(p, i, best_s) <= best * (1 + 1e-9);
    ties = most_tied_candidate(F, near, best, o.rel_accuracy, ties, &tied_s, &tied_a);
  }
  const Grasp plain = rational_grasp(poly, best_a, best_s, o.precision);
  const Grasp tied = rational_grasp(poly, tied_a, tied_s, o.precision);
  const Grasp float_grasp = better_grasp(poly, tied, plain, o.precision);
  {
    std::ostringstream os;
    os << "per-pattern problems: " << refuted << " refuted by a Lagrangian bound, " << optimised << " optimised";
    r.notes.push_back(os.str());
  }
  if (unresolved)
    r.notes.push_back(std::to_string(unresolved) + " problem(s) ended with a gap above the requested accuracy");

  // ==== finishing block (issue 13): exact optimum, reported grasp, certificate ====
  // Inputs from the search: `near` (optimised problems), `best`, the float grasp,
  // the paper's type `ties`. Moves as one block into a new search.
  const MwFinish fin = finish_mw_exact(poly, o, F, near, best, float_grasp);
  r.fingers = fin.fingers;
  finish_result(poly, o, r);
  r.type = std::max(r.type, ties);
  set_mw_algebraic(poly, fin, r);
  if (o.certificate && r.found) mw_certificate_gap(poly, o, F, cheap, fin, r);
  // ==== end of the finishing block ====
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace grasp::optimizer
