// Placeholder until the M_w optimizers (issue 3) land: every method reports that
// it is not implemented. Delete this file when mw_*.cpp define the functions.
#include <stdexcept>

#include "optimize/internal.hpp"

namespace grasp::detail {
OptimizeResult optimize_mw_discrete(const Polygon&, const OptimizeOptions&) { throw std::runtime_error("M_w discrete: not implemented yet"); }
OptimizeResult optimize_mw_paper(const Polygon&, const OptimizeOptions&) { throw std::runtime_error("M_w paper: not implemented yet"); }
OptimizeResult optimize_mw_global(const Polygon&, const OptimizeOptions&) { throw std::runtime_error("M_w global: not implemented yet"); }
}  // namespace grasp::detail
