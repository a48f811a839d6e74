// Affine functions of the four finger parameters s = (s_0..s_3):
// f(s) = c[0] s_0 + c[1] s_1 + c[2] s_2 + c[3] s_3 + c[4].
// Used with T = double (searches) and T = Rational (exact work).
#pragma once

#include <array>
#include <cassert>
#include <cstddef>

namespace grasp::complex {

template <class T>
struct Aff {
  std::array<T, 5> c{};  // c[0..3]: coefficients of s_0..s_3, c[4]: constant

  static Aff constant(const T& v) {
    Aff a;
    a.c[4] = v;
    return a;
  }
  static Aff variable(int j, const T& coef, const T& cst) {
    Aff a;
    a.c[j] = coef;
    a.c[4] = cst;
    return a;
  }
  bool is_constant() const { return c[0] == 0 && c[1] == 0 && c[2] == 0 && c[3] == 0; }
  template <class S>
  T operator()(const S& s) const {
    T v = c[4];
    for (int j = 0; j < 4; ++j) v += c[j] * s[j];
    return v;
  }
  Aff& operator+=(const Aff& o) {
    for (int k = 0; k < 5; ++k) c[k] += o.c[k];
    return *this;
  }
  Aff& operator-=(const Aff& o) {
    for (int k = 0; k < 5; ++k) c[k] -= o.c[k];
    return *this;
  }
  Aff& operator*=(const T& t) {
    for (int k = 0; k < 5; ++k) c[k] *= t;
    return *this;
  }
  friend Aff operator+(Aff a, const Aff& b) { return a += b; }
  friend Aff operator-(Aff a, const Aff& b) { return a -= b; }
  friend Aff operator*(Aff a, const T& t) { return a *= t; }
  friend Aff operator*(const T& t, Aff a) { return a *= t; }
  Aff operator-() const {
    Aff a = *this;
    for (int k = 0; k < 5; ++k) a.c[k] = -a.c[k];
    return a;
  }
  // Maximum over the box [lo, hi] (per coordinate).
  template <class S>
  T max_over_box(const S& lo, const S& hi) const {
    T v = c[4];
    for (int j = 0; j < 4; ++j) v += c[j] > 0 ? c[j] * hi[j] : c[j] * lo[j];
    return v;
  }
};

// Product of two affine functions of which at least one is constant (the only
// products that occur in the wrench determinants: each s_j enters one row only).
template <class T>
Aff<T> mul(const Aff<T>& a, const Aff<T>& b) {
  if (a.is_constant()) return b * a.c[4];
  assert(b.is_constant());
  return a * b.c[4];
}

template <class T>
using AffVec = std::array<Aff<T>, 3>;

template <class T>
AffVec<T> cross(const AffVec<T>& a, const AffVec<T>& b) {
  return {mul(a[1], b[2]) - mul(a[2], b[1]), mul(a[2], b[0]) - mul(a[0], b[2]), mul(a[0], b[1]) - mul(a[1], b[0])};
}

template <class T>
Aff<T> dot(const AffVec<T>& a, const AffVec<T>& b) {
  return mul(a[0], b[0]) + mul(a[1], b[1]) + mul(a[2], b[2]);
}

template <class T, class V>
Aff<T> dot_const(const AffVec<T>& a, const V& w) {
  return a[0] * T(w[0]) + a[1] * T(w[1]) + a[2] * T(w[2]);
}

}  // namespace grasp::complex
