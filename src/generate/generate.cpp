// Random polygons: closed walks on an arrangement of random lines (rule face-union-1,
// described in include/grasp/generate.hpp).
#include "grasp/generate.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <stdexcept>

#include "generate/arrangement.hpp"
#include "grasp/error.hpp"

namespace grasp {

// ---- portable random integers ---------------------------------------------------

std::uint64_t Rng::below(std::uint64_t n) {
  if (n == 0) throw std::logic_error("Rng::below(0)");
  // 2^64 mod n values at the bottom are rejected, so the rest splits evenly.
  const std::uint64_t reject = (0 - n) % n;
  for (;;) {
    std::uint64_t r = g_();
    if (r >= reject) return r % n;
  }
}

std::int64_t Rng::uniform(std::int64_t lo, std::int64_t hi) {
  if (hi < lo) throw std::logic_error("Rng::uniform: empty range");
  return lo + static_cast<std::int64_t>(below(static_cast<std::uint64_t>(hi - lo) + 1));
}

std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t k) {
  std::uint64_t z = seed + (k + 1) * 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

std::vector<Triple> pythagorean_triples(long max_c) {
  std::vector<Triple> t;
  for (long m = 2; m * m + 1 <= max_c; ++m)
    for (long n = 1; n < m; ++n) {
      if ((m - n) % 2 == 0 || std::gcd(m, n) != 1) continue;
      long a = m * m - n * n, b = 2 * m * n, c = m * m + n * n;
      if (c > max_c) continue;
      if (a > b) std::swap(a, b);
      t.push_back(Triple{a, b, c});
    }
  std::sort(t.begin(), t.end(), [](const Triple& x, const Triple& y) { return x.c < y.c || (x.c == y.c && x.a < y.a); });
  return t;
}

const char* directions_name(LineDirections d) { return d == LineDirections::Pythagorean ? "pythagorean" : "general"; }

std::string generated_polygon_name(std::size_t index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "poly_%03zu.txt", index);
  return buf;
}

namespace {

constexpr long kMaxTripleC = 200;
constexpr std::size_t kMaxFaces = 64;
constexpr std::size_t kMaxRestarts = 100000;

struct Dir {
  long x, y;
};

std::vector<Dir> pythagorean_directions() {
  std::vector<Dir> d{{1, 0}, {0, 1}};
  for (const Triple& t : pythagorean_triples(kMaxTripleC)) {
    d.push_back({t.a, t.b});
    d.push_back({-t.a, t.b});
    d.push_back({t.b, t.a});
    d.push_back({-t.b, t.a});
  }
  return d;
}

bool same_line(const RandomLine& p, const RandomLine& q) {
  if (p.dx * q.dy - p.dy * q.dx != 0) return false;
  return (q.px - p.px) * p.dy - (q.py - p.py) * p.dx == 0;
}

std::vector<RandomLine> draw_lines(const GenerateOptions& o) {
  Rng rng(o.seed);
  const std::vector<Dir> dirs = pythagorean_directions();
  std::vector<RandomLine> lines;
  while (static_cast<int>(lines.size()) < o.lines) {
    RandomLine l;
    if (o.directions == LineDirections::Pythagorean) {
      const Dir& d = dirs[rng.below(dirs.size())];
      l.dx = d.x;
      l.dy = d.y;
    } else {
      l.dx = rng.uniform(-100, 100);
      l.dy = rng.uniform(0, 100);
      if (l.dx == 0 && l.dy == 0) continue;
      if (l.dy == 0) l.dx = 1;
    }
    l.px = rng.uniform(1, o.box - 1);
    l.py = rng.uniform(1, o.box - 1);
    bool dup = false;
    for (const auto& m : lines) dup = dup || same_line(l, m);
    if (!dup) lines.push_back(l);
  }
  return lines;
}

// The line clipped to [0, box]^2: P + t d for t in [t0, t1].
generate::Segment clip(const RandomLine& l, long box) {
  bool first = true;
  Rational t0, t1;
  auto axis = [&](long p, long d) {
    if (d == 0) return;  // p is strictly inside (0, box): no constraint
    Rational a = Rational(-p) / Rational(d), b = Rational(box - p) / Rational(d);
    if (a > b) std::swap(a, b);
    if (first || a > t0) t0 = a;
    if (first || b < t1) t1 = b;
    first = false;
  };
  axis(l.px, l.dx);
  axis(l.py, l.dy);
  auto at = [&](const Rational& t) { return Point{l.px + t * l.dx, l.py + t * l.dy}; };
  return generate::Segment{at(t0), at(t1)};
}

using HalfEdge = std::pair<std::size_t, std::size_t>;

class Grower {
 public:
  Grower(const generate::PlanarMap& map) : map_(map) {
    for (std::size_t f = 0; f < map.faces.size(); ++f) {
      const auto& c = map.faces[f];
      for (std::size_t k = 0; k < c.size(); ++k) owner_[{c[k], c[(k + 1) % c.size()]}] = f;
    }
  }

  // One polygon (its corner vertex indices, counter-clockwise from the smallest).
  std::vector<std::size_t> grow(Rng& rng, int min_v, int max_v, std::size_t* faces, std::size_t* restarts) {
    for (std::size_t attempt = 0; attempt < kMaxRestarts; ++attempt) {
      *restarts = attempt;
      const int target = static_cast<int>(rng.uniform(min_v, max_v));
      std::set<std::size_t> in{static_cast<std::size_t>(rng.below(map_.faces.size()))};
      std::set<HalfEdge> boundary;
      for (auto h : halfedges(*in.begin())) boundary.insert(h);
      std::vector<std::size_t> corners = corner_cycle(boundary);
      while (in.size() <= kMaxFaces) {
        const int m = static_cast<int>(corners.size());
        if (m >= target && m <= max_v) {
          *faces = in.size();
          return corners;
        }
        // Neighbours across the boundary, in increasing face order.
        std::set<std::size_t> cand_set;
        for (const auto& [u, v] : boundary) {
          auto it = owner_.find({v, u});
          if (it != owner_.end() && !in.count(it->second)) cand_set.insert(it->second);
        }
        std::vector<std::size_t> cand(cand_set.begin(), cand_set.end());
        bool grew = false;
        while (!cand.empty() && !grew) {
          std::size_t k = static_cast<std::size_t>(rng.below(cand.size()));
          std::size_t f = cand[k];
          cand.erase(cand.begin() + static_cast<std::ptrdiff_t>(k));
          std::set<HalfEdge> nb = boundary;
          for (const auto& h : halfedges(f)) {
            auto rev = nb.find({h.second, h.first});
            if (rev != nb.end())
              nb.erase(rev);
            else
              nb.insert(h);
          }
          std::vector<std::size_t> nc = corner_cycle(nb);
          if (nc.empty() || static_cast<int>(nc.size()) > max_v) continue;
          boundary = std::move(nb);
          corners = std::move(nc);
          in.insert(f);
          grew = true;
        }
        if (!grew) break;
      }
    }
    throw std::runtime_error("grasp generate: no polygon found within the vertex bounds; widen them");
  }

 private:
  const generate::PlanarMap& map_;
  std::map<HalfEdge, std::size_t> owner_;

  std::vector<HalfEdge> halfedges(std::size_t f) const {
    const auto& c = map_.faces[f];
    std::vector<HalfEdge> h;
    for (std::size_t k = 0; k < c.size(); ++k) h.push_back({c[k], c[(k + 1) % c.size()]});
    return h;
  }

  // The corners of the boundary when it is one simple cycle (every vertex with one
  // outgoing and one incoming boundary half-edge); empty otherwise.
  std::vector<std::size_t> corner_cycle(const std::set<HalfEdge>& b) const {
    std::map<std::size_t, std::size_t> next;
    std::map<std::size_t, int> in_deg;
    for (const auto& [u, v] : b) {
      if (!next.emplace(u, v).second) return {};
      if (++in_deg[v] > 1) return {};
    }
    if (b.empty()) return {};
    const std::size_t start = next.begin()->first;  // the smallest vertex
    std::vector<std::size_t> walk;
    std::size_t u = start;
    do {
      walk.push_back(u);
      u = next.at(u);
      if (walk.size() > b.size()) return {};
    } while (u != start);
    if (walk.size() != b.size()) return {};  // more than one cycle: a hole or a second piece
    std::vector<std::size_t> corners;
    const std::size_t n = walk.size();
    for (std::size_t k = 0; k < n; ++k) {
      const Point& a = map_.vertices[walk[(k + n - 1) % n]];
      const Point& p = map_.vertices[walk[k]];
      const Point& c = map_.vertices[walk[(k + 1) % n]];
      if (cross(p.x - a.x, p.y - a.y, c.x - p.x, c.y - p.y) != 0) corners.push_back(walk[k]);
    }
    return corners;
  }
};

}  // namespace

GenerateResult generate_polygons(const GenerateOptions& o) {
  if (o.lines < 3 || o.lines > 2000) throw InputError(ErrorCode::BadOption, "--lines must lie in 3..2000");
  if (o.count < 1 || o.count > 100000) throw InputError(ErrorCode::BadOption, "--count must lie in 1..100000");
  if (o.min_vertices < 3 || o.max_vertices < o.min_vertices || o.max_vertices > 200)
    throw InputError(ErrorCode::BadOption, "need 3 <= --min-vertices <= --max-vertices <= 200");
  if (o.box < 10 || o.box > 1000000000) throw InputError(ErrorCode::BadOption, "--box must lie in 10..10^9");

  GenerateResult r;
  r.lines = draw_lines(o);
  std::vector<generate::Segment> segs;
  for (const auto& l : r.lines) segs.push_back(clip(l, o.box));
  const generate::PlanarMap map = generate::segment_arrangement(segs);
  r.arrangement_vertices = map.vertices.size();
  r.arrangement_edges = map.edges;
  r.bounded_faces = map.faces.size();
  if (map.faces.empty()) throw std::runtime_error("grasp generate: the arrangement has no bounded face");

  Grower grower(map);
  std::set<std::vector<std::size_t>> seen;
  for (int k = 0; k < o.count; ++k) {
    Rng rng(mix_seed(o.seed, static_cast<std::uint64_t>(k)));
    GeneratedPolygon g;
    std::vector<std::size_t> corners;
    std::size_t restarts_total = 0;
    do {
      std::size_t restarts = 0;
      corners = grower.grow(rng, o.min_vertices, o.max_vertices, &g.faces, &restarts);
      restarts_total += restarts + 1;
    } while (!seen.insert(corners).second);
    g.restarts = restarts_total - 1;
    for (std::size_t i : corners) g.vertices.push_back(map.vertices[i]);
    // Simple by construction; checked exactly all the same.
    Polygon P = Polygon::from_vertices(g.vertices);
    if (!P.warnings().empty() || P.reversed() || P.size() != g.vertices.size())
      throw std::logic_error("grasp generate: polygon " + std::to_string(k) + " is not a clean counter-clockwise polygon");
    if (o.directions == LineDirections::Pythagorean && !P.rational_normal())
      throw std::logic_error("grasp generate: polygon " + std::to_string(k) + " is not rational-normal");
    r.polygons.push_back(std::move(g));
  }
  return r;
}

std::string generated_polygon_text(const GenerateOptions& o, const GeneratedPolygon& p, std::size_t index) {
  std::ostringstream s;
  s << "# grasp generate: " << generated_polygon_name(index) << ", polygon " << index
    << " of a closed walk on a random-line arrangement\n";
  s << "# seed " << o.seed << ", " << o.lines << " lines with " << directions_name(o.directions)
    << " directions, box [0, " << o.box << "]^2\n";
  s << "# rule face-union-1: boundary of " << p.faces << " adjacent arrangement face" << (p.faces == 1 ? "" : "s")
    << " grown from a random face; vertex bounds [" << o.min_vertices << ", " << o.max_vertices << "]\n";
  s << "# " << p.vertices.size() << " vertices, counter-clockwise, exact rationals\n";
  s << "# regenerate: grasp generate --lines " << o.lines << " --count " << (index + 1) << " --seed " << o.seed << " --"
    << directions_name(o.directions) << " --min-vertices " << o.min_vertices << " --max-vertices " << o.max_vertices;
  if (o.box != 1000) s << " --box " << o.box;
  s << " --outdir DIR\n";
  for (const Point& v : p.vertices) s << to_string(v.x) << " " << to_string(v.y) << "\n";
  return s.str();
}

}  // namespace grasp
