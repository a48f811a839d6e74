// Format 2's arc traversal (docs/CERTIFICATE.md, "Format 2"): the direction table's
// masks at level k, the depth-first traversal over arc tuples, and direction records.
#include <algorithm>

#include "grasp/certify.hpp"
#include "numeric.hpp"

namespace grasp::certify {
namespace {

// Per arc, the bits of its mask (the OR of rows p[2j], p[2j + 1], of `words` words)
// that no other arc has; popcnt where the CPU has it (dispatched at load time).
__attribute__((target_clones("popcnt", "default"))) std::array<std::size_t, 4> unique_bits(
    const std::uint64_t* const* p, std::size_t words) {
  std::array<std::size_t, 4> unique{};
  for (std::size_t w = 0; w < words; ++w) {
    const std::uint64_t q[4] = {p[0][w] | p[1][w], p[2][w] | p[3][w], p[4][w] | p[5][w], p[6][w] | p[7][w]};
    const std::uint64_t twice = (q[0] & (q[1] | q[2] | q[3])) | (q[1] & (q[2] | q[3])) | (q[2] & q[3]);
    for (int j = 0; j < 4; ++j) unique[j] += std::size_t(__builtin_popcountll(q[j] & ~twice));
  }
  return unique;
}

// d . w(e, t) - k (M_w, v < 0) or d . w(e, t) + k d . w_v (M_f): a direction record or a
// table bit refutes edge e's end t when this is < 0.
template <class T>
T excess(const Field<T>& F, const std::array<T, 3>& d, std::size_t e, int t, long v) {
  const T x = dot3(d, wrench(F, e, t));
  return v < 0 ? x - F.k : x + F.k * dot3(d, wrench(F, std::size_t(v) / 2, int(v % 2)));
}

// Frontier::for_each_survivor's traversal over `table`, the ORs of 2^l of the n edges'
// masks (a free function: clang's target_clones do not apply to members; AVX2 for the ORs).
__attribute__((target_clones("avx2", "default"))) std::size_t traverse(const std::vector<std::vector<std::uint64_t>>& table,
    const std::vector<std::uint64_t>& full, std::size_t n, const std::function<bool(const Edges&)>& f) {
  const std::size_t words = full.size();
  auto range = [&](std::size_t lo, std::size_t hi, const std::uint64_t** rows) {  // two rows whose OR is the mask
    const int l = 63 - __builtin_clzll(hi - lo + 1);
    rows[0] = &table[l][lo * words], rows[1] = &table[l][(hi + 1 - (std::size_t(1) << l)) * words];
  };
  struct Node { Edges lo, hi; };
  std::size_t nodes = 0;
  std::vector<Node> stack{{{0, 0, 0, 0}, {n - 1, n - 1, n - 1, n - 1}}};
  while (!stack.empty()) {
    Node a = stack.back();
    stack.pop_back();
    for (;;) {  // the node, then its lower half, and so on; the upper halves wait on the stack
      // the canonical tuples of the node: e_0 <= e_1 <= e_2 <= e_3, no edge three times
      for (int j = 1; j < 4; ++j) a.lo[j] = std::max(a.lo[j], a.lo[j - 1]);
      for (int j = 2; j >= 0; --j) a.hi[j] = std::min(a.hi[j], a.hi[j + 1]);
      bool empty = false, single = true;
      for (int j = 0; j < 4; ++j) empty = empty || a.lo[j] > a.hi[j], single = single && a.lo[j] == a.hi[j];
      if (empty || (single && (a.lo[0] == a.lo[2] || a.lo[1] == a.lo[3]))) break;
      ++nodes;
      const std::uint64_t* p[8];
      for (int j = 0; j < 4; ++j) range(a.lo[j], a.hi[j], &p[2 * j]);
      std::uint64_t missing = 0;  // (branch-free: vectorized)
      for (std::size_t w = 0; w < words; ++w)
        missing |= full[w] & ~(p[0][w] | p[1][w] | p[2][w] | p[3][w] | p[4][w] | p[5][w] | p[6][w] | p[7][w]);
      if (missing) break;  // refuted
      if (single) {
        if (!f(a.lo)) return nodes;
        break;
      }
      // split the finger whose arc covers the most bits no other arc covers, then the
      // widest, then the lowest index; at the middle, the lower half first
      int best = -1;
      std::size_t best_unique = 0, best_width = 0;  // (the counts matter only with two arcs to choose from)
      const bool choice = (a.lo[0] != a.hi[0]) + (a.lo[1] != a.hi[1]) + (a.lo[2] != a.hi[2]) + (a.lo[3] != a.hi[3]) > 1;
      const std::array<std::size_t, 4> uniques = choice ? unique_bits(p, words) : std::array<std::size_t, 4>{};
      for (int j = 0; j < 4; ++j) {
        if (a.lo[j] == a.hi[j]) continue;
        const std::size_t unique = uniques[j];
        const std::size_t width = a.hi[j] - a.lo[j];
        if (best < 0 || unique > best_unique || (unique == best_unique && width > best_width))
          best = j, best_unique = unique, best_width = width;
      }
      Node high = a;
      a.hi[best] = a.lo[best] + (a.hi[best] - a.lo[best]) / 2;
      high.lo[best] = a.hi[best] + 1;
      stack.push_back(high);
    }
  }
  return nodes;
}

}  // namespace

Frontier::Frontier(const Polygon& P, char metric, const Rational& k, const std::vector<Direction>& table)
    : mw_(metric == 'w'), k_(k), n_(P.size()), words_((table.size() + 63) / 64),
      fs_(std::make_shared<Fields>(P, k)) {
  if (table.empty() || table.size() > 4096) invalid_ = "the table has " + std::to_string(table.size()) + " directions (1..4096)";
  for (std::size_t i = 0; i < table.size() && invalid_.empty() && mw_; ++i) {  // double intervals, then exactly
    const std::array<DI, 3> d{make_di(table[i][0]), make_di(table[i][1]), make_di(table[i][2])};
    if (!(dot3(d, d).lo >= 1) && table[i][0] * table[i][0] + table[i][1] * table[i][1] + table[i][2] * table[i][2] < 1)
      invalid_ = "direction " + std::to_string(i) + " is shorter than 1";
  }
  if (!invalid_.empty()) return;
  const Field<DI>& F = fs_->di;
  std::vector<std::uint64_t> base(n_ * words_, 0);
  const std::vector<std::array<DI, 3>>& w = fs_->ends;
  std::vector<double> dw(2 * n_);  // the upper ends of d . w_u for the d at hand (all a bit needs)
  const DIDotColumns cols(w);      // the same upper ends, branch-free (the kernel's)
  for (std::size_t i = 0; i < table.size(); ++i) {
    const std::array<DI, 3> d{F.of(table[i][0]), F.of(table[i][1]), F.of(table[i][2])};
    if (!cols.upper(d, dw.data()))
      for (std::size_t u = 0; u < 2 * n_; ++u) dw[u] = (d[0] * w[u][0] + d[1] * w[u][1] + d[2] * w[u][2]).hi;
    std::size_t v = 0;  // M_f: the (first) v with the largest lower bound of -d . w_v
    for (std::size_t u = 1; u < 2 * n_ && !mw_; ++u) v = -dw[u] > -dw[v] ? u : v;
    const DI thr = mw_ ? F.k : -(F.k * dot3(d, w[v]));  // M_w: k; M_f: -k d . w_v
    for (std::size_t e = 0; e < n_; ++e)
      if (!(lt0(DI{dw[2 * e], dw[2 * e]} - thr) && lt0(DI{dw[2 * e + 1], dw[2 * e + 1]} - thr)))
        base[e * words_ + i / 64] |= std::uint64_t(1) << (i % 64);
  }
  full_.assign(words_, ~std::uint64_t(0));
  if (table.size() % 64) full_.back() = (std::uint64_t(1) << (table.size() % 64)) - 1;
  table_.push_back(std::move(base));
  for (std::size_t len = 2; len <= n_; len *= 2) {  // table_[l]: ORs of 2^l edges
    const auto& prev = table_.back();
    std::vector<std::uint64_t> next((n_ - len + 1) * words_);
    for (std::size_t e = 0; e + len <= n_; ++e)
      for (std::size_t w = 0; w < words_; ++w) next[e * words_ + w] = prev[e * words_ + w] | prev[(e + len / 2) * words_ + w];
    table_.push_back(std::move(next));
  }
}

std::size_t Frontier::for_each_survivor(const std::function<bool(const Edges&)>& f) const { return traverse(table_, full_, n_, f); }

bool Frontier::refutes(const Edges& ed, const Direction& d, long vertex) const {
  const Fields& fs = *fs_;
  const std::array<DI, 3> dd{fs.di.of(d[0]), fs.di.of(d[1]), fs.di.of(d[2])};
  if (mw_ ? vertex != -1 || (!(dot3(dd, dd).lo >= 1) && d[0] * d[0] + d[1] * d[1] + d[2] * d[2] < 1)
          : vertex < 0 || vertex >= long(2 * n_))
    return false;
  const DI thr = mw_ ? fs.di.k : -(fs.di.k * dot3(dd, fs.ends[std::size_t(vertex)]));  // as in excess()
  for (int j = 0; j < 4; ++j)
    for (int t = 0; t < 2; ++t)
      if (!lt0(dot3(dd, fs.ends[2 * ed[j] + std::size_t(t)]) - thr) &&  // the double intervals first, then MPFI
          !surely_negative(fs, [&](const auto& F) {
            return excess(F, {F.of(d[0]), F.of(d[1]), F.of(d[2])}, ed[j], t, vertex);
          }))
        return false;
  return true;
}

}  // namespace grasp::certify
