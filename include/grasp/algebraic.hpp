// Univariate polynomials over Q and real algebraic numbers, exactly (GMP):
// what the M_f optimizer needs to state its optimum as "the root of this integer
// polynomial in this rational interval" and to decide signs at that root.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "grasp/number.hpp"

namespace grasp::complex {

class Poly {
 public:
  Poly() = default;
  explicit Poly(std::vector<Rational> c) : c_(std::move(c)) { trim(); }
  static Poly constant(const Rational& v) { return Poly({v}); }
  static Poly x() { return Poly({Rational(0), Rational(1)}); }

  int degree() const { return static_cast<int>(c_.size()) - 1; }  // -1 for the zero polynomial
  bool zero() const { return c_.empty(); }
  const std::vector<Rational>& coeffs() const { return c_; }
  const Rational& coeff(int k) const { return c_[k]; }
  const Rational& lead() const { return c_.back(); }

  Rational eval(const Rational& x) const;
  double eval_double(double x) const;
  Poly derivative() const;
  Poly monic() const;
  // Primitive integer multiple with positive leading coefficient.
  std::vector<Integer> primitive_integer() const;
  static Poly from_integers(const std::vector<Integer>& c);

  friend Poly operator+(const Poly& a, const Poly& b);
  friend Poly operator-(const Poly& a, const Poly& b);
  friend Poly operator*(const Poly& a, const Poly& b);
  friend Poly operator*(const Poly& a, const Rational& k);
  friend bool operator==(const Poly& a, const Poly& b) { return a.c_ == b.c_; }
  // a = q b + r with deg r < deg b (b != 0)
  static void divmod(const Poly& a, const Poly& b, Poly& q, Poly& r);
  static Poly gcd(Poly a, Poly b);  // monic (zero if both zero)
  Poly squarefree() const;          // p / gcd(p, p'), monic
  std::string to_string() const;

 private:
  std::vector<Rational> c_;
  void trim();
};

// Lagrange interpolation through (x_k, y_k), distinct x_k (Newton form).
Poly interpolate(const std::vector<Rational>& x, const std::vector<Rational>& y);

// Sturm sequence of a squarefree polynomial: number of distinct real roots in (a, b].
class Sturm {
 public:
  explicit Sturm(const Poly& p);
  int variations(const Rational& x) const;
  int count(const Rational& a, const Rational& b) const { return variations(a) - variations(b); }

 private:
  std::vector<Poly> s_;
};

// A real algebraic number: a root of the squarefree polynomial p, either known
// exactly as a rational (is_rational) or the unique root of p in the open
// interval (lo, hi), with p(lo), p(hi) non-zero and of opposite signs.
struct Algebraic {
  Poly p;
  bool is_rational = false;
  Rational value;   // when is_rational
  Rational lo, hi;  // isolating interval (lo == hi == value when rational)

  double to_double() const;
  // Halves the interval until hi - lo <= width (no-op for rationals).
  void refine(const Rational& width);
  // Sign of q at this number (exact).
  int sign_at(const Poly& q) const;
  // Tries to recognise a rational root (rational root theorem bound); on success
  // sets is_rational/value and replaces p by the linear factor.
  bool detect_rational(unsigned max_bits = 4096);
  // Polynomial with integer coefficients (primitive, positive leading coefficient).
  std::vector<Integer> integer_coeffs() const;
};

// All real roots of a squarefree non-zero polynomial, in increasing order.
std::vector<Algebraic> real_roots(const Poly& p);

// Exact comparison of algebraic numbers: -1, 0, +1.
int compare(const Algebraic& a, const Algebraic& b);

// The simplest rational (smallest denominator) in [a, b], a <= b.
Rational simplest_rational(const Rational& a, const Rational& b);

}  // namespace grasp::complex
