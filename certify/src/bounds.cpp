// The cheap bounds (docs/CERTIFICATE.md, "Cheap bounds"): projections of the grasp's
// wrench hull onto the force plane and onto the torque axis. Every test is tabulated
// once per edge or pair of edges; refutes() only combines booleans.
#include <algorithm>

#include "grasp/certify.hpp"
#include "numeric.hpp"

namespace grasp::certify {
namespace {

// Angular order of the rational normals N, exact: half-plane first, then turn.
int half(const Edge& e) { return (e.ny < 0 || (e.ny == 0 && e.nx < 0)) ? 1 : 0; }
int turn(const Edge& p, const Edge& q) { return sgn(Rational(p.nx * q.ny - p.ny * q.nx)); }
bool before(const Edge& p, const Edge& q) {
  return half(p) != half(q) ? half(p) < half(q) : turn(p, q) > 0;
}

}  // namespace

CheapBounds::CheapBounds(const Polygon& poly, char metric, const Rational& k) : n_(poly.size()) {
  const std::size_t n = n_;
  const auto& E = poly.edges();
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return before(E[a], E[b]); });
  rank_.assign(n, 0);
  for (std::size_t t = 1; t < n; ++t)
    rank_[order[t]] = rank_[order[t - 1]] + (before(E[order[t - 1]], E[order[t]]) ? 1 : 0);

  const Fields fs(poly, k);
  turn_.assign(n * n, 0);
  bad_.assign(n * n, 0);
  for (std::size_t p = 0; p < n; ++p)
    for (std::size_t q = 0; q < n; ++q) {
      turn_[p * n + q] = static_cast<signed char>(turn(E[p], E[q]));
      if (turn_[p * n + q] <= 0) continue;  // only chords p -> q turning left are hull edges
      if (metric == 'w') {
        // The disk of radius k lies in conv(n's) only if the chord's distance
        // sqrt((1 + n_p.n_q) / 2) >= k:  refuted when L_p L_q (1 - 2k^2) + N_p.N_q < 0.
        bad_[p * n + q] = surely_negative(fs, [&](const auto& F) {
          const auto &P = F.e[p], &Q = F.e[q];
          return P.L * Q.L * (F.of(1) - F.of(2) * F.k * F.k) + (P.nx * Q.nx + P.ny * Q.ny);
        });
      } else {
        // Every -k n_j must satisfy (n_p + n_q) . x <= 1 + n_p . n_q; times L_p L_q L_j:
        // refuted when k (L_q N_p.N_j + L_p N_q.N_j) + L_j (L_p L_q + N_p.N_q) < 0.
        for (std::size_t j = 0; j < n && !bad_[p * n + q]; ++j)
          bad_[p * n + q] = surely_negative(fs, [&](const auto& F) {
            const auto &P = F.e[p], &Q = F.e[q], &J = F.e[j];
            return F.k * (Q.L * (P.nx * J.nx + P.ny * J.ny) + P.L * (Q.nx * J.nx + Q.ny * J.ny)) +
                   J.L * (P.L * Q.L + (P.nx * Q.nx + P.ny * Q.ny));
          });
      }
    }

  // Torque axis. Edge a spans [l_a, u_a] with l = m0 / (L rho), u = (m0 + L^2) / (L rho).
  u_low_.assign(n, 0);
  l_low_.assign(n, 0);
  for (std::size_t a = 0; a < n; ++a) {
    if (metric == 'w') {
      // u_a < k  and  -l_a < k, times L_a rho.
      u_low_[a] = surely_negative(fs, [&](const auto& F) {
        const auto& A = F.e[a];
        return A.m0 + A.len2 - F.k * A.L * F.rho;
      });
      l_low_[a] = surely_negative(fs, [&](const auto& F) {
        const auto& A = F.e[a];
        return -A.m0 - F.k * A.L * F.rho;
      });
    } else {
      // u_a < -k min_j l_j: some j with (m0_a + L_a^2) L_j + k m0_j L_a < 0;
      // -l_a < k max_j u_j: some j with -m0_a L_j - k (m0_j + L_j^2) L_a < 0.
      for (std::size_t j = 0; j < n && !u_low_[a]; ++j)
        u_low_[a] = surely_negative(fs, [&](const auto& F) {
          const auto &A = F.e[a], &J = F.e[j];
          return (A.m0 + A.len2) * J.L + F.k * J.m0 * A.L;
        });
      for (std::size_t j = 0; j < n && !l_low_[a]; ++j)
        l_low_[a] = surely_negative(fs, [&](const auto& F) {
          const auto &A = F.e[a], &J = F.e[j];
          return -A.m0 * J.L - F.k * (J.m0 + J.len2) * A.L;
        });
    }
  }
}

bool CheapBounds::refutes(const std::array<std::size_t, 4>& edges) const {
  bool all_u = true, all_l = true;
  for (std::size_t e : edges) {
    all_u = all_u && u_low_[e];
    all_l = all_l && l_low_[e];
  }
  if (all_u || all_l) return true;  // [-k, k] does not fit in [min l, max u]
  // The distinct normal directions, in angular order.
  std::array<std::size_t, 4> d = edges;
  std::sort(d.begin(), d.end(), [&](std::size_t a, std::size_t b) { return rank_[a] < rank_[b]; });
  std::size_t m = 1;
  for (std::size_t t = 1; t < 4; ++t)
    if (rank_[d[t]] != rank_[d[m - 1]]) d[m++] = d[t];
  if (m < 3) return true;  // the normals do not positively span the plane
  for (std::size_t t = 0; t < m; ++t) {
    const std::size_t p = d[t], q = d[(t + 1) % m];
    if (turn_[p * n_ + q] <= 0) return true;  // a gap of at least pi: origin not inside
    if (bad_[p * n_ + q]) return true;
  }
  return false;
}

void for_each_canonical(std::size_t n, const std::function<void(const std::array<std::size_t, 4>&)>& f) {
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a; b < n; ++b)
      for (std::size_t c = b; c < n; ++c)
        for (std::size_t d = c; d < n; ++d)
          if (!(a == c || b == d)) f({a, b, c, d});  // no edge three times
}

}  // namespace grasp::certify
