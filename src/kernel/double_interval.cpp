// DIDotColumns (grasp/double_interval.hpp): the upper ends of many double-interval dot
// products, branch-free and vectorized, bit for bit those of operator* and operator+.
#include "grasp/double_interval.hpp"

namespace grasp {
namespace {

// up() for finite x, without branches: +-0 gives denorm_min, any other x moves one ulp up
// (its magnitude grows for x > 0, shrinks for x < 0).
inline double up_finite(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  b = (b << 1) == 0 ? 1 : b + 1 - 2 * (b >> 63);
  std::memcpy(&x, &b, sizeof b);
  return x;
}

__attribute__((target_clones("avx2", "default"))) void upper_dots(const std::array<DI, 3>& d,
                                                                   const std::array<std::vector<double>, 6>& c,
                                                                   double* out) {
  const double *l0 = c[0].data(), *h0 = c[1].data(), *l1 = c[2].data(), *h1 = c[3].data(), *l2 = c[4].data(),
               *h2 = c[5].data();
  // operator*'s upper end {.., up(hi)}: hi is the largest of the four endpoint products
  auto hi = [&](int m, double l, double h) {
    return up_finite(std::max(std::max(d[m].lo * l, d[m].lo * h), std::max(d[m].hi * l, d[m].hi * h)));
  };
  for (std::size_t u = 0; u < c[0].size(); ++u)  // operator+: up(a.hi + b.hi), left to right
    out[u] = up_finite(up_finite(hi(0, l0[u], h0[u]) + hi(1, l1[u], h1[u])) + hi(2, l2[u], h2[u]));
}

}  // namespace

DIDotColumns::DIDotColumns(const std::vector<std::array<DI, 3>>& w) {
  for (auto& c : c_) c.reserve(w.size());
  for (const auto& x : w)
    for (int m = 0; m < 3; ++m) {
      c_[2 * m].push_back(x[m].lo);
      c_[2 * m + 1].push_back(x[m].hi);
      bounded_ = bounded_ && std::fabs(x[m].lo) <= kBound && std::fabs(x[m].hi) <= kBound;
    }
}

bool DIDotColumns::upper(const std::array<DI, 3>& d, double* out) const {
  for (const DI& x : d)
    if (!(std::fabs(x.lo) <= kBound && std::fabs(x.hi) <= kBound)) return false;
  if (!bounded_) return false;
  upper_dots(d, c_, out);
  return true;
}

}  // namespace grasp
