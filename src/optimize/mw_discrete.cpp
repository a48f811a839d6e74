// --method discrete for M_w: the paper's §4 baseline. The boundary is cut into K
// equally spaced points by arc length, starting at vertex 0; these points and the
// vertices (s = 0 and s = 1 on each edge) are the candidate finger positions. Every
// edge quadruple and triple (one edge twice) whose normals positively span the
// force plane is enumerated, and every placement of the fingers on the candidates
// of their edges is evaluated in floating point (fast_eval.hpp). The best placement
// is re-evaluated exactly (finish_result).
//
// Exact s: on a rational-normal polygon (all edge lengths rational) the perimeter
// and the points' arc lengths are rational, and s = (arc - start of edge) / L is
// exact. Otherwise s is the float position rounded to the nearest multiple of 2^-32
// (the point then moves by at most L * 2^-33 along its edge).
#include <algorithm>
#include <chrono>
#include <cmath>

#include "optimize/internal.hpp"
#include "optimize/mw_problem.hpp"

namespace grasp::optimizer {

namespace {

struct Candidate {
  Rational s;
  W3 w;
};

std::vector<std::vector<Candidate>> candidates(const Polygon& P, const FastPolygon& F, int K) {
  const std::size_t n = P.size();
  std::vector<std::vector<Rational>> pos(n);
  for (std::size_t j = 0; j < n; ++j) pos[j] = {Rational(0), Rational(1)};
  if (P.rational_normal()) {
    Rational per = 0;
    std::vector<Rational> start(n);
    for (std::size_t j = 0; j < n; ++j) {
      start[j] = per;
      per += P.edge(j).len;
    }
    std::size_t j = 0;
    for (int k = 0; k < K; ++k) {
      const Rational arc = per * k / K;
      while (j + 1 < n && arc >= start[j] + P.edge(j).len) ++j;
      Rational s = (arc - start[j]) / P.edge(j).len;
      s.canonicalize();
      pos[j].push_back(s);
    }
  } else {
    double per = 0;
    std::vector<double> start(n);
    for (std::size_t j = 0; j < n; ++j) {
      start[j] = per;
      per += P.edge(j).L;
    }
    std::size_t j = 0;
    const double scale = std::ldexp(1.0, 32);
    for (int k = 0; k < K; ++k) {
      const double arc = per * k / K;
      while (j + 1 < n && arc >= start[j] + P.edge(j).L) ++j;
      const double s = std::min(1.0, std::max(0.0, (arc - start[j]) / P.edge(j).L));
      Rational q(Integer(static_cast<long>(std::llround(s * scale))), Integer(1));
      q /= Rational(scale);
      q.canonicalize();
      pos[j].push_back(q);
    }
  }
  std::vector<std::vector<Candidate>> out(n);
  for (std::size_t j = 0; j < n; ++j) {
    std::sort(pos[j].begin(), pos[j].end());
    pos[j].erase(std::unique(pos[j].begin(), pos[j].end()), pos[j].end());
    for (const Rational& s : pos[j]) out[j].push_back(Candidate{s, F.wrench(j, to_double(s))});
  }
  return out;
}

inline W3 sub(const W3& a, const W3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline W3 add(const W3& a, const W3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline double dist(double D, const W3& N) { return std::fabs(D) / std::sqrt(dot(N, N)); }

}  // namespace

OptimizeResult optimize_mw_discrete(const Polygon& poly, const OptimizeOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  OptimizeResult r;
  const FastPolygon F(poly);
  const auto cand = candidates(poly, F, o.resolution);
  r.assignments = assignment_count(poly.size());
  double best = 0;
  Grasp bestg;
  bool found = false;
  std::vector<double> angle(poly.size());
  for (std::size_t e = 0; e < poly.size(); ++e) angle[e] = std::atan2(F.ny[e], F.nx[e]);
  for_each_assignment(poly.size(), [&](const Assignment& a) {
    // skip edges whose normals do not positively span the force plane (the largest
    // angular gap between them is at least pi)
    double ang[4];
    for (int j = 0; j < 4; ++j) ang[j] = angle[a.edges[j]];
    std::sort(ang, ang + 4);
    const double maxgap = std::max({ang[1] - ang[0], ang[2] - ang[1], ang[3] - ang[2], ang[0] + 2 * M_PI - ang[3]});
    if (maxgap >= M_PI) {
      ++r.pruned;
      return;
    }
    const auto &c0 = cand[a.edges[0]], &c1 = cand[a.edges[1]], &c2 = cand[a.edges[2]], &c3 = cand[a.edges[3]];
    const bool same01 = a.edges[0] == a.edges[1], same12 = a.edges[1] == a.edges[2], same23 = a.edges[2] == a.edges[3];
    for (std::size_t i0 = 0; i0 < c0.size(); ++i0) {
      const W3& w0 = c0[i0].w;
      for (std::size_t i1 = same01 ? i0 + 1 : 0; i1 < c1.size(); ++i1) {
        const W3& w1 = c1[i1].w;
        const W3 c01 = crossw(w0, w1);
        for (std::size_t i2 = same12 ? i1 + 1 : 0; i2 < c2.size(); ++i2) {
          const W3& w2 = c2[i2].w;
          const W3 c02 = crossw(w0, w2), c12 = crossw(w1, w2);
          // facet 3 (fingers 0, 1, 2) does not depend on finger 3
          const double D3 = dot(c01, w2);
          const W3 N3 = sub(add(c01, c12), c02);
          const double q3 = D3 != 0 ? dist(D3, N3) : 0;
          const std::size_t first3 = same23 ? i2 + 1 : 0;
          if (c3.size() > first3) r.evaluations += c3.size() - first3;
          if (q3 <= best) continue;  // no placement of finger 3 can beat the best
          const double s3 = -D3;     // (-1)^3 D_3
          for (std::size_t i3 = first3; i3 < c3.size(); ++i3) {
            const W3& w3 = c3[i3].w;
            const double D2 = dot(c01, w3);
            if (!(D2 * s3 > 0)) continue;
            const double D1 = dot(c02, w3);
            if (!(-D1 * s3 > 0)) continue;
            const double D0 = dot(c12, w3);
            if (!(D0 * s3 > 0)) continue;
            double q = q3;
            q = std::min(q, dist(D2, add(c01, crossw(sub(w1, w0), w3))));
            if (q <= best) continue;
            q = std::min(q, dist(D1, add(c02, crossw(sub(w2, w0), w3))));
            if (q <= best) continue;
            q = std::min(q, dist(D0, add(c12, crossw(sub(w2, w1), w3))));
            if (q <= best) continue;
            best = q;
            found = true;
            bestg = Grasp{Finger{a.edges[0], c0[i0].s}, Finger{a.edges[1], c1[i1].s}, Finger{a.edges[2], c2[i2].s},
                          Finger{a.edges[3], c3[i3].s}};
          }
        }
      }
    }
  });
  if (found) {
    r.fingers = bestg;
    finish_result(poly, o, r);
  } else {  // optimize() says why in a note
    r.found = false;
    r.metric = o.metric;
    r.method = o.method;
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace grasp::optimizer
