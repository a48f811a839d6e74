#include "grasp/polygon.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>

#include "grasp/error.hpp"
#include "kernel/simple.hpp"

namespace grasp {

namespace {

std::string vtx(std::size_t i) { return "vertex " + std::to_string(i); }

constexpr std::size_t kListedMerges = 3;  // merged vertices named in the one warning line

Rational cross3(const Point& o, const Point& a, const Point& b) {
  return cross(a.x - o.x, a.y - o.y, b.x - o.x, b.y - o.y);
}

}  // namespace

const char* error_code_name(ErrorCode code) {
  switch (code) {
    case ErrorCode::FileNotFound: return "file-not-found";
    case ErrorCode::EmptyInput: return "empty-input";
    case ErrorCode::TooFewVertices: return "too-few-vertices";
    case ErrorCode::BadNumber: return "bad-number";
    case ErrorCode::BadSyntax: return "bad-syntax";
    case ErrorCode::RepeatedVertex: return "repeated-vertex";
    case ErrorCode::ZeroLengthEdge: return "zero-length-edge";
    case ErrorCode::OverlappingEdges: return "overlapping-edges";
    case ErrorCode::SelfIntersection: return "self-intersection";
    case ErrorCode::ZeroArea: return "zero-area";
    case ErrorCode::BadFinger: return "bad-finger";
    case ErrorCode::BadOption: return "bad-option";
    case ErrorCode::TooLarge: return "too-large";
  }
  return "unknown";
}

std::string escape_text(const std::string& s) {
  static const char* hex = "0123456789abcdef";
  std::string r;
  r.reserve(s.size());
  for (const char ch : s) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (c == '\n') r += "\\n";
    else if (c == '\r') r += "\\r";
    else if (c == '\t') r += "\\t";
    else if (c < 0x20 || c == 0x7f) r += std::string("\\x") + hex[c >> 4] + hex[c & 15];
    else r += ch;
  }
  return r;
}

std::string cut_line(const std::string& s, std::size_t max) {
  // Escaping only the first max + 1 characters keeps a huge token cheap.
  std::string r = escape_text(s.substr(0, max + 1));
  if (r.size() <= max && s.size() <= max) return r;
  std::size_t keep = max > 3 ? max - 3 : 0;
  // Never cut inside an escape or a UTF-8 sequence.
  while (keep > 0 && (static_cast<unsigned char>(r[keep]) & 0xC0) == 0x80) --keep;
  const std::size_t bs = r.rfind('\\', keep);
  if (bs != std::string::npos && keep - bs < 4) keep = bs;
  return r.substr(0, keep) + "...";
}

namespace {

// The vertices over one common denominator D > 0: x_i = X[i] / D, y_i = Y[i] / D. The
// validation's signs and the exact data below are then integer arithmetic, without a gcd
// per operation (from_vertices of star(100): 1.55 -> 0.46 ms, docs/PERFORMANCE.md). Used only when
// D has at most twice the bits of the longest denominator plus kCommonSlackBits: the lcm
// of many unrelated denominators is their product, far longer than any input number
// (then the rational formulas, whose numbers stay as long as the input's).
struct Common {
  Integer D;
  std::vector<Integer> X, Y;
};
constexpr std::size_t kCommonSlackBits = 64;

bool common_denominator(const std::vector<Point>& v, Common* c) {
  Integer D = 1;
  std::size_t longest = 1;
  for (const Point& p : v)
    for (const Rational* q : {&p.x, &p.y}) {
      longest = std::max(longest, mpz_sizeinbase(q->get_den_mpz_t(), 2));
      if (mpz_divisible_p(D.get_mpz_t(), q->get_den_mpz_t())) continue;
      mpz_lcm(D.get_mpz_t(), D.get_mpz_t(), q->get_den_mpz_t());
      if (mpz_sizeinbase(D.get_mpz_t(), 2) > 2 * longest + kCommonSlackBits) return false;
    }
  c->D = D;
  c->X.resize(v.size());
  c->Y.resize(v.size());
  for (std::size_t i = 0; i < v.size(); ++i)
    for (int k = 0; k < 2; ++k) {
      const Rational& q = k ? v[i].y : v[i].x;
      Integer& out = k ? c->Y[i] : c->X[i];
      mpz_divexact(out.get_mpz_t(), D.get_mpz_t(), q.get_den_mpz_t());
      out *= q.get_num();
    }
  return true;
}

Rational over(const Integer& num, const Integer& den) {  // num / den in lowest terms (den > 0)
  Rational q(num, den);
  q.canonicalize();
  return q;
}

}  // namespace

Polygon Polygon::from_vertices(std::vector<Point> v, bool floats) { return build(std::move(v), true, floats); }
Polygon Polygon::from_vertices_rational(std::vector<Point> v) { return build(std::move(v), false, true); }

Polygon Polygon::build(std::vector<Point> v, bool integers, bool floats) {
  Polygon P;
  const std::size_t n0 = v.size();
  if (n0 == 0) throw InputError(ErrorCode::EmptyInput, "polygon has no vertices");
  if (n0 < 3)
    throw InputError(ErrorCode::TooFewVertices,
                     "polygon has " + std::to_string(n0) + " vertices; at least 3 are needed");
  for (std::size_t i = 0; i < n0; ++i) {
    std::size_t j = (i + 1) % n0;
    if (v[i] == v[j])
      throw InputError(ErrorCode::ZeroLengthEdge,
                       "zero-length edge: " + vtx(i) + " and " + vtx(j) + " coincide" +
                           (j == 0 ? " (do not repeat the first vertex at the end)" : ""),
                       {i, j});
  }
  Common com;
  const bool ints = integers && common_denominator(v, &com);
  // The signs the validation needs, exactly: on the integers when there are, else on the
  // rationals (the same signs: D > 0 scales every coordinate alike).
  auto orient = [&](std::size_t o, std::size_t a, std::size_t b) {
    if (!ints) return sgn(cross3(v[o], v[a], v[b]));
    const auto &X = com.X, &Y = com.Y;
    return sgn(Integer((X[a] - X[o]) * (Y[b] - Y[o]) - (Y[a] - Y[o]) * (X[b] - X[o])));
  };
  auto forward = [&](std::size_t a, std::size_t b, std::size_t c) {  // sign of (b - a) . (c - b)
    if (!ints) return sgn(Rational((v[b].x - v[a].x) * (v[c].x - v[b].x) + (v[b].y - v[a].y) * (v[c].y - v[b].y)));
    const auto &X = com.X, &Y = com.Y;
    return sgn(Integer((X[b] - X[a]) * (X[c] - X[b]) + (Y[b] - Y[a]) * (Y[c] - Y[b])));
  };
  auto less = [&](std::size_t a, std::size_t b) {
    if (!ints) return v[a].x < v[b].x || (v[a].x == v[b].x && (v[a].y < v[b].y || (v[a].y == v[b].y && a < b)));
    const int cx = cmp(com.X[a], com.X[b]), cy = cmp(com.Y[a], com.Y[b]);
    return cx < 0 || (cx == 0 && (cy < 0 || (cy == 0 && a < b)));
  };
  {
    std::vector<std::size_t> idx(n0);
    for (std::size_t i = 0; i < n0; ++i) idx[i] = i;
    std::sort(idx.begin(), idx.end(), less);
    for (std::size_t k = 0; k + 1 < n0; ++k)
      if (v[idx[k]] == v[idx[k + 1]])
        throw InputError(ErrorCode::RepeatedVertex,
                         "repeated vertex: " + vtx(idx[k]) + " and " + vtx(idx[k + 1]) + " coincide",
                         {idx[k], idx[k + 1]});
  }
  {
    bool all_collinear = true;
    for (std::size_t i = 2; i < n0 && all_collinear; ++i)
      if (orient(0, 1, i) != 0) all_collinear = false;
    if (all_collinear) throw InputError(ErrorCode::ZeroArea, "polygon has zero area: all vertices are collinear");
  }
  std::vector<std::size_t> orig;  // input index of each kept vertex
  // Merge consecutive collinear vertices (v_i strictly between its neighbours);
  // reject fold-backs (v_i collinear but not between: the edges overlap). Linear: a
  // stack of kept vertices, each vertex pushed and popped at most once, then the
  // wrap-around at the ends of the stack. The merged ones make one warning line.
  {
    std::vector<std::size_t> merged;  // input indices, in the order merged
    auto middle_merges = [&](std::size_t a, std::size_t b, std::size_t c) {
      if (orient(a, b, c) != 0) return false;
      if (forward(a, b, c) < 0)
        throw InputError(ErrorCode::OverlappingEdges, "overlapping edges: the polygon folds back at " + vtx(b), {b});
      merged.push_back(b);
      return true;
    };
    std::deque<std::size_t> st;
    for (std::size_t i = 0; i < n0; ++i) {
      st.push_back(i);
      while (st.size() >= 3 && middle_merges(st[st.size() - 3], st[st.size() - 2], st[st.size() - 1]))
        st.erase(st.end() - 2);
    }
    for (bool changed = true; changed && st.size() >= 3;) {
      changed = false;
      if (middle_merges(st[st.size() - 2], st.back(), st.front())) {
        st.pop_back();
        changed = true;
      } else if (st.size() >= 3 && middle_merges(st.back(), st.front(), st[1])) {
        st.pop_front();
        changed = true;
      }
    }
    if (!merged.empty()) {
      auto one = [&](std::size_t i) { return vtx(i) + " (" + to_string(v[i].x) + ", " + to_string(v[i].y) + ")"; };
      std::string w;
      if (merged.size() == 1) {
        w = "merged collinear " + one(merged[0]) + " into the edge through its neighbours";
      } else {
        std::sort(merged.begin(), merged.end());
        w = "merged " + std::to_string(merged.size()) + " collinear vertices into the edges through their neighbours: ";
        for (std::size_t k = 0; k < merged.size() && k < kListedMerges; ++k) w += (k ? ", " : "") + one(merged[k]);
        if (merged.size() > kListedMerges) w += ", ... (" + std::to_string(merged.size() - kListedMerges) + " more)";
      }
      P.warnings_.push_back(cut_line(w));
    }
    std::vector<Point> kept;
    kept.reserve(st.size());
    for (std::size_t i : st) kept.push_back(v[i]);
    if (ints && st.size() < n0) {
      std::vector<Integer> X, Y;
      for (std::size_t i : st) X.push_back(com.X[i]), Y.push_back(com.Y[i]);
      com.X = std::move(X);
      com.Y = std::move(Y);
    }
    orig.assign(st.begin(), st.end());
    v = std::move(kept);
  }
  if (v.size() < 3)
    throw InputError(ErrorCode::TooFewVertices, "fewer than 3 vertices remain after merging collinear ones");
  if (!(ints ? detail::is_simple_integer(com.X, com.Y) : is_simple_exact(v)))
    throw InputError(ErrorCode::SelfIntersection, "polygon is not simple: two of its edges cross or touch");

  const std::size_t n = v.size();
  // Mass properties (MATH.md §1), exact. With integers, cr_i = C_i / D^2,
  // C_i = X_p Y_q - X_q Y_p: 2A = S / D^2, c = (SX, SY) / (3 D S), J = SJ / (12 D^4).
  Rational A2 = 0, cx = 0, cy = 0, J = 0;
  Integer S = 0, SX = 0, SY = 0, SJ = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t q = (i + 1) % n;
    if (ints) {
      const Integer &Xp = com.X[i], &Yp = com.Y[i], &Xq = com.X[q], &Yq = com.Y[q];
      const Integer C = Xp * Yq - Xq * Yp;
      S += C;
      SX += (Xp + Xq) * C;
      SY += (Yp + Yq) * C;
      SJ += C * (Xp * Xp + Xp * Xq + Xq * Xq + Yp * Yp + Yp * Yq + Yq * Yq);
      continue;
    }
    const Point &a = v[i], &b = v[q];
    const Rational cr = cross(a.x, a.y, b.x, b.y);
    A2 += cr;
    cx += (a.x + b.x) * cr;
    cy += (a.y + b.y) * cr;
    J += cr * (a.x * a.x + a.x * b.x + b.x * b.x + a.y * a.y + a.y * b.y + b.y * b.y);
  }
  if (ints ? S == 0 : A2 == 0) throw InputError(ErrorCode::ZeroArea, "polygon has zero area");
  if (ints ? S < 0 : A2 < 0) {
    // the reversed order negates every term (each cross product; the rest is symmetric)
    std::reverse(v.begin(), v.end());
    std::reverse(orig.begin(), orig.end());
    std::reverse(com.X.begin(), com.X.end());
    std::reverse(com.Y.begin(), com.Y.end());
    S = -S, SX = -SX, SY = -SY, SJ = -SJ;
    A2 = -A2, cx = -cx, cy = -cy, J = -J;
    P.reversed_ = true;
    P.warnings_.push_back("input is clockwise; vertices reversed to counter-clockwise order");
  }
  P.v_ = std::move(v);
  P.input_index_ = std::move(orig);
  const Integer D2 = com.D * com.D, S3 = 3 * S;
  if (ints) {
    P.area_ = over(S, 2 * D2);
    P.c_.x = over(SX, com.D * S3);
    P.c_.y = over(SY, com.D * S3);
    J = over(SJ, 12 * D2 * D2);
  } else {
    P.area_ = A2 / 2;
    P.c_.x = cx / (3 * A2);
    P.c_.y = cy / (3 * A2);
    J /= 12;
  }
  P.j_ = J - P.area_ * (P.c_.x * P.c_.x + P.c_.y * P.c_.y);
  P.rho2_ = P.j_ / P.area_;

  P.rational_normal_ = true;
  P.e_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    Edge& e = P.e_[i];
    const std::size_t j = (i + 1) % n;
    e.a = P.v_[i];
    e.b = P.v_[j];
    if (ints) {
      // d = (dX, dY) / D; m0 = cross(a - c, N) = (UX dX + UY dY) / (3 S D^2) with
      // a - c = (UX, UY) / (3 D S); L^2 = (dX^2 + dY^2) / D^2, rational iff the sum is a square.
      const Integer dX = com.X[j] - com.X[i], dY = com.Y[j] - com.Y[i], s2 = dX * dX + dY * dY;
      e.dx = over(dX, com.D);
      e.dy = over(dY, com.D);
      e.len2 = over(s2, D2);
      e.rational_length = mpz_perfect_square_p(s2.get_mpz_t()) != 0;
      if (e.rational_length) {
        Integer r;
        mpz_sqrt(r.get_mpz_t(), s2.get_mpz_t());
        e.len = over(r, com.D);
      }
      e.m0 = over(Integer((S3 * com.X[i] - SX) * dX + (S3 * com.Y[i] - SY) * dY), S3 * D2);
    } else {
      e.dx = e.b.x - e.a.x;
      e.dy = e.b.y - e.a.y;
      e.len2 = e.dx * e.dx + e.dy * e.dy;
      e.rational_length = rational_sqrt(e.len2, &e.len);
    }
    e.nx = -e.dy;
    e.ny = e.dx;
    if (!e.rational_length) {
      e.len = 0;
      P.rational_normal_ = false;
    }
    if (!ints) e.m0 = cross(e.a.x - P.c_.x, e.a.y - P.c_.y, e.nx, e.ny);
  }
  if (!floats) return P;
  const Interval rho = P.rho(128);
  P.rho_d_ = rho.mid();
  for (std::size_t i = 0; i < n; ++i) {  // the floats (optimizer fast paths)
    Edge& e = P.e_[i];
    const Interval L = P.length(i, 128);
    e.L = L.mid();
    e.unx = (Interval(e.nx, 128) / L).mid();
    e.uny = (Interval(e.ny, 128) / L).mid();
    Interval l = Interval(e.m0, 128) / (L * rho);
    e.l = l.mid();
    e.u = (l + L / rho).mid();
  }
  return P;
}

Interval Polygon::rho(unsigned long prec) const { return sqrt(Interval(rho2_, prec)); }

Interval Polygon::length(std::size_t i, unsigned long prec) const {
  const Edge& e = e_.at(i);
  return e.rational_length ? Interval(e.len, prec) : sqrt(Interval(e.len2, prec));
}

Point Polygon::point(std::size_t i, const Rational& s) const {
  const Edge& e = e_.at(i);
  return Point{e.a.x + s * e.dx, e.a.y + s * e.dy};
}

std::vector<int> normal_direction_classes(const Polygon& P) {
  struct Less {
    bool operator()(const std::pair<Integer, Integer>& a, const std::pair<Integer, Integer>& b) const {
      const int c = mpz_cmp(a.first.get_mpz_t(), b.first.get_mpz_t());
      return c < 0 || (c == 0 && mpz_cmp(a.second.get_mpz_t(), b.second.get_mpz_t()) < 0);
    }
  };
  std::map<std::pair<Integer, Integer>, int, Less> ids;
  std::vector<int> out;
  out.reserve(P.size());
  for (std::size_t i = 0; i < P.size(); ++i) {
    const Edge& d = P.edge(i);
    Integer x = d.nx.get_num() * d.ny.get_den(), y = d.ny.get_num() * d.nx.get_den(), g;
    mpz_gcd(g.get_mpz_t(), x.get_mpz_t(), y.get_mpz_t());  // > 0: a normal is never zero
    mpz_divexact(x.get_mpz_t(), x.get_mpz_t(), g.get_mpz_t());
    mpz_divexact(y.get_mpz_t(), y.get_mpz_t(), g.get_mpz_t());
    out.push_back(ids.emplace(std::make_pair(x, y), static_cast<int>(ids.size())).first->second);
  }
  return out;
}

}  // namespace grasp
