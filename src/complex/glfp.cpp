#include "complex/glfp.hpp"

#include <cmath>
#include <limits>

namespace grasp::complex {

namespace {
// Float tolerances of the GLFP search (issue 10). Nothing here is a final verdict: every
// result is re-evaluated exactly (finish_result, parametric.hpp) or certified.
// May decide (floats, search only): that a facet's denominator G_i(s), or a row's -q(s),
// is too small against the row's coefficients to scale the row by (the coefficient
// size scales it instead); a wrong decision only changes the LP's conditioning.
constexpr double kScaleFloorRelative = 1e-9;
// May decide (floats, search only): the float LP at a level is feasible (z above it: a
// grasp strictly above the level) or refuted (z at most it); the stop level of the LP;
// a row that holds at s by at most this much joins the row-generation subset. A wrong
// decision skips or keeps an assignment in the float search; the exact optimum (§3.1)
// and the certificate re-decide every claim.
constexpr double kLevelMargin = 1e-12;
// May decide (floats, search only): in param_value, that a ratio row's denominator is
// negative (relative to the row's size) and that a plain row fails at s; a wrong
// decision changes a float objective value, which is re-evaluated exactly.
constexpr double kParamDenominatorNegative = 1e-14;
constexpr double kParamRowFails = 1e-12;
}  // namespace

void level_rows(const AssignData<double>& D, int sigma, double k, const std::array<double, 4>& scale,
                std::vector<Aff<double>>& rows) {
  const std::size_t nv = D.Kw[0].size();
  rows.resize(4 * nv);
  for (int i = 0; i < 4; ++i) {
    const double f = facet_sign(sigma, i) / scale[i];
    const Aff<double>& d = D.det[i];
    for (std::size_t v = 0; v < nv; ++v) {
      const Aff<double>& kw = D.Kw[i][v];
      Aff<double>& o = rows[i * nv + v];
      for (int c = 0; c < 5; ++c) o.c[c] = f * (d.c[c] + k * kw.c[c]);
    }
  }
}

std::array<double, 4> facet_scales(const AssignData<double>& D, int sigma, const S4& s) {
  std::array<double, 4> G, A;
  mf_value(D, sigma, s, &G, &A);
  std::array<double, 4> sc;
  for (int i = 0; i < 4; ++i) {
    double mx = 0;
    for (int c = 0; c < 5; ++c) mx = std::max(mx, std::fabs(D.det[i].c[c]));
    sc[i] = G[i] > kScaleFloorRelative * mx ? G[i] : (mx > 0 ? mx : 1.0);
  }
  return sc;
}

std::array<int, 4> corner_near(const S4& s) {
  return {s[0] >= 0.5, s[1] >= 0.5, s[2] >= 0.5, s[3] >= 0.5};
}

static const std::array<double, 4> kLo{0, 0, 0, 0}, kHi{1, 1, 1, 1};

// An LP solution clamped into the box (the simplex may overshoot by rounding).
static S4 clamp01(S4 s) {
  for (auto& v : s) v = std::min(1.0, std::max(0.0, v));
  return s;
}

// The Dinkelbach-type iteration shared by both programs: rows_at(k, s, rows) builds
// the normalised LP rows at level k around s, value(s) is the objective. Each LP
// maximises the slack z at the current level; its solution replaces r.s when it
// improves r.value, and the loop stops when nothing improves or z (an estimate of
// the remaining gap) is below a tenth of the requested accuracy.
template <class RowsAt, class Value>
static void dinkelbach(GlfpResult& r, double rel_acc, int max_iter, RowsAt rows_at, Value value) {
  thread_local std::vector<Aff<double>> rows;  // reused (see level_feasible)
  for (int it = 0; it < max_iter; ++it) {
    rows_at(r.value, r.s, rows);
    LpResult<double> lp = SmallLp<double>::solve(rows, kLo, kHi, corner_near(r.s));
    ++r.lps;
    r.last_lp = lp;
    r.last_level = r.value;
    if (lp.status != LpStatus::Optimal) break;
    const S4 s = clamp01(lp.s);
    const double val = value(s);
    const bool improved = val > r.value;
    if (improved) {
      r.value = val;
      r.s = s;
    }
    if (!improved || lp.z <= rel_acc * 0.1 * r.value) break;
  }
}

LevelTest level_feasible(const AssignData<double>& D, int sigma, double k, const S4& hint) {
  LevelTest t;
  thread_local std::vector<Aff<double>> rows;  // reused: 8n rows per call (page faults when fresh)
  level_rows(D, sigma, k, facet_scales(D, sigma, hint), rows);
  const std::size_t nv = D.Kw[0].size();
  if (nv > 16) {
    // Row generation: an LP on a subset of the rows is a relaxation, so its
    // infeasibility refutes the level; a point feasible for the subset is checked
    // against every row, and each facet's most violated row joins the subset.
    thread_local std::vector<char> in;
    thread_local std::vector<Aff<double>> sub;
    in.assign(rows.size(), 0);
    sub.clear();
    auto add_min_rows = [&](const S4& s) {
      bool added = false;
      for (int i = 0; i < 4; ++i) {
        std::size_t arg = 0;
        double mn = std::numeric_limits<double>::infinity();
        for (std::size_t v = 0; v < nv; ++v) {
          const double f = rows[i * nv + v](s);
          if (f < mn) {
            mn = f;
            arg = i * nv + v;
          }
        }
        if (!in[arg] && mn <= kLevelMargin) {
          in[arg] = 1;
          sub.push_back(rows[arg]);
          added = true;
        }
      }
      return added;
    };
    add_min_rows(hint);
    for (int i = 0; i < 4; ++i) {  // make sure every facet is represented
      bool any = false;
      for (std::size_t v = 0; v < nv; ++v) any = any || in[i * nv + v];
      if (!any) {
        in[i * nv] = 1;
        sub.push_back(rows[i * nv]);
      }
    }
    S4 corner_hint = hint;
    for (int round = 0; round < 40; ++round) {
      LpResult<double> lp = SmallLp<double>::solve(sub, kLo, kHi, corner_near(corner_hint), nullptr, true, kLevelMargin);
      if (lp.status == LpStatus::Optimal && lp.z <= kLevelMargin) {
        t.lp = lp;
        t.z = lp.z;
        t.s = lp.s;
        t.feasible = false;
        return t;
      }
      if (lp.status != LpStatus::Optimal && lp.status != LpStatus::StoppedAbove) break;
      const S4 s = clamp01(lp.s);
      if (!add_min_rows(s)) {
        // every row holds at s with a margin: feasible
        double mn = std::numeric_limits<double>::infinity();
        for (const auto& r : rows) mn = std::min(mn, r(s));
        if (mn > kLevelMargin) {
          t.lp = lp;
          t.z = mn;
          t.s = s;
          t.feasible = true;
          return t;
        }
        break;
      }
      corner_hint = s;
    }
  }
  t.lp = SmallLp<double>::solve(rows, kLo, kHi, corner_near(hint), nullptr, true, kLevelMargin);
  t.z = t.lp.z;
  t.s = clamp01(t.lp.s);
  t.feasible = (t.lp.status == LpStatus::StoppedAbove || t.lp.status == LpStatus::Optimal) && t.lp.z > kLevelMargin;
  return t;
}

GlfpResult solve_glfp(const AssignData<double>& D, int sigma, const S4& s0, double rel_acc, int max_iter) {
  GlfpResult r;
  r.s = s0;
  r.value = mf_value(D, sigma, s0);
  if (!(r.value > 0)) return r;
  r.found = true;
  dinkelbach(
      r, rel_acc, max_iter,
      [&](double k, const S4& s, std::vector<Aff<double>>& rows) {
        r.last_scale = facet_scales(D, sigma, s);
        level_rows(D, sigma, k, r.last_scale, rows);
      },
      [&](const S4& s) { return mf_value(D, sigma, s); });
  return r;
}

}  // namespace grasp::complex

namespace grasp::complex {

double param_value(const std::vector<FRow>& rows, const S4& s) {
  double m = std::numeric_limits<double>::infinity();
  for (const auto& r : rows) {
    const double p = r.p(s), q = r.q(s);
    double scale = 0;
    for (int c = 0; c < 5; ++c) scale = std::max(scale, std::fabs(r.p.c[c]));
    if (q < -kParamDenominatorNegative * scale) {
      m = std::min(m, p / -q);
    } else if (p < -kParamRowFails * scale) {
      return 0;
    }
  }
  return std::isfinite(m) ? std::max(m, 0.0) : 0.0;
}

namespace {
void param_rows(const std::vector<FRow>& rows, double k, const S4& s, std::vector<Aff<double>>& out) {
  out.resize(rows.size());
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const double q = -rows[r].q(s);
    double sc = 0;
    for (int c = 0; c < 5; ++c) sc = std::max(sc, std::fabs(rows[r].p.c[c] + k * rows[r].q.c[c]));
    if (q > kScaleFloorRelative * sc) sc = q;
    if (!(sc > 0)) sc = 1;
    for (int c = 0; c < 5; ++c) out[r].c[c] = (rows[r].p.c[c] + k * rows[r].q.c[c]) / sc;
  }
}
}  // namespace

GlfpResult solve_param_glfp(const std::vector<FRow>& rows, const S4& s0, double rel_acc, double above, int max_iter) {
  GlfpResult r;
  r.s = s0;
  r.value = param_value(rows, s0);
  std::vector<Aff<double>> lr;
  if (r.value < above) {
    param_rows(rows, above, s0, lr);
    LpResult<double> lp = SmallLp<double>::solve(lr, kLo, kHi, corner_near(s0), nullptr, true, kLevelMargin);
    ++r.lps;
    if (lp.status != LpStatus::StoppedAbove && !(lp.status == LpStatus::Optimal && lp.z > kLevelMargin)) return r;
    const S4 s = clamp01(lp.s);
    const double val = param_value(rows, s);
    if (val > r.value) {
      r.value = val;
      r.s = s;
    }
  }
  if (!(r.value > 0)) return r;
  r.found = true;
  dinkelbach(
      r, rel_acc, max_iter, [&](double k, const S4& s, std::vector<Aff<double>>& out) { param_rows(rows, k, s, out); },
      [&](const S4& s) { return param_value(rows, s); });
  return r;
}

}  // namespace grasp::complex
