#include <algorithm>

#include "grasp/error.hpp"
#include "complex/glfp.hpp"
#include "complex/mf_data.hpp"
#include "optimize/internal.hpp"
#include "optimize/mw_problem.hpp"

namespace grasp {

std::vector<Assignment> all_assignments(std::size_t n) {
  std::vector<Assignment> out;
  out.reserve(assignment_count(n));
  for_each_assignment(n, [&](const Assignment& a) { out.push_back(a); });
  return out;
}

OptimizeResult optimize(const Polygon& poly, const OptimizeOptions& o) {
  if (o.metric == Metric::W) {
    if (o.method == "discrete") return optimizer::optimize_mw_discrete(poly, o);
    if (o.method == "paper") return optimizer::optimize_mw_paper(poly, o);
    if (o.method == "global") return optimizer::optimize_mw_global(poly, o);
    throw InputError(ErrorCode::BadOption, "unknown method '" + o.method + "' for --metric w (discrete, paper, global)");
  }
  if (o.method == "discrete") return optimizer::optimize_mf_discrete(poly, o);
  if (o.method == "global") return optimizer::optimize_mf_global(poly, o);
  if (o.method == "complex") return optimizer::optimize_mf_complex(poly, o);
  throw InputError(ErrorCode::BadOption, "unknown method '" + o.method + "' for --metric f (discrete, global, complex)");
}

AssignmentOptimum optimize_assignment(const Polygon& poly, Metric metric, const Assignment& a, int sigma) {
  AssignmentOptimum out;
  if (metric == Metric::W) {
    const optimizer::FastPolygon F(poly);
    const optimizer::mw::Problem p = optimizer::mw::make_problem(F, a, sigma);
    const optimizer::mw::SolveResult r = optimizer::mw::solve(p, optimizer::mw::Box{}, optimizer::mw::SolveOptions{});
    out.found = r.lower > 0;
    out.value = out.found ? r.lower : 0;
    out.s = r.s;
    return out;
  }
  const complex::MfPolygon M = complex::make_mf_polygon(poly);
  const auto D = complex::build_double(M, a);
  const auto t = complex::level_feasible(D, sigma, 0.0, {0.5, 0.5, 0.5, 0.5});
  if (!t.feasible) return out;
  const auto g = complex::solve_glfp(D, sigma, t.s, 1e-13);
  out.found = g.found;
  out.value = g.value;
  out.s = g.s;
  return out;
}

namespace optimizer {

void finish_result(const Polygon& poly, const OptimizeOptions& o, OptimizeResult& r) {
  r.metric = o.metric;
  r.method = o.method;
  std::sort(r.fingers.begin(), r.fingers.end(), [](const Finger& a, const Finger& b) {
    return a.edge < b.edge || (a.edge == b.edge && a.s < b.s);
  });
  for (int j = 0; j < 4; ++j) r.assignment.edges[j] = r.fingers[j].edge;
  r.quality = evaluate_grasp(poly, r.fingers, o.precision);
  r.found = r.quality.closure.force_closure;
  r.sign_pattern = r.quality.closure.sigma;
  r.value = o.metric == Metric::W ? r.quality.mw_double() : r.quality.mf_double();
  r.active_facets.clear();
  r.fingers_at_vertices.clear();
  for (int j = 0; j < 4; ++j)
    if (r.fingers[j].s == 0 || r.fingers[j].s == 1) r.fingers_at_vertices.push_back(j);
  if (!r.found) return;
  // Active facets: those within a relative 1e3 * rel_accuracy of the minimum. The
  // optimum is known to rel_accuracy only, so an exact tie test would be wrong for
  // a rational approximation of an irrational optimum; this is a classification.
  for (int i = 0; i < 4; ++i) {
    const double fi = o.metric == Metric::W ? r.quality.mw_facet[i].mid() : r.quality.mf_facet[i].mid();
    if (fi <= r.value * (1 + 1e3 * o.rel_accuracy)) r.active_facets.push_back(i);
  }
  if (o.metric == Metric::W) r.type = static_cast<int>(r.active_facets.size());
}

}  // namespace optimizer
}  // namespace grasp
