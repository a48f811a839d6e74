// Placeholder until the M_f optimizers (issue 4) land. Delete this file when
// mf_*.cpp define the functions.
#include <stdexcept>

#include "optimize/internal.hpp"

namespace grasp::detail {
OptimizeResult optimize_mf_discrete(const Polygon&, const OptimizeOptions&) { throw std::runtime_error("M_f discrete: not implemented yet"); }
OptimizeResult optimize_mf_global(const Polygon&, const OptimizeOptions&) { throw std::runtime_error("M_f global: not implemented yet"); }
OptimizeResult optimize_mf_complex(const Polygon&, const OptimizeOptions&) { throw std::runtime_error("M_f complex: not implemented yet"); }
}  // namespace grasp::detail
