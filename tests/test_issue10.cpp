// Issue 10 (reliability): right answers on extreme but valid input, one clean error
// line for every bad input, bounded readers, a linear collinear merge.
#include <dirent.h>
#include <sys/stat.h>

#include <algorithm>
#include <random>
#include <set>

#include <nlohmann/json.hpp>

#include "grasp/certify.hpp"
#include "grasp/friction_optimize.hpp"
#include "grasp/optimize.hpp"
#include "test_util.hpp"

namespace {

using namespace gt;
using grasp::Metric;

Rational pow10(long k) {
  Rational r = 1;
  mpz_ui_pow_ui(r.get_num_mpz_t(), 10, static_cast<unsigned long>(k < 0 ? -k : k));
  if (k < 0) r = 1 / r;
  return r;
}

std::vector<Point> scaled(const std::vector<Point>& v, const Rational& f, const Rational& t = 0) {
  std::vector<Point> out;
  for (const Point& p : v) out.push_back({p.x * f + t, p.y * f - t});
  return out;
}

std::vector<std::string> shape_files() {
  std::vector<std::string> files;
  DIR* d = opendir(source_path("datasets/shapes").c_str());
  for (dirent* e; d && (e = readdir(d));) {
    const std::string n = e->d_name;
    if (n.size() > 4 && n.substr(n.size() - 4) == ".txt") files.push_back(n);
  }
  if (d) closedir(d);
  std::sort(files.begin(), files.end());
  return files;
}

struct Certified {
  grasp::OptimizeResult r;
  grasp::certify::Result c;
};

Certified optimize_certified(const Polygon& P, Metric m) {
  grasp::OptimizeOptions o;
  o.metric = m;
  o.certificate_path = temp_path("issue10_cert.jsonl");
  Certified out;
  out.r = grasp::optimize(P, o);
  out.c = grasp::certify::certify_file(o.certificate_path);
  std::remove(o.certificate_path.c_str());
  return out;
}

// Both certified intervals [lo, hi + epsilon) hold the one optimum: they intersect.
void expect_same_optimum(const Certified& a, const Certified& b, const std::string& what) {
  ASSERT_TRUE(a.c.certified) << what << ": " << a.c.summary();
  ASSERT_TRUE(b.c.certified) << what << ": " << b.c.summary();
  EXPECT_LT(a.c.lo, b.c.hi + b.c.epsilon) << what;
  EXPECT_LT(b.c.lo, a.c.hi + a.c.epsilon) << what;
  // The fingers are the same grasp (edge, s) up to the search's tie choice: same quality.
  EXPECT_NEAR(a.r.value, b.r.value, 1e-9 * a.r.value) << what;
}

// Every dataset shape (of at most 4 vertices) scaled by 10^+-80 and 10^+-3000 and translated by 10^50 has the
// optimum of the shape itself under both metrics, and its certificate certifies.
TEST(Issue10Similarity, ShapesScaledAndTranslated) {
  const std::vector<std::string> files = shape_files();
  ASSERT_GE(files.size(), 20u);
  for (const std::string& f : files) {
    const std::vector<Point> v = Polygon::from_vertices(grasp::read_vertices(source_path("datasets/shapes/" + f))).vertices();
    // Keep the suite fast: the shapes of at most 4 vertices (most of datasets/shapes).
    if (v.size() > 4) continue;
    for (Metric m : {Metric::W, Metric::F}) {
      const Certified base = optimize_certified(Polygon::from_vertices(v), m);
      for (const auto& [k, t] : std::vector<std::pair<long, long>>{{80, 0}, {-80, 0}, {3000, 0}, {-3000, 0}, {0, 50}}) {
        const std::string what = f + " metric " + grasp::metric_name(m) + " scale 1e" + std::to_string(k) + " shift 1e" + std::to_string(t);
        const Certified s = optimize_certified(Polygon::from_vertices(scaled(v, pow10(k), t ? pow10(t) : Rational(0))), m);
        ASSERT_TRUE(s.r.found) << what;
        expect_same_optimum(base, s, what);
      }
    }
  }
}

// Slivers of aspect 1e12, 1e16 and 1e20 (axis-aligned, so that their doubles resolve
// them): a force-closure optimum, certified. Before the component-wise hull tolerances,
// the solver's rescaling and the M_f leaf's rescaling, 1e16 and 1e20 found no grasp, and
// the 1e-12 rectangle none under M_f; the 1e20 M_f certificate failed until a direction
// record could take another adversary vertex than the float one (its 1e-20 components
// round away).
TEST(Issue10Similarity, SliversHaveAnOptimum) {
  struct Case {
    long aspect;
    int shape;  // 0 rectangle, 1 quadrilateral, 2 triangle
    Metric m;
  };
  const std::vector<Case> cases = {{12, 0, Metric::W}, {12, 0, Metric::F}, {12, 1, Metric::W}, {12, 1, Metric::F},
                                   {12, 2, Metric::W}, {12, 2, Metric::F}, {16, 1, Metric::W}, {16, 1, Metric::F},
                                   {20, 1, Metric::W}, {20, 1, Metric::F}};
  for (const Case& c : cases) {
    const Rational h = pow10(-c.aspect);
    const std::vector<Point> v =
        c.shape == 0   ? std::vector<Point>{pt(0, 0), pt(1, 0), pt(Rational(1), h), pt(Rational(0), h)}
        : c.shape == 1 ? std::vector<Point>{pt(0, 0), pt(3, 0), pt(Rational(2), Rational(2) * h), pt(Rational(1), Rational(3) * h)}
                       : std::vector<Point>{pt(0, 0), pt(Rational(1), h), pt(Rational(1, 2), Rational(3) * h)};
    const std::string what = "aspect 1e" + std::to_string(c.aspect) + " shape " + std::to_string(c.shape) + " metric " +
                             grasp::metric_name(c.m);
    const Certified k = optimize_certified(Polygon::from_vertices(v), c.m);
    EXPECT_TRUE(k.r.found && k.r.quality.closure.force_closure) << what;
    EXPECT_TRUE(k.c.certified) << what << ": " << k.c.summary();
    EXPECT_GT(k.r.value, 0) << what;
  }
}

// The M_w optimum of this quadrilateral family is h, the height parameter (the certified
// optimum at h = 1e-12, which doubles resolve easily, is 1e-12 to 1e-15): at h = 1e-16 the
// certified interval holds h too, at the default gap.
TEST(Issue10Similarity, Sliver16HasTheOptimumAtTheDefaultGap) {
  const Rational h = pow10(-16);
  const Polygon P = Polygon::from_vertices({pt(0, 0), pt(3, 0), pt(Rational(2), Rational(2) * h), pt(Rational(1), Rational(3) * h)});
  const Certified k = optimize_certified(P, Metric::W);
  ASSERT_TRUE(k.c.certified) << k.c.summary();
  EXPECT_LE(k.r.cert_gap, 1e-15);
  EXPECT_LE(k.c.lo, h);
  EXPECT_LT(h, k.c.hi + k.c.epsilon);
}

// A sliver along a general direction: its nearly antiparallel unit normals round to the
// same doubles, so the float search runs on an exactly rotated copy (longest edge along
// x) and the certificate is restated for the original (directions and leaf vectors
// rotated back exactly) and certified again. The 1e16 quadrilateral rotated by (4/5, 3/5)
// (an exact rotation) and mapped by (x, y) -> x (1, 2) + y (-2, 1) (a similarity: a
// rotation by atan 2, no rational one, times sqrt 5) has the axis-aligned one's optimum
// under both metrics. Before the rotated frame both found no grasp (exit 3).
TEST(Issue10Similarity, RotatedSliversHaveTheSameOptimum) {
  for (long k : {16L, 20L}) {
    const Rational h = pow10(-k);
    const std::vector<Point> v = {pt(0, 0), pt(3, 0), pt(Rational(2), Rational(2) * h), pt(Rational(1), Rational(3) * h)};
    std::vector<Point> rot, gen;
    for (const Point& p : v) {
      rot.push_back({Rational(4, 5) * p.x - Rational(3, 5) * p.y, Rational(3, 5) * p.x + Rational(4, 5) * p.y});
      gen.push_back({p.x - 2 * p.y, 2 * p.x + p.y});
    }
    for (Metric m : {Metric::W, Metric::F}) {
      const std::string what = "aspect 1e" + std::to_string(k) + " metric " + grasp::metric_name(m);
      const Certified base = optimize_certified(Polygon::from_vertices(v), m);
      for (const auto& w : {rot, gen}) {
        const Certified c = optimize_certified(Polygon::from_vertices(w), m);
        ASSERT_TRUE(c.r.found) << what;
        expect_same_optimum(base, c, what);
        bool noted = false;
        for (const std::string& n : c.r.notes) noted = noted || n.find("exactly rotated copy") != std::string::npos;
        EXPECT_TRUE(noted) << what;
      }
    }
  }
}

// What the float search cannot resolve is never "no grasp" with exit 0 (issue 10). The
// 1e10000 x 1e-10000 triangle, whose similar copy of size 1 is 1e-20000 thin (area / rho^2
// about 2^-66436), past any double: every float search refuses it up front with one line
// and exit 2 (ninth session; before, M_w and M_f ended in exit 3 and the frictional
// searches did not end). The 1e-300 thin triangle (2^-994) is within the doubles but past
// what the M_w search resolves: exit 3, saying so.
TEST(Issue10Similarity, TooThinForDoublesIsRefused) {
  const std::string p = write_temp("tri10000.txt", "0 0\n1e10000 0\n0 1e-10000\n");
  for (const char* a : {"--metric w", "--metric f", "--friction 1/2 --fingers 3", "--friction 1/2 --fingers 2",
                        "--objective mustar --fingers 3", "--metric w --method discrete"}) {
    const CliResult r = run_cli("optimize " + shell_quote(p) + " " + a);
    EXPECT_EQ(r.status, 2) << a << ": " << r.err;
    EXPECT_NE(r.err.find("too thin for the float search"), std::string::npos) << a << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.out.find("no force-closure grasp found"), std::string::npos) << r.out;
  }
  try {
    grasp::optimize(grasp::Polygon::from_vertices(grasp::read_vertices(p)), grasp::OptimizeOptions{});
    ADD_FAILURE() << "optimize did not refuse";
  } catch (const grasp::InputError& e) {
    EXPECT_EQ(e.code(), grasp::ErrorCode::TooLarge);
  }
  const std::string q = write_temp("tri1e300.txt", "0 0\n1 0\n0 1e-300\n");
  const CliResult w = run_cli("optimize " + shell_quote(q) + " --metric w");
  EXPECT_EQ(w.status, 3) << w.err;
  EXPECT_NE(w.err.find("thinner than the float search handles"), std::string::npos) << w.err;
}

// Issue 10's sweep of random thin polygons (aspect 1e5..1e20, scales 1e-300..1e300):
// (1) this thin hexagon made `optimize --certificate` die of SIGFPE (a float quality of
// +inf where two fingers of one edge meet went to GMP's mpf_set_d); now every outcome is
// an exit status, 0 or 3, never a signal.
TEST(Issue10Sweep, ThinHexagonCertificateDoesNotCrash) {
  const std::string p = write_temp("sweep_fpe.txt",
      "-999998937999999999999996680000/1 999998584000000000000002490000/1\n"
      "-999998742999999999999986480000/1 999998324000000000000010140000/1\n"
      "-1000000021000000000000029120000/1 1000000027999999999999978160000/1\n"
      "-999999172000000000000036040000/1 999998895999999999999972970000/1\n"
      "-999998974000000000000016600000/1 999998631999999999999987550000/1\n"
      "-999997321000000000000012640000/1 999996427999999999999990520000/1\n");
  const std::string c = temp_path("sweep_fpe.jsonl");
  const CliResult r = run_cli("optimize " + shell_quote(p) + " --metric w --certificate " + shell_quote(c));
  EXPECT_TRUE(r.status == 0 || r.status == 3) << r.status << " " << r.err;
  std::remove(c.c_str());
}

// (2) This thin 7-gon's float M_w optimum (a ridge: two tied facets, the per-assignment
// solver ends above its accuracy) is 1e-11 short of the true one, so a proof at the
// default gap met a better grasp and the certificate failed with "found a grasp above the
// optimum". The better grasp (its exact M_w above the level) is now adopted and the
// certificate written for it, at a wider gap where the tight one cannot hold.
TEST(Issue10Sweep, CertificateAdoptsABetterGrasp) {
  const Polygon P = Polygon::from_vertices(grasp::read_vertices(write_temp("sweep_ridge.txt",
      "0 0\n"
      "-49050011/500000000000000 -16349967/500000000000000\n"
      "-262500397/1000000000000000 -87498809/1000000000000000\n"
      "-116249523/500000000000000 -38751431/500000000000000\n"
      "-83249629/500000000000000 -27751113/500000000000000\n"
      "-4499349/500000000000000 -1501953/500000000000000\n"
      "155401/2000000000000 51797/2000000000000\n")));
  grasp::OptimizeOptions o;
  const grasp::OptimizeResult plain = grasp::optimize(P, o);
  const Certified c = optimize_certified(P, Metric::W);
  ASSERT_TRUE(c.c.certified) << c.c.summary();
  EXPECT_GE(c.r.quality.mw.lower_rational(), plain.quality.mw.lower_rational());
  // the certified interval holds both reported grasps' exact values
  EXPECT_LE(c.c.lo, c.r.quality.mw.upper_rational());
  EXPECT_LT(plain.quality.mw.lower_rational(), c.c.hi + c.c.epsilon);
  bool adopted = false;
  for (const std::string& n : c.r.notes) adopted = adopted || n.find("adopted") != std::string::npos;
  EXPECT_TRUE(adopted);
}

// (3) This thin triangle (thinness 1e-11, a flat pair at its optimum) certifies only at a
// relative gap near 1e-5; the gap limit was 1e-6, and the certificate failed (exit 3). It
// is now 1e-3: a weaker claim, certified, and the output says the requested gap could not
// be proved.
TEST(Issue10Sweep, ThinTriangleCertifiesAtAWiderGap) {
  const Polygon P = Polygon::from_vertices(grasp::read_vertices(write_temp("sweep_thin_triangle.txt",
      "49999999999999999999999999999967449999999934/5 -100000000000000000000000000000260399999999967/10\n"
      "49999999999999999999999999999982850000000066/5 -100000000000000000000000000000137200000000033/10\n"
      "9999999999999999999999999999991820000000102/1 -20000000000000000000000000000065440000000051/2\n")));
  const Certified c = optimize_certified(P, Metric::W);
  ASSERT_TRUE(c.c.certified) << c.c.summary();
  EXPECT_LE(c.r.cert_gap, 1.01e-3);
  bool noted = false;
  for (const std::string& n : c.r.notes) noted = noted || n.find("could not be proved") != std::string::npos;
  EXPECT_EQ(noted, c.r.cert_gap > 1e-14);
}

// (3b) Twelfth session: an L of two arms of thickness h (six axis-parallel edges, two of
// length h). At h = 1e-11 .. 1e-18 M_w with a certificate ended in exit 3 ("could not
// refute the level optimum * (1 + 0.001) on assignment [0, 1, 2, 5]"), the search's optimum
// being right. Two faults of make_leaf's 2^-60 leaves: it shrank v by the factor
// 1 - 4 / 2^60 per retry, which is 1.0 in doubles, so a unit v whose rounded squares
// summed just above 1 became the zero vector; and the weight of the facet without the
// h-long edge, about h times the largest in raw units, was a multiple of 2^-60 (at 1e-18
// one unit). Now every h certifies at a gap of at most 1e-11 (the default 1e-15 is not
// proved here: below 1e-11 the proofs need polished KKT multipliers, and this assignment's
// maximum is a ridge, where the KKT system is singular; docs/ROBUSTNESS.md).
TEST(Issue10Sweep, LShapeWithThinArmsCertifies) {
  std::vector<double> values;
  for (const std::string h : {"1e-12", "1e-14", "1e-18"}) {
    const Polygon P = Polygon::from_vertices(grasp::read_vertices(
        write_temp("thin_L.txt", "0 0\n1 0\n1 " + h + "\n" + h + " " + h + "\n" + h + " 1\n0 1\n")));
    const Certified c = optimize_certified(P, Metric::W);
    ASSERT_TRUE(c.c.certified) << h << ": " << c.c.summary();
    EXPECT_LE(c.r.cert_gap, 1e-11) << h;
    values.push_back(c.r.value);
  }
  EXPECT_NEAR(values[0], values[1], 1e-11);  // the optimum moves by O(h)
  EXPECT_NEAR(values[0], values[2], 1e-11);
}

// (4) Eighth session: seed 7's sweep (thinness 1e-9 .. 1e-20) ended in exit 3 for 8 M_w and
// 1 M_f certificates ("could not refute the level optimum * (1 + 0.001)"), and 20 of seed 1's
// 38 frictional certificates at mu 0 with 4 fingers in "the split tree did not close".
// Their rotated copies' directions have components of 1e-20 and less, which the writers'
// decimals (9 and 16 digits for records, 12 for frictional leaves) rounded to 0, so no
// direction refuted and the proofs could not close either. The writers now also try the
// doubles themselves, exactly. This triangle (thinness ~1e-19, M_w 5.7e-20) and hexagon
// were two of the failures.
namespace {

// Without friction four fingers' eps_0 is M_w (the same wrenches): T's frictional optimum
// closes and equals its M_w optimum `mw` (two float optima, each evaluated exactly); with
// `cert` non-empty its frictional certificate is written and certifies.
void expect_frictionless_four_is_mw(const Polygon& T, double mw, const std::string& cert) {
  grasp::FrictionOptimizeOptions o;
  o.mu = grasp::Rational(0);
  o.fingers = 4;
  o.certificate_path = cert;
  const grasp::FrictionOptimizeResult f = grasp::optimize_friction(T, o);
  ASSERT_TRUE(f.found);
  EXPECT_TRUE(grasp::friction_force_closure(T, f.fingers, o.mu));
  EXPECT_NEAR(f.quality.eps_double(), mw, 1e-6 * mw);
  if (cert.empty()) return;
  ASSERT_TRUE(f.certificate.written);
  const grasp::certify::Result c = grasp::certify::certify_file(cert);
  EXPECT_TRUE(c.certified) << c.summary();
  std::remove(cert.c_str());
}

}  // namespace

TEST(Issue10Sweep, SliverDirectionsKeepTheirTinyComponents) {
  const Polygon T = Polygon::from_vertices(grasp::read_vertices(write_temp("sweep_sliver_triangle.txt",
      "5000000000000000000000000000000000000000000002309999999999999999829/100000000000000 "
      "-999999999999999999999999999999999999999999999722799999999999999943/20000000000000\n"
      "50000000000000000000000000000000000000000000011299999999999999999067/1000000000000000 "
      "-9999999999999999999999999999999999999999999998643999999999999999689/200000000000000\n"
      "50000000000000000000000000000000000000000000002800000000000000001017/1000000000000000 "
      "-9999999999999999999999999999999999999999999999664000000000000000339/200000000000000\n")));
  const Certified w = optimize_certified(T, Metric::W);
  ASSERT_TRUE(w.c.certified) << w.c.summary();
  EXPECT_GT(w.c.direction_records, 0u);
  EXPECT_LE(w.r.cert_gap, 1e-7);  // docs/ROBUSTNESS.md: these slivers certify at 1e-7, not 1e-15
  expect_frictionless_four_is_mw(T, w.r.value, temp_path("issue10_sliver_friction.jsonl"));
  const Polygon H = Polygon::from_vertices(grasp::read_vertices(write_temp("sweep_sliver_hexagon.txt",
      "45000000000000000002919999999999999999989/50000000000000 -44999999999999999997079999999999999999989/50000000000000\n"
      "90000000000000000002629999999999999999121/100000000000000 -89999999999999999997369999999999999999121/100000000000000\n"
      "89999999999999999994469999999999999999713/100000000000000 -90000000000000000005529999999999999999713/100000000000000\n"
      "8999999999999999999943000000000000000041/10000000000000 -9000000000000000000057000000000000000041/10000000000000\n"
      "90000000000000000001330000000000000000281/100000000000000 -89999999999999999998670000000000000000281/100000000000000\n"
      "45000000000000000002795000000000000000199/50000000000000 -44999999999999999997205000000000000000199/50000000000000\n")));
  const Certified h = optimize_certified(H, Metric::F);
  EXPECT_TRUE(h.c.certified) << h.c.summary();
}

// (5) Eighth session: on this sliver (seed 1's sweep, thinness ~1e-17, size 1e-41) the float
// eps_mu of four frictionless fingers was 3.5e-17 for an optimum of 6.5e-18 (the hull's
// near-degenerate planes are skipped), the rounds ended on that grasp, it did not close, and
// optimize exited 3 ("no force-closure grasp found ... a bug"). A second pass now counts every
// incumbent at the level by its exact value. Without friction four fingers' eps_0 is M_w.
TEST(Issue10Sweep, FrictionlessFourFingersOnASliverClose) {
  const Polygon T = Polygon::from_vertices(grasp::read_vertices(write_temp("sweep_sliver_frictionless.txt",
      "2000000000000000966000000000000003/40000000000000000000000000000000000000000000000000000000000 "
      "-400000000000000038639999999999997/8000000000000000000000000000000000000000000000000000000000\n"
      "62499999999999964000000000000000023/1250000000000000000000000000000000000000000000000000000000000 "
      "-12499999999999998559999999999999977/250000000000000000000000000000000000000000000000000000000000\n"
      "99999999999999958999999999999999823/2000000000000000000000000000000000000000000000000000000000000 "
      "-19999999999999998360000000000000177/400000000000000000000000000000000000000000000000000000000000\n")));
  grasp::OptimizeOptions w;
  w.metric = Metric::W;
  const grasp::OptimizeResult m = grasp::optimize(T, w);
  ASSERT_TRUE(m.found);
  expect_frictionless_four_is_mw(T, m.value, "");
}

// eval on a triangle with coordinates 1e10000 and 1e-10000: finite enclosures, and the
// exact M_f = M_f of its similar copy.
TEST(Issue10Similarity, EvalOfHugeTriangleIsFinite) {
  const std::string p = write_temp("tri.txt", "0 0\n1e10000 0\n0 1e-10000\n");
  const CliResult e = run_cli("eval " + shell_quote(p) + " --finger 0:1/3 --finger 1:1/4 --finger 1:3/4 --finger 2:1/2");
  EXPECT_EQ(e.status, 0) << e.err;
  EXPECT_NE(e.out.find("force closure (exact): yes"), std::string::npos) << e.out.substr(0, 2000);
  EXPECT_EQ(e.out.find("inf"), std::string::npos) << e.out;
  EXPECT_EQ(e.out.find("nan"), std::string::npos) << e.out;
}

// ---- one-line errors ----------------------------------------------------------

void expect_one_line_error(const CliResult& r, const std::string& what) {
  EXPECT_EQ(r.status, 2) << what << ": " << r.err;
  ASSERT_FALSE(r.err.empty()) << what;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << what << ": " << r.err;
  EXPECT_LE(r.err.size(), grasp::kMaxLineChars + 40) << what;
  for (char c : r.err.substr(0, r.err.size() - 1))
    EXPECT_FALSE(static_cast<unsigned char>(c) < 0x20 || c == 0x7f) << what << ": control character in " << r.err;
}

TEST(Issue10Errors, EveryBadDatasetFileIsOneLine) {
  DIR* d = opendir(source_path("datasets/bad").c_str());
  ASSERT_NE(d, nullptr);
  int errors = 0;
  for (dirent* e; (e = readdir(d));) {
    const std::string n = e->d_name;
    if (n[0] == '.' || n == "README.md" || n == "expected.tsv") continue;
    const CliResult r = run_cli("info " + shell_quote(source_path("datasets/bad/" + n)));
    if (r.status == 0) continue;  // accepted with a warning (merged_collinear, clockwise)
    ++errors;
    expect_one_line_error(r, n);
  }
  closedir(d);
  EXPECT_GE(errors, 20);
}

TEST(Issue10Errors, HostileTextIsEscapedAndCut) {
  const std::string big(50000, '7');  // one number past kMaxNumberChars, within the line limit
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"ansi.txt", "0 0\n1 0\n\x1b[31mred\x1b[0m 1\n"},
      {"long_token.txt", "0 0\n1 0\n" + big + "x 1\n"},
      {"long_line.txt", "0 0\n1 0\n0 1 " + std::string(200000, ' ') + "#\n"},
      {"nul.txt", std::string("0 0\n1 0\n0 1\0x 2\n", 16)},
      {"newline_in_number.json", "{\"vertices\": [[\"0\", \"0\"], [\"1\\n2\", \"0\"], [\"0\", \"1\"]]}"},
      {"escape_in_number.json", "{\"vertices\": [[\"0\", \"0\"], [\"1\\u001b[2J\", \"0\"], [\"0\", \"1\"]]}"},
      {"duplicate_key.json", "{\"vertices\": [[0, 0], [1, 0], [0, 1]], \"vertices\": [[0, 0], [2, 0], [0, 2]]}"},
      {"deep.json", std::string(100000, '[') + std::string(100000, ']')},
      {"deep_object.json", "{\"vertices\": [[0, 0], [1, 0], [0, 1]], \"x\": " + std::string(5000, '[') + std::string(5000, ']') + "}"},
      {"long_number.json", "{\"vertices\": [[0, 0], [1, 0], [0, \"1" + std::string(30000, '0') + "\"]]}"}};
  for (const auto& [name, text] : cases) {
    const std::string p = write_temp(name, text);
    expect_one_line_error(run_cli("info " + shell_quote(p)), name);
  }
  // The duplicate key is named; the long token is cut with an ellipsis.
  EXPECT_NE(run_cli("info " + shell_quote(write_temp("d.json", cases[6].second))).err.find("twice"), std::string::npos);
  EXPECT_NE(run_cli("info " + shell_quote(write_temp("l.txt", cases[1].second))).err.find("..."), std::string::npos);
  // A directory is named as one, for polygons and certificates.
  const std::string dir = temp_path("adir");
  ASSERT_EQ(mkdir(dir.c_str(), 0700), 0);
  const CliResult pi = run_cli("info " + shell_quote(dir)), ci = run_cli("certify " + shell_quote(dir));
  rmdir(dir.c_str());
  expect_one_line_error(pi, "info DIR");
  expect_one_line_error(ci, "certify DIR");
  EXPECT_NE(ci.err.find("is a directory"), std::string::npos) << ci.err;
}

TEST(Issue10Errors, EscapeAndCutHelpers) {
  EXPECT_EQ(grasp::escape_text("a\nb\x1b[0m\t\x7f"), "a\\nb\\x1b[0m\\t\\x7f");
  EXPECT_EQ(grasp::escape_text(grasp::escape_text("a\nb")), grasp::escape_text("a\nb"));  // idempotent
  const std::string cut = grasp::cut_line(std::string(1000, 'x'), 50);
  EXPECT_EQ(cut.size(), 50u);
  EXPECT_EQ(cut.substr(47), "...");
  EXPECT_EQ(grasp::cut_line("short"), "short");
  // Never cut inside an escape: the result ends with "..." after whole escapes.
  const std::string e = grasp::cut_line(std::string(48, 'x') + "\x1b\x1b\x1b", 52);
  ASSERT_EQ(e.substr(e.size() - 3), "...");
  EXPECT_LE(e.size(), 52u);
  const std::string body = e.substr(0, e.size() - 3);
  const std::size_t bs = body.rfind('\\');
  if (bs != std::string::npos) {
    EXPECT_EQ(body.size() - bs, 4u) << body;
  }
}

// A certificate's own strings cannot put a line starting with CERTIFIED in the output
// of a rejected certificate, and duplicate keys are malformed.
TEST(Issue10Errors, AdversarialCertificateText) {
  const std::string sq = "[[\"0\",\"0\"],[\"1\",\"0\"],[\"1\",\"1\"],[\"0\",\"1\"]]";
  const std::vector<std::string> texts = {
      "{\"format\": \"x\\nCERTIFIED [0, 1) gap 0\", \"vertices\": " + sq + "}",
      "{\"format\": \"x\\rCERTIFIED\\u001b[2K\", \"vertices\": " + sq + "}",
      "{\"format\": \"grasp-certificate-1\\nCERTIFIED\"}\n"};
  for (const std::string& t : texts) {
    const std::string p = write_temp("adv.json", t);
    const CliResult r = run_cli("certify " + shell_quote(p));
    EXPECT_NE(r.status, 0) << t;
    std::istringstream lines(r.out + r.err);
    for (std::string line; std::getline(lines, line);) {
      EXPECT_NE(line.rfind("CERTIFIED", 0), 0u) << t << " gave the line: " << line;
      EXPECT_EQ(line.find('\r'), std::string::npos) << line;
      EXPECT_EQ(line.find('\x1b'), std::string::npos) << line;
    }
  }
  const std::string dup = write_temp("dup.json", "{\"format\": \"grasp-certificate-1\", \"format\": \"grasp-certificate-1\"}");
  const CliResult r = run_cli("certify " + shell_quote(dup));
  expect_one_line_error(r, "duplicate key");
  EXPECT_NE(r.err.find("duplicate key"), std::string::npos) << r.err;
}

// ---- limits ----------------------------------------------------------------------

// 10,000 collinear vertices: merged in linear time into one warning line with a count.
TEST(Issue10Limits, CollinearMergeIsOneWarning) {
  std::vector<Point> v;
  const long n = 10000;
  for (long i = 0; i < n; ++i) v.push_back(pt(i, 0));
  v.push_back(pt(n, n));
  for (long i = n; i > 0; --i) v.push_back(pt(0, i));  // the left side too, wrapping round vertex 0
  const Polygon P = Polygon::from_vertices(v);
  EXPECT_EQ(P.size(), 4u);
  ASSERT_EQ(P.warnings().size(), 1u);
  EXPECT_NE(P.warnings()[0].find("merged " + std::to_string(2 * n - 3) + " collinear vertices"), std::string::npos)
      << P.warnings()[0];
  EXPECT_LE(P.warnings()[0].size(), grasp::kMaxLineChars);
  // The kept vertices are the corners, in input order, with their input indices.
  EXPECT_EQ(P.vertices()[0], pt(0, 0));
  EXPECT_EQ(P.vertices()[1], pt(n - 1, 0));
  EXPECT_EQ(P.vertices()[2], pt(n, n));
  EXPECT_EQ(P.vertices()[3], pt(0, n));
  EXPECT_EQ(P.input_index()[3], static_cast<std::size_t>(n + 1));
}

TEST(Issue10Limits, MergeKeepsFoldBackAnError) {
  EXPECT_THROW(Polygon::from_vertices(pts({{0, 0}, {2, 0}, {1, 0}, {1, 1}})), grasp::InputError);
  // A collinear run across the start of the list is merged as well.
  const Polygon P = Polygon::from_vertices(pts({{1, 0}, {2, 0}, {2, 2}, {0, 2}, {0, 0}}));
  EXPECT_EQ(P.size(), 4u);
  EXPECT_EQ(P.input_index(), (std::vector<std::size_t>{1, 2, 3, 4}));
}

TEST(Issue10Limits, ReadersRefuseOversizedInput) {
  const std::string many = [] {
    std::string s;
    for (std::size_t i = 0; i <= grasp::kMaxPolygonVertices; ++i) s += "0 0\n";
    return s;
  }();
  const CliResult r = run_cli("info " + shell_quote(write_temp("many.txt", many)));
  expect_one_line_error(r, "too many vertices");
  EXPECT_NE(r.err.find("more than"), std::string::npos) << r.err;
}

}  // namespace

namespace {

// A small format-1 certificate for a 301-gon: the checker walks the ~340 million
// canonical assignments one at a time (it stored them all: 10 GB), so under a 512 MB
// address-space limit it rejects the uncovered first assignment cleanly (exit 1).
TEST(Issue10Limits, CertifyMemoryFollowsTheCertificate) {
  std::vector<Point> v;
  for (long i = 0; i < 300; ++i) v.push_back(pt(i, i * i));
  v.push_back(pt(0, 299 * 299));
  const Polygon P = Polygon::from_vertices(v);
  ASSERT_EQ(P.size(), 301u);
  grasp::GraspQuality gq;
  bool found = false;
  for (std::size_t a : {0, 50, 100, 150, 200}) {
    gq = grasp::evaluate_grasp(P, grasp_of({{a, q(1, 2)}, {250, q(1, 2)}, {299, q(1, 2)}, {300, q(1, 2)}}));
    if ((found = gq.closure.force_closure)) break;
  }
  ASSERT_TRUE(found);
  nlohmann::ordered_json c{{"format", "grasp-certificate-1"}, {"vertices", nlohmann::ordered_json::array()}, {"metric", "w"}};
  for (const Point& p : P.vertices()) c["vertices"].push_back({grasp::to_string(p.x), grasp::to_string(p.y)});
  for (const grasp::Finger& f : gq.fingers) c["fingers"].push_back({{"edge", f.edge}, {"s", grasp::to_string(f.s)}});
  c["quality"] = {{"lo", grasp::to_string(gq.mw.lower_rational())}, {"hi", grasp::to_string(gq.mw.upper_rational())}};
  c["epsilon"] = "0";
  c["assignments"] = nlohmann::ordered_json::array();
  const std::string p = write_temp("c301.json", c.dump());
  EXPECT_LT(c.dump().size(), 20000u);
  const std::string cmd = "sh -c " + shell_quote("ulimit -v 524288; exec " + shell_quote(GRASP_EXE) + " certify " + shell_quote(p)) + " 2>&1";
  FILE* f = popen(cmd.c_str(), "r");
  ASSERT_NE(f, nullptr);
  std::string out;
  char buf[4096];
  for (std::size_t k; (k = fread(buf, 1, sizeof buf, f)) > 0;) out.append(buf, k);
  const int st = pclose(f);
  EXPECT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 1) << out;
  EXPECT_EQ(out.rfind("REJECTED: coverage", 0), 0u) << out;
}

}  // namespace

// Issue 10, sixth session: a sliver along a general direction (seed 7 of
// tools/sweep-thin.py, thinness ~1e-19) was rotated for the float search by --method global
// only; --method paper and --method complex stopped with "no force-closure grasp found ...
// (a bug)", exit 3. They now search the rotated copy and find the global optimum's value.
// The discrete method (50 boundary points and the vertices) finds no force-closure grasp
// of this sliver: that is its answer, exit 1 with a note, not an internal error.
TEST(Issue10Methods, SliversAreSearchedOnTheRotatedCopyByEveryMethod) {
  const std::string p = write_temp("sweep_sliver_methods.txt",
      "16000072200000000000000921/2000000000000000000000000000000 -80001804999999999999999079/10000000000000000000000000000000\n"
      "3999975350000000000000089/500000000000000000000000000000 -19999383749999999999999911/2500000000000000000000000000000\n"
      "3999981300000000000000011/500000000000000000000000000000 -19999532499999999999999989/2500000000000000000000000000000\n");
  const Polygon P = grasp::load_polygon(p);
  for (const auto& [metric, method] : {std::pair<Metric, const char*>{Metric::W, "paper"}, {Metric::F, "complex"}}) {
    grasp::OptimizeOptions g, o;
    g.metric = o.metric = metric;
    o.method = method;
    const grasp::OptimizeResult a = grasp::optimize(P, g), b = grasp::optimize(P, o);
    ASSERT_TRUE(a.found && b.found) << method;
    EXPECT_GT(a.value, 0);
    EXPECT_NEAR(b.value, a.value, 1e-6 * a.value) << method;
    bool rotated = false;
    for (const std::string& n : b.notes) rotated = rotated || n.find("rotated copy") != std::string::npos;
    EXPECT_TRUE(rotated) << method;
  }
  for (const char* m : {"w", "f"}) {
    const CliResult r = run_cli("optimize " + shell_quote(p) + " --metric " + m + " --method discrete");
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_NE(r.err.find("the discrete method found no force-closure grasp"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("a bug"), std::string::npos) << r.err;
  }
}

// Issue 10, sixth session: the frictional optimizer searched the polygon as given. On issue
// 10's thin sweep (seed 1, 96 valid polygons, thinness 1 .. 1e-20, scale 1e+-300) it said "no
// force-closure grasp found" with exit 0 for 73 at mu = 0 with 4 fingers, and for 62 at
// mu = 0.3 with 3: wrong answers (four fingers hold every polygon). It now searches the
// similar frame of optimize() (92 and 96 found; the 4 others at mu = 0 an internal error,
// never "no grasp"). This triangle at scale 1e-300 and this quadrilateral of thinness
// 1e-20 were two of them: eps_0 with 4 fingers is M_w's optimum.
TEST(Issue10Methods, FrictionalGraspsOfExtremePolygonsAreFound) {
  const std::string tri = write_temp("sweep_fric_tri.txt",
      "40000000000000000000000000000000000000637/200000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000 -39999999999999999999999999999999999999217/200000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000\n"
      "19999999999999999999999999999999999999763/100000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000 -20000000000000000000000000000000000000113/100000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000\n"
      "4999999999999999999999999999999999999959/25000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000 -20000000000000000000000000000000000000331/100000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000\n");
  const std::string quad = write_temp("sweep_fric_quad.txt",
      "6999999999999999999999999999999999999056999999999998350000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000/1 -6999999999999999999999999999999999999057000000000001650000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000/1\n"
      "6999999999999999999999999999999999999895999999999993210000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000/1 -6999999999999999999999999999999999999896000000000006790000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000/1\n"
      "7000000000000000000000000000000000000046999999999994600000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000/1 -7000000000000000000000000000000000000047000000000005400000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000/1\n"
      "7000000000000000000000000000000000000758999999999998500000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000/1 -7000000000000000000000000000000000000759000000000001500000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000/1\n");
  for (const std::string& p : {tri, quad}) {
    const Polygon P = grasp::load_polygon(p);
    grasp::OptimizeOptions w;
    w.metric = Metric::W;
    const grasp::OptimizeResult mw = grasp::optimize(P, w);
    ASSERT_TRUE(mw.found);
    grasp::FrictionOptimizeOptions o;
    o.mu = grasp::Rational(0);
    o.fingers = 4;
    const grasp::FrictionOptimizeResult f0 = grasp::optimize_friction(P, o);
    ASSERT_TRUE(f0.found) << p;
    EXPECT_NEAR(f0.quality.eps_double(), mw.value, 1e-6 * mw.value) << p;
    o.mu = grasp::Rational(3, 10);
    o.fingers = 3;
    const grasp::FrictionOptimizeResult f3 = grasp::optimize_friction(P, o);
    ASSERT_TRUE(f3.found) << p;
    EXPECT_GT(f3.quality.eps_double(), 0) << p;
  }
}

// Issue 10, seventh session: `optimize --objective mustar` crashed (SIGFPE inside GMP) on
// polygons scaled by 10^+-200: the two-finger method placed its fingers along a direction
// built from double square roots of the squared edge lengths, which overflow or vanish
// there, and the three-finger branch and bound ran in doubles on the polygon as given. The
// two-finger value is exact and must not move under a similarity; the three-finger search
// runs on optimize()'s similar frame and must find the same value (within its gap) and
// lower bound.
TEST(Issue10Mustar, ScaledPolygonsGetTheSameLeastFriction) {
  for (const auto& v : {triangle_345(), hexagon_345(), l_shape(), quad_irrational()}) {
    const Polygon P = Polygon::from_vertices(v);
    const grasp::LeastFriction two = grasp::least_friction_two_fingers(P);
    grasp::LeastFrictionOptions o;
    o.exact_zero_test = false;  // the branch and bound itself, on one triple
    o.two_finger_start = false;
    o.triples = {{0, 1, 2}};
    const grasp::LeastFrictionThree three = grasp::optimize_least_friction_three(P, o);
    ASSERT_TRUE(two.found && three.found);
    EXPECT_TRUE(three.notes.empty());  // the original is in the doubles' range
    for (const long k : {200L, -200L}) {
      const Polygon S = Polygon::from_vertices(scaled(v, pow10(k), k > 0 ? pow10(k + 30) : Rational(0)));
      const grasp::LeastFriction t = grasp::least_friction_two_fingers(S);
      ASSERT_TRUE(t.found) << k;
      EXPECT_EQ(t.value.is_rational, two.value.is_rational) << k;
      if (two.value.is_rational) EXPECT_EQ(t.value.value, two.value.value) << k;
      else EXPECT_EQ(t.value.polynomial, two.value.polynomial) << k;
      const grasp::MuStar own = grasp::minimal_friction(S, t.fingers);  // the fingers close at mu* + 1e-9
      EXPECT_NEAR(own.approx, two.value.approx, 1e-9) << k;
      EXPECT_TRUE(grasp::friction_force_closure(S, t.fingers, grasp::Rational(grasp::to_double(own.hi) + 1e-9)));
      const grasp::LeastFrictionThree r = grasp::optimize_least_friction_three(S, o);
      ASSERT_TRUE(r.found) << k;
      ASSERT_FALSE(r.notes.empty()) << k;
      EXPECT_NE(r.notes[0].find("similar copy"), std::string::npos) << r.notes[0];
      const double gap = std::max(o.abs_tol, o.rel_tol * three.value.approx);
      EXPECT_NEAR(r.value.approx, three.value.approx, 2 * gap) << k;
      EXPECT_NEAR(r.lower_bound, three.lower_bound, 2 * gap) << k;
    }
  }
  const std::string p = write_temp("mustar_scaled.txt", "0 0\n7" + std::string(200, '0') + " 0\n2" +
                                                            std::string(200, '0') + " 5" + std::string(200, '0') + "\n");
  for (const char* k : {"2", "3"}) {
    const CliResult r = run_cli("optimize " + shell_quote(p) + " --objective mustar --fingers " + k + " --json");
    EXPECT_EQ(r.status, 0) << k << ": " << r.err;
  }
}

// Issue 10, seventh session: with --certificate the frictional optimizer searched the
// polygon as given, so a polygon scaled by 10^+-200 got "no force-closure grasp found" with
// exit 0 (a wrong answer; without a certificate it was found). The copy is now searched,
// its certificate restated for the original (vertices; a rotated sliver's leaf directions
// rotated back) and checked again: it certifies, with the unscaled polygon's value.
TEST(Issue10Methods, FrictionalCertificatesOfScaledPolygonsCertify) {
  const Polygon P = Polygon::from_vertices(triangle_345());
  grasp::FrictionOptimizeOptions o;
  o.mu = grasp::Rational(0);
  o.fingers = 4;
  const grasp::FrictionOptimizeResult base = grasp::optimize_friction(P, o);
  ASSERT_TRUE(base.found);
  o.certificate_path = temp_path("issue10_friction_cert.jsonl");
  for (const long k : {200L, -200L}) {
    const Polygon S = Polygon::from_vertices(scaled(triangle_345(), pow10(k), k > 0 ? pow10(k + 30) : Rational(0)));
    const grasp::FrictionOptimizeResult r = grasp::optimize_friction(S, o);
    ASSERT_TRUE(r.found) << k;
    ASSERT_TRUE(r.certificate.written) << k;
    const grasp::certify::Result c = grasp::certify::certify_file(o.certificate_path);
    EXPECT_TRUE(c.certified) << k << ": " << c.summary();
    EXPECT_NEAR(r.quality.eps_double(), base.quality.eps_double(), 1e-6 * base.quality.eps_double()) << k;
  }
  // a sliver along a general direction (aspect 6e7, a rotated copy): its leaves' directions
  // are rotated back
  o.mu = grasp::Rational(1, 2);
  const Polygon T = Polygon::from_vertices(pts({{0, 0}, {30000000, 40000000}, {1, 0}}));
  const grasp::FrictionOptimizeResult t = grasp::optimize_friction(T, o);
  ASSERT_TRUE(t.found);
  bool rotated = false;
  for (const std::string& n : t.notes) rotated = rotated || n.find("rotated copy") != std::string::npos;
  EXPECT_TRUE(rotated);
  EXPECT_TRUE(grasp::certify::certify_file(o.certificate_path).certified);
  std::remove(o.certificate_path.c_str());
}


// Issue 10, seventh session: two frictional fingers close only where the contact line stays
// inside both cones, a band of parameters as narrow as the polygon is thin; the leaves' box
// search of [0,1]^2 never met it on slivers, so the rounds stepped down for minutes (this
// sliver of aspect 6e7: 329 s, 300+ rounds). A capped leaf now tries its edge pair's exact
// least-friction grasp; where that closes at mu, its exact eps_mu is an incumbent, and the
// rounds go straight below that known value.
TEST(Issue10Methods, TwoFrictionalFingersOnASliverAreFoundQuickly) {
  const Polygon T = Polygon::from_vertices(pts({{0, 0}, {30000000, 40000000}, {1, 0}}));
  grasp::FrictionOptimizeOptions o;
  o.mu = grasp::Rational(3, 10);
  o.fingers = 2;
  const grasp::FrictionOptimizeResult r = grasp::optimize_friction(T, o);
  ASSERT_TRUE(r.found);
  EXPECT_TRUE(grasp::friction_force_closure(T, r.fingers, o.mu));
  EXPECT_GT(r.quality.eps.lower(), 0);
  EXPECT_LT(r.rounds, 80u);
  bool seeded = false;
  for (const std::string& n : r.notes) seeded = seeded || n.find("least-friction seeds") != std::string::npos;
  EXPECT_TRUE(seeded);
  // the seed is at least the pair's own least-friction grasp's quality
  const grasp::LeastFriction lf = grasp::least_friction_two_fingers(T, r.fingers[0].edge, r.fingers[1].edge);
  ASSERT_TRUE(lf.found);
  const grasp::FrictionQuality q = grasp::evaluate_friction(T, lf.fingers, o.mu);
  ASSERT_TRUE(q.force_closure);
  EXPECT_GE(r.quality.eps.upper(), q.eps.lower());
  // the seeds and the known value do not depend on the number of threads
  o.threads = 2;
  const grasp::FrictionOptimizeResult r2 = grasp::optimize_friction(T, o);
  ASSERT_TRUE(r2.found);
  EXPECT_EQ(r2.rounds, r.rounds);
  for (std::size_t j = 0; j < 2; ++j) {
    EXPECT_EQ(r2.fingers[j].edge, r.fingers[j].edge);
    EXPECT_EQ(r2.fingers[j].s, r.fingers[j].s);
  }
}

// Issue 10, seventh session: "no force-closure grasp found" with two frictional fingers was
// the float search's word. It is now decided exactly where the search finds nothing: no
// two-finger grasp closes iff mu <= the least friction over all of them (an infimum never
// attained as closure). The isosceles triangle (0,0), (6,0), (3,4) needs more than exactly
// 1/2 (least_friction_two_fingers): at mu = 1/2 none closes, just above it one does.
TEST(Issue10Methods, TwoFingerNoGraspIsExact) {
  const Polygon P = Polygon::from_vertices(pts({{0, 0}, {6, 0}, {3, 4}}));
  const grasp::LeastFriction lf = grasp::least_friction_two_fingers(P);
  ASSERT_TRUE(lf.found && lf.value.is_rational);
  EXPECT_EQ(lf.value.value, grasp::Rational(1, 2));
  grasp::FrictionOptimizeOptions o;
  o.fingers = 2;
  o.mu = grasp::Rational(1, 2);
  const grasp::FrictionOptimizeResult none = grasp::optimize_friction(P, o);
  EXPECT_FALSE(none.found);
  bool exact = false;
  for (const std::string& n : none.notes) exact = exact || n.rfind("exact: every two-finger grasp", 0) == 0;
  EXPECT_TRUE(exact);
  o.mu = grasp::Rational(51, 100);
  const grasp::FrictionOptimizeResult some = grasp::optimize_friction(P, o);
  ASSERT_TRUE(some.found);
  EXPECT_TRUE(grasp::friction_force_closure(P, some.fingers, o.mu));
}

// Issue 10, ninth session: a tiny irrational mu* was printed as the midpoint of its
// isolating interval, refined to an absolute 2^-64 only. The 1e-50 thin triangle
// (0,0), (1,0), (0,1e-50) needs least friction tan(atan(h) / 2) = h / (1 + sqrt(1 + h^2)),
// about 5e-51, which `optimize --objective mustar` printed (and wrote to --json) as 1.45e-20;
// a three-finger grasp's mu* (the root of x^2 + 2e50 x - 1, about 5e-51) came out as
// 4.29e-51. The float now lies within an ulp of the root.
TEST(Issue10Sweep, TinyIrrationalMuStarHasItsOwnDigits) {
  const Rational h = Rational(1) / pow10(50);
  const Polygon P = Polygon::from_vertices({pt(0, 0), pt(1, 0), pt(Rational(0), h)});
  const grasp::LeastFriction lf = grasp::least_friction_two_fingers(P);
  ASSERT_TRUE(lf.found);
  ASSERT_FALSE(lf.value.is_rational);
  EXPECT_NEAR(lf.value.approx * 2e50, 1.0, 1e-14);
  EXPECT_LE(grasp::to_double(lf.value.lo), lf.value.approx);
  EXPECT_LE(lf.value.approx, grasp::to_double(lf.value.hi));
  const std::vector<grasp::Finger> three{{0, Rational(1, 5)}, {0, Rational(4, 5)}, {1, Rational(1, 2)}};
  const grasp::MuStar m = grasp::minimal_friction(P, three);
  ASSERT_FALSE(m.is_rational || m.infinite);
  EXPECT_NEAR(m.approx * 2e50, 1.0, 1e-14);
}

// Issue 10, ninth session: `grasp mf-theorems` searched the polygon as given, so at scale
// 1e3000 (and on the thin sweep's slivers) it found no optimum and printed "optimum 0:
// exact active set unavailable" with exit 0. It now searches the float frame's copy, like
// optimize(): the scaled slivers get the M_f optimum and the theorems' check, as unscaled
// (the rational-normal one the same exact optimum and assignment; the other's exact data
// are its surrogate's, lengths rounded within 2^-50, which scaling changes), and a failed
// search is an internal error, never "0".
TEST(Issue10Sweep, MfTheoremsOnAScaledSliver) {
  for (const char* f : {"sliver_triangle_rational.txt", "sliver_quad.txt"}) {
    const std::vector<Point> v =
        Polygon::from_vertices(grasp::read_vertices(source_path(std::string("datasets/shapes/") + f))).vertices();
    const grasp::MfTheoremCheck base = grasp::check_mf_theorems(Polygon::from_vertices(v));
    ASSERT_TRUE(base.checked) << f;
    for (int k : {3000, -3000}) {
      const Polygon S = Polygon::from_vertices(scaled(v, pow10(k)));
      const grasp::MfTheoremCheck s = grasp::check_mf_theorems(S);
      ASSERT_TRUE(s.checked) << f << " " << k;
      EXPECT_NEAR(s.optimum / base.optimum, 1.0, 1e-12) << f << " " << k;
      EXPECT_TRUE(s.theorem5 && s.theorem6) << f << " " << k;
      if (S.rational_normal()) {
        EXPECT_EQ(s.assignment.edges, base.assignment.edges) << f << " " << k;
        EXPECT_EQ(s.polynomial, base.polynomial) << f << " " << k;
      }
    }
  }
  const std::string thin = write_temp("mft_1e300.txt", "0 0\n1 0\n0 1e-300\n");
  const CliResult r = run_cli("mf-theorems " + shell_quote(thin));
  EXPECT_EQ(r.status, 3) << r.out << r.err;
  EXPECT_EQ(r.out.find("optimum 0"), std::string::npos) << r.out;
}

namespace {

// Exact: p (integer coefficients, highest degree first) at x.
Rational eval_desc(const std::vector<grasp::Integer>& p, const Rational& x) {
  Rational v = 0;
  for (const auto& c : p) v = v * x + Rational(c);
  return v;
}

// mu* agrees with the exact closure predicate on both sides: closure at (or just above) the
// upper end, none at (or just below) the lower end; for a rational mu* the two points are
// mu* (1 +- 2^-64) and mu* itself decides `attained`.
void expect_mu_star_brackets_closure(const Polygon& P, const std::vector<grasp::Finger>& f, const grasp::MuStar& m,
                                     const std::string& what) {
  ASSERT_FALSE(m.infinite) << what;
  const Rational eps = Rational(1) / Rational(grasp::Integer(1) << 64);
  if (m.is_rational) {
    EXPECT_EQ(grasp::friction_force_closure(P, f, m.value), m.attained) << what;
    if (sgn(m.value) > 0) {
      EXPECT_TRUE(grasp::friction_force_closure(P, f, m.value * (1 + eps))) << what;
      EXPECT_FALSE(grasp::friction_force_closure(P, f, m.value * (1 - eps))) << what;
    } else {
      EXPECT_TRUE(grasp::friction_force_closure(P, f, eps * eps * eps)) << what;
    }
  } else {
    EXPECT_TRUE(sgn(m.lo) > 0 && m.lo < m.hi) << what;
    EXPECT_LE(m.hi - m.lo, eps * m.lo) << what;  // the relative width of a root below 1
    EXPECT_NE(sgn(eval_desc(m.polynomial, m.lo)), sgn(eval_desc(m.polynomial, m.hi))) << what;
    EXPECT_FALSE(grasp::friction_force_closure(P, f, m.lo)) << what;
    EXPECT_TRUE(grasp::friction_force_closure(P, f, m.hi)) << what;
  }
}

}  // namespace

// Issue 10, tenth session: the exact frictional commands did not end on coordinates of
// 10^+-10000 (eval --friction and --objective mustar --fingers 2 past 60 s, eval of three
// fingers past 100 s). minimal_friction halved its bracket from a Cauchy bound near 2^66440
// one binary order per exact closure test, tested a root's rationality by halving to a
// width of 1 / (2 a^2) (about 200,000 steps), and could not separate determinant roots a
// relative 2^-2000 apart by halving. Now: exponent steps, integer Newton steps for the
// rationality test, and exact root ordering (resolve_by_roots). Hand values: the
// 10^+-1000 triangle's edges 0 and 1 meet at an angle of pi - delta, tan delta = 10^-2000,
// so two fingers need tan(delta / 2), the root of x^2 + 2 10^2000 x - 1 (about 5e-2001);
// fingers at the three edge midpoints have normals through the circumcentre (mu* = 0, not
// attained); on the 10^+-10000 triangle fingers at the midpoints of edges 0 and 2 see each
// other along a line at slope 10^-20000 to edge 0, so mu* = 10^20000 exactly.
TEST(Issue10Sweep, ExactFrictionOnTenThousandDigitCoordinates) {
  const Polygon T = Polygon::from_vertices({pt(0, 0), {pow10(1000), Rational(0)}, {Rational(0), pow10(-1000)}});
  const grasp::LeastFriction lf = grasp::least_friction_two_fingers(T);
  ASSERT_TRUE(lf.found);
  ASSERT_FALSE(lf.value.is_rational);
  const std::vector<grasp::Integer> poly{1, grasp::Integer(2 * pow10(2000)), -1};
  EXPECT_EQ(lf.value.polynomial, poly);
  EXPECT_LE(lf.value.hi - lf.value.lo, lf.value.lo / Rational(grasp::Integer(1) << 64));
  const grasp::MuStar own = grasp::minimal_friction(T, lf.fingers);
  expect_mu_star_brackets_closure(T, lf.fingers, own, "least-friction fingers");
  EXPECT_GE(own.is_rational ? own.value : own.hi, lf.value.lo);
  const std::vector<grasp::Finger> mids{{0, Rational(1, 2)}, {1, Rational(1, 2)}, {2, Rational(1, 2)}};
  const grasp::MuStar m3 = grasp::minimal_friction(T, mids);
  EXPECT_TRUE(m3.is_rational && sgn(m3.value) == 0 && !m3.attained);
  EXPECT_TRUE(grasp::friction_force_closure(T, mids, pow10(-3000)));
  const std::vector<grasp::Finger> skew{{0, Rational(1, 3)}, {1, Rational(1, 2)}, {2, Rational(3, 4)}};
  expect_mu_star_brackets_closure(T, skew, grasp::minimal_friction(T, skew), "skew three fingers");

  const Polygon W = Polygon::from_vertices({pt(0, 0), {pow10(10000), Rational(0)}, {Rational(0), pow10(-10000)}});
  const std::vector<grasp::Finger> two{{0, Rational(1, 2)}, {2, Rational(1, 2)}};
  const grasp::MuStar m2 = grasp::minimal_friction(W, two);
  EXPECT_TRUE(m2.is_rational && m2.value == pow10(20000));
  expect_mu_star_brackets_closure(W, two, m2, "10^10000 two fingers");

  const std::string f = write_temp("tri1000.txt", "0 0\n1e1000 0\n0 1e-1000\n");
  const CliResult r = run_cli("optimize " + shell_quote(f) + " --objective mustar --fingers 2");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("least mu* = about 5e-2001 (exact algebraic"), std::string::npos) << r.out;
}

// The same agreement with the exact closure predicate for random grasps (2..4 fingers) on
// thin triangles, where determinant roots lie close together. Some take minimal_friction's
// exact root ordering (resolve_by_roots) rather than halving: a fifth of 150 such random
// grasps did in a traced run of the tenth session (not these exact ones).
TEST(Issue10Sweep, MuStarAgreesWithClosureOnThinTriangles) {
  std::mt19937 rng(10);
  for (int k : {20, 100}) {
    const Polygon T = Polygon::from_vertices({pt(0, 0), pt(1, 0), {Rational(0), pow10(-k)}});
    for (int t = 0; t < 25; ++t) {
      std::vector<grasp::Finger> f(2 + rng() % 3);
      for (auto& x : f) x = {rng() % 3, Rational(1 + long(rng() % 49), 50)};
      const grasp::MuStar m = grasp::minimal_friction(T, f);
      if (m.infinite) {
        EXPECT_FALSE(grasp::friction_force_closure(T, f, pow10(k + 50))) << k << " " << t;
        continue;
      }
      expect_mu_star_brackets_closure(T, f, m, "h = 1e-" + std::to_string(k) + ", grasp " + std::to_string(t));
    }
  }
}
