// The one JSON schema of an optimizer result (owned by grasp_optimize): what
// `grasp optimize --json` prints, what `grasp report` and `grasp experiment`
// records hold, and what the Python module's to_dict() returns (the certificate
// itself is written by optimize(), OptimizeOptions::certificate_path). Exact rationals are "p/q" strings,
// enclosures {"lo", "hi"} rounded outward, floats JSON numbers; every result
// lists its keys by kind under "exactness".
#pragma once

#include "grasp/optimize.hpp"
#include "grasp/output.hpp"
#include "grasp/polygon.hpp"

namespace grasp {

// with_polygon = false leaves out "polygon" and "reversed" (records inside a file
// that holds the polygon already).
nlohmann::ordered_json to_json(const Polygon& P, const OptimizeResult& r, bool with_polygon = true);

}  // namespace grasp
