#include <algorithm>
#include <cstdio>
#include <fstream>
#include <mpfr.h>
#include <sstream>
#include <stdexcept>

#include "grasp/certify.hpp"
#include "grasp/error.hpp"
#include "grasp/friction.hpp"
#include "grasp/output.hpp"
#include "complex/glfp.hpp"
#include "complex/mf_data.hpp"
#include "optimize/internal.hpp"
#include "optimize/mw_problem.hpp"

namespace grasp {

std::vector<Assignment> all_assignments(std::size_t n) {
  std::vector<Assignment> out;
  out.reserve(assignment_count(n));
  for_each_assignment(n, [&](const Assignment& a) { out.push_back(a); });
  return out;
}

namespace {

OptimizeResult dispatch(const Polygon& poly, const OptimizeOptions& o) {
  if (o.metric == Metric::W) {
    if (o.method == "discrete") return optimizer::optimize_mw_discrete(poly, o);
    if (o.method == "paper") return optimizer::optimize_mw_paper(poly, o);
    if (o.method == "global") return optimizer::optimize_mw_global(poly, o);
    throw InputError(ErrorCode::BadOption, "unknown method '" + o.method + "' for --metric w (discrete, paper, global)");
  }
  if (o.method == "discrete") return optimizer::optimize_mf_discrete(poly, o);
  if (o.method == "global") return optimizer::optimize_mf_global(poly, o);
  if (o.method == "complex") return optimizer::optimize_mf_complex(poly, o);
  throw InputError(ErrorCode::BadOption, "unknown method '" + o.method + "' for --metric f (discrete, global, complex)");
}

// May decide: when optimize_assignment's float GLFP iteration stops (a float result).
constexpr double kAssignmentGlfpTol = 1e-13;
// May decide: which facets are reported active (within this many rel_accuracy of the
// minimum; a classification of a float optimum, no exact claim).
constexpr double kActiveFacetFactor = 1e3;
// The float search needs rho and the centroid within these powers of two of 1
// (decides only whether to search on a similar copy; any copy gives the same optimum).
constexpr long kFloatSafeExponent = 16;
// The translation is the centroid rounded to 2^(e - kTranslationBits): the copy's
// centroid is then within 2^-kTranslationBits of 0 (relative to rho ~ 1).
constexpr long kTranslationBits = 64;

Rational times_pow2(const Rational& q, long e) {
  Rational r;
  if (e >= 0) mpq_mul_2exp(r.get_mpq_t(), q.get_mpq_t(), static_cast<unsigned long>(e));
  else mpq_div_2exp(r.get_mpq_t(), q.get_mpq_t(), static_cast<unsigned long>(-e));
  return r;
}

long log2_floor_estimate(const Rational& q) {  // floor(log2 |q|) or one less, q != 0
  return static_cast<long>(mpz_sizeinbase(q.get_num_mpz_t(), 2)) - static_cast<long>(mpz_sizeinbase(q.get_den_mpz_t(), 2));
}

// Thinness area / rho^2 (similarity invariant; about 4.5 h for the triangle (0,0), (1,0),
// (0,h)), as a binary exponent. Decides (exactly, on the rational) which polygons the float
// searches refuse: below 2^kLeastThinnessBits, the least positive double, the similar copy
// of size 1 has no double resolution across (the 1e10000 x 1e-10000 triangle is 2^-66440),
// and the frictional searches on it did not end (issue 10). Below 2^kThinNoteBits (about
// 1e-250, where the M_w and M_f searches were last seen to work) a failed search says so.
constexpr long kLeastThinnessBits = -1074;
constexpr long kThinNoteBits = -830;
long thinness_bits(const Polygon& poly) { return log2_floor_estimate(Rational(poly.area() / poly.rho2())); }

// A float search that found nothing on a valid polygon (every simple polygon has a
// frictionless four-finger force-closure grasp, so M_w, M_f > 0): an internal error, which
// says why where the polygon is past the search's range.
[[noreturn]] void no_optimum(const Polygon& poly, const std::string& what) {
  const long thin = thinness_bits(poly);
  if (thin < kThinNoteBits)
    throw std::logic_error(what + ": the polygon is thinner than the float search handles (area / rho^2 about 2^" +
                           std::to_string(thin) + "; works to about 1e-250)");
  throw std::logic_error(what + " for a valid simple polygon (a bug: please report it)");
}

Rational dyadic_round(const Rational& q, long e) {  // q rounded down to a multiple of 2^e
  const Rational t = times_pow2(q, -e);
  Integer f;
  mpz_fdiv_q(f.get_mpz_t(), t.get_num_mpz_t(), t.get_den_mpz_t());
  return times_pow2(Rational(f), e);
}

// Rewrites the certificate at `path` line by line (its header through `header`, every
// further line through `line`) into a temporary file that is then renamed over it: the
// file is never held whole in memory. Returns the bytes written.
template <class Header, class Line>
std::size_t restate_lines(const std::string& path, Header&& header, Line&& line) {
  std::ifstream in(path, std::ios::binary);
  std::string s;
  if (!in || !std::getline(in, s)) throw std::logic_error("certificate: cannot reread '" + path + "'");
  const std::string tmp = path + ".restate~";
  std::size_t bytes = 0;
  bool ok = true;
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    auto put = [&](const std::string& t) {
      out << t << "\n";
      bytes += t.size() + 1;
    };
    put(header(s));
    while (out && std::getline(in, s)) put(line(s));
    out.flush();
    ok = bool(out);
  }
  if (!ok || std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw InputError(ErrorCode::FileNotFound, "cannot write '" + path + "'");
  }
  return bytes;
}

// ---- the rotated search frame of a sliver (issue 10) -------------------------------------
// A sliver's nearly antiparallel unit normals differ by about 1/aspect; along a general
// direction that is below the rounding of their doubles, and the float search sees no
// grasp. Rotated (exactly: a rational rotation, c^2 + s^2 = 1) so that its longest edge
// lies along the x axis, the differences sit in the small components, which doubles hold
// with full relative accuracy. Decides only the frame of the float search.
// A polygon is a sliver when its width across its longest edge is below this fraction of
// that edge's length (aspect 1e6; the float search resolves far less thin shapes).
constexpr double kSliverWidth = 0x1p-20;
// Bits of the rotation's half-angle tangent: twice the aspect's bits (the residual angle
// is then below the sliver's own angles squared) plus this, at most kMaxRotationBits.
constexpr long kRotationExtraBits = 64;
constexpr long kMaxRotationBits = 8192;

struct Rotation {
  Rational c = 1, s = 0;  // (x, y) -> (c x - s y, s x + c y)
  bool identity() const { return s == 0; }
};

Rotation sliver_rotation(const Polygon& P) {
  Rotation R;
  const std::vector<Point>& v = P.vertices();
  const std::size_t n = v.size();
  std::size_t best = 0;
  Rational best_len = -1;
  for (std::size_t i = 0; i < n; ++i) {
    const Point& a = v[i];
    const Point& b = v[(i + 1) % n];
    const Rational l = (b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y);
    if (l > best_len) best_len = l, best = i;
  }
  const Point& a = v[best];
  Rational ux = v[(best + 1) % n].x - a.x, uy = v[(best + 1) % n].y - a.y;
  if (ux == 0 || uy == 0) return R;  // along an axis already
  Rational w = 0;  // max |u x (p - a)|: the width times |u|
  for (const Point& p : v) w = std::max(w, Rational(abs(ux * (p.y - a.y) - uy * (p.x - a.x))));
  const Rational thin = w / best_len;  // width / |u|
  if (!(thin < Rational(kSliverWidth))) return R;
  const long aspect_bits = thin == 0 ? kMaxRotationBits : -log2_floor_estimate(thin) + 1;
  const long bits = std::min(kMaxRotationBits, 2 * aspect_bits + kRotationExtraBits);
  if (ux < 0) ux = -ux, uy = -uy;  // the same line, pointing to +x
  // t = tan(-phi / 2) = -uy / (|u| + ux), phi the angle of u; rounded to `bits` bits
  mpfr_t m, q;
  mpfr_inits2(static_cast<mpfr_prec_t>(bits + 16), m, q, static_cast<mpfr_ptr>(nullptr));
  mpfr_set_q(m, best_len.get_mpq_t(), MPFR_RNDN);
  mpfr_sqrt(m, m, MPFR_RNDN);
  mpfr_set_q(q, ux.get_mpq_t(), MPFR_RNDN);
  mpfr_add(m, m, q, MPFR_RNDN);
  mpfr_set_q(q, uy.get_mpq_t(), MPFR_RNDN);
  mpfr_div(q, q, m, MPFR_RNDN);
  mpfr_neg(q, q, MPFR_RNDN);
  mpfr_prec_round(q, static_cast<mpfr_prec_t>(bits), MPFR_RNDN);
  Rational t;
  mpfr_get_q(t.get_mpq_t(), q);
  mpfr_clears(m, q, static_cast<mpfr_ptr>(nullptr));
  const Rational d = 1 + t * t;
  R.c = (1 - t * t) / d;
  R.s = 2 * t / d;
  return R;
}

// A wrench-space vector (f_x, f_y, torque) of the rotated frame, back in the original's:
// the transpose rotation on the force part (exact; lengths are kept exactly).
nlohmann::ordered_json unrotate_vector(const nlohmann::ordered_json& j, const Rotation& R) {
  const Rational x = parse_rational(j.at(0).get<std::string>(), "certificate"),
                 y = parse_rational(j.at(1).get<std::string>(), "certificate");
  return nlohmann::ordered_json::array({exact_json(R.c * x + R.s * y), exact_json(R.c * y - R.s * x), j.at(2)});
}

void unrotate_proof(nlohmann::ordered_json& node, const Rotation& R) {
  if (node.contains("split")) {
    unrotate_proof(node["low"], R);
    unrotate_proof(node["high"], R);
    return;
  }
  if (node.contains("v"))
    for (auto& v : node["v"]) v = unrotate_vector(v, R);
}

// A certificate written for the search's copy, restated for the original (every format:
// M_w and M_f format 2, frictional). Its records are in wrench space (torques about the
// centroid over rho) or in finger parameters, and the checker's numbers are homogeneous in
// the polygon's size, so translation and scaling change only the header's vertices. A
// rotation also turns every direction (the table's, the records', a frictional leaf's) and
// every M_w leaf's v_i back, exactly (M_f leaves are weights: invariant); the checker then
// decides the same exact predicates on the same geometric vectors, and decides the restated
// file again, since the claim now rests on it.
std::size_t restate_for_original(const std::string& path, const Polygon& original, const Rotation& R) {
  const std::size_t bytes = restate_lines(
      path,
      [&](const std::string& first) {
        nlohmann::ordered_json h = nlohmann::ordered_json::parse(first);
        h["vertices"] = polygon_json(original);
        if (!R.identity() && h.contains("directions"))
          for (auto& d : h["directions"]) d = unrotate_vector(d, R);
        return h.dump();
      },
      [&](const std::string& l) {
        if (R.identity()) return l;
        nlohmann::ordered_json j = nlohmann::ordered_json::parse(l);
        if (j.contains("direction")) j["direction"] = unrotate_vector(j["direction"], R);
        if (j.contains("proofs"))
          for (auto& [k, node] : j["proofs"].items()) unrotate_proof(node, R);
        return j.dump();
      });
  if (!R.identity()) {
    const certify::Result chk = certify::certify_file(path);
    if (!chk.certified) {
      std::remove(path.c_str());
      throw std::logic_error("certificate: the restated certificate of the rotated copy is rejected: " + chk.summary());
    }
  }
  return bytes;
}

}  // namespace

// Both metrics and the grasp parameters (edge, s) are invariant under similarities
// (MATH.md §5). The float search runs on a copy translated by a dyadic rounding of the
// centroid and scaled by 2^-e (rho in [1, 2)): a power of two and a rational
// translation keep every exact sign and every rational value (M_w^2, M_f, s) the same
// and rational-normal polygons rational-normal, so the exact decisions made on the copy
// are those of the original; the reported quality is re-evaluated on the original.
namespace {

// The frame of a float search (see optimize()): a translation by a dyadic rounding of the
// centroid and a scaling by 2^-e where the polygon's size or position is past the doubles'
// safe range, and a rotation where it is a sliver (rotate = true). `needed` = false: the
// original is searched as it is.
struct SearchFrame {
  bool needed = false, scale = false;
  long e = 0;
  Rotation R;
  std::vector<Point> vertices;  // the copy's (when needed)
};

SearchFrame search_frame(const Polygon& poly, bool rotate) {
  const long thin = thinness_bits(poly);
  if (thin < kLeastThinnessBits)
    throw InputError(ErrorCode::TooLarge, "polygon too thin for the float search: area / rho^2 is about 2^" +
                                              std::to_string(thin) + ", below 2^" + std::to_string(kLeastThinnessBits) +
                                              " (the least double); info, eval and --objective mustar --fingers 2 are exact and work");
  SearchFrame F;
  F.e = size_exponent(poly.rho2());
  const Point& c = poly.centroid();
  const bool far = (sgn(c.x) != 0 && log2_floor_estimate(c.x) > F.e + kFloatSafeExponent) ||
                   (sgn(c.y) != 0 && log2_floor_estimate(c.y) > F.e + kFloatSafeExponent);
  if (rotate) F.R = sliver_rotation(poly);
  F.scale = !(F.e >= -kFloatSafeExponent && F.e <= kFloatSafeExponent && !far);
  F.needed = F.scale || !F.R.identity();
  if (!F.needed) return F;
  const Point t = F.scale ? Point{dyadic_round(c.x, F.e - kTranslationBits), dyadic_round(c.y, F.e - kTranslationBits)}
                          : Point{Rational(0), Rational(0)};
  const long f = F.scale ? F.e : 0;
  for (const Point& p : poly.vertices()) {
    const Rational x = times_pow2(p.x - t.x, -f), y = times_pow2(p.y - t.y, -f);
    F.vertices.push_back({F.R.c * x - F.R.s * y, F.R.s * x + F.R.c * y});
  }
  return F;
}

Polygon frame_copy(const Polygon& poly, const SearchFrame& F) {
  const Polygon copy = Polygon::from_vertices(F.vertices);
  if (copy.size() != poly.size() || copy.reversed()) throw std::logic_error("normalised copy changed the polygon");
  return copy;
}

void frame_notes(const SearchFrame& F, std::vector<std::string>& notes) {
  if (F.scale)
    notes.push_back("float search on a similar copy: translated by a dyadic centroid, scaled by 2^" + std::to_string(-F.e) +
                    " (exact decisions unchanged)");
  if (!F.R.identity())
    notes.push_back("float search on an exactly rotated copy (a sliver: its longest edge along the x axis; "
                    "exact decisions unchanged)");
}

}  // namespace

FrictionOptimizeResult optimize_friction(const Polygon& P, const FrictionOptimizeOptions& o) {
  // The float search runs on the similar frame of optimize() (eps_mu and (edge, s) are
  // similarity invariant), the fingers are evaluated exactly on the original. A certificate
  // is written for the copy searched and restated for the original.
  const SearchFrame F = search_frame(P, true);
  FrictionOptimizeResult r;
  if (!F.needed) {
    r = optimizer::optimize_friction_on(P, o);
  } else {
    r = optimizer::optimize_friction_on(frame_copy(P, F), o);
    if (r.found) {
      r.quality = evaluate_friction(P, r.fingers, o.mu, o.precision, true);
      r.found = r.quality.force_closure;
    }
    if (r.certificate.written) r.certificate.bytes = restate_for_original(o.certificate_path, P, F.R);
    frame_notes(F, r.notes);
  }
  // Four fingers hold every simple polygon in force closure without friction, so with any
  // mu >= 0 too: "no grasp" there is a failure of the search, never an answer (issue 10).
  if (!r.found && o.fingers == 4)
    throw std::logic_error("no force-closure grasp found with 4 fingers for a valid simple polygon (the float search "
                           "failed on it; a bug: please report it)");
  return r;
}

LeastFrictionThree optimize_least_friction_three(const Polygon& P, const LeastFrictionOptions& o) {
  const SearchFrame F = search_frame(P, true);
  if (!F.needed) return least_friction_three_fingers(P, o);
  LeastFrictionThree r = least_friction_three_fingers(frame_copy(P, F), o);
  if (r.found) r.value = minimal_friction(P, r.fingers);  // the same value, from the original
  frame_notes(F, r.notes);
  return r;
}

OptimizeResult optimize(const Polygon& poly, const OptimizeOptions& o) {
  OptimizeResult r;
  // A sliver is rotated for every method but the discrete one ((edge, s) and both metrics
  // are rotation invariant). The discrete method found fewer grasps on the rotated copies
  // of issue 10's sweep (M_f seed 1: 83 of 193 against 105), so it searches the original.
  const SearchFrame F = search_frame(poly, o.method != "discrete");
  const Rotation& R = F.R;
  if (!F.needed) {
    r = dispatch(poly, o);
  } else {
    const Polygon copy = frame_copy(poly, F);
    r = dispatch(copy, o);
    if (r.found) {
      const int type = r.type;
      optimizer::finish_result(poly, o, r);
      r.type = type;
      if (r.certificate.written) r.certificate.bytes = restate_for_original(o.certificate_path, poly, R);
    }
    frame_notes(F, r.notes);
  }
  // Every simple polygon has a force-closure grasp (four fingers, frictionless). The
  // discrete method searches its candidates only, and a sliver's force-closure grasps can
  // all lie between them: that is the method's answer (found = false, with a note), not a bug.
  if (!r.found && o.method == "discrete") {
    r.notes.push_back("the discrete method found no force-closure grasp (" + std::to_string(o.resolution) +
                      " boundary points and the vertices: a sliver's force-closure grasps can lie between them, and "
                      "its float evaluation can miss them); --method global finds the optimum");
    return r;
  }
  if (!r.found) no_optimum(poly, "no force-closure grasp found");
  return r;
}

// The theorems are checked on the search frame's copy, like optimize(). On a rational-normal
// polygon the data are exact and similarity invariant (the assignment, pattern, exact
// optimum and active set; a rational rotation keeps it rational-normal); otherwise they are
// the surrogate's (lengths rounded within 2^-50), the copy's surrogate rather than the
// original's. Searched as given, a sliver or a polygon at 1e3000 got "optimum 0" with exit
// 0 (issue 10, ninth session). M_f > 0 for every simple polygon: no optimum is an error.
MfTheoremCheck check_mf_theorems(const Polygon& poly) {
  const SearchFrame F = search_frame(poly, true);
  const MfTheoremCheck c = optimizer::check_mf_theorems_on(F.needed ? frame_copy(poly, F) : poly);
  if (!(c.optimum > 0)) no_optimum(poly, "no M_f optimum found");
  return c;
}

AssignmentOptimum optimize_assignment(const Polygon& poly, Metric metric, const Assignment& a, int sigma) {
  AssignmentOptimum out;
  if (metric == Metric::W) {
    const optimizer::FastPolygon F(poly);
    const optimizer::mw::Problem p = optimizer::mw::make_problem(F, a, sigma);
    const optimizer::mw::SolveResult r = optimizer::mw::solve(p, optimizer::mw::Box{}, optimizer::mw::SolveOptions{});
    out.found = r.lower > 0;
    out.value = out.found ? r.lower : 0;
    out.s = r.s;
    return out;
  }
  const complex::MfPolygon M = complex::make_mf_polygon(poly);
  const auto D = complex::build_double(M, a);
  const auto t = complex::level_feasible(D, M, sigma, 0.0, {0.5, 0.5, 0.5, 0.5});
  if (!t.feasible) return out;
  const auto g = complex::solve_glfp(D, sigma, t.s, kAssignmentGlfpTol);
  out.found = g.found;
  out.value = g.value;
  out.s = g.s;
  return out;
}

namespace optimizer {

void finish_result(const Polygon& poly, const OptimizeOptions& o, OptimizeResult& r) {
  r.metric = o.metric;
  r.method = o.method;
  std::sort(r.fingers.begin(), r.fingers.end(), [](const Finger& a, const Finger& b) {
    return a.edge < b.edge || (a.edge == b.edge && a.s < b.s);
  });
  for (int j = 0; j < 4; ++j) r.assignment.edges[j] = r.fingers[j].edge;
  r.quality = evaluate_grasp(poly, r.fingers, o.precision);
  r.found = r.quality.closure.force_closure;
  r.sign_pattern = r.quality.closure.sigma;
  r.value = o.metric == Metric::W ? r.quality.mw_double() : r.quality.mf_double();
  r.active_facets.clear();
  r.fingers_at_vertices.clear();
  for (int j = 0; j < 4; ++j)
    if (r.fingers[j].s == 0 || r.fingers[j].s == 1) r.fingers_at_vertices.push_back(j);
  if (!r.found) return;
  // Active facets: those within a relative kActiveFacetFactor * rel_accuracy of the minimum. The
  // optimum is known to rel_accuracy only, so an exact tie test would be wrong for
  // a rational approximation of an irrational optimum; this is a classification.
  for (int i = 0; i < 4; ++i) {
    const double fi = o.metric == Metric::W ? r.quality.mw_facet[i].mid() : r.quality.mf_facet[i].mid();
    if (fi <= r.value * (1 + kActiveFacetFactor * o.rel_accuracy)) r.active_facets.push_back(i);
  }
  if (o.metric == Metric::W) r.type = static_cast<int>(r.active_facets.size());
}

}  // namespace optimizer
}  // namespace grasp
