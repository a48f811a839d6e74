// Shared by the frictional tests (issue 12): a dense discrete search of eps_mu.
#pragma once

#include <algorithm>
#include <functional>
#include <vector>

#include "grasp/friction.hpp"
#include "test_util.hpp"

namespace gt {

// The best float eps_mu over every canonical edge tuple with s on a grid of step 1/g.
inline double discrete_best(const Polygon& P, double mu, int K, int g) {
  const std::size_t n = P.size();
  double best = 0;
  std::vector<Finger> f(K);
  std::vector<std::size_t> e(K, 0);
  std::function<void(int, std::size_t)> edges = [&](int j, std::size_t from) {
    if (j == K) {
      std::vector<int> s(K, 0);
      for (;;) {
        for (int i = 0; i < K; ++i) f[i] = Finger{e[i], q(s[i], g)};
        best = std::max(best, grasp::friction_eps_double(P, f, mu));
        int i = 0;
        while (i < K && ++s[i] > g) s[i++] = 0;
        if (i == K) break;
      }
      return;
    }
    for (std::size_t x = from; x < n; ++x) {
      e[j] = x;
      edges(j + 1, x);
    }
  };
  edges(0, 0);
  return best;
}

}  // namespace gt
