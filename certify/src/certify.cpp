// The checks of docs/CERTIFICATE.md, in order; the first failure is the verdict.
#include <atomic>
#include <chrono>
#include <exception>
#include <thread>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "certificate.hpp"
#include "grasp/certify.hpp"
#include "grasp/error.hpp"
#include "numeric.hpp"

namespace grasp::certify {
namespace {

std::string str(const Rational& q) { return q.get_str(); }
std::string num(double d) { std::ostringstream s; s.precision(17); s << d; return s.str(); }
std::string edges_str(const Edges& e) {
  return "[" + std::to_string(e[0]) + "," + std::to_string(e[1]) + "," + std::to_string(e[2]) + "," +
         std::to_string(e[3]) + "]";
}
template <class T>
std::string encl(const T& x) {
  if constexpr (std::is_same_v<T, DI>) return "[" + num(x.lo) + ", " + num(x.hi) + "]";
  else return "[" + x.lower_string(17) + ", " + x.upper_string(17) + "]";
}

// ---- quality of the certificate's grasp ----------------------------------
// With det_i, K_i at the fingers and sgn_i det_i > 0 (force closure):
//   M_w >= q  iff  for all i:       det_i^2 - q^2 (K_x^2 + K_y^2 + rho^2 K_z^2) >= 0   (q >= 0)
//   M_w <= q  iff  for some i:      ... <= 0
//   M_f >= q  iff  for all i, v:    sgn_i det_i L_v + q sgn_i K_i . r_v >= 0
//   M_f <= q  iff  for some i, v:   ... <= 0
// Returns, for (quality >= lo, quality <= hi), 1 (holds), 0 (fails) or -1 (undecided).
// With `open`: an empty one is filled with the comparisons this pass leaves undecided, a
// filled one restricts the pass to those (the others' verdicts stand, see check_grasp).
template <class T>
std::pair<int, int> quality_tests(const Field<T>& F, const Edges& ed, const std::array<Rational, 4>& s, bool mw,
                                  int sigma, const Rational& lo, const Rational& hi, std::vector<char>* open) {
  using V = std::array<T, 3>;  // at the fingers: rows r_j = (N_j, m0_j + s_j L_j^2), facets by MATH.md §3-4
  std::array<V, 4> r;
  for (int j = 0; j < 4; ++j) r[j] = {F.e[ed[j]].nx, F.e[ed[j]].ny, T(F.e[ed[j]].m0 + F.of(s[j]) * F.e[ed[j]].len2)};
  auto cross = [](const V& a, const V& b) -> V {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  };
  const T qlo = F.of(lo), qhi = F.of(hi);
  bool lo_all = true, lo_fail = false, hi_some = false, hi_all_fail = true, fill = open && open->empty();
  std::size_t pair = 0;
  auto skip = [&] { return open && !fill && !(*open)[pair++]; };
  auto judge = [&](const T& elo, const T& ehi) {
    lo_all = lo_all && ge0(elo);
    lo_fail = lo_fail || lt0(elo);
    hi_some = hi_some || le0(ehi);
    hi_all_fail = hi_all_fail && gt0(ehi);
    if (fill) open->push_back(!(ge0(elo) || lt0(elo)) || !(le0(ehi) || gt0(ehi)));
  };
  for (int i = 0; i < 4; ++i) {
    const int a = kOthers[i][0], b = kOthers[i][1], c = kOthers[i][2];  // det'_i = det(r_a, r_b, r_c)
    const V ab = cross(r[a], r[b]), bc = cross(r[b], r[c]), ca = cross(r[c], r[a]);
    const T d = dot3(r[a], bc), La = F.e[ed[a]].L, Lb = F.e[ed[b]].L, Lc = F.e[ed[c]].L;
    auto K = [&](int x) -> T { return Lc * ab[x] + La * bc[x] + Lb * ca[x]; };  // K_i = L_c r_a x r_b + ...
    const T kx = K(0), ky = K(1), kz = K(2);
    const T sg = F.of(facet_sign(sigma, i));
    if (mw) {
      const T n2 = kx * kx + ky * ky + F.rho2 * kz * kz;
      if (!skip()) judge(d * d - qlo * qlo * n2, d * d - qhi * qhi * n2);
    } else {
      for (std::size_t v = 0; v < 2 * F.e.size(); ++v) {
        if (skip()) continue;
        const auto& e = F.e[v / 2];
        const T Mv = (v % 2) ? T(e.m0 + e.len2) : e.m0;
        const T kr = sg * (kx * e.nx + ky * e.ny + kz * Mv), base = sg * d * e.L;
        judge(base + qlo * kr, base + qhi * kr);
      }
    }
  }
  return {lo_all ? 1 : (lo_fail ? 0 : -1), hi_some ? 1 : (hi_all_fail ? 0 : -1)};
}

// ---- proofs ------------------------------------------------------------------
struct Box {
  std::array<Rational, 4> lo{0, 0, 0, 0}, hi{1, 1, 1, 1};
  std::string str() const {
    std::string r;
    for (int j = 0; j < 4; ++j) r += (j ? " x [" : "[") + certify::str(lo[j]) + ", " + certify::str(hi[j]) + "]";
    return r;
  }
};

// max over the box of the leaf's affine function g (docs/CERTIFICATE.md, leaf semantics)
template <class T>
T leaf_max(const Field<T>& F, const Facets<T>& fc, int sigma, const Node& leaf, const Box& box) {
  Aff<T> g;
  if (leaf.mw_leaf) {
    for (int i = 0; i < 4; ++i) {
      const T mu = F.of(leaf.mu[i]);
      const T b = -(F.k * mu);
      axpy(g, F.of(facet_sign(sigma, i)) * mu, fc.det[i], 31u & ~(2u << i));  // (facet i has no s_i)
      axpy(g, b * F.of(leaf.v[i][0]), fc.K[i][0], 31u & ~(2u << i));
      axpy(g, b * F.of(leaf.v[i][1]), fc.K[i][1], 31u & ~(2u << i));
      axpy(g, b * F.rho * F.of(leaf.v[i][2]), fc.K[i][2], 1);
    }
  } else {
    for (const Lambda& l : leaf.lambda) {
      const auto& e = F.e[l.vertex / 2];
      const T c = F.of(facet_sign(sigma, int(l.facet))) * F.of(l.weight);
      const T ck = c * F.k / e.L;
      axpy(g, c, fc.det[l.facet], 31u & ~(2u << l.facet));
      axpy(g, ck * e.nx, fc.K[l.facet][0], 31u & ~(2u << l.facet));
      axpy(g, ck * e.ny, fc.K[l.facet][1], 31u & ~(2u << l.facet));
      axpy(g, ck * ((l.vertex % 2) ? T(e.m0 + e.len2) : e.m0), fc.K[l.facet][2], 1);
    }
  }
  std::array<T, 4> lo, hi;
  for (int j = 0; j < 4; ++j) lo[j] = F.of(box.lo[j]), hi[j] = F.of(box.hi[j]);
  return box_max(g, lo, hi);
}

struct Prover {
  const Fields& fs;
  bool mw;
  std::size_t nvert;
  Edges ed;
  int sigma;
  Facets<DI> fd;
  Result& r;  // counters

  // Empty when the subtree refutes level k on the box, else why not.
  std::string verify(const Node& nd, Box& box) {
    if (nd.split) {
      const std::size_t f = nd.finger;
      if (f > 3) return "split on finger " + std::to_string(f) + " (fingers are 0..3)";
      if (nd.at < box.lo[f] || nd.at > box.hi[f])
        return "split of finger " + std::to_string(f) + " at " + str(nd.at) + " outside the box " + box.str();
      const Rational old_lo = box.lo[f], old_hi = box.hi[f];
      box.hi[f] = nd.at;
      std::string why = verify(*nd.low, box);
      box.hi[f] = old_hi;
      if (!why.empty()) return why;
      box.lo[f] = nd.at;
      why = verify(*nd.high, box);
      box.lo[f] = old_lo;
      return why;
    }
    if (nd.mw_leaf != mw) return std::string("an ") + (mw ? "M_f" : "M_w") + " leaf in an " + (mw ? "M_w" : "M_f") + " certificate";
    auto where = [&] { return "leaf on box " + box.str() + ": "; };  // (only on failure)
    if (mw) {
      for (int i = 0; i < 4; ++i) {
        if (nd.mu[i] < 0) return where() + "mu[" + std::to_string(i) + "] = " + str(nd.mu[i]) + " < 0";
        const auto& v = nd.v[i];  // |v|^2 <= 1: double intervals first, then exactly
        const DI x = fs.di.of(v[0]), y = fs.di.of(v[1]), z = fs.di.of(v[2]);
        if (!((x * x + y * y + z * z).hi <= 1) && v[0] * v[0] + v[1] * v[1] + v[2] * v[2] > 1) return where() + "|v[" + std::to_string(i) + "]| > 1";
      }
    } else {
      for (const Lambda& l : nd.lambda) {
        if (l.facet > 3 || l.vertex >= nvert)
          return where() + "lambda (facet " + std::to_string(l.facet) + ", vertex " + std::to_string(l.vertex) +
                 ") out of range";
        if (l.weight < 0) return where() + "weight " + str(l.weight) + " < 0";
      }
    }
    ++r.leaves;
    const DI d = leaf_max(fs.di, fd, sigma, nd, box);
    if (lt0(d)) return "";
    if (ge0(d)) return where() + "max of g in " + encl(d) + " is not < 0";
    ++r.interval_fallbacks;
    std::string last;
    for (int l = 0; l < kLevels; ++l) {
      const Field<Interval>& F = fs.mpfi(l);
      const Interval x = leaf_max(F, facets(F, ed, true), sigma, nd, box);
      if (lt0(x)) return "";
      last = encl(x);
      if (ge0(x)) break;
    }
    return where() + "max of g in " + last + " is not < 0";
  }
};

// ---- the algebraic claim: the checker's own Sturm sequences --------------------
using Pol = std::vector<Rational>;  // lowest degree first, no trailing zeros
void trim(Pol& p) { while (!p.empty() && p.back() == 0) p.pop_back(); }
Rational eval(const Pol& p, const Rational& x) {
  Rational v = 0;
  for (auto it = p.rbegin(); it != p.rend(); ++it) v = v * x + *it;
  return v;
}
Pol rem(Pol a, const Pol& b) {  // b non-zero
  while (a.size() >= b.size()) {
    const Rational f = a.back() / b.back();
    for (std::size_t i = 0; i < b.size(); ++i) a[a.size() - b.size() + i] -= f * b[i];
    a.pop_back();
    trim(a);
  }
  return a;
}
// Sturm sequence p, p', -rem, ...; its last member is gcd(p, p') up to a constant.
std::vector<Pol> sturm(const Pol& p) {
  std::vector<Pol> s{p, Pol()};
  for (std::size_t k = 1; k < p.size(); ++k) s[1].push_back(p[k] * Rational(long(k)));
  for (Pol r; s.back().size() > 1 && !(r = rem(s[s.size() - 2], s.back())).empty(); s.push_back(r))
    for (auto& c : r) c = -c;
  return s;
}
int variations(const std::vector<Pol>& s, const Rational& x) {
  int v = 0, last = 0;
  for (const Pol& p : s) {
    const int g = sgn(eval(p, x));
    if (g != 0 && last != 0 && g != last) ++v;
    if (g != 0) last = g;
  }
  return v;
}
// The claim holds iff the polynomial is squarefree, the interval isolates one root,
// that root lies in [lo, k] and no other root does (so "the optimum is this root").
void check_algebraic(const Certificate& c, const Rational& k) {
  Pol p = c.poly;
  trim(p);
  if (p.size() < 2) reject("algebraic", "the polynomial is constant");
  const std::vector<Pol> s = sturm(p);
  if (s.back().size() > 1) reject("algebraic", "the polynomial is not squarefree");
  auto count = [&](const Rational& a, const Rational& b) { return variations(s, a) - variations(s, b); };  // (a, b]
  if (!(c.iso_lo < c.iso_hi) || eval(p, c.iso_lo) == 0 || eval(p, c.iso_hi) == 0 || count(c.iso_lo, c.iso_hi) != 1)
    reject("algebraic", "the interval (" + str(c.iso_lo) + ", " + str(c.iso_hi) + ") does not isolate one root");
  const Rational a = std::max(c.iso_lo, c.lo), b = std::min(c.iso_hi, k);
  if (!(a <= b) || (eval(p, a) != 0 && count(a, b) != 1))
    reject("algebraic", "the root is outside the certified bracket [" + str(c.lo) + ", " + str(k) + "]");
  const int n = count(c.lo, k) + (eval(p, c.lo) == 0);
  if (n != 1) reject("algebraic", "the certified bracket holds " + std::to_string(n) + " roots of the polynomial");
}

// ---- the checks ----------------------------------------------------------------
// polygon: valid and stored exactly as given (every format).
std::unique_ptr<Polygon> check_polygon(const Certificate& c) {
  std::unique_ptr<Polygon> poly;
  try {
    poly = std::make_unique<Polygon>(Polygon::from_vertices(c.vertices, false));  // exact data only
  } catch (const InputError& e) {
    reject("polygon", e.what());
  }
  Polygon& P = *poly;
  if (P.reversed()) reject("polygon", "vertices are clockwise; validation would reverse them");
  if (P.vertices() != c.vertices)
    reject("polygon", "validation merges collinear vertices: " + std::to_string(c.vertices.size()) + " given, " +
                          std::to_string(P.size()) + " stored");
  return poly;
}

// metric, fingers, force-closure, quality: common to formats 1 and 2.
std::unique_ptr<Polygon> check_grasp(const Certificate& c) {
  std::unique_ptr<Polygon> poly = check_polygon(c);
  const Polygon& P = *poly;
  const std::size_t n = P.size();

  if (c.metric != "w" && c.metric != "f") reject("metric", "unknown metric '" + c.metric + "' (w or f)");
  const bool mw = c.metric == "w";
  if (c.fingers.size() != 4) reject("fingers", std::to_string(c.fingers.size()) + " fingers, 4 needed");
  Edges ge;
  std::array<Rational, 4> gs;
  for (int j = 0; j < 4; ++j) {
    ge[j] = c.fingers[j].first;
    gs[j] = c.fingers[j].second;
    if (ge[j] >= n) reject("fingers", "finger " + std::to_string(j) + ": edge " + std::to_string(ge[j]) + " >= " + std::to_string(n));
    if (gs[j] < 0 || gs[j] > 1) reject("fingers", "finger " + std::to_string(j) + ": s = " + str(gs[j]) + " not in [0, 1]");
  }

  // force closure, exactly: the four sgn_i det'_i share one non-zero sign
  {
    const Field<Rational> X(P, 0);
    const Facets<Rational> fc = facets(X, ge, false);
    std::string signs;
    int sigma = 0;  // the common sign: the grasp's pattern
    bool fc_ok = true;
    for (int i = 0; i < 4; ++i) {
      const int si = facet_sign(1, i) * sgn(at(fc.det[i], gs));
      signs += si > 0 ? '+' : (si < 0 ? '-' : '0');
      if (i == 0) sigma = si;
      fc_ok = fc_ok && si != 0 && si == sigma;
    }
    if (!fc_ok) reject("force-closure", "signs of (-1)^i det'_i are " + signs);

    // quality
    if (c.lo < 0) reject("quality", "lo = " + str(c.lo) + " < 0");
    if (c.lo > c.hi) reject("quality", "lo = " + str(c.lo) + " > hi = " + str(c.hi));
    if (c.epsilon < 0) reject("quality", "epsilon = " + str(c.epsilon) + " < 0");
    std::pair<int, int> t{-1, -1};
    if (P.rational_normal()) {
      t = quality_tests(X, ge, gs, mw, sigma, c.lo, c.hi, nullptr);
    } else {  // M_f: double intervals; MPFI (128 .. 4096 bits) only for the comparisons they leave open
      std::vector<char> open;
      const std::pair<int, int> d = t = mw ? t : quality_tests(Field<DI>(P, 0), ge, gs, mw, sigma, c.lo, c.hi, &open);
      for (int l = 0; l < kLevels && (t.first < 0 || t.second < 0); ++l) {
        t = quality_tests(Field<Interval>(P, 0, 128ul << l), ge, gs, mw, sigma, c.lo, c.hi, mw ? nullptr : &open);
        t = {d.first >= 0 ? d.first : t.first, d.second >= 0 ? d.second : t.second};
      }
    }
    const std::string qt = std::string("the grasp's ") + (mw ? "M_w" : "M_f");
    if (t.first == 0) reject("quality", qt + " is below lo = " + str(c.lo));
    if (t.second == 0) reject("quality", qt + " is above hi = " + str(c.hi));
    if (t.first < 0 || t.second < 0)
      reject("quality", qt + ": comparison with [lo, hi] undecided at 4096 bits");
  }
  return poly;
}

// Format 1: listed assignments and the cheap bounds cover every assignment.
void check_format1(const Certificate& c, const Polygon& P, Result& r) {
  const std::size_t n = P.size();
  const bool mw = c.metric == "w";
  // listed assignments: canonical, each (edges, pattern) at most once
  std::map<std::pair<Edges, int>, const Listed*> listed;
  for (std::size_t t = 0; t < c.assignments.size(); ++t) {
    const Listed& l = c.assignments[t];
    const std::string w = "assignments[" + std::to_string(t) + "] " + edges_str(l.edges);
    for (int j = 0; j < 4; ++j)
      if (l.edges[j] >= n) reject("assignments", w + ": edge " + std::to_string(l.edges[j]) + " >= " + std::to_string(n));
    for (int j = 0; j < 3; ++j)
      if (l.edges[j] > l.edges[j + 1]) reject("assignments", w + ": edges not non-decreasing");
    if (l.edges[0] == l.edges[2] || l.edges[1] == l.edges[3]) reject("assignments", w + ": an edge three times");
    if (!listed.emplace(std::make_pair(l.edges, l.sigma), &l).second)
      reject("assignments", w + " pattern " + (l.sigma > 0 ? "+" : "-") + " listed twice");
  }

  // every assignment and pattern refuted at k = hi + epsilon
  const Rational k = c.hi + c.epsilon;
  const Fields fs(P, k);
  const CheapBounds cheap(P, mw ? 'w' : 'f', k);
  for_each_canonical(n, [&](const Edges& ed) {
    int cheap_known = -1;  // computed on demand
    for (int sigma : {1, -1}) {
      ++r.assignments_checked;
      auto w = [&] { return edges_str(ed) + " pattern " + (sigma > 0 ? "+" : "-"); };
      auto it = listed.find({ed, sigma});
      if (it != listed.end()) {
        Prover pr{fs, mw, 2 * n, ed, sigma, facets(fs.di, ed, true), r};
        Box box;
        const std::string why = pr.verify(it->second->proof, box);
        if (!why.empty()) reject("proof", w() + ": " + why);
        ++r.refuted_by_proof;
        continue;
      }
      if (cheap_known < 0) cheap_known = cheap.refutes(ed) ? 1 : 0;
      if (!cheap_known)
        reject("coverage", w() + ": not listed, and the cheap bounds do not refute k = " + str(k));
      ++r.refuted_by_cheap_bound;
    }
  });
  if (c.algebraic) check_algebraic(c, k);
}

// Format 2: the records, one per survivor of the table's traversal, in its order;
// verified in chunks by `threads` threads (the first failure in order is the verdict).
void check_format2(std::istream& in, const Certificate& c, const Polygon& P, Result& r, unsigned threads) {
  const bool mw = c.metric == "w";
  const Rational k = c.hi + c.epsilon;
  const Frontier fr(P, mw ? 'w' : 'f', k, c.directions);
  if (!fr.invalid().empty()) reject("directions", fr.invalid());
  const Fields& fs = fr.fields();
  auto verify = [&](const Edges& ed, const std::string& line, std::size_t index, Result& part) {
    const std::string w = "record " + std::to_string(index);
    thread_local Record rec;  // reused: its numbers keep their memory
    parse_record(line, w, &rec);
    if (rec.edges != ed) reject("coverage", w + " is for " + edges_str(rec.edges) + ", the traversal needs " + edges_str(ed));
    if (rec.direction) {
      if (!fr.refutes(ed, rec.d, rec.vertex)) reject("record", w + " " + edges_str(ed) + ": the direction does not refute k = " + str(k));
      ++part.direction_records;
      return;
    }
    Prover pr{fs, mw, 2 * P.size(), ed, 1, facets(fs.di, ed, true), part};  // the facets serve both patterns
    for (int p = 0; p < 2; ++p, pr.sigma = -1) {
      Box box;
      const std::string why = pr.verify(rec.proof[p], box);
      if (!why.empty()) reject("proof", w + " " + edges_str(ed) + " pattern " + (p ? "-" : "+") + ": " + why);
    }
    if (++part.refuted_by_proof, line.size() > (1u << 16)) rec = Record();  // (a long line's proof tree is not kept)
  };
  std::vector<std::pair<Edges, std::string>> chunk;
  std::size_t count = 0;
  auto flush = [&] {
    std::vector<std::exception_ptr> err(chunk.size());
    std::vector<Result> parts(threads);
    std::atomic<std::size_t> next{0};
    auto work = [&](Result& part) {
      for (std::size_t i; (i = next++) < chunk.size();) try {
          verify(chunk[i].first, chunk[i].second, count - chunk.size() + i + 1, part);
        } catch (...) {
          err[i] = std::current_exception();
        }
    };
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work, std::ref(parts[t]));
    work(parts[0]);
    for (auto& th : pool) th.join();
    for (const auto& e : err)
      if (e) std::rethrow_exception(e);
    for (const Result& p : parts)  // the counters of the threads' parts
      r.direction_records += p.direction_records, r.refuted_by_proof += p.refuted_by_proof, r.leaves += p.leaves, r.interval_fallbacks += p.interval_fallbacks;
    chunk.clear();
  };
  std::string line;
  r.nodes = fr.for_each_survivor([&](const Edges& ed) {
    ++r.assignments_checked;
    if (!std::getline(in, line) || parse_end(line) >= 0) reject("coverage", edges_str(ed) + ": no record where the traversal needs one");
    chunk.emplace_back(ed, line);
    if (++count % 1024 == 0) flush();
    return true;
  });
  flush();
  if (!std::getline(in, line) || parse_end(line) != long(count))
    reject("coverage", "expected the end line {\"end\": " + std::to_string(count) + "} after the last record");
  while (std::getline(in, line))
    if (!line.empty()) reject("coverage", "content after the end line");
  if (c.algebraic) check_algebraic(c, k);
}

}  // namespace

Result certify_stream(std::istream& in, unsigned threads) {
  const auto t0 = std::chrono::steady_clock::now();
  Result r;
  Certificate c;
  std::string format, text;
  try {
    // Format 2 is JSON Lines with the header on the first line; anything else is
    // one JSON document (format 1).
    std::getline(in, text);
    const bool header = is_json(text);
    if (!header) {
      std::ostringstream rest;
      rest << in.rdbuf();
      text += "\n" + rest.str();
    }
    if (!parse_certificate(text, &c, &format))
      reject("format", "unknown format " + format + " (expected " + kFormat1 + ", " + kFormat2 + " or " + kFormat3 + ")");
    if (c.format > 1 && !header) reject("format", "a format-2 or -3 header must be the first line");
    r.have_interval = true;
    r.lo = c.lo;
    r.hi = c.hi;
    r.epsilon = c.epsilon;
    const std::unique_ptr<Polygon> P = c.format == 3 ? check_polygon(c) : check_grasp(c);
    if (c.format == 1) check_format1(c, *P, r);
    else if (c.format == 2) check_format2(in, c, *P, r, std::max(1u, threads));
    else check_friction(in, c, *P, r);
    r.certified = true;
  } catch (const Reject& e) {
    r.check = e.check;
    r.data = e.data;
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

Result certify_text(const std::string& text, unsigned threads) {
  std::istringstream in(text);
  return certify_stream(in, threads);
}

Result certify_file(const std::string& path, unsigned threads) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(ErrorCode::FileNotFound, "cannot read certificate '" + echo(path) + "': it is a directory");
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(ErrorCode::FileNotFound, "cannot read certificate '" + echo(path) + "'");
  return certify_stream(f, threads);
}

std::string Result::summary() const {
  if (!certified) return cut_line("REJECTED: " + check + ": " + data);  // one line, input escaped
  return "CERTIFIED [" + str(lo) + ", " + str(Rational(hi + epsilon)) + ") gap " + str(epsilon) + "\n  in decimals, rounded outward: [" +
         Interval(lo, 128).lower_string(17) + ", " + Interval(Rational(hi + epsilon), 128).upper_string(17) + "), gap " +
         Interval(epsilon, 128).upper_string(3);
}

std::string Result::json() const {
  using J = nlohmann::ordered_json;
  J j{{"verdict", certified ? "CERTIFIED" : "REJECTED"}, {"check", certified ? J(nullptr) : J(check)}};
  if (!certified) j["data"] = data;
  const Rational top = hi + epsilon;
  j["interval"] = have_interval ? J{{"lo", str(lo)}, {"hi", str(top)}} : J(nullptr);
  if (have_interval)
    j["interval_decimal"] = {{"lo", Interval(lo, 128).lower_string(17)}, {"hi", Interval(top, 128).upper_string(17)}};
  j["epsilon"] = have_interval ? J(str(epsilon)) : J(nullptr);
  const std::pair<const char*, std::size_t> counts[] = {{"assignments_checked", assignments_checked}, {"refuted_by_cheap_bound", refuted_by_cheap_bound},
      {"refuted_by_proof", refuted_by_proof}, {"direction_records", direction_records}, {"nodes", nodes}, {"leaves", leaves}, {"interval_fallbacks", interval_fallbacks}};
  for (const auto& [key, count] : counts) j[key] = count;
  j["seconds"] = seconds;
  return j.dump(2);
}

}  // namespace grasp::certify
