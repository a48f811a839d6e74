#include <stdexcept>

#include "optimize/internal.hpp"

namespace grasp::detail {
OptimizeResult optimize_mf_complex(const Polygon&, const OptimizeOptions&) { throw std::runtime_error("M_f complex: pending"); }
}  // namespace grasp::detail
