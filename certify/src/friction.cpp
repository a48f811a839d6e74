// Frictional certificates, grasp-friction-certificate-1 (docs/CERTIFICATE.md, "Frictional
// certificates"; MATH.md §9). A finger on edge e at s with side g = +-1 has the primitive
// wrench ((N + g mu T) / L, (m0 + s L^2 - g mu d0) / (L rho)), T = (N_y, -N_x), d0 = (a - c) . N.
// Checked: the grasp's eps_mu >= lo (its own facet algebra), then a split tree over arcs and
// finger-parameter boxes whose every leaf has a direction refuting k = hi + epsilon.
#include <istream>

#include "certificate.hpp"
#include "numeric.hpp"

namespace grasp::certify {
namespace {

template <class T>
std::array<T, 3> wrench(const Field<T>& F, const Rational& gmu, std::size_t e, const Rational& s) {
  const EdgeNums<T>& E = F.e[e];
  const T m = F.of(gmu);
  return {(E.nx + m * E.ny) / E.L, (E.ny - m * E.nx) / E.L, (E.m0 + F.of(s) * E.len2 - m * E.d0) / (E.L * F.rho)};
}

// eps_mu >= lo? 1 holds, 0 fails, -1 undecided. Every plane through three wrenches with no
// wrench surely beyond it counts as a facet (a supporting plane can only lower the minimum;
// every true facet is among them), and each must have the origin inside at distance >= lo.
template <class T>
int claim_test(const Field<T>& F, const std::vector<std::array<T, 3>>& w, const Rational& lo) {
  int result = 1;
  const T lo2 = F.of(lo * lo);
  for (std::size_t a = 0; a < w.size(); ++a)
    for (std::size_t b = a + 1; b < w.size(); ++b)
      for (std::size_t c = b + 1; c < w.size(); ++c) {
        std::array<T, 3> u, v, N;
        for (int x = 0; x < 3; ++x) u[x] = w[b][x] - w[a][x], v[x] = w[c][x] - w[a][x];
        N = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
        const T h0 = dot3(N, w[a]);
        bool pos = false, neg = false;
        for (std::size_t q = 0; q < w.size(); ++q) {
          const T x = dot3(N, w[q]) - h0;
          pos = pos || gt0(x), neg = neg || lt0(x);
        }
        if (pos && neg) continue;
        if (!pos && !neg) return -1;  // no wrench surely off the plane: undecided (or flat)
        const T h = pos ? -h0 : h0, t = h * h - lo2 * dot3(N, N);
        if (le0(h) || lt0(t)) return 0;
        if (!gt0(h) || !ge0(t)) result = -1;
      }
  return result;
}

struct TNode {
  Edges lo{}, hi{};
  std::array<Rational, 4> a, b;  // finger parameter boxes (split only on single arcs)
};

}  // namespace

void check_friction(std::istream& in, const Certificate& c, const Polygon& P, Result& r) {
  const std::size_t n = P.size(), K = c.fingers.size();
  if (c.metric != "friction") reject("metric", "a frictional certificate has metric \"friction\", not '" + c.metric + "'");
  if (c.mu < 0) reject("friction", "mu = " + c.mu.get_str() + " < 0");
  if (K < 2 || K > 4) reject("fingers", std::to_string(K) + " fingers, 2 to 4 needed");
  for (std::size_t j = 0; j < K; ++j)
    if (c.fingers[j].first >= n || c.fingers[j].second < 0 || c.fingers[j].second > 1)
      reject("fingers", "finger " + std::to_string(j) + ": not a point of the boundary (edge < n, 0 <= s <= 1)");
  if (c.lo <= 0 || c.lo > c.hi || c.epsilon < 0) reject("quality", "needs 0 < lo <= hi and epsilon >= 0");
  const Rational k = c.hi + c.epsilon;
  const Fields fs(P, k, true);
  auto test = [&](const auto& F) {
    std::vector<std::array<std::decay_t<decltype(F.k)>, 3>> w;
    for (std::size_t j = 0; j < K; ++j)
      for (int side = 0; side < 2; ++side) {
        bool seen = side && sgn(c.mu) == 0;  // without friction both sides are one wrench;
        for (std::size_t i = 0; i < j; ++i) seen = seen || c.fingers[i] == c.fingers[j];  // no wrench twice
        if (!seen) w.push_back(wrench(F, side ? Rational(-c.mu) : c.mu, c.fingers[j].first, c.fingers[j].second));
      }
    return claim_test(F, w, c.lo);
  };
  int t = test(fs.di);
  for (int l = 0; l < kLevels && t < 0; ++l) t = test(fs.mpfi(l));
  if (t != 1) reject("quality", t ? "eps_mu >= lo undecided at 4096 bits" : "the grasp's eps_mu is below lo = " + c.lo.get_str());

  TNode root;
  for (std::size_t j = 0; j < K; ++j) root.hi[j] = n - 1, root.a[j] = 0, root.b[j] = 1;
  std::vector<TNode> stack{root};
  std::string line;
  long count = 0;
  while (!stack.empty()) {
    TNode a = std::move(stack.back());
    stack.pop_back();
    // the canonical tuples of the node (e_0 <= ... <= e_{K-1}); all K fingers on one edge
    // never close (every force has N . f > 0), so that tuple needs no line
    bool empty = false, single = true;
    for (std::size_t j = 1; j < K; ++j) a.lo[j] = std::max(a.lo[j], a.lo[j - 1]);
    for (std::size_t j = K - 1; j-- > 0;) a.hi[j] = std::min(a.hi[j], a.hi[j + 1]);
    for (std::size_t j = 0; j < K; ++j) empty = empty || a.lo[j] > a.hi[j], single = single && a.lo[j] == a.hi[j];
    if (empty || (single && a.lo[0] == a.lo[K - 1])) continue;
    ++r.nodes;
    const std::string w = "line " + std::to_string(count + 2);
    if (!std::getline(in, line) || parse_end(line) >= 0) reject("coverage", w + ": the tree ends where a node needs a line");
    ++count;
    thread_local TreeLine tl;  // reused: its numbers keep their memory
    parse_tree_line(line, w, &tl);
    if (tl.split) {
      const std::size_t j = tl.finger;
      if (j >= K) reject("tree", w + ": finger " + std::to_string(j) + " >= " + std::to_string(K));
      TNode low = a, high = a;
      if (a.lo[j] < a.hi[j]) {  // an arc: [lo, at] and [at + 1, hi]
        if (tl.at.get_den() != 1 || tl.at < a.lo[j] || tl.at >= a.hi[j]) reject("tree", w + ": not an edge index inside the arc");
        low.hi[j] = tl.at.get_num().get_ui(), high.lo[j] = low.hi[j] + 1;
      } else {  // one edge: the box [a, at] and [at, b]
        if (!(tl.at > a.a[j] && tl.at < a.b[j])) reject("tree", w + ": the split is not inside the box");
        low.b[j] = tl.at, high.a[j] = tl.at;
      }
      stack.push_back(std::move(high));
      stack.push_back(std::move(low));
      continue;
    }
    const Direction& d = tl.d;
    if (d[0] * d[0] + d[1] * d[1] + d[2] * d[2] < 1) reject("record", w + ": the direction is shorter than 1");
    // every wrench of the node (both box ends of every edge of every arc, both sides)
    // must be surely below k in direction d: then no grasp of the node reaches k
    for (std::size_t j = 0; j < K; ++j)
      for (std::size_t e = a.lo[j]; e <= a.hi[j]; ++e)
        for (const Rational& g : {c.mu, Rational(-c.mu)})
          for (const Rational& s : {a.a[j], a.b[j]})
            if (!surely_negative(fs, [&](const auto& F) {
                  return dot3({F.of(d[0]), F.of(d[1]), F.of(d[2])}, wrench(F, g, e, s)) - F.k;
                }))
              reject("record", w + ": the direction does not refute k = " + k.get_str() + " on edge " + std::to_string(e));
    ++r.direction_records;
  }
  if (!std::getline(in, line) || parse_end(line) != count)
    reject("coverage", "expected the end line {\"end\": " + std::to_string(count) + "} after the tree");
  while (std::getline(in, line))
    if (!line.empty()) reject("coverage", "content after the end line");
}

}  // namespace grasp::certify
