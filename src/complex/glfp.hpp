// The generalized linear-fractional program of one assignment and sign pattern
// (MATH.md §6), in floats: LP feasibility at a level and a Dinkelbach-type
// (Crouzeix-Ferland-Schaible) iteration. Never a final verdict: results are
// re-evaluated exactly (finish_result) or verified (parametric.hpp, certificates).
#pragma once

#include <array>
#include <vector>

#include "complex/mf_data.hpp"
#include "complex/small_lp.hpp"

namespace grasp::complex {

using S4 = std::array<double, 4>;

// Rows f_iv(s; k) / c_i (row index i * 2n + v), c_i > 0 per-facet scales.
void level_rows(const AssignData<double>& D, int sigma, double k, const std::array<double, 4>& scale,
                std::vector<Aff<double>>& rows);

// Per-facet scales: the denominators max_v g_iv at s (or 1 where not positive).
std::array<double, 4> facet_scales(const AssignData<double>& D, int sigma, const S4& s);

struct LevelTest {
  bool feasible = false;  // some s in the box has f_iv(s; k) > 0 for all i, v (float)
  S4 s{};
  double z = 0;
  LpResult<double> lp;
};
// Is there s with M_f(s) > k on this assignment and pattern? (Stops at the first
// strictly feasible vertex.) Uses D.det and D.K with the adversary wrenches M.wd (and
// their block bounds, M.wd_blocks), never D.Kw: the rows it needs are built on demand,
// the same doubles as level_rows(D, ...) with facet_scales(D, sigma, hint), so D may come
// from build_double(..., false).
LevelTest level_feasible(const AssignData<double>& D, const MfPolygon& M, int sigma, double k, const S4& hint);
// The scans' values u . w_v, by blocks of MfPolygon::kWdBlock with bounds `blocks` (as
// MfPolygon::wd_blocks): every v of a block marked in `done` gets val[v]; a block left
// out has every value below (the largest value) - margin. Returns the largest value, the
// same double as over every v (NaN values are passed over, as std::max does).
double block_values(const std::array<double, 3>& u, const std::vector<std::array<double, 3>>& w,
                    const std::vector<std::array<double, 9>>& blocks, double margin, std::vector<double>& val,
                    std::vector<char>& done);

struct GlfpResult {
  bool found = false;
  double value = 0;
  S4 s{};
  int lps = 0;
  LpResult<double> last_lp;  // the final LP (its basis describes the optimum)
  double last_level = 0;
  std::array<double, 4> last_scale{};
};

// Maximises M_f over the box from a start point with M_f(s0) > 0.
GlfpResult solve_glfp(const AssignData<double>& D, int sigma, const S4& s0, double rel_acc, int max_iter = 80);

// A starting corner for the LP near s.
std::array<int, 4> corner_near(const S4& s);

}  // namespace grasp::complex

namespace grasp::complex {

// A generic program: rows f_r(s; k) = p_r(s) + k q_r(s) >= 0 (ratio rows have q < 0
// where they bind; rows with q = 0 are plain constraints, e.g. cell walls).
struct FRow {
  Aff<double> p, q;
};
// The value at s: min over rows with q_r(s) < 0 of p_r / -q_r, or 0 when a row with
// q_r(s) >= 0 has p_r(s) < 0 (s outside the region), beyond a relative tolerance.
double param_value(const std::vector<FRow>& rows, const S4& s);
// Dinkelbach-type maximisation from s0 (param_value(s0) > 0). When above > 0 and
// the optimum cannot exceed it (LP at that level infeasible), returns found = false.
GlfpResult solve_param_glfp(const std::vector<FRow>& rows, const S4& s0, double rel_acc, double above = 0,
                            int max_iter = 80);

}  // namespace grasp::complex
