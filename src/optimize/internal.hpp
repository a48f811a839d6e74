// Private interface between the optimizer dispatcher and the method files.
#pragma once

#include "grasp/friction_optimize.hpp"
#include "grasp/optimize.hpp"

namespace grasp::optimizer {

// M_w (issue 3): src/optimize/mw_*.cpp
OptimizeResult optimize_mw_discrete(const Polygon& poly, const OptimizeOptions& o);
OptimizeResult optimize_mw_paper(const Polygon& poly, const OptimizeOptions& o);
OptimizeResult optimize_mw_global(const Polygon& poly, const OptimizeOptions& o);

// M_f (issue 4): src/optimize/mf_*.cpp
OptimizeResult optimize_mf_discrete(const Polygon& poly, const OptimizeOptions& o);
OptimizeResult optimize_mf_global(const Polygon& poly, const OptimizeOptions& o);
OptimizeResult optimize_mf_complex(const Polygon& poly, const OptimizeOptions& o);
// check_mf_theorems on the polygon as given (mf_global.cpp); check_mf_theorems (in
// optimize.cpp) runs it on the float search's similar frame.
MfTheoremCheck check_mf_theorems_on(const Polygon& poly);

// Frictional grasps (issue 12): src/optimize/friction_opt.cpp. optimize_friction (in
// optimize.cpp) runs this on the float search's similar frame.
FrictionOptimizeResult optimize_friction_on(const Polygon& P, const FrictionOptimizeOptions& o);

// Fills the fields every method shares, from result.fingers: quality (exact
// evaluation), value, assignment (canonical order: the fingers are sorted by edge,
// then s), sign_pattern, active_facets, fingers_at_vertices.
void finish_result(const Polygon& poly, const OptimizeOptions& o, OptimizeResult& r);

}  // namespace grasp::optimizer
