#include "complex/mf_data.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "grasp/algebraic.hpp"

namespace grasp::complex {

std::vector<std::array<double, 9>> wd_block_bounds(const std::vector<std::array<double, 3>>& w) {
  std::vector<PointBox> out;
  for (std::size_t lo = 0; lo < w.size(); lo += MfPolygon::kWdBlock) {
    PointBox& b = out.emplace_back(kEmptyBox);
    for (std::size_t v = lo; v < std::min(w.size(), lo + MfPolygon::kWdBlock); ++v) box_add(b, w[v]);
  }
  return out;
}

MfPolygon make_mf_polygon(const Polygon& P, const Point* origin) {
  MfPolygon M;
  M.n = P.size();
  M.rational_normal = P.rational_normal();
  const Point c = P.centroid();
  M.R.reserve(M.n), M.len2.reserve(M.n), M.L.reserve(M.n), M.vrow.reserve(2 * M.n), M.w.reserve(2 * M.n);  // (no copies of rationals)
  for (std::size_t j = 0; j < M.n; ++j) {
    const Edge& e = P.edge(j);
    Rational m0 = e.m0;
    if (origin) m0 += grasp::cross(Rational(c.x - origin->x), Rational(c.y - origin->y), e.nx, e.ny);  // cross(a - o, N) = cross(a - c, N) + cross(c - o, N)
    M.R.push_back(Row{e.nx, e.ny, m0});
    M.len2.push_back(e.len2);
    if (e.rational_length) {
      M.L.push_back(e.len);
    } else {
      // the simplest rational within a relative 2^-50 of L: small numbers for the
      // exact surrogate computations
      Interval L = sqrt(Interval(e.len2, 128));
      const Rational lo = L.lower_rational(), hi = L.upper_rational();
      const Rational tol = lo / Rational(Integer(1) << 50);
      M.L.push_back(simplest_rational(lo - tol, hi + tol));
    }
    M.Rd.push_back({to_double(e.nx), to_double(e.ny), to_double(m0)});
    M.len2d.push_back(to_double(e.len2));
    M.Ld.push_back(e.L);
    M.ux.push_back(e.unx);
    M.uy.push_back(e.uny);
  }
  for (std::size_t v = 0; v < 2 * M.n; ++v) {
    const std::size_t j = v / 2;
    Row r = M.R[j];
    if (v % 2) r[2] += M.len2[j];
    M.vrow.push_back(r);
    M.w.push_back({r[0] / M.L[j], r[1] / M.L[j], r[2] / M.L[j]});
    const double Lj = M.Ld[j];
    M.wd.push_back({M.ux[j], M.uy[j], to_double(r[2]) / Lj});
  }
  M.wd_blocks = wd_block_bounds(M.wd);
  M.dir_class = normal_direction_classes(P);  // same unit normal iff N_a, N_b are positive multiples
  M.tau_plus = -std::numeric_limits<double>::infinity();
  M.tau_minus = -std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < M.n; ++j) {
    M.tau_lo.push_back(M.wd[2 * j][2]);
    M.tau_hi.push_back(M.wd[2 * j + 1][2]);
    M.tau_plus = std::max(M.tau_plus, M.tau_hi[j]);
    M.tau_minus = std::max(M.tau_minus, -M.tau_lo[j]);
  }
  std::vector<std::size_t> idx(M.n);
  std::iota(idx.begin(), idx.end(), 0);
  std::vector<double> ang(M.n);
  for (std::size_t j = 0; j < M.n; ++j) ang[j] = std::atan2(-M.uy[j], -M.ux[j]);
  std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return ang[a] < ang[b]; });
  for (std::size_t k : idx) {
    M.adv_angle.push_back(ang[k]);
    M.adv_edge.push_back(k);
  }
  return M;
}

namespace {

// Into D, reusing its vectors' storage (a leaf of the search calls this for every
// assignment; fresh vectors of 8n affine functions each time cost page faults). R, len2,
// L: the polygon's per-edge rows, squared lengths and lengths in T (MfPolygon's exact
// ones or their doubles).
template <class T, class Rows>
void build(const MfPolygon& M, const Assignment& A, const Rows& R, const std::vector<T>& len2, const std::vector<T>& length,
           AssignData<T>& D) {
  D.A = A;
  std::array<AffVec<T>, 4> r;
  std::array<T, 4> L;
  for (int j = 0; j < 4; ++j) {
    const std::size_t e = A.edges[j];
    r[j] = {Aff<T>::constant(R[e][0]), Aff<T>::constant(R[e][1]), Aff<T>::variable(j, len2[e], R[e][2])};
    L[j] = length[e];
  }
  const std::size_t nv = 2 * M.n;
  for (int i = 0; i < 4; ++i) {
    const int a = kOthers[i][0], b = kOthers[i][1], c = kOthers[i][2];
    D.det[i] = dot(r[a], cross(r[b], r[c]));
    const AffVec<T> ab = cross(r[a], r[b]), bc = cross(r[b], r[c]), ca = cross(r[c], r[a]);
    for (int k = 0; k < 3; ++k) D.K[i][k] = ab[k] * L[c] + bc[k] * L[a] + ca[k] * L[b];
    D.Kw[i].resize(nv);
  }
}

}  // namespace

AssignData<double> build_double(const MfPolygon& M, const Assignment& A) {
  AssignData<double> D;
  build_double(M, A, D);
  return D;
}

void build_double(const MfPolygon& M, const Assignment& A, AssignData<double>& D, bool with_kw) {
  build<double>(M, A, M.Rd, M.len2d, M.Ld, D);
  if (with_kw) fill_kw(M, D);
}

void fill_kw(const MfPolygon& M, AssignData<double>& D) {
  const std::size_t nv = 2 * M.n;
  for (int i = 0; i < 4; ++i)
    for (std::size_t v = 0; v < nv; ++v) D.Kw[i][v] = kw_of(D.K[i], M.wd[v]);
}

AssignData<Rational> build_exact(const MfPolygon& M, const Assignment& A, bool with_kw) {
  AssignData<Rational> D;
  build<Rational>(M, A, M.R, M.len2, M.L, D);
  const std::size_t nv = 2 * M.n;
  for (int i = 0; i < 4; ++i) {
    if (!with_kw) {
      D.Kw[i].clear();
      continue;
    }
    for (std::size_t v = 0; v < nv; ++v) D.Kw[i][v] = dot_const(D.K[i], M.w[v]);
  }
  return D;
}

std::array<FacetCross, 4> facet_crosses(const MfPolygon& M, const Assignment& A) {
  std::array<AffVec<Rational>, 4> r;
  for (int j = 0; j < 4; ++j) {
    const std::size_t e = A.edges[j];
    r[j] = {Aff<Rational>::constant(M.R[e][0]), Aff<Rational>::constant(M.R[e][1]),
            Aff<Rational>::variable(j, M.len2[e], M.R[e][2])};
  }
  std::array<FacetCross, 4> out;
  for (int i = 0; i < 4; ++i) {
    FacetCross& f = out[i];
    f.a = kOthers[i][0];
    f.b = kOthers[i][1];
    f.c = kOthers[i][2];
    f.ab = cross(r[f.a], r[f.b]);
    f.bc = cross(r[f.b], r[f.c]);
    f.ca = cross(r[f.c], r[f.a]);
  }
  return out;
}

std::array<Aff<Rational>, 4> facet_dets(const MfPolygon& M, const Assignment& A) {
  std::array<AffVec<Rational>, 4> r;
  for (int j = 0; j < 4; ++j) {
    const std::size_t e = A.edges[j];
    r[j] = {Aff<Rational>::constant(M.R[e][0]), Aff<Rational>::constant(M.R[e][1]),
            Aff<Rational>::variable(j, M.len2[e], M.R[e][2])};
  }
  std::array<Aff<Rational>, 4> det;
  for (int i = 0; i < 4; ++i) det[i] = dot(r[kOthers[i][0]], cross(r[kOthers[i][1]], r[kOthers[i][2]]));
  return det;
}

std::vector<int> search_patterns(const Assignment& A) {
  for (int j = 0; j < 3; ++j)
    if (A.edges[j] == A.edges[j + 1]) return {+1};
  return {+1, -1};
}

double mf_value(const AssignData<double>& D, int sigma, const std::array<double, 4>& s, std::array<double, 4>* G,
                std::array<double, 4>* Anum) {
  double m = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) {
    const double sg = facet_sign(sigma, i);
    const double a = sg * D.det[i](s);
    double g = -std::numeric_limits<double>::infinity();
    for (const auto& kw : D.Kw[i]) g = std::max(g, -sg * kw(s));
    if (G) (*G)[i] = g;
    if (Anum) (*Anum)[i] = a;
    if (!(a > 0) || !(g > 0)) {
      m = 0;
      continue;
    }
    m = std::min(m, a / g);
  }
  return m;
}

namespace {

// f's values at the 16 corners: corner m has s_j = bit j of m. Aff's value is
// c4 + c0 s0 + c1 s1 + c2 s2 + c3 s3 in that order; at a corner the products are the
// coefficients or zeros, so adding the set bits' coefficients in ascending order gives
// the same doubles.
inline void corner_values(const Aff<double>& f, double* t) {
  t[0] = f.c[4] + 0.0;
  for (int m = 1; m < 16; ++m) {
    const int j = 31 - __builtin_clz(unsigned(m));
    t[m] = t[m & ~(1 << j)] + f.c[j];
  }
}

}  // namespace

double mf_corner_best(const AssignData<double>& D, int sigma) {
  std::array<double, 16> val;
  val.fill(std::numeric_limits<double>::infinity());
  for (int i = 0; i < 4; ++i) {
    const double sg = facet_sign(sigma, i);
    double a[16], t[16], ext[16];
    corner_values(D.det[i], a);
    // g_i = max_v -sg kw_v: -min_v kw_v for sg = +1, max_v kw_v for sg = -1
    for (int m = 0; m < 16; ++m) ext[m] = sg > 0 ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
    for (const auto& kw : D.Kw[i]) {
      corner_values(kw, t);
      if (sg > 0)
        for (int m = 0; m < 16; ++m) ext[m] = std::min(ext[m], t[m]);
      else
        for (int m = 0; m < 16; ++m) ext[m] = std::max(ext[m], t[m]);
    }
    for (int m = 0; m < 16; ++m) {
      const double am = sg * a[m], g = sg > 0 ? -ext[m] : ext[m];
      if (!(am > 0) || !(g > 0))
        val[m] = 0;
      else
        val[m] = std::min(val[m], am / g);
    }
  }
  double best = 0;
  for (double v : val) best = std::max(best, v);
  return best;
}

CheapBound cheap_bound(const MfPolygon& M, const Assignment& A) {
  CheapBound b;
  // torque projection
  double umax = -std::numeric_limits<double>::infinity(), lmin = std::numeric_limits<double>::infinity();
  for (std::size_t e : A.edges) {
    umax = std::max(umax, M.tau_hi[e]);
    lmin = std::min(lmin, M.tau_lo[e]);
  }
  b.torque = std::max(0.0, std::min(umax / M.tau_minus, -lmin / M.tau_plus));
  // force plane: distinct normals sorted by angle
  std::array<std::size_t, 4> e = A.edges;
  std::array<double, 4> ang;
  int k = 0;
  for (int j = 0; j < 4; ++j) {
    bool dup = false;
    for (int q = 0; q < j; ++q) dup = dup || M.dir_class[e[q]] == M.dir_class[e[j]];
    if (dup) continue;
    e[k] = e[j];
    ang[k] = std::atan2(M.uy[e[j]], M.ux[e[j]]);
    ++k;
  }
  if (k < 3) return b.force = 0, b;
  std::array<int, 4> ord{0, 1, 2, 3};
  for (int x = 1; x < k; ++x)  // insertion sort of at most four angles
    for (int y = x; y > 0 && ang[ord[y]] < ang[ord[y - 1]]; --y) std::swap(ord[y], ord[y - 1]);
  double best = std::numeric_limits<double>::infinity();
  for (int q = 0; q < k; ++q) {
    const std::size_t p = e[ord[q]], pp = e[ord[(q + 1) % k]];
    const double px = M.ux[p], py = M.uy[p], qx = M.ux[pp], qy = M.uy[pp];
    const double cr = px * qy - py * qx;  // > 0 iff the angular gap is < pi
    if (!(cr > 0)) return b.force = 0, b;
    const double hx = px + qx, hy = py + qy;
    // max_j (p + p') . (-n_j): the adversary direction nearest to the angle of h
    const double th = std::atan2(hy, hx);
    auto it = std::lower_bound(M.adv_angle.begin(), M.adv_angle.end(), th);
    double hmax = -std::numeric_limits<double>::infinity();
    for (int side = 0; side < 2; ++side) {
      std::size_t pos = (it == M.adv_angle.end() ? 0 : static_cast<std::size_t>(it - M.adv_angle.begin()));
      if (side) pos = (pos + M.n - 1) % M.n;
      const std::size_t j = M.adv_edge[pos];
      hmax = std::max(hmax, -(hx * M.ux[j] + hy * M.uy[j]));
    }
    const double num = 1 + px * qx + py * qy;
    best = std::min(best, num / hmax);
  }
  b.force = best;
  return b;
}

}  // namespace grasp::complex
