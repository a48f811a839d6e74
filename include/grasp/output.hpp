// Output forms shared by every layer, the command line and the Python module
// (owned by grasp_kernel): exact rationals as JSON strings "p/q", enclosures as
// {"lo", "hi"} decimal strings rounded outward, points and polygons, and files
// written whole or not at all.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "grasp/friction.hpp"
#include "grasp/grasp.hpp"
#include "grasp/interval.hpp"
#include "grasp/number.hpp"
#include "grasp/polygon.hpp"

namespace grasp {

nlohmann::ordered_json exact_json(const Rational& q);                          // "p/q" (exact)
nlohmann::ordered_json enclosure_json(const Interval& x, int digits = 20);     // {"lo", "hi"}, rounded outward
nlohmann::ordered_json point_json(const Point& p);                             // ["x", "y"] (exact)
nlohmann::ordered_json polygon_json(const Polygon& poly);                      // the stored counter-clockwise vertices
// An algebraic number: {"polynomial": integer coefficients, lowest degree first,
// "isolating_interval": [lo, hi]} (exact).
nlohmann::ordered_json algebraic_json(const std::vector<Integer>& coeffs, const Rational& lo, const Rational& hi);

// The result of evaluating one grasp: what `grasp eval --json` prints and the Python
// module's Evaluation.to_dict() returns (keys listed by kind under "exactness").
nlohmann::ordered_json eval_json(const Polygon& poly, const GraspQuality& q);

// The result of evaluating one frictional grasp (issue 12, MATH.md §9): what
// `grasp eval --friction MU --json` prints and the Python module's
// FrictionEvaluation.to_dict() returns (keys listed by kind under "exactness").
nlohmann::ordered_json friction_json(const Polygon& poly, const FrictionQuality& q);

// Writes a whole file or nothing: a temporary beside it, then rename. Throws
// InputError(FileNotFound) naming the path when it cannot be written.
void write_file_atomic(const std::string& path, const std::string& content);

}  // namespace grasp
