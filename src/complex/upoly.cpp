#include "grasp/algebraic.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>

namespace grasp::complex {

void Poly::trim() {
  while (!c_.empty() && c_.back() == 0) c_.pop_back();
}

Rational Poly::eval(const Rational& x) const {
  Rational v(0);
  for (int k = degree(); k >= 0; --k) v = v * x + c_[k];
  return v;
}

double Poly::eval_double(double x) const {
  double v = 0;
  for (int k = degree(); k >= 0; --k) v = v * x + to_double(c_[k]);
  return v;
}

Poly Poly::derivative() const {
  std::vector<Rational> d;
  for (int k = 1; k <= degree(); ++k) d.push_back(c_[k] * k);
  return Poly(d);
}

Poly Poly::monic() const {
  if (zero()) return *this;
  Poly r = *this;
  Rational l = lead();
  for (auto& v : r.c_) v /= l;
  return r;
}

std::vector<Integer> Poly::primitive_integer() const {
  std::vector<Integer> out;
  if (zero()) return out;
  Integer den(1);
  for (const auto& v : c_) mpz_lcm(den.get_mpz_t(), den.get_mpz_t(), v.get_den_mpz_t());
  Integer g(0);
  for (const auto& v : c_) {
    Integer k = v.get_num() * (den / v.get_den());
    out.push_back(k);
    mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), k.get_mpz_t());
  }
  if (out.back() < 0) g = -g;
  for (auto& k : out) k /= g;
  return out;
}

Poly Poly::from_integers(const std::vector<Integer>& c) {
  std::vector<Rational> r;
  for (const auto& k : c) r.emplace_back(k);
  return Poly(r);
}

Poly operator+(const Poly& a, const Poly& b) {
  std::vector<Rational> c(std::max(a.c_.size(), b.c_.size()));
  for (std::size_t k = 0; k < a.c_.size(); ++k) c[k] += a.c_[k];
  for (std::size_t k = 0; k < b.c_.size(); ++k) c[k] += b.c_[k];
  return Poly(c);
}

Poly operator-(const Poly& a, const Poly& b) {
  std::vector<Rational> c(std::max(a.c_.size(), b.c_.size()));
  for (std::size_t k = 0; k < a.c_.size(); ++k) c[k] += a.c_[k];
  for (std::size_t k = 0; k < b.c_.size(); ++k) c[k] -= b.c_[k];
  return Poly(c);
}

Poly operator*(const Poly& a, const Poly& b) {
  if (a.zero() || b.zero()) return Poly();
  std::vector<Rational> c(a.c_.size() + b.c_.size() - 1);
  for (std::size_t i = 0; i < a.c_.size(); ++i)
    for (std::size_t j = 0; j < b.c_.size(); ++j) c[i + j] += a.c_[i] * b.c_[j];
  return Poly(c);
}

Poly operator*(const Poly& a, const Rational& k) {
  std::vector<Rational> c = a.c_;
  for (auto& v : c) v *= k;
  return Poly(c);
}

void Poly::divmod(const Poly& a, const Poly& b, Poly& q, Poly& r) {
  if (b.zero()) throw std::domain_error("Poly::divmod by zero");
  std::vector<Rational> rem = a.c_, quo(std::max(0, a.degree() - b.degree() + 1));
  const int db = b.degree();
  for (int k = static_cast<int>(rem.size()) - 1; k >= db; --k) {
    if (rem[k] == 0) continue;
    Rational f = rem[k] / b.lead();
    quo[k - db] = f;
    for (int j = 0; j <= db; ++j) rem[k - db + j] -= f * b.c_[j];
  }
  q = Poly(quo);
  r = Poly(rem);
}

Poly Poly::gcd(Poly a, Poly b) {
  while (!b.zero()) {
    Poly q, r;
    divmod(a, b, q, r);
    a = std::move(b);
    b = r.monic();  // keeps the numbers small
  }
  return a.monic();
}

Poly Poly::squarefree() const {
  if (degree() <= 0) return monic();
  Poly g = gcd(*this, derivative());
  Poly q, r;
  divmod(*this, g, q, r);
  return q.monic();
}

std::string Poly::to_string() const {
  std::string s;
  for (int k = degree(); k >= 0; --k) {
    if (c_[k] == 0) continue;
    if (!s.empty()) s += " + ";
    s += "(" + grasp::to_string(c_[k]) + ")";
    if (k > 0) s += "*x^" + std::to_string(k);
  }
  return s.empty() ? "0" : s;
}

Poly interpolate(const std::vector<Rational>& x, const std::vector<Rational>& y) {
  const std::size_t n = x.size();
  std::vector<Rational> dd = y;
  for (std::size_t j = 1; j < n; ++j)
    for (std::size_t i = n - 1; i >= j; --i) {
      dd[i] = (dd[i] - dd[i - 1]) / (x[i] - x[i - j]);
      if (i == j) break;
    }
  Poly p = Poly::constant(dd[n - 1]);
  for (std::size_t k = n - 1; k-- > 0;) p = p * Poly({-x[k], Rational(1)}) + Poly::constant(dd[k]);
  return p;
}

Sturm::Sturm(const Poly& p) {
  s_.push_back(p);
  s_.push_back(p.derivative());
  while (!s_.back().zero()) {
    Poly q, r;
    Poly::divmod(s_[s_.size() - 2], s_.back(), q, r);
    if (r.zero()) break;
    // -r, scaled by a positive constant to keep the numbers small
    Rational l = abs(r.lead());
    s_.push_back(r * Rational(-1 / l));
  }
}

int Sturm::variations(const Rational& x) const {
  int v = 0, last = 0;
  for (const auto& p : s_) {
    int sg = sgn(p.eval(x));
    if (sg == 0) continue;
    if (last != 0 && sg != last) ++v;
    last = sg;
  }
  return v;
}

double Algebraic::to_double() const {
  if (is_rational) return grasp::to_double(value);
  Algebraic a = *this;
  // refine until the double is determined
  for (int k = 0; k < 200; ++k) {
    double l = grasp::to_double(a.lo), h = grasp::to_double(a.hi);
    if (l == h || std::nextafter(l, h) == h) return l;
    a.refine((a.hi - a.lo) / 1024);
  }
  return grasp::to_double((a.lo + a.hi) / 2);
}

void Algebraic::refine(const Rational& width) {
  if (is_rational) return;
  int slo = sgn(p.eval(lo));
  while (hi - lo > width) {
    Rational mid = (lo + hi) / 2;
    int sm = sgn(p.eval(mid));
    if (sm == 0) {
      is_rational = true;
      value = mid;
      lo = hi = mid;
      p = Poly({-mid, Rational(1)});
      return;
    }
    if (sm == slo)
      lo = mid;
    else
      hi = mid;
  }
}

int Algebraic::sign_at(const Poly& q) const {
  if (q.zero()) return 0;
  if (is_rational) return sgn(q.eval(value));
  Poly g = Poly::gcd(p, q);
  if (g.degree() >= 1) {
    int a = sgn(g.eval(lo)), b = sgn(g.eval(hi));
    if (a == 0 || b == 0 || a != b) return 0;  // g (squarefree, simple roots) vanishes here
  }
  // q(alpha) != 0: shrink the interval until q has no root in it.
  Poly qs = q.squarefree();
  Sturm st(qs);
  Algebraic a = *this;
  for (int it = 0; it < 100000; ++it) {
    int sl = sgn(q.eval(a.lo)), sh = sgn(q.eval(a.hi));
    if (sl != 0 && sl == sh && st.count(a.lo, a.hi) == 0) return sl;
    a.refine((a.hi - a.lo) / 2);
    if (a.is_rational) return sgn(q.eval(a.value));
  }
  throw std::runtime_error("Algebraic::sign_at: no separation");
}

std::vector<Integer> Algebraic::integer_coeffs() const { return p.primitive_integer(); }

Rational simplest_rational(const Rational& a, const Rational& b) {
  assert(a <= b);
  if (a <= 0 && b >= 0) return Rational(0);
  if (b < 0) return -simplest_rational(-b, -a);
  // 0 < a <= b: the continued fraction they share, then the first term that fits, on the
  // integers of a = pa / qa and b = pb / qb, in place (no gcd and no allocation per step:
  // a quarter of the recursive form's instructions on 128-bit ends). With t = floor(a): a integer ->
  // t; t + 1 <= b -> t + 1; else the rest is the simplest in [1 / (b - t), 1 / (a - t)].
  Integer pa = a.get_num(), qa = a.get_den(), pb = b.get_num(), qb = b.get_den();
  Integer h1 = 1, h2 = 0, k1 = 0, k2 = 1, t, ra, rest;  // h1 / k1: the convergent of the terms so far
  for (;;) {
    mpz_fdiv_qr(t.get_mpz_t(), ra.get_mpz_t(), pa.get_mpz_t(), qa.get_mpz_t());  // a = t + ra / qa
    rest = pb;
    mpz_submul(rest.get_mpz_t(), t.get_mpz_t(), qb.get_mpz_t());  // b - t = rest / qb
    const bool last = ra == 0 || rest >= qb;
    if (last && ra != 0) t += 1;
    mpz_addmul(h2.get_mpz_t(), t.get_mpz_t(), h1.get_mpz_t());  // h2 = t h1 + h2: the next convergent
    mpz_addmul(k2.get_mpz_t(), t.get_mpz_t(), k1.get_mpz_t());
    mpz_swap(h1.get_mpz_t(), h2.get_mpz_t());
    mpz_swap(k1.get_mpz_t(), k2.get_mpz_t());
    if (last) {
      Rational r(h1, k1);
      r.canonicalize();  // (convergents are already in lowest terms, k > 0)
      return r;
    }
    // a' = qb / rest, b' = qa / ra
    mpz_swap(pa.get_mpz_t(), qb.get_mpz_t());
    mpz_swap(qa.get_mpz_t(), rest.get_mpz_t());
    mpz_swap(pb.get_mpz_t(), rest.get_mpz_t());
    mpz_swap(qb.get_mpz_t(), ra.get_mpz_t());
  }
}

bool Algebraic::detect_rational(unsigned max_bits) {
  if (is_rational) return true;
  std::vector<Integer> ic = p.primitive_integer();
  Integer lc = abs(ic.back());
  // Any rational root c = u/v in lowest terms has v | lc, so two distinct candidates
  // with denominators <= lc differ by at least 1/lc^2: at width < 1/(2 lc^2) the
  // simplest rational of the interval is the only possible rational root.
  const std::size_t need = 2 * mpz_sizeinbase(lc.get_mpz_t(), 2) + 2;
  for (unsigned bits = 64;; bits *= 2) {
    const unsigned b = static_cast<unsigned>(std::min<std::size_t>(bits, need));
    Integer den(1);
    den <<= b;
    refine(Rational(1) / Rational(den));
    if (is_rational) return true;
    Rational c = simplest_rational(lo, hi);
    if (p.eval(c) == 0) {
      is_rational = true;
      value = c;
      lo = hi = c;
      p = Poly({-c, Rational(1)});
      return true;
    }
    if (b >= need || bits >= max_bits) return false;
  }
}

std::vector<Algebraic> real_roots(const Poly& p0) {
  std::vector<Algebraic> out;
  if (p0.degree() <= 0) return out;
  Poly p = p0.squarefree();
  Sturm st(p);
  // Cauchy bound
  Rational B(0);
  for (int k = 0; k < p.degree(); ++k) {
    Rational r = abs(p.coeff(k) / p.lead());
    if (r > B) B = r;
  }
  B += 1;
  struct Iv {
    Rational a, b;
  };
  std::vector<Iv> stack{{-B, B}};
  // The open lower end of (a, b], which holds one root, none at b: a itself unless a is a
  // root (a rational root of a neighbouring interval), else a point above a and below the
  // root, found by halving the step until the root is still above it (a fixed step of
  // (b - a) / 1024 once jumped past it: from the interval (0, 370.7], a root at 0.2966 was
  // given the isolating interval (0.362, 370.7), and the exact M_f step missed its optimum).
  auto open_end = [&](const Rational& a, const Rational& b) {
    if (p.eval(a) != 0) return a;
    for (Rational step = (b - a) / 2;; step /= 2) {
      const Rational x = a + step;
      if (p.eval(x) != 0 && st.count(x, b) == 1) return x;
    }
  };
  while (!stack.empty()) {
    Iv iv = stack.back();
    stack.pop_back();
    int c = st.count(iv.a, iv.b);  // roots in (a, b]
    if (c == 0) continue;
    if (c == 1 && p.eval(iv.b) == 0) {  // (with more roots in (a, b], halved like the others:
      Algebraic r;                       // dropping (b - (b - a) / 1024, b) could lose one)
      r.p = Poly({-iv.b, Rational(1)});
      r.is_rational = true;
      r.value = r.lo = r.hi = iv.b;
      out.push_back(r);
      continue;
    }
    if (c == 1) {
      Algebraic r;
      r.p = p;
      r.lo = open_end(iv.a, iv.b);
      r.hi = iv.b;
      out.push_back(r);
      continue;
    }
    Rational m = (iv.a + iv.b) / 2;
    stack.push_back({iv.a, m});
    stack.push_back({m, iv.b});
  }
  std::sort(out.begin(), out.end(),
            [](const Algebraic& x, const Algebraic& y) { return x.lo + x.hi < y.lo + y.hi; });
  return out;
}

int compare(const Algebraic& a0, const Algebraic& b0) {
  if (a0.is_rational && b0.is_rational) return sgn(a0.value - b0.value);
  if (a0.is_rational) return -b0.sign_at(Poly({-a0.value, Rational(1)}));  // sign(a - b) = -sign(b - a)
  if (b0.is_rational) return a0.sign_at(Poly({-b0.value, Rational(1)}));
  Algebraic a = a0, b = b0;
  Poly g = Poly::gcd(a.p, b.p);
  const bool common = g.degree() >= 1 && a.sign_at(g) == 0 && b.sign_at(g) == 0;
  // Both are roots of g: they are equal iff, once their intervals are narrow
  // enough, the hull of the two intervals holds a single root of g.
  Sturm sg(common ? g : Poly::x());
  for (int it = 0; it < 100000; ++it) {
    if (a.hi <= b.lo) return -1;
    if (b.hi <= a.lo) return 1;
    if (common && sg.count(std::min(a.lo, b.lo), std::max(a.hi, b.hi)) == 1) return 0;
    a.refine((a.hi - a.lo) / 2);
    b.refine((b.hi - b.lo) / 2);
    if (a.is_rational || b.is_rational) return compare(a, b);
  }
  throw std::runtime_error("compare: no separation");
}

}  // namespace grasp::complex
