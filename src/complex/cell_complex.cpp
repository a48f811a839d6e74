#include "complex/mf_data.hpp"
#include "grasp/mf.hpp"

#include <algorithm>
#include <bitset>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

#include "complex/small_lp.hpp"

namespace grasp::complex {

const char* hkind_name(HKind k) {
  switch (k) {
    case HKind::BoxLower: return "box_lower";
    case HKind::BoxUpper: return "box_upper";
    case HKind::Closure: return "closure";
    case HKind::Wall: return "wall";
  }
  return "?";
}

std::vector<HalfSpace> box_halfspaces() {
  std::vector<HalfSpace> out;
  for (int j = 0; j < 4; ++j) {
    HalfSpace lo{Aff<Rational>::variable(j, Rational(1), Rational(0)), HKind::BoxLower, j, 0, 0};
    HalfSpace hi{Aff<Rational>::variable(j, Rational(-1), Rational(1)), HKind::BoxUpper, j, 0, 0};
    out.push_back(lo);
    out.push_back(hi);
  }
  return out;
}

namespace {

// power-of-two scale making the largest coefficient of f about 1 (exact)
Aff<Rational> normalised(const Aff<Rational>& f) {
  double mx = 0;
  for (const auto& c : f.c) mx = std::max(mx, std::fabs(to_double(c)));
  if (mx == 0) return f;
  int e;
  std::frexp(mx, &e);
  Rational s(1);
  if (e > 0)
    s /= Rational(Integer(1) << e);
  else if (e < 0)
    s *= Rational(Integer(1) << -e);
  return f * s;
}

Aff<double> to_d(const Aff<Rational>& f) {
  Aff<double> d;
  for (int k = 0; k < 5; ++k) d.c[k] = to_double(f.c[k]);
  return d;
}

}  // namespace

namespace {
// May decide (floats, search only): when the float LP's value is low enough to try the
// exact Farkas shortcut below instead of the exact LP. A wrong decision costs one exact
// LP, never a wrong cell: emptiness is only ever concluded from exact arithmetic.
constexpr double kTryFarkasBelow = 1e-7;

// Exact refutation from a float LP: its multipliers y_r >= 0 read as exact rationals;
// if sum_r y_r f_r(s) <= 0 on the whole box (exact maximum over the box), every s has
// some f_r(s) <= 0, so the polyhedron has no interior point. Decides (exactly): "no
// interior"; false only means "not shown this way".
bool farkas_no_interior(const std::vector<Aff<Rational>>& rows, const LpResult<double>& lp) {
  Aff<Rational> g;
  Rational wsum(0);
  for (int c = 0; c < 5; ++c) {
    const int q = lp.basis[c];
    if (q < 0 || q >= static_cast<int>(rows.size()) || !(lp.y[c] > 0) || !std::isfinite(lp.y[c])) continue;
    const Rational y(lp.y[c]);
    g += rows[q] * y;
    wsum += y;
  }
  if (!(wsum > 0)) return false;
  const Q4 lo{0, 0, 0, 0}, hi{1, 1, 1, 1};
  return g.max_over_box(lo, hi) <= 0;
}
}  // namespace

bool interior_point(const std::vector<Aff<Rational>>& H, Q4& point, Rational& depth, std::size_t* lps) {
  std::vector<Aff<Rational>> rows;
  rows.reserve(H.size() + 8);
  for (const auto& f : H) rows.push_back(normalised(f));
  for (const auto& b : box_halfspaces()) rows.push_back(b.f);
  std::vector<Aff<double>> rd;
  rd.reserve(rows.size());
  for (const auto& f : rows) rd.push_back(to_d(f));
  const std::array<double, 4> lo{0, 0, 0, 0}, hi{1, 1, 1, 1};
  auto lp = SmallLp<double>::solve(rd, lo, hi, {0, 0, 0, 0});
  if (lps) ++*lps;
  // clearly empty in floats, and shown empty exactly by the LP's own multipliers
  if (lp.status == LpStatus::Optimal && lp.z < -kTryFarkasBelow && farkas_no_interior(rows, lp)) return false;
  const Q4 qlo{0, 0, 0, 0}, qhi{1, 1, 1, 1};
  auto ex = SmallLp<Rational>::solve(rows, qlo, qhi, {0, 0, 0, 0}, &lp.basis, false, Rational(0), 5000);
  if (lps) ++*lps;
  if (ex.status != LpStatus::Optimal) throw std::runtime_error("interior_point: exact LP failed");
  if (!(ex.z > 0)) return false;
  point = ex.s;
  depth = ex.z;
  return true;
}

// ---- double description ------------------------------------------------------

namespace {

constexpr std::size_t kMaxH = 512;
using ZSet = std::bitset<kMaxH>;

struct DV {
  Q4 x;
  ZSet z;
};

}  // namespace

std::vector<DDVertex> dd_vertices(const std::vector<Aff<Rational>>& H) {
  if (H.size() > kMaxH) throw std::runtime_error("dd_vertices: too many constraints");
  std::vector<DV> V;
  for (int m = 0; m < 16; ++m) {
    DV d;
    for (int j = 0; j < 4; ++j) {
      const int up = (m >> j) & 1;
      d.x[j] = up;
      d.z.set(2 * j + up);
    }
    V.push_back(d);
  }
  for (std::size_t t = 8; t < H.size(); ++t) {
    const Aff<Rational>& h = H[t];
    std::vector<Rational> val(V.size());
    std::vector<std::size_t> pos, neg;
    for (std::size_t k = 0; k < V.size(); ++k) {
      val[k] = h(V[k].x);
      if (val[k] > 0) pos.push_back(k);
      else if (val[k] < 0) neg.push_back(k);
      else V[k].z.set(t);
    }
    if (neg.empty()) continue;
    std::vector<DV> add;
    for (std::size_t p : pos)
      for (std::size_t q : neg) {
        const ZSet common = V[p].z & V[q].z;
        if (common.count() < 3) continue;
        bool adjacent = true;
        for (std::size_t w = 0; w < V.size() && adjacent; ++w)
          if (w != p && w != q && (V[w].z & common) == common) adjacent = false;
        if (!adjacent) continue;
        DV d;
        const Rational lam = val[p] / (val[p] - val[q]);
        for (int j = 0; j < 4; ++j) d.x[j] = V[p].x[j] + lam * (V[q].x[j] - V[p].x[j]);
        d.z = common;
        d.z.set(t);
        add.push_back(d);
      }
    std::vector<DV> keep;
    for (std::size_t k = 0; k < V.size(); ++k)
      if (!(val[k] < 0)) keep.push_back(V[k]);
    for (auto& d : add) keep.push_back(d);
    V.swap(keep);
  }
  std::vector<DDVertex> out;
  for (const auto& d : V) {
    DDVertex o;
    o.x = d.x;
    for (std::size_t t = 0; t < H.size(); ++t)
      if (d.z.test(t)) o.tight.push_back(static_cast<int>(t));
    out.push_back(o);
  }
  return out;
}

namespace {

// affine dimension of a set of points
int affine_dim(const std::vector<const Q4*>& pts) {
  if (pts.empty()) return -1;
  std::vector<std::array<Rational, 4>> M;
  for (std::size_t k = 1; k < pts.size(); ++k) {
    std::array<Rational, 4> r;
    for (int j = 0; j < 4; ++j) r[j] = (*pts[k])[j] - (*pts[0])[j];
    M.push_back(r);
  }
  int rank = 0;
  for (int col = 0; col < 4 && rank < static_cast<int>(M.size()); ++col) {
    int piv = -1;
    for (std::size_t r = rank; r < M.size(); ++r)
      if (M[r][col] != 0) {
        piv = static_cast<int>(r);
        break;
      }
    if (piv < 0) continue;
    std::swap(M[piv], M[rank]);
    for (std::size_t r = 0; r < M.size(); ++r) {
      if (static_cast<int>(r) == rank || M[r][col] == 0) continue;
      Rational f = M[r][col] / M[rank][col];
      for (int j = col; j < 4; ++j) M[r][j] -= f * M[rank][j];
    }
    ++rank;
  }
  return rank;
}

struct Q4Less {
  bool operator()(const Q4& a, const Q4& b) const {
    for (int j = 0; j < 4; ++j) {
      if (a[j] < b[j]) return true;
      if (b[j] < a[j]) return false;
    }
    return false;
  }
};

}  // namespace

CellComplex build_complex(const MfPolygon& M, const Assignment& A, int sigma, const ComplexOptions& o) {
  CellComplex X;
  X.A = A;
  X.sigma = sigma;
  X.exact = M.rational_normal;
  const AssignData<Rational> E = build_exact(M, A);
  const std::size_t nv = 2 * M.n;
  X.P = box_halfspaces();
  for (int i = 0; i < 4; ++i) {
    HalfSpace h{E.det[i] * Rational(facet_sign(sigma, i)), HKind::Closure, i, 0, 0};
    X.P.push_back(h);
  }
  // the four power diagrams
  std::array<std::vector<Aff<Rational>>, 4> g;  // g_iv(s)
  for (int i = 0; i < 4; ++i) {
    FacetDiagram& F = X.diagrams[i];
    F.facet = i;
    F.sign = facet_sign(sigma, i);
    const Rational sg(F.sign);
    if (!E.K[i][2].is_constant()) throw std::logic_error("K_z is not constant");
    F.C = sg * E.K[i][2].c[4];
    F.H = {E.K[i][0] * sg, E.K[i][1] * sg};
    std::vector<std::array<Rational, 3>> sites(nv);
    g[i].resize(nv);
    for (std::size_t v = 0; v < nv; ++v) {
      const Rational qx = -M.w[v][0], qy = -M.w[v][1], qt = -M.w[v][2];
      sites[v] = {qx, qy, qx * qx + qy * qy + 2 * F.C * qt};
      g[i][v] = E.Kw[i][v] * (-sg);
    }
    F.pd = build_power_diagram(sites);
    F.same_as.assign(nv, -1);
    for (std::size_t u = 0; u < nv; ++u) {
      const PowerSite& su = F.pd.sites[u];
      if (su.hidden || su.duplicate_of >= 0) continue;
      for (std::size_t w = 0; w < u; ++w) {
        const PowerSite& sw = F.pd.sites[w];
        if (sw.hidden || sw.duplicate_of >= 0 || F.same_as[w] >= 0) continue;
        if (g[i][u].c == g[i][w].c) {
          F.same_as[u] = static_cast<long>(w);
          break;
        }
      }
    }
  }
  {
    std::vector<Aff<Rational>> H;
    for (const auto& h : X.P) H.push_back(h.f);
    Rational depth;
    X.P_empty = !interior_point(H, X.P_interior, depth, &X.lps);
    if (X.P_empty) return X;
    if (o.faces) {
      for (const auto& d : dd_vertices(H)) X.P_vertices.push_back(d.x);
    }
  }
  // refinement, one facet at a time
  Cell root;
  root.H = X.P;
  root.interior = X.P_interior;
  std::vector<Cell> cells{root};
  for (int i = 0; i < 4; ++i) {
    const FacetDiagram& F = X.diagrams[i];
    std::vector<Cell> next;
    std::set<std::size_t> meets;
    for (const Cell& c : cells) {
      std::vector<Aff<Rational>> base;
      for (const auto& h : c.H) base.push_back(h.f);
      for (const PowerSite& u : F.pd.sites) {
        if (u.hidden || u.duplicate_of >= 0 || F.same_as[u.v] >= 0) continue;
        std::vector<Aff<Rational>> H = base;
        std::vector<HalfSpace> walls;
        for (std::size_t w : u.neighbours) {
          HalfSpace h{g[i][u.v] - g[i][w], HKind::Wall, i, u.v, w};
          if (h.f.is_constant() && h.f.c[4] >= 0) continue;  // never binding (0: the same function)
          walls.push_back(h);
          H.push_back(h.f);
        }
        Q4 pt;
        Rational depth;
        if (!interior_point(H, pt, depth, &X.lps)) continue;
        Cell child = c;
        child.label[i] = u.v;
        child.H.insert(child.H.end(), walls.begin(), walls.end());
        child.interior = pt;
        child.depth = depth;
        next.push_back(std::move(child));
        meets.insert(u.v);
      }
    }
    X.diagrams[i].meets_P.assign(meets.begin(), meets.end());
    cells.swap(next);
  }
  X.cells = std::move(cells);
  X.f[4] = X.cells.size();
  if (!o.faces) return X;

  // vertices, faces and adjacency
  std::map<Q4, std::size_t, Q4Less> vid;
  std::map<std::vector<std::size_t>, std::size_t> fid;
  for (std::size_t ci = 0; ci < X.cells.size(); ++ci) {
    Cell& c = X.cells[ci];
    std::vector<Aff<Rational>> H;
    for (const auto& h : c.H) H.push_back(h.f);
    const std::vector<DDVertex> V = dd_vertices(H);
    std::vector<std::size_t> gid(V.size());
    for (std::size_t k = 0; k < V.size(); ++k) {
      auto it = vid.find(V[k].x);
      if (it == vid.end()) {
        it = vid.emplace(V[k].x, X.vertices.size()).first;
        X.vertices.push_back(V[k].x);
      }
      gid[k] = it->second;
    }
    c.vertices = gid;
    std::sort(c.vertices.begin(), c.vertices.end());
    // facets of the cell: constraints whose tight vertices span dimension 3
    std::vector<std::vector<std::size_t>> facet_sets;  // local vertex indices
    std::set<std::vector<std::size_t>> seen;
    for (std::size_t t = 0; t < H.size(); ++t) {
      std::vector<std::size_t> S;
      std::vector<const Q4*> pts;
      for (std::size_t k = 0; k < V.size(); ++k)
        if (std::binary_search(V[k].tight.begin(), V[k].tight.end(), static_cast<int>(t))) {
          S.push_back(k);
          pts.push_back(&V[k].x);
        }
      if (S.size() < 4 || affine_dim(pts) != 3) continue;
      if (seen.insert(S).second) {
        c.facets.push_back(static_cast<int>(t));
        facet_sets.push_back(S);
      }
    }
    // all faces: intersections of facets
    std::set<std::vector<std::size_t>> faces(facet_sets.begin(), facet_sets.end());
    std::vector<std::vector<std::size_t>> queue(facet_sets.begin(), facet_sets.end());
    while (!queue.empty()) {
      std::vector<std::size_t> f = std::move(queue.back());
      queue.pop_back();
      for (const auto& F : facet_sets) {
        std::vector<std::size_t> g2;
        std::set_intersection(f.begin(), f.end(), F.begin(), F.end(), std::back_inserter(g2));
        if (g2.empty() || g2.size() == f.size()) continue;
        if (faces.insert(g2).second) queue.push_back(g2);
      }
    }
    for (const auto& f : faces) {
      std::vector<std::size_t> key;
      std::vector<const Q4*> pts;
      for (std::size_t k : f) {
        key.push_back(gid[k]);
        pts.push_back(&V[k].x);
      }
      std::sort(key.begin(), key.end());
      auto it = fid.find(key);
      if (it == fid.end()) {
        Face F;
        F.dim = affine_dim(pts);
        F.vertices = key;
        it = fid.emplace(key, X.faces.size()).first;
        X.faces.push_back(F);
      }
      auto& inc = X.faces[it->second].cells;
      if (std::find(inc.begin(), inc.end(), ci) == inc.end()) inc.push_back(ci);
    }
  }
  for (const Face& F : X.faces) {
    if (F.dim >= 0 && F.dim <= 3) ++X.f[F.dim];
    if (F.dim == 3 && F.cells.size() == 2) {
      X.cells[F.cells[0]].neighbours.push_back(F.cells[1]);
      X.cells[F.cells[1]].neighbours.push_back(F.cells[0]);
    }
  }
  for (auto& c : X.cells) std::sort(c.neighbours.begin(), c.neighbours.end());
  X.euler = static_cast<long>(X.f[0]) - static_cast<long>(X.f[1]) + static_cast<long>(X.f[2]) -
            static_cast<long>(X.f[3]) + static_cast<long>(X.f[4]);
  return X;
}

}  // namespace grasp::complex
