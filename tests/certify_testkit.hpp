// Test-side (untrusted) helpers that build grasp-certificate-1 files: a float model
// of the wrench algebra, a box search for the best grasp of one assignment, and a
// proof builder that solves, per box, the small LP for the leaf weights (mu for M_w,
// lambda for M_f) and splits the box when no leaf refutes it. Everything here is
// double precision and unchecked: the checker in certify/ is what decides.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "canonical_testutil.hpp"
#include "grasp/certify.hpp"
#include "grasp/polygon.hpp"

namespace testkit {

using grasp::Point;
using grasp::Polygon;
using grasp::Rational;
using json = nlohmann::json;
using Edges = std::array<std::size_t, 4>;
using S = std::array<double, 4>;
constexpr int kOth[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};

inline std::string q(const Rational& r) { return r.get_str(); }
inline Rational dyadic(double x, int bits = 40) {  // round(x 2^bits) / 2^bits, exact
  Rational r(std::nearbyint(std::ldexp(x, bits)));
  mpq_div_2exp(r.get_mpq_t(), r.get_mpq_t(), bits);
  return r;
}

struct DEdge {
  double nx, ny, m0, len2, L;
};
struct Model {
  std::vector<DEdge> e;
  double rho2;
  explicit Model(const Polygon& P) : rho2(grasp::to_double(P.rho2())) {
    for (const auto& d : P.edges())
      e.push_back({grasp::to_double(d.nx), grasp::to_double(d.ny), grasp::to_double(d.m0),
                   grasp::to_double(d.len2), std::sqrt(grasp::to_double(d.len2))});
  }
  using V3 = std::array<double, 3>;
  static V3 cross(const V3& a, const V3& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  }
  // det'_i and K_i at s
  void facets(const Edges& ed, const S& s, double det[4], V3 K[4]) const {
    V3 r[4];
    for (int j = 0; j < 4; ++j) {
      const DEdge& d = e[ed[j]];
      r[j] = {d.nx, d.ny, d.m0 + s[j] * d.len2};
    }
    for (int i = 0; i < 4; ++i) {
      const int a = kOth[i][0], b = kOth[i][1], c = kOth[i][2];
      const V3 ab = cross(r[a], r[b]), bc = cross(r[b], r[c]), ca = cross(r[c], r[a]);
      det[i] = r[a][0] * bc[0] + r[a][1] * bc[1] + r[a][2] * bc[2];
      for (int x = 0; x < 3; ++x) K[i][x] = e[ed[c]].L * ab[x] + e[ed[a]].L * bc[x] + e[ed[b]].L * ca[x];
    }
  }
  V3 vrow(std::size_t v) const {
    const DEdge& d = e[v / 2];
    return {d.nx, d.ny, d.m0 + (v % 2 ? d.len2 : 0.0)};
  }
  // Signed quality for pattern sigma: min over facets of sgn_i det_i / (facet norm);
  // equals the quality when positive, negative when the grasp is not of this pattern.
  double quality(char metric, const Edges& ed, int sigma, const S& s) const {
    double det[4];
    V3 K[4];
    facets(ed, s, det, K);
    double best = INFINITY;
    for (int i = 0; i < 4; ++i) {
      const double sg = (i % 2 ? -sigma : sigma), d = sg * det[i];
      double den;
      if (metric == 'w') {
        den = std::sqrt(K[i][0] * K[i][0] + K[i][1] * K[i][1] + rho2 * K[i][2] * K[i][2]);
      } else {
        den = -INFINITY;
        for (std::size_t v = 0; v < 2 * e.size(); ++v) {
          const V3 r = vrow(v);
          den = std::max(den, -sg * (K[i][0] * r[0] + K[i][1] * r[1] + K[i][2] * r[2]) / e[v / 2].L);
        }
        if (den <= 0) den = 1e-300;
      }
      best = std::min(best, d / den);
    }
    return best;
  }
};

struct Box {
  std::array<Rational, 4> lo{0, 0, 0, 0}, hi{1, 1, 1, 1};
  double l(int j) const { return grasp::to_double(lo[j]); }
  double h(int j) const { return grasp::to_double(hi[j]); }
};

// Grid search, then a compass search, for the best signed quality in the box.
inline std::pair<S, double> best_in_box(const Model& M, char metric, const Edges& ed, int sigma, const Box& b,
                                        int grid = 6) {
  S best{}, s{};
  double bq = -INFINITY;
  for (int i0 = 0; i0 <= grid; ++i0)
    for (int i1 = 0; i1 <= grid; ++i1)
      for (int i2 = 0; i2 <= grid; ++i2)
        for (int i3 = 0; i3 <= grid; ++i3) {
          const int id[4] = {i0, i1, i2, i3};
          for (int j = 0; j < 4; ++j) s[j] = b.l(j) + (b.h(j) - b.l(j)) * id[j] / grid;
          const double v = M.quality(metric, ed, sigma, s);
          if (v > bq) bq = v, best = s;
        }
  double step = 1.0 / grid;
  for (int it = 0; it < 200 && step > 1e-12; ++it) {
    bool moved = false;  // moves along one or two coordinates (the quality has ridges)
    for (int j = 0; j < 4; ++j)
      for (int j2 = j; j2 < 4; ++j2)
        for (int d1 : {-1, 1})
          for (int d2 : {-1, 0, 1}) {
            S t = best;
            t[j] = std::clamp(t[j] + d1 * step * (b.h(j) - b.l(j)), b.l(j), b.h(j));
            t[j2] = std::clamp(t[j2] + d2 * step * (b.h(j2) - b.l(j2)), b.l(j2), b.h(j2));
            const double v = M.quality(metric, ed, sigma, t);
            if (v > bq) bq = v, best = t, moved = true;
          }
    if (!moved) step /= 2;
  }
  return {best, bq};
}

// min over y in the simplex of max_c sum_i y_i H[i][c] (a matrix game), by the
// simplex method on  max sum y  s.t.  (H + C)^T y <= 1, y >= 0  (Bland's rule).
inline double solve_game(const std::vector<std::array<double, 16>>& H, std::vector<double>* y_out) {
  const std::size_t m = H.size(), rows = 16, cols = m + rows;
  double lo = INFINITY;
  for (const auto& h : H)
    for (double x : h) lo = std::min(lo, x);
  const double C = 1 - lo;
  std::vector<std::vector<double>> T(rows + 1, std::vector<double>(cols + 1, 0));
  std::vector<std::size_t> basis(rows);
  for (std::size_t c = 0; c < rows; ++c) {
    for (std::size_t i = 0; i < m; ++i) T[c][i] = H[i][c] + C;
    T[c][m + c] = 1;
    T[c][cols] = 1;
    basis[c] = m + c;
  }
  for (std::size_t i = 0; i < m; ++i) T[rows][i] = -1;  // objective row: maximise sum y
  for (int iter = 0; iter < 10000; ++iter) {
    std::size_t enter = cols;
    for (std::size_t j = 0; j < cols; ++j)
      if (T[rows][j] < -1e-12) {
        enter = j;
        break;
      }
    if (enter == cols) break;
    std::size_t leave = rows;
    double ratio = INFINITY;
    for (std::size_t r = 0; r < rows; ++r)
      if (T[r][enter] > 1e-12) {
        const double t = T[r][cols] / T[r][enter];
        if (t < ratio - 1e-15 || (t < ratio + 1e-15 && leave < rows && basis[r] < basis[leave])) ratio = t, leave = r;
      }
    if (leave == rows) return INFINITY;  // unbounded: cannot happen with H + C >= 1
    const double p = T[leave][enter];
    for (double& x : T[leave]) x /= p;
    for (std::size_t r = 0; r <= rows; ++r)
      if (r != leave && T[r][enter] != 0) {
        const double f = T[r][enter];
        for (std::size_t j = 0; j <= cols; ++j) T[r][j] -= f * T[leave][j];
      }
    basis[leave] = enter;
  }
  std::vector<double> y(m, 0);
  for (std::size_t r = 0; r < rows; ++r)
    if (basis[r] < m) y[basis[r]] = std::max(0.0, T[r][cols]);  // drift can make it < 0
  double sum = 0;
  for (double x : y) sum += x;
  if (!(sum > 0)) return INFINITY;
  for (double& x : y) x /= sum;
  *y_out = y;
  double val = -INFINITY;  // recompute the game value for the normalised y
  for (std::size_t c = 0; c < rows; ++c) {
    double g = 0;
    for (std::size_t i = 0; i < m; ++i) g += y[i] * H[i][c];
    val = std::max(val, g);
  }
  return val;
}

struct ProofBuilder {
  const Polygon& P;
  Model M;
  char metric;
  Rational k;
  double kd;
  int max_depth = 10;
  int force_split = 0;  // split this many levels even when a leaf would do
  std::size_t leaves = 0;

  ProofBuilder(const Polygon& poly, char m, const Rational& level)
      : P(poly), M(poly), metric(m), k(level), kd(grasp::to_double(level)) {}

  S corner(const Box& b, int c) const {
    S s;
    for (int j = 0; j < 4; ++j) s[j] = (c >> j & 1) ? b.h(j) : b.l(j);
    return s;
  }

  // A leaf for the box, or null when the LP finds none with a clear margin.
  json leaf(const Edges& ed, int sigma, const Box& b) {
    std::vector<std::array<double, 16>> H;
    std::vector<std::array<Rational, 3>> vs;  // M_w: the v_i
    std::vector<std::pair<int, std::size_t>> iv;  // M_f: the (facet, vertex) of each weight
    double det[4];
    Model::V3 K[4];
    if (metric == 'w') {
      const S ref = best_in_box(M, metric, ed, sigma, b, 4).first;
      M.facets(ed, ref, det, K);
      double v[4][3];
      for (int i = 0; i < 4; ++i) {
        const double t[3] = {K[i][0], K[i][1], std::sqrt(M.rho2) * K[i][2]};
        const double nrm = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
        std::array<Rational, 3> vr;
        for (int x = 0; x < 3; ++x) {
          v[i][x] = nrm > 0 ? t[x] / nrm * (1 - 1e-9) : 0.0;
          vr[x] = dyadic(v[i][x]);
          v[i][x] = grasp::to_double(vr[x]);
        }
        vs.push_back(vr);
      }
      H.assign(4, {});
      for (int c = 0; c < 16; ++c) {
        M.facets(ed, corner(b, c), det, K);
        for (int i = 0; i < 4; ++i) {
          const double sg = (i % 2 ? -sigma : sigma);
          H[i][c] = sg * det[i] - kd * (v[i][0] * K[i][0] + v[i][1] * K[i][1] + std::sqrt(M.rho2) * v[i][2] * K[i][2]);
        }
      }
    } else {
      for (int i = 0; i < 4; ++i)
        for (std::size_t v = 0; v < 2 * M.e.size(); ++v) iv.push_back({i, v});
      H.assign(iv.size(), {});
      for (int c = 0; c < 16; ++c) {
        M.facets(ed, corner(b, c), det, K);
        for (std::size_t t = 0; t < iv.size(); ++t) {
          const int i = iv[t].first;
          const double sg = (i % 2 ? -sigma : sigma);
          const Model::V3 r = M.vrow(iv[t].second);
          H[t][c] = sg * (det[i] + kd * (K[i][0] * r[0] + K[i][1] * r[1] + K[i][2] * r[2]) / M.e[iv[t].second / 2].L);
        }
      }
    }
    double scale = 0;
    for (const auto& h : H)
      for (double x : h) scale = std::max(scale, std::fabs(x));
    if (!(scale > 0)) return nullptr;
    for (auto& h : H)
      for (double& x : h) x /= scale;  // entries in [-1, 1]: a well-conditioned game
    std::vector<double> y;
    const double val = solve_game(H, &y) * scale;
    if (!(val < -1e-7 * scale)) return nullptr;
    ++leaves;
    const double ymax = *std::max_element(y.begin(), y.end());
    if (metric == 'w') {
      json mu = json::array(), v = json::array();
      for (int i = 0; i < 4; ++i) {
        mu.push_back(q(dyadic(y[i] / ymax)));
        v.push_back({q(vs[i][0]), q(vs[i][1]), q(vs[i][2])});
      }
      return json{{"mu", mu}, {"v", v}};
    }
    json lam = json::array();
    for (std::size_t t = 0; t < iv.size(); ++t)
      if (y[t] > 1e-14 * ymax)
        lam.push_back({{"facet", iv[t].first}, {"vertex", iv[t].second}, {"weight", q(dyadic(y[t] / ymax))}});
    return json{{"lambda", lam}};
  }

  // A proof tree for the box (null when depth runs out).
  json proof(const Edges& ed, int sigma, const Box& b = Box(), int depth = 0) {
    if (depth >= force_split) {
      json l = leaf(ed, sigma, b);
      if (!l.is_null() || depth >= max_depth) return l;
    }
    int j = 0;
    for (int t = 1; t < 4; ++t)
      if (b.hi[t] - b.lo[t] > b.hi[j] - b.lo[j]) j = t;
    const Rational mid = (b.lo[j] + b.hi[j]) / 2;
    Box lo = b, hi = b;
    lo.hi[j] = mid;
    hi.lo[j] = mid;
    json L = proof(ed, sigma, lo, depth + 1);
    if (L.is_null()) return nullptr;
    json R = proof(ed, sigma, hi, depth + 1);
    if (R.is_null()) return nullptr;
    return json{{"split", {{"finger", j}, {"at", q(mid)}}}, {"low", L}, {"high", R}};
  }
};

struct Spec {
  std::vector<Point> vertices;
  char metric = 'w';
  std::array<std::pair<std::size_t, Rational>, 4> fingers;
  Rational lo, hi, epsilon;
};

inline json base_json(const Spec& sp) {
  json j;
  j["format"] = "grasp-certificate-1";
  j["vertices"] = json::array();
  for (const auto& p : sp.vertices) j["vertices"].push_back({q(p.x), q(p.y)});
  j["metric"] = std::string(1, sp.metric);
  j["fingers"] = json::array();
  for (const auto& f : sp.fingers) j["fingers"].push_back({{"edge", f.first}, {"s", q(f.second)}});
  j["quality"] = {{"lo", q(sp.lo)}, {"hi", q(sp.hi)}};
  j["epsilon"] = q(sp.epsilon);
  j["assignments"] = json::array();
  return j;
}

// A full certificate: a proof for every assignment the checker's cheap bounds leave.
// *missing counts the (assignment, pattern) pairs for which no proof was found.
inline json build_certificate(const Spec& sp, int* missing = nullptr, int force_split = 0) {
  json j = base_json(sp);
  const Polygon P = Polygon::from_vertices(sp.vertices);
  const Rational k = sp.hi + sp.epsilon;
  const grasp::certify::CheapBounds cheap(P, sp.metric, k);
  ProofBuilder pb(P, sp.metric, k);
  pb.force_split = force_split;
  int miss = 0;
  for (const Edges& ed : gt::canonical_assignments(P.size())) {
    if (cheap.refutes(ed)) continue;
    for (int sigma : {1, -1}) {
      json pr = pb.proof(ed, sigma);
      if (pr.is_null()) {
        ++miss;
        continue;
      }
      j["assignments"].push_back({{"edges", ed}, {"pattern", sigma > 0 ? "+" : "-"}, {"proof", pr}});
    }
  }
  if (missing) *missing = miss;
  return j;
}

inline grasp::certify::Result certify(const json& j) { return grasp::certify::certify_text(j.dump()); }

inline std::vector<Point> pts(const std::vector<std::pair<Rational, Rational>>& v) {
  std::vector<Point> out;
  for (const auto& p : v) out.push_back({p.first, p.second});
  return out;
}

// The hand-derived optima (see test_certify.cpp): unit square and 2 x 1 rectangle, M_w.
inline Spec square_mw() {  // derivation in test_certify.cpp
  Spec sp;
  sp.vertices = pts({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  sp.metric = 'w';
  sp.fingers = {{{0, 1}, {1, 0}, {2, 1}, {3, 0}}};
  sp.lo = Rational(46291004988, 100000000000);  // sqrt(3/14) = 0.46291004988627573...
  sp.hi = Rational(46291004989, 100000000000);
  sp.epsilon = Rational(1, 1000);
  return sp;
}

inline Spec rectangle_mw() {
  Spec sp;
  sp.vertices = pts({{0, 0}, {2, 0}, {2, 1}, {0, 1}});
  sp.metric = 'w';
  sp.fingers = {{{0, Rational(3, 4)}, {1, 0}, {2, Rational(3, 4)}, {3, 0}}};
  sp.lo = Rational(42008402520, 100000000000);  // sqrt(3/17) = 0.42008402520840...
  sp.hi = Rational(42008402521, 100000000000);
  sp.epsilon = Rational(1, 1000);
  return sp;
}

}  // namespace testkit
