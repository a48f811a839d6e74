// The one JSON schema of an optimizer result (owned by grasp_optimize): what
// `grasp optimize --json` prints, what `grasp report` and `grasp experiment`
// records hold, and what the Python module's to_dict() returns; and the
// certificate writer (docs/CERTIFICATE.md). Exact rationals are "p/q" strings,
// enclosures {"lo", "hi"} rounded outward, floats JSON numbers; every result
// lists its keys by kind under "exactness".
#pragma once

#include <string>

#include "grasp/optimize.hpp"
#include "grasp/output.hpp"
#include "grasp/polygon.hpp"

namespace grasp {

// with_polygon = false leaves out "polygon" and "reversed" (records inside a file
// that holds the polygon already).
nlohmann::ordered_json to_json(const Polygon& P, const OptimizeResult& r, bool with_polygon = true);

// The certificate of a result computed with OptimizeOptions::certificate.
nlohmann::ordered_json certificate_json(const Polygon& P, const OptimizeResult& r);
// Writes it whole or not at all.
void write_certificate(const std::string& path, const Polygon& P, const OptimizeResult& r);

}  // namespace grasp
