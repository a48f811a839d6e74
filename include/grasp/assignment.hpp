// Edge assignments: which edge each of the four fingers sits on (kernel; used by
// the optimizers, the M_f machinery and, independently re-derived, the checker).
#pragma once

#include <array>
#include <cstddef>

namespace grasp {

// The edges of the four fingers, non-decreasing, each edge at most twice (three
// fingers on one edge are never force closure: their wrenches are collinear).
struct Assignment {
  std::array<std::size_t, 4> edges{};
};
inline bool operator==(const Assignment& a, const Assignment& b) { return a.edges == b.edges; }

// Every canonical assignment of an n-gon, in lexicographic order, without storing
// them: f(assignment) is called for each.
template <class F>
void for_each_assignment(std::size_t n, F&& f) {
  Assignment a;
  for (std::size_t p = 0; p < n; ++p)
    for (std::size_t q = p; q < n; ++q)
      for (std::size_t r = q; r < n; ++r)
        for (std::size_t s = r; s < n; ++s) {
          if (p == r || q == s) continue;  // an edge three times
          a.edges = {p, q, r, s};
          f(a);
        }
}
// Their number: C(n, 4) + n C(n-1, 2) + C(n, 2) (four edges; one twice; two twice).
inline std::size_t assignment_count(std::size_t n) {
  if (n < 2) return 0;
  const std::size_t c4 = n < 4 ? 0 : n * (n - 1) * (n - 2) * (n - 3) / 24;
  const std::size_t c1 = n < 3 ? 0 : n * ((n - 1) * (n - 2) / 2);
  return c4 + c1 + n * (n - 1) / 2;
}

}  // namespace grasp
