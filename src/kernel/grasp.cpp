#include "grasp/grasp.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "grasp/error.hpp"

namespace grasp {

Finger parse_finger(const std::string& spec, const Polygon& poly) {
  auto colon = spec.find(':');
  if (colon == std::string::npos)
    throw InputError(ErrorCode::BadFinger, "finger '" + spec + "': expected EDGE:S, e.g. 0:1/2");
  std::string e = spec.substr(0, colon), s = spec.substr(colon + 1);
  if (e.empty() || e.size() > 18 || e.find_first_not_of("0123456789") != std::string::npos)
    throw InputError(ErrorCode::BadFinger, "finger '" + spec + "': edge index must be a non-negative integer");
  std::size_t edge = std::stoull(e);
  if (edge >= poly.size())
    throw InputError(ErrorCode::BadFinger,
                     "finger '" + spec + "': edge " + e + " does not exist (the polygon has edges 0.." +
                         std::to_string(poly.size() - 1) + ")",
                     {edge});
  Rational q;
  try {
    q = parse_rational(s, "position s");
  } catch (const InputError& err) {
    throw InputError(ErrorCode::BadFinger, "finger '" + spec + "': " + err.what(), {edge});
  }
  if (q < 0 || q > 1)
    throw InputError(ErrorCode::BadFinger, "finger '" + spec + "': s must lie in [0, 1]", {edge});
  return Finger{edge, q};
}

Row finger_row(const Polygon& poly, const Finger& f) {
  const Edge& e = poly.edge(f.edge);
  return Row{e.nx, e.ny, e.m0 + f.s * e.len2};
}

Row vertex_row(const Polygon& poly, std::size_t v) {
  const Edge& e = poly.edge(v / 2);
  return Row{e.nx, e.ny, (v % 2) ? Rational(e.m0 + e.len2) : e.m0};
}

std::array<double, 3> finger_wrench_double(const Polygon& poly, const Finger& f) {
  const Edge& e = poly.edge(f.edge);
  double s = to_double(f.s);
  return {e.unx, e.uny, e.l + s * (e.u - e.l)};
}

ClosureVerdict force_closure(const std::array<Row, 4>& r) {
  ClosureVerdict v;
  static const int others[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};
  for (int i = 0; i < 4; ++i) {
    bool filt = false;
    Sign s = det3_sign(r[others[i][0]], r[others[i][1]], r[others[i][2]], &filt);
    if (i % 2) s = static_cast<Sign>(-to_int(s));
    v.signs[i] = s;
    v.filtered += filt ? 1 : 0;
  }
  v.force_closure = v.signs[0] != Sign::Zero && v.signs[0] == v.signs[1] && v.signs[1] == v.signs[2] &&
                    v.signs[2] == v.signs[3];
  v.sigma = v.force_closure ? to_int(v.signs[0]) : 0;
  return v;
}

ClosureVerdict force_closure(const Polygon& poly, const Grasp& g) {
  std::array<Row, 4> r;
  for (int j = 0; j < 4; ++j) r[j] = finger_row(poly, g[j]);
  return force_closure(r);
}

bool force_closure_naive_double(const Polygon& poly, const Grasp& g) {
  std::array<std::array<double, 3>, 4> w;
  for (int j = 0; j < 4; ++j) w[j] = finger_wrench_double(poly, g[j]);
  auto det = [](const std::array<double, 3>& a, const std::array<double, 3>& b, const std::array<double, 3>& c) {
    return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
           a[2] * (b[0] * c[1] - b[1] * c[0]);
  };
  double d[4] = {det(w[1], w[2], w[3]), -det(w[0], w[2], w[3]), det(w[0], w[1], w[3]), -det(w[0], w[1], w[2])};
  bool pos = d[0] > 0 && d[1] > 0 && d[2] > 0 && d[3] > 0;
  bool neg = d[0] < 0 && d[1] < 0 && d[2] < 0 && d[3] < 0;
  return pos || neg;
}

namespace {

Row cross(const Row& a, const Row& b) {
  return Row{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}


}  // namespace

// The M_f vertex filter of evaluate_grasp. May decide: which vertices cannot hold the
// maximum (never the enclosure: it is that of every vertex). kFilterPrecision: the
// least precision whose enclosures are far narrower than the filter's error bound
// (kFilterRounding, relative to the terms' size, covers the doubles' rounding and the
// enclosure's width; kFilterWidthFactor covers K's width with the doubles' rounding);
// kFilterRange: the doubles' safe range.
constexpr unsigned long kFilterPrecision = 64;
constexpr double kFilterRounding = 1e-13;
constexpr double kFilterWidthFactor = 1.01;
constexpr double kFilterRange = 1e280;
constexpr double kInf = std::numeric_limits<double>::infinity();

GraspQuality evaluate_grasp(const Polygon& poly, const Grasp& g, unsigned long prec) {
  GraspQuality q;
  q.fingers = g;
  q.precision = prec;
  for (int j = 0; j < 4; ++j) {
    q.rows[j] = finger_row(poly, g[j]);
    q.points[j] = poly.point(g[j].edge, g[j].s);
    q.wrenches[j] = finger_wrench_double(poly, g[j]);
  }
  static const int others[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};
  for (int i = 0; i < 4; ++i)
    q.det[i] = det3(q.rows[others[i][0]], q.rows[others[i][1]], q.rows[others[i][2]]);
  q.closure = force_closure(q.rows);
#ifdef GRASP_EXPENSIVE_CHECKS
  // Postcondition (MATH.md §2): sum_i (-1)^i det'_i r_i = 0 exactly, and the closure
  // signs agree with the exact determinants.
  for (int k = 0; k < 3; ++k) {
    Rational sum = 0;
    for (int i = 0; i < 4; ++i) sum += (i % 2 ? -1 : 1) * q.det[i] * q.rows[i][k];
    if (sum != 0) throw std::logic_error("postcondition failed: sum (-1)^i det'_i r_i != 0");
  }
  for (int i = 0; i < 4; ++i)
    if (to_int(q.closure.signs[i]) != (i % 2 ? -1 : 1) * sgn(q.det[i]))
      throw std::logic_error("postcondition failed: filtered closure sign differs from the exact determinant");
#endif
  q.mw = Interval(0L, prec);
  q.mf = Interval(0L, prec);
  for (int i = 0; i < 4; ++i) {
    q.mw_facet[i] = Interval(0L, prec);
    q.mf_facet[i] = Interval(0L, prec);
  }
  if (!q.closure.force_closure) return q;

  const std::size_t nv = 2 * poly.size();
  std::vector<Row> vrow(nv);
  std::vector<Interval> vlen;
  vlen.reserve(nv);
  for (std::size_t v = 0; v < nv; ++v) {
    vrow[v] = vertex_row(poly, v);
    vlen.push_back(poly.length(v / 2, prec));
  }
  const Interval rho2(poly.rho2(), prec);
  q.exact = poly.rational_normal();
  // A double filter for the M_f maximum over vertices (not rational-normal): vertex v
  // is skipped when its double value plus a certified error bound lies below another's
  // value minus its bound, so its enclosure can neither raise the maximum's bounds nor
  // be the argmax; the enclosure and argmax are those of the full loop. Off where the
  // doubles leave their normal range or the precision is low (kFilterPrecision).
  std::vector<std::array<double, 4>> vd(nv);  // x, y, z of the row; the length's lower bound
  bool filter = !q.exact && prec >= kFilterPrecision;
  for (std::size_t v = 0; v < nv && filter; ++v) {
    for (int k = 0; k < 3; ++k) vd[v][k] = to_double(vrow[v][k]);
    vd[v][3] = vlen[v].lower();
    for (int k = 0; k < 4; ++k)
      filter = filter && std::isfinite(vd[v][k]) && std::fabs(vd[v][k]) < kFilterRange &&
               (vd[v][k] == 0 ? (k < 3 && sgn(vrow[v][k]) == 0) : std::fabs(vd[v][k]) > 1 / kFilterRange);
  }
  for (int i = 0; i < 4; ++i) {
    const int a = others[i][0], b = others[i][1], c = others[i][2];
    const Row ab = cross(q.rows[a], q.rows[b]), bc = cross(q.rows[b], q.rows[c]), ca = cross(q.rows[c], q.rows[a]);
    const int sd = sgn(q.det[i]);
    const Rational absdet = abs(q.det[i]);
    if (q.exact) {
      const Edge &ea = poly.edge(g[a].edge), &eb = poly.edge(g[b].edge), &ec = poly.edge(g[c].edge);
      Row K;
      for (int k = 0; k < 3; ++k) K[k] = ec.len * ab[k] + ea.len * bc[k] + eb.len * ca[k];
      q.mw_facet_sq[i] = q.det[i] * q.det[i] / (K[0] * K[0] + K[1] * K[1] + poly.rho2() * K[2] * K[2]);
      Rational best;
      std::size_t arg = 0;
      for (std::size_t v = 0; v < nv; ++v) {
        const Edge& ev = poly.edge(v / 2);
        Rational val = -sd * (K[0] * vrow[v][0] + K[1] * vrow[v][1] + K[2] * vrow[v][2]) / ev.len;
        if (v == 0 || val > best) {
          best = val;
          arg = v;
        }
      }
      q.mf_facet_exact[i] = absdet / best;
      q.mf_vertex[i] = arg;
      q.mw_facet[i] = sqrt(Interval(q.mw_facet_sq[i], prec));
      q.mf_facet[i] = Interval(q.mf_facet_exact[i], prec);
    } else {
      const Interval La = poly.length(g[a].edge, prec), Lb = poly.length(g[b].edge, prec),
                     Lc = poly.length(g[c].edge, prec);
      std::array<Interval, 3> K;
      for (int k = 0; k < 3; ++k)
        K[k] = Lc * Interval(ab[k], prec) + La * Interval(bc[k], prec) + Lb * Interval(ca[k], prec);
      const Interval D(absdet, prec);
      q.mw_facet[i] = D / sqrt(K[0] * K[0] + K[1] * K[1] + rho2 * K[2] * K[2]);
      std::vector<char> skip(nv, 0);
      if (filter) {
        std::array<double, 3> kd, kr;  // K's midpoint and width
        bool ok = true;
        for (int k = 0; k < 3; ++k) {
          kd[k] = 0.5 * (K[k].lower() + K[k].upper());
          kr[k] = K[k].upper() - K[k].lower();
          ok = ok && std::isfinite(kd[k]) && std::isfinite(kr[k]);
        }
        std::vector<double> val(nv), err(nv);
        double floor = -kInf;  // the largest certified lower bound
        for (std::size_t v = 0; v < nv && ok; ++v) {
          double a = 0, size = 0, width = 0;
          for (int k = 0; k < 3; ++k) {
            a += kd[k] * vd[v][k];
            size += (std::fabs(kd[k]) + kr[k]) * std::fabs(vd[v][k]);
            width += kr[k] * std::fabs(vd[v][k]);
          }
          ok = std::isfinite(size) && (size == 0 || size > 1 / kFilterRange);
          val[v] = (sd > 0 ? -a : a) / vd[v][3];
          // K's width, the doubles' rounding and the enclosure's own width (prec >= 64 bits)
          err[v] = (kFilterWidthFactor * width + kFilterRounding * size) / vd[v][3];
          floor = std::max(floor, val[v] - err[v]);
        }
        for (std::size_t v = 0; v < nv && ok; ++v) skip[v] = val[v] + err[v] < floor;
        if (!ok) std::fill(skip.begin(), skip.end(), 0);
      }
      Interval best(prec);
      double best_mid = 0;
      bool first = true;
      for (std::size_t v = 0; v < nv; ++v) {
        if (skip[v]) continue;
        Interval val = (K[0] * Interval(vrow[v][0], prec) + K[1] * Interval(vrow[v][1], prec) +
                        K[2] * Interval(vrow[v][2], prec)) /
                       vlen[v];
        if (sd > 0) val = -val;
        if (first) {
          first = false;
          best = val;
          best_mid = val.mid();
          q.mf_vertex[i] = v;
        } else {
          best = max(best, val);
          if (val.mid() > best_mid) {
            best_mid = val.mid();
            q.mf_vertex[i] = v;
          }
        }
      }
      q.mf_facet[i] = D / best;
    }
  }
  q.mw = q.mw_facet[0];
  q.mf = q.mf_facet[0];
  for (int i = 1; i < 4; ++i) {
    q.mw = min(q.mw, q.mw_facet[i]);
    q.mf = min(q.mf, q.mf_facet[i]);
  }
  if (q.exact) {
    q.mw_sq = q.mw_facet_sq[0];
    q.mf_exact = q.mf_facet_exact[0];
    for (int i = 1; i < 4; ++i) {
      if (q.mw_facet_sq[i] < q.mw_sq) q.mw_sq = q.mw_facet_sq[i];
      if (q.mf_facet_exact[i] < q.mf_exact) q.mf_exact = q.mf_facet_exact[i];
    }
  }
  return q;
}

}  // namespace grasp
