// Issue 12: the three-finger grasp needing the least friction (grasp optimize
// --objective mustar --fingers 3; least_friction_three_fingers, src/kernel/friction_least.cpp),
// and the faster float eps_mu path giving the same doubles as before.
#include <cmath>
#include <fstream>
#include <functional>
#include <random>

#include <nlohmann/json.hpp>

#include "grasp/error.hpp"
#include "grasp/friction.hpp"
#include "test_util.hpp"

namespace {

using namespace gt;
using grasp::least_friction_three_fingers;
using grasp::LeastFrictionOptions;
using grasp::minimal_friction;
using grasp::to_double;

Polygon make(const std::vector<Point>& v) { return Polygon::from_vertices(v); }

LeastFrictionOptions search_only() {
  LeastFrictionOptions o;
  o.exact_zero_test = false;
  o.two_finger_start = false;
  return o;
}
double gap_of(const LeastFrictionOptions& o, double v) { return std::max(o.abs_tol, o.rel_tol * v); }

// Triangle (0,0),(4,0),(0,3): incircle centre (1,1), radius (3 + 4 - 5)/2 = 1, touching edge 0
// at (1,0) (s = 1/4), edge 1 at (8/5, 9/5) (3 from (4,0) along the edge of length 5: s = 3/5)
// and edge 2 at (0,1) (s = 2/3). The three normal lines meet at the centre, so the three
// frictionless wrenches, their torques about the centre being 0, satisfy
//   3 n_0 + 5 n_1 + 4 n_2 = 3 (0,1) + 5 (-3,-4)/5 + 4 (1,0) = 0
// and span only a plane: no closure at mu = 0 (and three vectors never positively span R^3
// anyway), but each contact's two friction directions add torque (its contact is off the
// centre), so the six primitive wrenches positively span R^3 for every mu > 0: mu* = 0, an
// infimum that no grasp attains as closure.
TEST(Issue12Mustar3, TriangleInfimumZeroNotAttained) {
  const Polygon P = make(triangle_345());
  const std::vector<Finger> incircle{Finger{0, q(1, 4)}, Finger{1, q(3, 5)}, Finger{2, q(2, 3)}};
  const auto m = minimal_friction(P, incircle);
  ASSERT_TRUE(m.is_rational);
  EXPECT_EQ(m.value, 0);
  EXPECT_FALSE(m.attained);
  EXPECT_FALSE(grasp::friction_force_closure(P, incircle, q(0)));
  EXPECT_TRUE(grasp::friction_force_closure(P, incircle, q(1, 1000000)));

  const auto r = least_friction_three_fingers(P);
  ASSERT_TRUE(r.found);
  ASSERT_TRUE(r.value.is_rational);
  EXPECT_EQ(r.value.value, 0);
  EXPECT_FALSE(r.value.attained);  // its grasp does not close at mu = 0
  EXPECT_TRUE(r.infimum_reached);
  EXPECT_EQ(r.lower_bound, 0);
  ASSERT_EQ(r.fingers.size(), 3u);
  EXPECT_FALSE(grasp::friction_force_closure(P, r.fingers, q(0)));
  EXPECT_TRUE(grasp::friction_force_closure(P, r.fingers, q(1, 1000000)));
  const auto own = minimal_friction(P, r.fingers);  // the reported value is the grasp's own
  ASSERT_TRUE(own.is_rational);
  EXPECT_EQ(own.value, 0);

  // The branch and bound alone (no exact shortcut) converges to the same infimum: its bound
  // is 0 (boxes around the family of concurrent grasps keep a 0 bound) and its best grasp's
  // exact mu* is within the stopping gap of 0.
  const auto o = search_only();
  const auto b = least_friction_three_fingers(P, o);
  ASSERT_TRUE(b.found);
  EXPECT_FALSE(b.capped);
  EXPECT_EQ(b.lower_bound, 0);
  EXPECT_LE(b.value.approx, gap_of(o, 0) * 4);
  EXPECT_FALSE(grasp::friction_force_closure(P, b.fingers, q(0)));
  RecordProperty("search_only_value", std::to_string(b.value.approx));
  RecordProperty("search_only_boxes", std::to_string(b.boxes));
}

// Fingers restricted to edges (0, 0, 1) of the same triangle: a positive optimum by hand.
// Force balance with forces f_1, f_2 in the friction cone of n_0 and f_3 in that of n_1
// needs -f_3 in cone(n_0) (a sum of two vectors of a convex cone stays in it): the cones of
// n_0 = (0,1) and -n_1 = (3,4)/5 (angle gamma, cos gamma = 4/5) must meet, so
// 2 atan(mu) >= gamma, mu >= tan(gamma/2) = (1 - 4/5)/(3/5) = 1/3. The two-finger grasp along
// the bisector (least_friction_two_fingers: 1/3, Issue12Friction.LeastFrictionTriangleHand)
// with a third finger on edge 0 reaches it: the infimum over (0,0,1) is 1/3.
// Edges (1, 1, 2): n_1 and -n_2 = (-1,0): cos = 3/5, tan(gamma/2) = (1 - 3/5)/(4/5) = 1/2.
TEST(Issue12Mustar3, RestrictedTriplePositiveByHand) {
  const Polygon P = make(triangle_345());
  for (const auto& [tri, hand] : std::vector<std::pair<std::array<std::size_t, 3>, Rational>>{
           {{0, 0, 1}, q(1, 3)}, {{1, 2, 1}, q(1, 2)}}) {
    auto o = search_only();
    o.triples = {tri};
    const auto r = least_friction_three_fingers(P, o);
    ASSERT_TRUE(r.found);
    EXPECT_FALSE(r.capped);
    EXPECT_FALSE(r.infimum_reached);
    const double h = to_double(hand);
    // Every grasp on these edges needs at least the hand value (exact when rational) ...
    if (r.value.is_rational) EXPECT_GE(r.value.value, hand);
    else EXPECT_GE(r.value.lo, hand);
    // ... the search gets within its gap of it, and its lower bound is below it.
    EXPECT_LE(r.value.approx, h + 2 * gap_of(o, h));
    EXPECT_LE(r.lower_bound, h);
    EXPECT_GE(r.lower_bound, h - 2 * gap_of(o, h));
    for (const auto& f : r.fingers) EXPECT_TRUE(f.edge == tri[0] || f.edge == tri[1] || f.edge == tri[2]);
    RecordProperty("value_" + std::to_string(tri[0]) + std::to_string(tri[1]) + std::to_string(tri[2]),
                   (r.value.is_rational ? grasp::to_string(r.value.value) : std::to_string(r.value.approx)) + " lb " +
                       std::to_string(r.lower_bound) + " boxes " + std::to_string(r.boxes));
  }
}

// Cross-check against a dense discrete search (exact mu* of every grasp on a grid): the
// search's best is at most the grid's best (up to its gap), and its lower bound is at most
// every grid grasp's mu*.
TEST(Issue12Mustar3, AgainstDenseDiscrete) {
  const int g = 6;
  for (const auto& [shape, tri] : std::vector<std::pair<std::vector<Point>, std::array<std::size_t, 3>>>{
           {hexagon_345(), {0, 2, 4}}, {hexagon_345(), {1, 1, 4}}, {l_shape(), {0, 3, 4}}, {quad_irrational(), {0, 1, 3}}}) {
    const Polygon P = make(shape);
    auto o = search_only();
    o.triples = {tri};
    const auto r = least_friction_three_fingers(P, o);
    double grid_best = std::numeric_limits<double>::infinity();
    for (int a = 0; a <= g; ++a)
      for (int b = 0; b <= g; ++b)
        for (int c = 0; c <= g; ++c) {
          const auto m = minimal_friction(P, {Finger{tri[0], q(a, g)}, Finger{tri[1], q(b, g)}, Finger{tri[2], q(c, g)}});
          if (m.infinite) continue;
          grid_best = std::min(grid_best, m.approx);
          EXPECT_LE(r.lower_bound, m.is_rational ? to_double(m.value) : to_double(m.hi)) << a << " " << b << " " << c;
        }
    ASSERT_TRUE(std::isfinite(grid_best));
    ASSERT_TRUE(r.found);
    EXPECT_FALSE(r.capped);
    EXPECT_LE(r.value.approx, grid_best + 2 * gap_of(o, grid_best)) << tri[0] << tri[1] << tri[2];
    EXPECT_LE(r.lower_bound, r.value.approx * (1 + 1e-12));
    const auto own = minimal_friction(P, r.fingers);
    EXPECT_NEAR(own.approx, r.value.approx, 1e-15 + 1e-12 * own.approx);
    RecordProperty("grid_best_" + std::to_string(tri[0]) + std::to_string(tri[1]) + std::to_string(tri[2]), std::to_string(grid_best) + " value " + std::to_string(r.value.approx) + " lb " + std::to_string(r.lower_bound) + " boxes " + std::to_string(r.boxes));
  }
}

// On every shipped shape the infimum is 0, found exactly (three concurrent normals, or two
// opposed ones): the reported grasp closes for a tiny mu and not without friction.
TEST(Issue12Mustar3, ShippedShapesReachZero) {
  for (const char* name : {"triangle_345", "pentagon_general", "star5", "nonconvex_7", "l_shape", "sliver_triangle"}) {
    const Polygon P = grasp::load_polygon(std::string(GRASP_SOURCE_DIR) + "/datasets/shapes/" + name + ".txt");
    const auto r = least_friction_three_fingers(P);
    ASSERT_TRUE(r.found) << name;
    ASSERT_TRUE(r.value.is_rational) << name;
    EXPECT_EQ(r.value.value, 0) << name;
    EXPECT_TRUE(r.infimum_reached) << name;
    EXPECT_FALSE(grasp::friction_force_closure(P, r.fingers, q(0))) << name;
    EXPECT_TRUE(grasp::friction_force_closure(P, r.fingers, q(1, 1000000000))) << name;
  }
}

TEST(Issue12Mustar3, CliJsonTextAndFourRejected) {
  const std::string tri = write_temp("tri3.txt", "0 0\n4 0\n0 3\n");
  CliResult r = run_cli("optimize " + shell_quote(tri) + " --objective mustar --fingers 3 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["fingers_count"], 3);
  EXPECT_EQ(j["mu_star_exact"], "0");
  EXPECT_EQ(j["infimum_attained_by_a_grasp"], true);
  EXPECT_EQ(j["closure_at_infimum"], false);
  EXPECT_EQ(j["search_lower_bound"], 0.0);
  EXPECT_EQ(j["certified"], false);
  ASSERT_EQ(j["fingers"].size(), 3u);
  for (const auto& f : j["fingers"]) EXPECT_TRUE(f.contains("point"));
  for (const auto& kind : {"exact", "float"})
    for (const auto& key : j["exactness"][kind]) EXPECT_TRUE(j.contains(key.get<std::string>())) << key;
  CliResult t = run_cli("optimize " + shell_quote(tri) + " --objective mustar --fingers 3");
  ASSERT_EQ(t.status, 0) << t.err;
  EXPECT_NE(t.out.find("infimum over 3-finger grasps is 0"), std::string::npos) << t.out;
  const std::string outdir = gt::temp_path("fx_out");  // never created: the error comes first
  for (const std::string k : {"1", "5"}) {  // generate-exactness --friction takes 2..4 fingers
    CliResult e = run_cli("generate-exactness " + shell_quote(tri) + " --friction 1/2 --fingers " + k + " --outdir " +
                          shell_quote(outdir));
    EXPECT_EQ(e.status, 2) << k;
    EXPECT_NE(e.err.find("2..4"), std::string::npos) << e.err;
    EXPECT_EQ(e.err.find('\n'), e.err.size() - 1) << e.err;
  }
  for (const std::string args : {"--objective mustar --fingers 4", "--friction 1/2 --objective mustar --fingers 4"}) {
    CliResult e = run_cli("optimize " + shell_quote(tri) + " " + args);
    EXPECT_EQ(e.status, 2) << args;
    EXPECT_NE(e.err.find("--fingers 2 or 3"), std::string::npos) << e.err;
    EXPECT_EQ(e.err.find('\n'), e.err.size() - 1) << e.err;
  }
}

}  // namespace

namespace {

using gt::q;

// The float path as it was before it was made faster (brute force over triples, points in
// index order), kept here as the reference: the faster path must give the same double.
double reference_float_eps(const Polygon& poly, const std::vector<Finger>& fingers, double mu) {
  std::vector<std::array<double, 3>> w;
  const double rho = poly.rho_double();
  auto d = [](const Rational& x) { return mpq_get_d(x.get_mpq_t()); };
  const double cx = d(poly.centroid().x), cy = d(poly.centroid().y);
  for (const auto& f : fingers) {
    const grasp::Edge& e = poly.edge(f.edge);
    const double s = d(f.s);
    const double px = d(e.a.x) + s * d(e.dx) - cx, py = d(e.a.y) + s * d(e.dy) - cy;
    const double tx = e.uny, ty = -e.unx;
    for (int k = 0; k < (mu > 0 ? 2 : 1); ++k) {
      const double sg = k == 0 ? 1.0 : -1.0;
      const double fx = e.unx + sg * mu * tx, fy = e.uny + sg * mu * ty;
      w.push_back({fx, fy, (px * fy - py * fx) / rho});
    }
  }
  const std::size_t m = w.size();
  double best = std::numeric_limits<double>::infinity();
  bool any = false;
  for (std::size_t a = 0; a < m; ++a)
    for (std::size_t b = a + 1; b < m; ++b)
      for (std::size_t c = b + 1; c < m; ++c) {
        const double ux = w[b][0] - w[a][0], uy = w[b][1] - w[a][1], uz = w[b][2] - w[a][2];
        const double vx = w[c][0] - w[a][0], vy = w[c][1] - w[a][1], vz = w[c][2] - w[a][2];
        const double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
        const double nn2 = nx * nx + ny * ny + nz * nz;
        if (!(nn2 > 0)) continue;
        const double tol2 = 1e-12 * 1e-12 * nn2;
        const double off = nx * w[a][0] + ny * w[a][1] + nz * w[a][2];
        int side = 0;
        bool ok = true;
        for (std::size_t x = 0; x < m && ok; ++x) {
          const double v = nx * w[x][0] + ny * w[x][1] + nz * w[x][2] - off;
          if (v * v <= tol2) continue;
          const int s = v > 0 ? 1 : -1;
          if (side == 0) side = s;
          else if (s != side) ok = false;
        }
        if (!ok || side == 0) continue;
        any = true;
        const double dist = (side < 0 ? off : -off) / std::sqrt(nn2);
        if (!(dist > 0)) return 0.0;
        best = std::min(best, dist);
      }
  if (!any || !(best > 0)) return 0.0;
  return best;
}

// Every shipped near-boundary frictional case (datasets/exactness/friction, k3/, k4/):
// f(its JSON, the polygon, the fingers). Returns the number of cases.
int for_each_shipped_friction_case(
    const std::function<void(const nlohmann::json&, const Polygon&, const std::vector<Finger>&)>& f) {
  const std::string base = std::string(GRASP_SOURCE_DIR) + "/datasets/exactness/friction/";
  int cases = 0;
  for (const std::string sub : {"", "k3/", "k4/"}) {
    std::ifstream idx(base + sub + "index.tsv");
    std::string line;
    std::getline(idx, line);
    while (std::getline(idx, line)) {
      const std::string file = base + sub + line.substr(0, line.find('\t')) + ".json";
      const auto j = nlohmann::json::parse(gt::read_file(file));
      const Polygon P = grasp::load_polygon(file);
      std::vector<Finger> fingers;
      for (const auto& x : j["fingers"])
        fingers.push_back(Finger{x["edge"].get<std::size_t>(), grasp::parse_rational(x["s"].get<std::string>())});
      f(j, P, fingers);
      ++cases;
    }
  }
  return cases;
}

// K fingers on random edges of P at random s in {0, 1/1000, ..., 1}.
std::vector<Finger> random_grasp(const Polygon& P, std::mt19937& rng, int K) {
  std::vector<Finger> f;
  for (int j = 0; j < K; ++j) f.push_back(Finger{rng() % P.size(), q(static_cast<long>(rng() % 1001), 1000)});
  return f;
}

// The float path (one-shot and prepared) gives the reference's double exactly, on random
// grasps of 2..6 fingers at several mu (closure and not) and on every shipped
// near-boundary frictional case.
TEST(Issue12FloatPath, FasterPathSameDoubles) {
  std::mt19937 rng(77);
  int closed = 0, total = 0;
  for (const auto& shape : {hexagon_345(), l_shape(), quad_irrational(), triangle_345(), unit_square()}) {
    const Polygon P = make(shape);
    const grasp::FrictionFloatPolygon F(P);
    for (int t = 0; t < 300; ++t) {
      const std::vector<Finger> f = random_grasp(P, rng, 2 + t % 5);
      for (double mu : {0.0, 0.1, 0.5, 1.3}) {
        const double ref = reference_float_eps(P, f, mu);
        EXPECT_EQ(grasp::friction_eps_double(P, f, mu), ref);
        EXPECT_EQ(F.eps(f, mu), ref);
        closed += ref > 0;
        ++total;
      }
    }
  }
  EXPECT_GT(closed, total / 10);
  EXPECT_LT(closed, total);
  const int cases = for_each_shipped_friction_case([&](const nlohmann::json& j, const Polygon& P, const std::vector<Finger>& f) {
    const double mu = grasp::to_double(grasp::parse_rational(j["mu"].get<std::string>()));
    const double ref = reference_float_eps(P, f, mu);
    EXPECT_EQ(grasp::friction_eps_double(P, f, mu), ref);
    EXPECT_EQ(grasp::FrictionFloatPolygon(P).eps(f, mu), ref);
    EXPECT_EQ(ref > 0, j["float_path"]["force_closure"].get<bool>());
  });
  EXPECT_GE(cases, 3 * 84);
  std::vector<Finger> seven(7, Finger{0, q(1, 2)});
  EXPECT_THROW(grasp::friction_eps_double(make(unit_square()), seven, 0.5), grasp::InputError);
}

// The prepared exact verdict (FrictionFloatPolygon::force_closure) is the exact verdict:
// equal to friction_force_closure on random grasps, and to the stated exact verdict of every
// shipped near-boundary case (fingers 1e-10..1e-30 from the closure boundary, where the
// filter must hand over to the exact decision), at rational mu and at mu = 0.
TEST(Issue12FloatPath, PreparedExactVerdictIsExact) {
  std::mt19937 rng(78);
  int closed = 0, total = 0;
  for (const auto& shape : {hexagon_345(), l_shape(), quad_irrational(), triangle_345(), unit_square()}) {
    const Polygon P = make(shape);
    const grasp::FrictionFloatPolygon F(P);
    for (int t = 0; t < 200; ++t) {
      const std::vector<Finger> f = random_grasp(P, rng, 2 + t % 5);
      for (const Rational& mu : {q(0), q(1, 10), q(1, 2), q(13, 10)}) {
        const bool exact = grasp::friction_force_closure(P, f, mu);
        EXPECT_EQ(F.force_closure(f, mu), exact);
        closed += exact, ++total;
      }
    }
  }
  EXPECT_GT(closed, total / 10);
  EXPECT_LT(closed, total);
  int disagreeing_floats = 0;
  const int cases = for_each_shipped_friction_case([&](const nlohmann::json& j, const Polygon& P, const std::vector<Finger>& f) {
    const Rational mu = grasp::parse_rational(j["mu"].get<std::string>());
    const bool expected = j["expected"]["force_closure"].get<bool>();
    EXPECT_EQ(grasp::FrictionFloatPolygon(P).force_closure(f, mu), expected) << j["name"];
    disagreeing_floats += j["float_path"]["force_closure"].get<bool>() != expected;
  });
  EXPECT_GE(cases, 3 * 84);
  EXPECT_GT(disagreeing_floats, 0);  // the cases are hard: the float path is wrong on some
}

}  // namespace
