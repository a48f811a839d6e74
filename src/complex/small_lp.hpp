// A small dense LP solver for the one shape of linear program the M_f machinery
// needs:  maximise z  subject to  z <= f_r(s) for every row r (f_r affine in s),
// lo_j <= s_j <= hi_j for the four finger parameters.
//
// It is a primal simplex in inequality form on x = (s_0..s_3, z): a basis is a
// set of five linearly independent tight constraints (a vertex), a pivot drops
// the tight constraint with a negative multiplier and walks along the edge to
// the first blocking constraint. A box corner with z = min_r f_r is always a
// vertex, so no phase 1 is needed. T = double (tolerances) or Rational (exact;
// Bland's rule after degenerate pivots guarantees termination).
//
// Constraint ids: 0..m-1 are the rows; m+2j is s_j >= lo_j, m+2j+1 is s_j <= hi_j.
// At an optimum, y (the multipliers of the basis constraints, y >= 0) satisfies
// sum_{rows r in basis} y_r = 1 and the affine function sum_r y_r f_r(s) has
// maximum z* over the box (LP duality): the Farkas weights of a refutation.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "grasp/mf.hpp"
#include "grasp/number.hpp"

namespace grasp::complex {

// Float tolerances of the simplex (issue 10); T = Rational uses none. All floats, search
// only: a float LP is never a verdict (exact re-solves, the exact optimum and the
// certificates re-decide).
// May decide (tol()): that a multiplier is negative (not optimal yet), that a constraint
// blocks the edge direction (ratio test), and that a warm-start basis is feasible.
constexpr double kLpPivotTol = 1e-11;
// May decide: that the basis matrix is singular (largest pivot below it).
constexpr double kLpSingularPivot = 1e-300;
// May decide: that two ratio-test steps tie (relative), then the larger pivot wins.
constexpr double kLpRatioTie = 1e-15;

template <class T>
struct LpNum;
template <>
struct LpNum<double> {
  static constexpr bool exact = false;
  static double tol() { return kLpPivotTol; }
  static double abs(double v) { return std::fabs(v); }
};
template <>
struct LpNum<Rational> {
  static constexpr bool exact = true;
  static Rational tol() { return Rational(0); }
  static Rational abs(const Rational& v) { return ::abs(v); }
};

enum class LpStatus { Optimal, StoppedAbove, Unbounded, IterationLimit, Singular };

template <class T>
struct LpResult {
  LpStatus status = LpStatus::Singular;
  T z{};
  std::array<T, 4> s{};
  std::array<int, 5> basis{};
  std::array<T, 5> y{};  // multipliers, aligned with basis
  int iterations = 0;
};

template <class T>
class SmallLp {
 public:
  using Box = std::array<T, 4>;

  // rows: the f_r. corner: which bound each s_j starts at (0 lower, 1 upper);
  // warm: a basis to start from if it is a feasible vertex. Stops early with
  // StoppedAbove as soon as z > stop_above (when has_stop).
  static LpResult<T> solve(const std::vector<Aff<T>>& rows, const Box& lo, const Box& hi,
                           const std::array<int, 4>& corner, const std::array<int, 5>* warm = nullptr,
                           bool has_stop = false, const T& stop_above = T(0), int max_iter = 500) {
    SmallLp lp(rows, lo, hi);
    return lp.run(corner, warm, has_stop, stop_above, max_iter);
  }

 private:
  const std::vector<Aff<T>>& rows_;
  const Box &lo_, &hi_;
  int m_;
  std::array<int, 5> basis_{};
  std::array<std::array<T, 5>, 5> binv_{};
  std::array<T, 5> x_{};

  SmallLp(const std::vector<Aff<T>>& rows, const Box& lo, const Box& hi)
      : rows_(rows), lo_(lo), hi_(hi), m_(static_cast<int>(rows.size())) {}

  // constraint q as a.x <= b
  void constraint(int q, std::array<T, 5>& a, T& b) const {
    if (q < m_) {
      const Aff<T>& f = rows_[q];
      for (int j = 0; j < 4; ++j) a[j] = -f.c[j];
      a[4] = T(1);
      b = f.c[4];
    } else {
      int j = (q - m_) / 2;
      for (auto& v : a) v = T(0);
      if ((q - m_) % 2 == 0) {
        a[j] = T(-1);
        b = -lo_[j];
      } else {
        a[j] = T(1);
        b = hi_[j];
      }
    }
  }
  // a_q . d and slack b_q - a_q . x
  void eval(int q, const std::array<T, 5>& d, T& ad, T& slack) const {
    if (q < m_) {
      const Aff<T>& f = rows_[q];
      ad = d[4];
      slack = f.c[4] - x_[4];
      for (int j = 0; j < 4; ++j) {
        ad -= f.c[j] * d[j];
        slack += f.c[j] * x_[j];
      }
    } else {
      int j = (q - m_) / 2;
      if ((q - m_) % 2 == 0) {
        ad = -d[j];
        slack = x_[j] - lo_[j];
      } else {
        ad = d[j];
        slack = hi_[j] - x_[j];
      }
    }
  }

  bool invert() {
    std::array<std::array<T, 10>, 5> M;
    std::array<T, 5> b;
    std::array<T, 5> a;
    T bb;
    for (int r = 0; r < 5; ++r) {
      constraint(basis_[r], a, bb);
      b[r] = bb;
      for (int c = 0; c < 5; ++c) {
        M[r][c] = a[c];
        M[r][5 + c] = T(r == c ? 1 : 0);
      }
    }
    for (int col = 0; col < 5; ++col) {
      int piv = -1;
      if constexpr (LpNum<T>::exact) {
        for (int r = col; r < 5; ++r)
          if (M[r][col] != 0) {
            piv = r;
            break;
          }
      } else {
        T best = 0;
        for (int r = col; r < 5; ++r)
          if (LpNum<T>::abs(M[r][col]) > best) {
            best = LpNum<T>::abs(M[r][col]);
            piv = r;
          }
        if (best < kLpSingularPivot) piv = -1;
      }
      if (piv < 0) return false;
      std::swap(M[piv], M[col]);
      T inv = T(1) / M[col][col];
      for (int c = 0; c < 10; ++c) M[col][c] *= inv;
      for (int r = 0; r < 5; ++r) {
        if (r == col || M[r][col] == 0) continue;
        T f = M[r][col];
        for (int c = 0; c < 10; ++c) M[r][c] -= f * M[col][c];
      }
    }
    // M = [I | B^{-1}] with rows permuted back? Row swaps act on [B | I] from the
    // left, so the right half is B^{-1} (B^{-1} P^{-1} P = B^{-1}).
    for (int r = 0; r < 5; ++r)
      for (int c = 0; c < 5; ++c) binv_[r][c] = M[r][5 + c];
    for (int r = 0; r < 5; ++r) {
      T v = T(0);
      for (int c = 0; c < 5; ++c) v += binv_[r][c] * b[c];
      x_[r] = v;
    }
    return true;
  }

  bool in_basis(int q) const {
    for (int k = 0; k < 5; ++k)
      if (basis_[k] == q) return true;
    return false;
  }

  bool primal_feasible() const {
    std::array<T, 5> d{};
    T ad, slack;
    const T tol = LpNum<T>::tol();
    for (int q = 0; q < m_ + 8; ++q) {
      eval(q, d, ad, slack);
      if (slack < -tol * (T(1) + LpNum<T>::abs(x_[4]))) return false;
    }
    return true;
  }

  void start_corner(const std::array<int, 4>& corner) {
    std::array<T, 4> s;
    for (int j = 0; j < 4; ++j) {
      s[j] = corner[j] ? hi_[j] : lo_[j];
      basis_[j] = m_ + 2 * j + (corner[j] ? 1 : 0);
    }
    int arg = 0;
    T best = rows_[0](s);
    for (int r = 1; r < m_; ++r) {
      T v = rows_[r](s);
      if (v < best) {
        best = v;
        arg = r;
      }
    }
    basis_[4] = arg;
  }

  LpResult<T> run(const std::array<int, 4>& corner, const std::array<int, 5>* warm, bool has_stop,
                  const T& stop_above, int max_iter) {
    LpResult<T> res;
    bool ok = false;
    if (warm) {
      basis_ = *warm;
      bool valid = true;
      for (int k = 0; k < 5 && valid; ++k) valid = (*warm)[k] >= 0 && (*warm)[k] < m_ + 8;
      if (valid) ok = invert() && primal_feasible();
    }
    if (!ok) {
      start_corner(corner);
      if (!invert()) {
        res.status = LpStatus::Singular;
        return res;
      }
    }
    const T tol = LpNum<T>::tol();
    int degenerate = 0;
    for (int it = 0;; ++it) {
      res.iterations = it;
      if (has_stop && x_[4] > stop_above) {
        fill(res, LpStatus::StoppedAbove);
        return res;
      }
      if (it >= max_iter) {
        fill(res, LpStatus::IterationLimit);
        return res;
      }
      // multipliers y = row 4 of B^{-1}
      const bool bland = LpNum<T>::exact ? degenerate > 8 : degenerate > 30;
      int k = -1;
      if (bland) {
        for (int c = 0; c < 5; ++c)
          if (binv_[4][c] < -tol && (k < 0 || basis_[c] < basis_[k])) k = c;
      } else {
        T most = -tol;
        for (int c = 0; c < 5; ++c)
          if (binv_[4][c] < most) {
            most = binv_[4][c];
            k = c;
          }
      }
      if (k < 0) {
        fill(res, LpStatus::Optimal);
        return res;
      }
      std::array<T, 5> d;
      for (int r = 0; r < 5; ++r) d[r] = -binv_[r][k];
      int enter = -1;
      T tbest{}, adbest{};
      T ad, slack;
      for (int q = 0; q < m_ + 8; ++q) {
        if (in_basis(q)) continue;
        eval(q, d, ad, slack);
        if (!(ad > tol)) continue;
        if (slack < T(0)) slack = T(0);
        T t = slack / ad;
        bool better;
        if (enter < 0)
          better = true;
        else if constexpr (LpNum<T>::exact)
          better = t < tbest || (t == tbest && bland && q < enter);
        else
          better = t < tbest - kLpRatioTie * (T(1) + tbest) || (t <= tbest + kLpRatioTie * (T(1) + tbest) && ad > adbest);
        if (better) {
          enter = q;
          tbest = t;
          adbest = ad;
        }
      }
      if (enter < 0) {
        fill(res, LpStatus::Unbounded);
        return res;
      }
      degenerate = (tbest == T(0)) ? degenerate + 1 : 0;
      basis_[k] = enter;
      if (!invert()) {
        fill(res, LpStatus::Singular);
        return res;
      }
    }
  }

  void fill(LpResult<T>& res, LpStatus st) const {
    res.status = st;
    res.z = x_[4];
    for (int j = 0; j < 4; ++j) res.s[j] = x_[j];
    res.basis = basis_;
    for (int c = 0; c < 5; ++c) res.y[c] = binv_[4][c];
  }
};

}  // namespace grasp::complex
