#include "complex/glfp.hpp"

#include <algorithm>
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
// Row f_iv(s; k) / c_i from det_i and Kw_iv, f = sgn_i / c_i.
Aff<double> level_row(const Aff<double>& d, const Aff<double>& kw, double f, double k) {
  Aff<double> o;
  for (int c = 0; c < 5; ++c) o.c[c] = f * (d.c[c] + k * kw.c[c]);
  return o;
}

// A facet's scale c_i: its denominator G_i at the point, or the size of det_i where G_i
// is not clearly positive.
double facet_scale(const Aff<double>& det, double G) {
  double mx = 0;
  for (int c = 0; c < 5; ++c) mx = std::max(mx, std::fabs(det.c[c]));
  return G > kScaleFloorRelative * mx ? G : (mx > 0 ? mx : 1.0);
}
}  // namespace

void level_rows(const AssignData<double>& D, int sigma, double k, const std::array<double, 4>& scale,
                std::vector<Aff<double>>& rows) {
  const std::size_t nv = D.Kw[0].size();
  rows.resize(4 * nv);
  for (int i = 0; i < 4; ++i) {
    const double f = facet_sign(sigma, i) / scale[i];
    for (std::size_t v = 0; v < nv; ++v) rows[i * nv + v] = level_row(D.det[i], D.Kw[i][v], f, k);
  }
}

std::array<double, 4> facet_scales(const AssignData<double>& D, int sigma, const S4& s) {
  std::array<double, 4> G, A;
  mf_value(D, sigma, s, &G, &A);
  std::array<double, 4> sc;
  for (int i = 0; i < 4; ++i) sc[i] = facet_scale(D.det[i], G[i]);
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

namespace {

// May decide (floats, search only): which rows of a facet are candidates for its
// smallest (or largest) value at a point, from a cheap value K_i(s) . w_v that differs
// from the row's own evaluation by rounding only (a few ulps of the terms' sizes, far
// below this fraction of them). Every row that could be the extremum in the row's own
// doubles is a candidate, so the extremum, and the first row attaining it, are those of
// a scan of every row.
constexpr double kCandidateSlack = 1e-12;

// The rows f_iv(s; k) / c_i of one assignment and pattern, built on demand from det_i,
// K_i and the adversary wrenches w_v (the same doubles as build_double's Kw and
// level_rows), with the extrema over v of a facet found through K_i(s) . w_v.
class LazyRows {
 public:
  LazyRows(const AssignData<double>& D, const MfPolygon& M, int sigma, double k)
      : D_(D), w_(M.wd), blocks_(M.wd_blocks), sigma_(sigma), k_(k) {
    for (const auto& x : w_)
      for (int m = 0; m < 3; ++m) wmax_[m] = std::max(wmax_[m], std::fabs(x[m]));
  }
  std::size_t nv() const { return w_.size(); }
  Aff<double> kw(int i, std::size_t v) const { return kw_of(D_.K[i], w_[v]); }
  Aff<double> row(int i, std::size_t v) const {  // level_rows' row i * nv + v
    return level_row(D_.det[i], kw(i, v), facet_sign(sigma_, i) / scale_[i], k_);
  }
  // facet_scales(D, sigma, s) without D.Kw
  void set_scales(const S4& s) {
    for (int i = 0; i < 4; ++i) {
      const double sg = facet_sign(sigma_, i);
      double g = -std::numeric_limits<double>::infinity();
      scan(i, s, -sg, [&](std::size_t v) { g = std::max(g, -sg * kw(i, v)(s)); });
      scale_[i] = facet_scale(D_.det[i], g);
    }
  }
  // The first row of facet i with the smallest value at s, and that value.
  std::pair<std::size_t, double> min_row(int i, const S4& s) const {
    std::size_t arg = 0;
    double mn = std::numeric_limits<double>::infinity();
    const double sign = facet_sign(sigma_, i) * k_;  // the row's value grows with sign K_i(s) . w_v
    scan(i, s, -sign, [&](std::size_t v) {
      const double f = row(i, v)(s);
      if (f < mn) mn = f, arg = v;
    });
    return {arg, mn};
  }
 private:
  // visit(v), in increasing v, for every v whose value of dir * K_i(s) . w_v is within
  // the rounding slack of the largest (every v when the values are not all finite).
  template <class F>
  void scan(int i, const S4& s, double dir, F&& visit) const {
    const AffVec<double>& K = D_.K[i];
    std::array<double, 3> u, a;
    for (int m = 0; m < 3; ++m) {
      u[m] = dir * K[m](s);
      a[m] = std::fabs(K[m].c[4]);
      for (int j = 0; j < 4; ++j) a[m] += std::fabs(K[m].c[j] * s[j]);
    }
    const Aff<double>& d = D_.det[i];
    // the terms' size: det_i's, and K_i . w's times k (the rows) or times 1 (the scales)
    double size = std::fabs(d.c[4]) + (1 + std::fabs(k_)) * (a[0] * wmax_[0] + a[1] * wmax_[1] + a[2] * wmax_[2]);
    for (int j = 0; j < 4; ++j) size += std::fabs(d.c[j] * s[j]);
    thread_local std::vector<double> val;
    thread_local std::vector<char> done;
    const double margin = 2 * kCandidateSlack * size;
    const double best = block_values(u, w_, blocks_, margin, val, done);
    const double cut = best - margin;
    const bool all = !std::isfinite(best) || !std::isfinite(cut) || dir == 0;
    for (std::size_t v = 0; v < w_.size(); ++v)
      if (all || (done[v / MfPolygon::kWdBlock] && !(val[v] < cut))) visit(v);
  }
  const AssignData<double>& D_;
  const std::vector<std::array<double, 3>>& w_;
  const std::vector<std::array<double, 9>>& blocks_;
  int sigma_;
  double k_;
  std::array<double, 3> wmax_{};
  std::array<double, 4> scale_{};
};

}  // namespace

double block_values(const std::array<double, 3>& u, const std::vector<std::array<double, 3>>& w,
                    const std::vector<std::array<double, 9>>& blocks, double margin, std::vector<double>& val,
                    std::vector<char>& done) {
  // A block is computed unless its bound (box_bound: at least every value of the block as
  // computed) is below the best so far less the margin, so below the final best less the
  // margin. The block of the largest bound first.
  const std::size_t B = MfPolygon::kWdBlock, nb = blocks.size();
  thread_local std::vector<double> ub;
  val.resize(w.size()), ub.resize(nb), done.assign(nb, 0);
  std::size_t first = 0;
  for (std::size_t b = 0; b < nb; ++b) {
    ub[b] = box_bound(blocks[b], u);
    if (ub[b] > ub[first]) first = b;
  }
  double best = -std::numeric_limits<double>::infinity();
  auto compute = [&](std::size_t b) {
    for (std::size_t v = b * B; v < std::min(w.size(), (b + 1) * B); ++v) {
      const auto& x = w[v];
      val[v] = u[0] * x[0] + u[1] * x[1] + u[2] * x[2];
      best = std::max(best, val[v]);
    }
    done[b] = 1;
  };
  if (nb) compute(first);
  for (std::size_t b = 0; b < nb; ++b)
    if (!done[b] && !(ub[b] < best - margin)) compute(b);
  return best;
}

LevelTest level_feasible(const AssignData<double>& D, const MfPolygon& M, int sigma, double k, const S4& hint) {
  LevelTest t;
  LazyRows L(D, M, sigma, k);
  L.set_scales(hint);
  const std::size_t nv = L.nv();
  if (nv > 16) {
    // Row generation: an LP on a subset of the rows is a relaxation, so its
    // infeasibility refutes the level; a point feasible for the subset is checked
    // against every row, and each facet's most violated row joins the subset.
    thread_local std::vector<std::size_t> in;  // the subset's row indices i * nv + v
    thread_local std::vector<Aff<double>> sub;
    in.clear();
    sub.clear();
    auto add = [&](int i, std::size_t v) {
      in.push_back(i * nv + v);
      sub.push_back(L.row(i, v));
    };
    auto has = [&](std::size_t r) { return std::find(in.begin(), in.end(), r) != in.end(); };
    auto add_min_rows = [&](const S4& s, double* smallest) {
      bool added = false;
      double all_min = std::numeric_limits<double>::infinity();
      for (int i = 0; i < 4; ++i) {
        const auto [v, mn] = L.min_row(i, s);
        all_min = std::min(all_min, mn);
        if (!has(i * nv + v) && mn <= kLevelMargin) {
          add(i, v);
          added = true;
        }
      }
      if (smallest) *smallest = all_min;
      return added;
    };
    add_min_rows(hint, nullptr);
    for (int i = 0; i < 4; ++i) {  // make sure every facet is represented
      bool any = false;
      for (std::size_t r : in) any = any || r / nv == std::size_t(i);
      if (!any) add(i, 0);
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
      double mn;
      if (!add_min_rows(s, &mn)) {
        // every row holds at s with a margin: feasible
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
  thread_local std::vector<Aff<double>> rows;  // every row: small polygons, and the fallback
  rows.resize(4 * nv);
  for (int i = 0; i < 4; ++i)
    for (std::size_t v = 0; v < nv; ++v) rows[i * nv + v] = L.row(i, v);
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
