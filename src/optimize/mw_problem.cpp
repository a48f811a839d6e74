#include "optimize/mw_problem.hpp"

#include <algorithm>
#include <stdexcept>

namespace grasp::optimizer::mw {

namespace {

// Float tolerances of mw_problem.cpp (issue 10); the shared ones are in mw_problem.hpp.
// May decide (floats, search only): the relative steps above a level at which the dual
// bound is tried (first, last); a level not refuted gives the bound kInf, never a
// wrong one. kTinyLevel keeps the tried level positive when k = 0.
constexpr double kRefuteStepFirst = 1e-15;
constexpr double kRefuteStepLast = 1e-9;
constexpr double kTinyLevel = 1e-300;
// May decide (floats, search only): that a 4x4 vertex system of the dual LP is singular
// (skipped) and that a multiplier is negative (the vertex infeasible); a wrong decision
// weakens the float dual bound, which is only a search bound.
constexpr double kVertexPivot = 1e-14;
constexpr double kNegativeMultiplier = 1e-12;
// May decide (floats, classification only): that a facet is vertical (|N_z| below it),
// that a finger is at its box bound, and that no active facet changes along a
// coordinate (gradient below it): maybe_degenerate's reasons to look for other optima
// that tie more facets. A wrong decision only costs time or a type, never a value.
constexpr double kVerticalFacet = 1e-12;
constexpr double kAtBoxBound = 1e-9;
constexpr double kFlatGradient = 1e-9;

// The normals are unit vectors: conv is bounded by the chords between angularly
// consecutive distinct normals, at distance cos(gap / 2) from the origin; the origin
// is interior iff every gap is < pi.
double plane_bound_from_angles(double* ang) {
  std::sort(ang, ang + 4);
  double maxgap = 0;
  for (int j = 0; j < 4; ++j) {
    const double gap = j < 3 ? ang[j + 1] - ang[j] : ang[0] + 2 * M_PI - ang[3];
    maxgap = std::max(maxgap, gap);  // a repeated normal gives gap 0
  }
  // the nearest chord spans the largest gap: cos is decreasing on [0, pi]
  return maxgap >= M_PI ? 0.0 : std::cos(maxgap / 2);
}

}  // namespace

double force_plane_bound(const FastPolygon& F, const Assignment& a) {
  double ang[4];
  for (int j = 0; j < 4; ++j) ang[j] = std::atan2(F.ny[a.edges[j]], F.nx[a.edges[j]]);
  return plane_bound_from_angles(ang);
}

CheapBounds::CheapBounds(const FastPolygon& F) : F_(F) {
  for (std::size_t e = 0; e < F.n; ++e) angle_.push_back(std::atan2(F.ny[e], F.nx[e]));
}

std::vector<Candidate> CheapBounds::sorted_candidates() const {
  if (F_.n > 65535) throw std::length_error("polygon too large for the M_w optimizers");
  std::vector<Candidate> out;
  out.reserve(assignment_count(F_.n) / 2);  // about half positively span the plane
  for_each_assignment(F_.n, [&](const Assignment& a) {
    const double b = (*this)(a);
    if (b > 0)
      out.push_back(Candidate{b, {static_cast<std::uint16_t>(a.edges[0]), static_cast<std::uint16_t>(a.edges[1]),
                                  static_cast<std::uint16_t>(a.edges[2]), static_cast<std::uint16_t>(a.edges[3])}});
  });
  std::sort(out.begin(), out.end(), [](const Candidate& x, const Candidate& y) { return x.bound > y.bound; });
  return out;
}

double CheapBounds::operator()(const Assignment& a) const {
  const double tb = torque_bound(F_, a);
  if (!(tb > 0)) return tb;
  double ang[4];
  for (int j = 0; j < 4; ++j) ang[j] = angle_[a.edges[j]];
  return std::min(plane_bound_from_angles(ang), tb);
}

double torque_bound(const FastPolygon& F, const Assignment& a) {
  double mu = -kInf, ml = kInf;
  for (int j = 0; j < 4; ++j) {
    mu = std::max(mu, F.u[a.edges[j]]);
    ml = std::min(ml, F.l[a.edges[j]]);
  }
  return std::min(mu, -ml);
}

Problem make_problem(const FastPolygon& F, const Assignment& a, int sigma) {
  Problem p;
  p.as = a;
  p.sigma = sigma;
  double nx[4], ny[4], l[4], w[4];
  for (int j = 0; j < 4; ++j) {
    const std::size_t e = a.edges[j];
    nx[j] = F.nx[e];
    ny[j] = F.ny[e];
    l[j] = F.l[e];
    w[j] = F.u[e] - F.l[e];
  }
  auto cr = [&](int x, int y) { return nx[x] * ny[y] - ny[x] * nx[y]; };
  for (int i = 0; i < 4; ++i) {
    const int A = kOthers[i][0], B = kOthers[i][1], C = kOthers[i][2];
    // D_i = t_A (n_B x n_C) + t_B (n_C x n_A) + t_C (n_A x n_B)
    // N_i.x = t_A (n_C.y - n_B.y) + t_B (n_A.y - n_C.y) + t_C (n_B.y - n_A.y)
    // N_i.y = t_A (n_B.x - n_C.x) + t_B (n_C.x - n_A.x) + t_C (n_A.x - n_B.x)
    const int idx[3] = {A, B, C};
    const double dc[3] = {cr(B, C), cr(C, A), cr(A, B)};
    const double xc[3] = {ny[C] - ny[B], ny[A] - ny[C], ny[B] - ny[A]};
    const double yc[3] = {nx[B] - nx[C], nx[C] - nx[A], nx[A] - nx[B]};
    const double sg = ((i % 2) ? -1.0 : 1.0) * sigma;
    Aff d, x, y;
    for (int r = 0; r < 3; ++r) {
      const int j = idx[r];
      d.c += l[j] * dc[r];
      d.g[j] = w[j] * dc[r];
      x.c += l[j] * xc[r];
      x.g[j] = w[j] * xc[r];
      y.c += l[j] * yc[r];
      y.g[j] = w[j] * yc[r];
    }
    d.c *= sg;
    for (double& g : d.g) g *= sg;
    p.num[i] = d;
    p.Nx[i] = x;
    p.Ny[i] = y;
    p.Nz[i] = dc[0] + dc[1] + dc[2];
  }
  return p;
}

void dual_affine(const Problem& p, const Dual& d, Aff& A, Aff& B) {
  A = Aff{};
  B = Aff{};
  for (int i = 0; i < 4; ++i) {
    const double lam = d.lambda[i];
    if (lam == 0) continue;
    A.c += lam * p.num[i].c;
    B.c += lam * (d.v[i][0] * p.Nx[i].c + d.v[i][1] * p.Ny[i].c + d.v[i][2] * p.Nz[i]);
    for (int j = 0; j < 4; ++j) {
      A.g[j] += lam * p.num[i].g[j];
      B.g[j] += lam * (d.v[i][0] * p.Nx[i].g[j] + d.v[i][1] * p.Ny[i].g[j]);
    }
  }
}

double dual_upper_bound(const Aff& A, const Aff& B, const Box& box) {
  // k_opt <= k for every k with phi(k) < 0 (for k <= k_opt some s has h_k(s) >= 0).
  // Newton from the left on the convex piecewise-linear phi: each step solves the
  // active piece A(x) - k B(x) = 0 at the maximising vertex x; the iterates
  // increase and stay at or below the smallest root (at most 16 pieces). The
  // result is confirmed by phi < 0 just beyond it: phi may touch 0 and rise again.
  double k = 0;
  if (dual_phi(A, B, box, 0) < 0) return 0;
  for (int it = 0; it < 40; ++it) {
    Aff h;
    h.c = A.c - k * B.c;
    for (int j = 0; j < 4; ++j) h.g[j] = A.g[j] - k * B.g[j];
    Vec4 x;
    aff_max(h, box, &x);
    const double a = A(x), b = B(x);
    if (b <= 0) return kInf;
    const double kn = a / b;
    if (!(kn > k)) break;
    k = kn;
  }
  for (double rel = kRefuteStepFirst; rel < kRefuteStepLast; rel *= 4) {
    const double u = k * (1 + rel) + kTinyLevel;
    if (dual_phi(A, B, box, u) < 0) return u;
  }
  return kInf;
}

double lp_dual(const Problem& p, const Box& box, const Vec4& s, double k, Dual* d) {
  Dual v;
  Vec4 c, w;
  for (int j = 0; j < 4; ++j) {
    c[j] = 0.5 * (box.lo[j] + box.hi[j]);
    w[j] = 0.5 * (box.hi[j] - box.lo[j]);
  }
  double a[4], g[4][4];  // h_i = a_i + g_i . (s' - c)
  for (int i = 0; i < 4; ++i) {
    const double nx = p.Nx[i](s), ny = p.Ny[i](s), nz = p.Nz[i];
    const double nn = std::sqrt(nx * nx + ny * ny + nz * nz);
    v.v[i] = {nx / nn, ny / nn, nz / nn};
    a[i] = p.num[i](c) - k * (v.v[i][0] * p.Nx[i](c) + v.v[i][1] * p.Ny[i](c) + v.v[i][2] * nz);
    for (int j = 0; j < 4; ++j) g[i][j] = p.num[i].g[j] - k * (v.v[i][0] * p.Nx[i].g[j] + v.v[i][1] * p.Ny[i].g[j]);
  }
  auto phi = [&](const double* l) {
    double f = 0;
    for (int i = 0; i < 4; ++i) f += l[i] * a[i];
    for (int j = 0; j < 4; ++j) {
      double gj = 0;
      for (int i = 0; i < 4; ++i) gj += l[i] * g[i][j];
      f += w[j] * std::fabs(gj);
    }
    return f;
  };
  // hyperplanes in lambda space: e_i . lambda = 0 (h < 4) and g_.j . lambda = 0
  double H[8][4];
  int nh = 0;
  for (int i = 0; i < 4; ++i, ++nh)
    for (int q = 0; q < 4; ++q) H[nh][q] = q == i;
  for (int j = 0; j < 4; ++j) {
    if (w[j] == 0) continue;
    for (int i = 0; i < 4; ++i) H[nh][i] = g[i][j];
    ++nh;
  }
  double best = kInf, bl[4] = {0.25, 0.25, 0.25, 0.25};
  for (int x = 0; x < nh; ++x)
    for (int y = x + 1; y < nh; ++y)
      for (int z = y + 1; z < nh; ++z) {
        double M[4][5];
        const int rows[3] = {x, y, z};
        for (int r = 0; r < 3; ++r) {
          for (int q = 0; q < 4; ++q) M[r][q] = H[rows[r]][q];
          M[r][4] = 0;
        }
        for (int q = 0; q < 4; ++q) M[3][q] = 1;
        M[3][4] = 1;
        // Gaussian elimination with partial pivoting
        bool ok = true;
        for (int col = 0; col < 4 && ok; ++col) {
          int piv = col;
          for (int r = col + 1; r < 4; ++r)
            if (std::fabs(M[r][col]) > std::fabs(M[piv][col])) piv = r;
          if (std::fabs(M[piv][col]) < kVertexPivot) {
            ok = false;
            break;
          }
          for (int q = 0; q < 5; ++q) std::swap(M[col][q], M[piv][q]);
          for (int r = 0; r < 4; ++r) {
            if (r == col) continue;
            const double f = M[r][col] / M[col][col];
            for (int q = col; q < 5; ++q) M[r][q] -= f * M[col][q];
          }
        }
        if (!ok) continue;
        double l[4];
        bool feasible = true;
        for (int q = 0; q < 4; ++q) {
          l[q] = M[q][4] / M[q][q];
          if (l[q] < -kNegativeMultiplier) feasible = false;
          l[q] = std::max(l[q], 0.0);
        }
        if (!feasible) continue;
        const double f = phi(l);
        if (f < best) {
          best = f;
          for (int q = 0; q < 4; ++q) bl[q] = l[q];
        }
      }
  for (int q = 0; q < 4; ++q) v.lambda[q] = bl[q];
  if (d) *d = v;
  return best;
}

bool maybe_degenerate(const Problem& p, const Vec4& s, double best) {
  int active[4], na = 0;
  for (int i = 0; i < 4; ++i)
    if (facet_value(p, i, s) <= best * (1 + kMwTieRelative)) active[na++] = i;
  if (na <= 1) return true;
  for (int r = 0; r < na; ++r)
    if (std::fabs(p.Nz[active[r]]) < kVerticalFacet) return true;
  for (int j = 0; j < 4; ++j) {
    if (s[j] < kAtBoxBound || s[j] > 1 - kAtBoxBound) continue;
    bool flat = true;
    for (int r = 0; r < na && flat; ++r) {
      const int i = active[r];
      const double nx = p.Nx[i](s), ny = p.Ny[i](s), nz = p.Nz[i];
      const double nn = std::sqrt(nx * nx + ny * ny + nz * nz);
      const double dn = (nx * p.Nx[i].g[j] + ny * p.Ny[i].g[j]) / nn;
      const double g = (p.num[i].g[j] * nn - p.num[i](s) * dn) / (nn * nn);
      flat = std::fabs(g) < kFlatGradient;
    }
    if (flat) return true;
  }
  return false;
}

int most_tied_candidate(const FastPolygon& F, const std::vector<NearOptimum>& near, double best, double accuracy,
                        int ties, Vec4* s, Assignment* a) {
  for (const NearOptimum& c : near) {
    if (c.value < best * (1 - accuracy)) continue;
    const Problem pc = make_problem(F, c.a, c.sigma);
    Vec4 cs = c.s;
    int t = 0;
    if (maybe_degenerate(pc, c.s, best))
      t = most_tied_optimum(pc, best, &cs);
    else  // locally unique: its own ties are final
      for (int i = 0; i < 4; ++i) t += facet_value(pc, i, c.s) <= best * (1 + kMwTieRelative);
    if (t > ties) {
      ties = t;
      *s = cs;
      *a = c.a;
    }
  }
  return ties;
}

}  // namespace grasp::optimizer::mw
