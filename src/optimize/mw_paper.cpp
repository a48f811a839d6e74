#include <stdexcept>

#include "optimize/internal.hpp"

namespace grasp::detail {
OptimizeResult optimize_mw_paper(const Polygon&, const OptimizeOptions&) { throw std::runtime_error("M_w paper: in progress"); }
}  // namespace grasp::detail
