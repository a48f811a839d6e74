// The exactness cases: grasps on the force-closure boundary and 10^-k next to it,
// with the exact verdict and the naive double verdict (datasets/exactness).
#include <nlohmann/json.hpp>
#include <algorithm>
#include <sstream>

#include "grasp/error.hpp"
#include "grasp/generate.hpp"
#include "grasp/friction.hpp"
#include "grasp/grasp.hpp"

namespace grasp {

namespace {

const int kNudges[] = {10, 20, 30};

Rational pow10_inv(int k) {
  mpz_class d;
  mpz_ui_pow_ui(d.get_mpz_t(), 10, static_cast<unsigned long>(k));
  return Rational(mpz_class(1), d);
}

std::string signs_string(const ClosureVerdict& v) {
  std::string s;
  for (Sign x : v.signs) s += x == Sign::Positive ? '+' : (x == Sign::Negative ? '-' : '0');
  return s;
}

// det'_i for the grasp (rows of the fingers other than i, in increasing order).
Rational facet_det(const std::array<Row, 4>& r, int i) {
  static const int others[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};
  return det3(r[others[i][0]], r[others[i][1]], r[others[i][2]]);
}

// The first force-closure grasp in a fixed order: edges e0 <= e1 <= e2 <= e3, each at
// most twice, then positions s_j in {1/2, 1/4, 3/4} (finger 0 varying fastest), two
// fingers on one edge with s_a < s_b.
bool base_grasp(const Polygon& P, Grasp* g) {
  const std::size_t n = P.size();
  const Rational grid[3] = {Rational(1, 2), Rational(1, 4), Rational(3, 4)};
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a; b < n; ++b)
      for (std::size_t c = b; c < n; ++c)
        for (std::size_t d = c; d < n; ++d) {
          if (a == c || b == d) continue;
          const std::array<std::size_t, 4> e{a, b, c, d};
          for (int code = 0; code < 81; ++code) {
            Grasp G;
            bool ok = true;
            for (int j = 0, k = code; j < 4; ++j, k /= 3) {
              G[j] = Finger{e[j], grid[k % 3]};
              if (j > 0 && e[j - 1] == e[j] && !(G[j - 1].s < G[j].s)) ok = false;
            }
            if (ok && force_closure(P, G).force_closure) {
              *g = G;
              return true;
            }
          }
        }
  return false;
}

ExactnessCase make_case(const std::string& pname, const Polygon& P, const Grasp& g, int j, int i,
                        const Rational& sstar, int k, int sign) {
  ExactnessCase c;
  c.polygon_name = pname;
  c.vertices = P.vertices();
  Grasp G = g;
  G[j].s = sstar;
  if (k > 0) G[j].s += sign * pow10_inv(k);
  for (int m = 0; m < 4; ++m) {
    c.edges[m] = G[m].edge;
    c.s[m] = G[m].s;
  }
  c.moved_finger = j;
  c.zero_facet = i;
  c.boundary_s = sstar;
  c.nudge_exponent = k;
  c.nudge_sign = k > 0 ? sign : 0;
  std::string stem = pname;
  auto slash = stem.find_last_of('/');
  if (slash != std::string::npos) stem = stem.substr(slash + 1);
  auto dot = stem.find_last_of('.');
  if (dot != std::string::npos) stem = stem.substr(0, dot);
  c.name = stem + "_f" + std::to_string(j) + "_D" + std::to_string(i) + "_" +
           (k == 0 ? std::string("exact") : (sign > 0 ? "plus" : "minus") + std::to_string(k));
  c.construction = "base grasp: the first force-closure grasp with s in {1/2, 1/4, 3/4}; "
                   "finger " + std::to_string(j) + " moved to the exact s* where D_" + std::to_string(i) + " = 0" +
                   (k == 0 ? std::string("") : std::string(", then s = s* ") + (sign > 0 ? "+ " : "- ") + "10^-" + std::to_string(k));
  ClosureVerdict v = force_closure(P, G);
  c.force_closure = v.force_closure;
  c.signs = signs_string(v);
  c.naive_double = force_closure_naive_double(P, G);
  return c;
}

}  // namespace

std::vector<ExactnessCase> make_exactness_cases(const std::vector<std::pair<std::string, Polygon>>& polys) {
  std::vector<ExactnessCase> out;
  for (std::size_t pi = 0; pi < polys.size(); ++pi) {
    const std::string& pname = polys[pi].first;
    const Polygon& P = polys[pi].second;
    Grasp g;
    if (!base_grasp(P, &g)) continue;
    std::array<Row, 4> rows;
    for (int m = 0; m < 4; ++m) rows[m] = finger_row(P, g[m]);
    const int sigma = force_closure(rows).sigma;
    // The first (finger j, facet i) whose boundary s* lies strictly inside (0, 1) and
    // where the other three facets keep the sign pattern: a true boundary point.
    // A second pass, for symmetric polygons where several D_i vanish together,
    // accepts the first s* inside (0, 1) whatever the other signs.
    bool done = false;
    for (int pass = 0; pass < 2 && !done; ++pass)
    // The search starts at finger pi mod 4, so that the cases move different fingers.
    for (int jj = 0; jj < 4 && !done; ++jj)
      for (int ii = 0; ii < 4 && !done; ++ii) {
        const int j = static_cast<int>((jj + pi) % 4), i = static_cast<int>((ii + pi + 1) % 4);
        if (i == j) continue;
        std::array<Row, 4> r0 = rows, r1 = rows;
        r0[j] = finger_row(P, Finger{g[j].edge, Rational(0)});
        r1[j] = finger_row(P, Finger{g[j].edge, Rational(1)});
        const Rational d0 = facet_det(r0, i), d1 = facet_det(r1, i);
        if (d0 == d1) continue;
        const Rational sstar = d0 / (d0 - d1);
        if (sstar <= 0 || sstar >= 1) continue;
        std::array<Row, 4> rs = rows;
        rs[j] = finger_row(P, Finger{g[j].edge, sstar});
        if (facet_det(rs, i) != 0) throw std::logic_error("exactness: D_i(s*) != 0");
        ClosureVerdict v = force_closure(rs);
        bool others_keep = true;
        for (int m = 0; m < 4; ++m)
          if (m != i && to_int(v.signs[m]) != sigma) others_keep = false;
        if (!others_keep && pass == 0) continue;
        out.push_back(make_case(pname, P, g, j, i, sstar, 0, 0));
        for (int k : kNudges)
          for (int sign : {+1, -1}) {
            Rational s = sstar + sign * pow10_inv(k);
            if (s < 0 || s > 1) continue;
            out.push_back(make_case(pname, P, g, j, i, sstar, k, sign));
          }
        done = true;
      }
  }
  return out;
}

std::string exactness_case_json(const ExactnessCase& c) {
  using json = nlohmann::ordered_json;
  json v = json::array();
  for (const Point& p : c.vertices) v.push_back(json::array({to_string(p.x), to_string(p.y)}));
  json f = json::array();
  std::string args;
  for (int m = 0; m < 4; ++m) {
    f.push_back(json{{"edge", c.edges[m]}, {"s", to_string(c.s[m])}});
    args += (m ? " " : "") + std::string("--finger ") + std::to_string(c.edges[m]) + ":" + to_string(c.s[m]);
  }
  std::string nudge = c.nudge_exponent == 0 ? "0" : std::string(c.nudge_sign > 0 ? "+" : "-") + "1e-" + std::to_string(c.nudge_exponent);
  json out{{"format", "grasp-exactness-case-1"},
           {"name", c.name},
           {"polygon_source", c.polygon_name},
           {"vertices", v},
           {"fingers", f},
           {"eval_args", args},
           {"construction",
            {{"moved_finger", c.moved_finger},
             {"zero_facet", c.zero_facet},
             {"boundary_s", to_string(c.boundary_s)},
             {"nudge", nudge},
             {"how", c.construction}}},
           {"expected", {{"force_closure", c.force_closure}, {"signs", c.signs}}},
           {"naive_double", {{"force_closure", c.naive_double}, {"agrees", c.naive_double == c.force_closure}}}};
  return out.dump(1) + "\n";
}

std::string exactness_index_tsv(const std::vector<ExactnessCase>& cases) {
  std::ostringstream s;
  s << "case\tpolygon\tnudge\tforce_closure\tsigns\tnaive_double\tnaive_agrees\n";
  for (const auto& c : cases) {
    std::string nudge = c.nudge_exponent == 0 ? "0" : std::string(c.nudge_sign > 0 ? "+" : "-") + "1e-" + std::to_string(c.nudge_exponent);
    s << c.name << "\t" << c.polygon_name << "\t" << nudge << "\t" << (c.force_closure ? "yes" : "no") << "\t" << c.signs
      << "\t" << (c.naive_double ? "yes" : "no") << "\t" << (c.naive_double == c.force_closure ? "yes" : "NO") << "\n";
  }
  return s.str();
}

// ---- frictional cases (issue 12) ----

namespace {

std::string file_stem(std::string stem) {
  if (auto sl = stem.find_last_of('/'); sl != std::string::npos) stem = stem.substr(sl + 1);
  if (auto dot = stem.rfind('.'); dot != std::string::npos) stem = stem.substr(0, dot);
  return stem;
}

// K = 3, 4: the last finger on a root of an affine determinant where closure at mu switches.
// The cases of one boundary grasp `on` (its last finger at s = sb, on the frictional closure
// boundary at mu): the grasp itself, then that finger moved by +-1e-10, 1e-20, 1e-30, each
// with its exact verdict and the float path's; names `prefix` + _exact / _plus10 / _minus10 ...
void add_nudged_cases(const Polygon& P, const std::string& pname, const Rational& mu, const std::vector<Finger>& on,
                      const Rational& sb, const std::string& prefix, std::vector<FrictionExactnessCase>& out) {
  for (int k : {0, 10, 20, 30})
    for (int dir : {1, -1}) {
      if (k == 0 && dir < 0) continue;
      FrictionExactnessCase c;
      c.polygon_name = pname;
      c.vertices = P.vertices();
      c.mu = mu;
      c.moved_finger = on.size() - 1;
      c.boundary_s = sb;
      c.nudge_exponent = k;
      c.nudge_sign = k ? dir : 0;
      c.fingers = on;
      if (k) c.fingers.back().s = sb + dir * pow10_inv(k);
      c.force_closure = friction_force_closure(P, c.fingers, mu);
      c.float_path = friction_eps_double(P, c.fingers, to_double(mu)) > 0;
      c.name = prefix + (k == 0 ? std::string("_exact") : std::string(dir > 0 ? "_plus" : "_minus") + std::to_string(k));
      for (char& ch : c.name)
        if (ch == '/') ch = '_';
      out.push_back(std::move(c));
    }
}

std::vector<FrictionExactnessCase> friction_cases_many(const std::vector<std::pair<std::string, Polygon>>& polys,
                                                       const Rational& mu, int K) {
  constexpr int kPerPolygon = 2;  // boundary grasps per polygon
  const Rational fixed_s[3] = {Rational(1, 2), Rational(1, 3), Rational(2, 5)};
  std::vector<FrictionExactnessCase> out;
  for (const auto& named : polys) {
    // Plain references, not a structured binding: clang before 16 cannot capture a binding in the lambda below.
    const std::string& pname = named.first;
    const Polygon& P = named.second;
    const std::size_t n = P.size();
    if (n < static_cast<std::size_t>(K)) continue;
    int made = 0;
    const std::string stem = file_stem(pname);
    // Fixed edges e[0] < ... < e[K-2] (lexicographic), the moved finger on any other edge.
    std::vector<std::size_t> e(K - 1);
    for (int j = 0; j < K - 1; ++j) e[j] = j;
    for (bool more = true; more && made < kPerPolygon;) {
      for (std::size_t mv = 0; mv < n && made < kPerPolygon; ++mv) {
        if (std::find(e.begin(), e.end(), mv) != e.end()) continue;
        std::vector<Finger> g;
        for (int j = 0; j < K - 1; ++j) g.push_back(Finger{e[j], fixed_s[j]});
        g.push_back(Finger{mv, Rational(0)});
        const std::vector<Row> r0 = primitive_wrenches(P, g, mu).rows;
        g.back().s = 1;
        const std::vector<Row> r1 = primitive_wrenches(P, g, mu).rows;
        // Roots in (0, 1) of every det(r_a, r_b, r_c)(s) = d0 + s (d1 - d0).
        std::vector<Rational> roots;
        const std::size_t m = r0.size();
        for (std::size_t a = 0; a < m; ++a)
          for (std::size_t b = a + 1; b < m; ++b)
            for (std::size_t c = b + 1; c < m; ++c) {
              const Rational d0 = det3(r0[a], r0[b], r0[c]), d1 = det3(r1[a], r1[b], r1[c]);
              if (d0 == d1) continue;
              Rational t = d0 / (d0 - d1);
              t.canonicalize();
              if (t > 0 && t < 1) roots.push_back(t);
            }
        std::sort(roots.begin(), roots.end());
        roots.erase(std::unique(roots.begin(), roots.end()), roots.end());
        auto closes = [&](const Rational& s) {
          std::vector<Finger> h = g;
          h.back().s = s;
          return friction_force_closure(P, h, mu);
        };
        for (std::size_t q = 0; q < roots.size() && made < kPerPolygon; ++q) {
          const Rational& sb = roots[q];
          const Rational left = q == 0 ? Rational(0) : roots[q - 1], right = q + 1 == roots.size() ? Rational(1) : roots[q + 1];
          const Rational eps = pow10_inv(10);
          if (sb - left <= eps || right - sb <= eps) continue;  // the nudges must stay between roots
          if (closes((left + sb) / 2) == closes((sb + right) / 2)) continue;
          std::vector<Finger> h = g;
          h.back().s = sb;
          const MuStar ms = minimal_friction(P, h);
          if (ms.infinite || !ms.is_rational || ms.value != mu) continue;
          ++made;
          std::string edges;
          for (std::size_t j = 0; j < h.size(); ++j) edges += (j ? "-" : "") + std::to_string(h[j].edge);
          add_nudged_cases(P, pname, mu, h, sb,
                           stem + "_mu" + to_string(mu) + "_k" + std::to_string(K) + "_e" + edges + "_r" + std::to_string(q), out);
        }
      }
      // Next fixed edge combination.
      int j = K - 2;
      while (j >= 0 && e[j] == n - (K - 1) + j) --j;
      if (j < 0) {
        more = false;
      } else {
        ++e[j];
        for (int l = j + 1; l < K - 1; ++l) e[l] = e[l - 1] + 1;
      }
    }
  }
  return out;
}

}  // namespace

std::vector<FrictionExactnessCase> make_friction_exactness_cases(const std::vector<std::pair<std::string, Polygon>>& polys,
                                                                 const Rational& mu, int fingers) {
  if (fingers < 2 || fingers > 4)
    throw InputError(ErrorCode::BadOption, "--fingers must lie in 2..4 for frictional exactness cases, got " + std::to_string(fingers));
  if (fingers > 2) return friction_cases_many(polys, mu, fingers);
  constexpr int kPerPolygon = 2;  // boundary grasps per polygon
  std::vector<FrictionExactnessCase> out;
  for (const auto& [pname, P] : polys) {
    int made = 0;
    std::string stem = pname;
    if (auto sl = stem.find_last_of('/'); sl != std::string::npos) stem = stem.substr(sl + 1);
    if (auto dot = stem.rfind('.'); dot != std::string::npos) stem = stem.substr(0, dot);
    for (std::size_t i = 0; i < P.size() && made < kPerPolygon; ++i)
      for (int sg : {1, -1}) {
        if (made >= kPerPolygon) break;
        const Edge& ei = P.edge(i);
        const Point p = P.point(i, Rational(1, 2));
        const Rational vx = ei.nx + sg * mu * ei.dx, vy = ei.ny + sg * mu * ei.dy;  // a cone edge of contact 0
        for (std::size_t j = 0; j < P.size() && made < kPerPolygon; ++j) {
          if (j == i) continue;
          const Edge& ej = P.edge(j);
          const Rational den = ej.dx * vy - ej.dy * vx;  // cross(E_j, v)
          if (sgn(den) == 0) continue;
          const Rational u = ((p.x - ej.a.x) * vy - (p.y - ej.a.y) * vx) / den;
          if (u <= 0 || u >= 1) continue;
          const Point q = P.point(j, u);
          if ((q.x - p.x) * vx + (q.y - p.y) * vy <= 0) continue;  // the ray, not its opposite
          const std::vector<Finger> base{Finger{i, Rational(1, 2)}, Finger{j, u}};
          const MuStar m = minimal_friction(P, base);
          if (m.infinite || !m.is_rational || m.value != mu) continue;
          // Only finger 0 on its cone edge (finger 1 strictly inside its own cone): then moving
          // finger 1 closes the grasp on one side only.
          const bool up = friction_force_closure(P, {base[0], Finger{j, u + pow10_inv(10)}}, mu);
          const bool down = friction_force_closure(P, {base[0], Finger{j, u - pow10_inv(10)}}, mu);
          if (up == down) continue;
          ++made;
          add_nudged_cases(P, pname, mu, {Finger{i, Rational(1, 2)}, Finger{j, u}}, u,
                           stem + "_mu" + to_string(mu) + "_e" + std::to_string(i) + "-" + std::to_string(j) + (sg > 0 ? "p" : "m"),
                           out);
        }
      }
  }
  return out;
}

std::string friction_exactness_case_json(const FrictionExactnessCase& c) {
  using json = nlohmann::ordered_json;
  json v = json::array();
  for (const Point& p : c.vertices) v.push_back(json::array({to_string(p.x), to_string(p.y)}));
  json f = json::array();
  std::string args = "--friction " + to_string(c.mu);
  for (const auto& x : c.fingers) {
    f.push_back(json{{"edge", x.edge}, {"s", to_string(x.s)}});
    args += " --finger " + std::to_string(x.edge) + ":" + to_string(x.s);
  }
  const std::string nudge =
      c.nudge_exponent == 0 ? "0" : std::string(c.nudge_sign > 0 ? "+" : "-") + "1e-" + std::to_string(c.nudge_exponent);
  json construction{{"boundary_s", to_string(c.boundary_s)},
                    {"nudge", nudge},
                    {"how", "finger 0 at the midpoint of its edge; finger 1 where an edge of finger 0's friction cone at mu "
                            "meets its edge (mu* of that grasp is exactly mu), then moved by the nudge"}};
  if (c.fingers.size() > 2)
    construction = json{{"moved_finger", c.moved_finger},
                        {"boundary_s", to_string(c.boundary_s)},
                        {"nudge", nudge},
                        {"how", "fingers 0.." + std::to_string(c.fingers.size() - 2) +
                                    " fixed (s = 1/2, 1/3, 2/5); the last finger at a root of a determinant of three "
                                    "primitive rows at mu (affine in its s) where force closure at mu switches, kept "
                                    "when the grasp's exact mu* is mu; then moved by the nudge"}};
  json out{{"format", "grasp-exactness-friction-case-1"},
           {"name", c.name},
           {"polygon_source", c.polygon_name},
           {"vertices", v},
           {"mu", to_string(c.mu)},
           {"fingers", f},
           {"eval_args", args},
           {"construction", construction},
           {"expected", {{"force_closure", c.force_closure}}},
           {"float_path", {{"force_closure", c.float_path}, {"agrees", c.float_path == c.force_closure}}}};
  return out.dump(1) + "\n";
}

std::string friction_exactness_index_tsv(const std::vector<FrictionExactnessCase>& cases) {
  std::ostringstream s;
  s << "case\tpolygon\tmu\tnudge\tforce_closure\tfloat_path\tfloat_agrees\n";
  for (const auto& c : cases) {
    const std::string nudge =
        c.nudge_exponent == 0 ? "0" : std::string(c.nudge_sign > 0 ? "+" : "-") + "1e-" + std::to_string(c.nudge_exponent);
    s << c.name << "\t" << c.polygon_name << "\t" << to_string(c.mu) << "\t" << nudge << "\t"
      << (c.force_closure ? "yes" : "no") << "\t" << (c.float_path ? "yes" : "no") << "\t"
      << (c.float_path == c.force_closure ? "yes" : "NO") << "\n";
  }
  return s.str();
}

}  // namespace grasp
