#include "grasp/interval.hpp"

#include <mpfr.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace grasp {

Interval::Interval(unsigned long prec) {
  mpfi_init2(v_, static_cast<mpfr_prec_t>(prec));
  mpfi_set_ui(v_, 0);
}
Interval::Interval(const Rational& q, unsigned long prec) {
  mpfi_init2(v_, static_cast<mpfr_prec_t>(prec));
  mpfi_set_q(v_, q.get_mpq_t());
}
Interval::Interval(long v, unsigned long prec) {
  mpfi_init2(v_, static_cast<mpfr_prec_t>(prec));
  mpfi_set_si(v_, v);
}
Interval::Interval(const Interval& o) {
  mpfi_init2(v_, mpfi_get_prec(o.v_));
  mpfi_set(v_, o.v_);
}
Interval::Interval(Interval&& o) noexcept {
  mpfi_init2(v_, mpfi_get_prec(o.v_));
  mpfi_swap(v_, o.v_);
}
Interval& Interval::operator=(const Interval& o) {
  if (this != &o) {
    mpfi_set_prec(v_, mpfi_get_prec(o.v_));
    mpfi_set(v_, o.v_);
  }
  return *this;
}
Interval& Interval::operator=(Interval&& o) noexcept {
  mpfi_swap(v_, o.v_);
  return *this;
}
Interval::~Interval() { mpfi_clear(v_); }

unsigned long Interval::precision() const { return static_cast<unsigned long>(mpfi_get_prec(v_)); }

double Interval::lower() const { return mpfr_get_d(&v_->left, MPFR_RNDD); }
double Interval::upper() const { return mpfr_get_d(&v_->right, MPFR_RNDU); }
double Interval::mid() const {
  mpfr_t m;
  mpfr_init2(m, mpfi_get_prec(v_));
  mpfi_mid(m, v_);
  double d = mpfr_get_d(m, MPFR_RNDN);
  mpfr_clear(m);
  return d;
}
bool Interval::positive() const { return mpfr_sgn(&v_->left) > 0; }
bool Interval::negative() const { return mpfr_sgn(&v_->right) < 0; }
bool Interval::contains_zero() const { return !positive() && !negative(); }
bool Interval::contains(const Rational& q) const {
  return mpfr_cmp_q(&v_->left, q.get_mpq_t()) <= 0 && mpfr_cmp_q(&v_->right, q.get_mpq_t()) >= 0;
}

double Interval::relative_width() const {
  if (contains_zero()) return std::numeric_limits<double>::infinity();
  mpfr_t w, a;
  mpfr_init2(w, 64);
  mpfr_init2(a, 64);
  mpfr_sub(w, &v_->right, &v_->left, MPFR_RNDU);
  if (positive())
    mpfr_set(a, &v_->left, MPFR_RNDD);
  else
    mpfr_neg(a, &v_->right, MPFR_RNDD);
  mpfr_div(w, w, a, MPFR_RNDU);
  double d = mpfr_get_d(w, MPFR_RNDU);
  mpfr_clear(w);
  mpfr_clear(a);
  return d;
}

namespace {
std::string bound_string(mpfr_srcptr x, int digits, mpfr_rnd_t rnd) {
  if (mpfr_zero_p(x)) return "0";
  std::vector<char> buf(static_cast<std::size_t>(digits) + 64);
  mpfr_snprintf(buf.data(), buf.size(), rnd == MPFR_RNDD ? "%.*RDe" : "%.*RUe", digits - 1, x);
  return std::string(buf.data());
}
Rational to_rational(mpfr_srcptr x) {
  mpz_t m;
  mpz_init(m);
  mpfr_exp_t e = mpfr_get_z_2exp(m, x);
  Rational q{Integer(m)};
  mpz_clear(m);
  if (e >= 0)
    mpq_mul_2exp(q.get_mpq_t(), q.get_mpq_t(), static_cast<mp_bitcnt_t>(e));
  else
    mpq_div_2exp(q.get_mpq_t(), q.get_mpq_t(), static_cast<mp_bitcnt_t>(-e));
  return q;
}
}  // namespace

std::string Interval::lower_string(int digits) const { return bound_string(&v_->left, digits, MPFR_RNDD); }
std::string Interval::upper_string(int digits) const { return bound_string(&v_->right, digits, MPFR_RNDU); }
Rational Interval::lower_rational() const { return to_rational(&v_->left); }
Rational Interval::upper_rational() const { return to_rational(&v_->right); }

static unsigned long pmax(const Interval& a, const Interval& b) {
  return std::max(a.precision(), b.precision());
}

// The compound operators compute at the larger of the two precisions, as the binary ones
// always did: a lower precision is raised first, which is exact.
void Interval::widen_to(const Interval& o) {
  if (o.precision() > precision()) mpfi_round_prec(v_, static_cast<mpfr_prec_t>(o.precision()));
}

Interval& Interval::operator+=(const Interval& o) {
  widen_to(o);
  mpfi_add(v_, v_, o.v_);  // in place (MPFI allows it): the same bits as into a new interval
  return *this;
}
Interval& Interval::operator-=(const Interval& o) {
  widen_to(o);
  mpfi_sub(v_, v_, o.v_);  // in place (MPFI allows it): the same bits as into a new interval
  return *this;
}
Interval& Interval::operator*=(const Interval& o) {
  widen_to(o);
  mpfi_mul(v_, v_, o.v_);  // in place (MPFI allows it): the same bits as into a new interval
  return *this;
}
Interval& Interval::operator/=(const Interval& o) {
  widen_to(o);
  mpfi_div(v_, v_, o.v_);  // in place (MPFI allows it): the same bits as into a new interval
  return *this;
}
Interval Interval::operator-() const {
  Interval r(precision());
  mpfi_neg(r.v_, v_);
  return r;
}
Interval sqrt(const Interval& a) {
  Interval r(a.precision());
  mpfi_sqrt(r.v_, a.v_);
  return r;
}
Interval abs(const Interval& a) {
  Interval r(a.precision());
  mpfi_abs(r.v_, a.v_);
  return r;
}
Interval min(const Interval& a, const Interval& b) {
  Interval r(pmax(a, b));
  mpfr_min(&r.v_->left, &a.v_->left, &b.v_->left, MPFR_RNDD);
  mpfr_min(&r.v_->right, &a.v_->right, &b.v_->right, MPFR_RNDU);
  return r;
}
Interval max(const Interval& a, const Interval& b) {
  Interval r(pmax(a, b));
  mpfr_max(&r.v_->left, &a.v_->left, &b.v_->left, MPFR_RNDD);
  mpfr_max(&r.v_->right, &a.v_->right, &b.v_->right, MPFR_RNDU);
  return r;
}
Interval hull(const Interval& a, const Interval& b) {
  Interval r(pmax(a, b));
  mpfi_union(r.v_, a.v_, b.v_);
  return r;
}

}  // namespace grasp
