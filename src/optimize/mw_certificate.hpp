// M_w certificate leaves (docs/CERTIFICATE.md): building proof trees from the
// solver's multipliers and verifying every leaf rigorously (exact rationals for the
// polygon data, MPFI for the edge lengths and rho) before it is emitted.
#pragma once

#include <memory>
#include <vector>

#include "grasp/double_interval.hpp"
#include "grasp/optimize.hpp"
#include "optimize/mw_problem.hpp"
#include "optimize/proof.hpp"

namespace grasp::optimizer::mw {

// The simplest rational within 2^-bits of s, clamped to [0, 1] (0 and 1 stay exact).
Rational rational_s(double s, int bits = 56);

// The float optimum s of an assignment as exact fingers: the simplest rationals
// within 2^-30 or 2^-56 of s, each also with coordinates within 1e-9 of 0 or
// 1 moved there; the candidate with the largest exact M_w wins (the kernel decides,
// not a float), the coarsest on ties.
Grasp rational_grasp(const Polygon& P, const Assignment& a, const Vec4& s, unsigned long prec);

// The better of two grasps by exact M_w (the kernel decides); `a` on ties.
const Grasp& better_grasp(const Polygon& P, const Grasp& a, const Grasp& b, unsigned long prec);
// The rational grasps of the search's best optimum and of its most tied candidate, the
// better by exact M_w (the tied one on exact ties); made once when the two are one.
Grasp float_optimum_grasp(const Polygon& P, const Assignment& best_a, const Vec4& best_s, const Assignment& tied_a,
                          const Vec4& tied_s, unsigned long prec);

// The polygon's edge data as double intervals, built once per certificate: the
// leaf checks' cheap filter (grasp/double_interval.hpp).
struct LeafEdges {
  struct E {
    DI nx, ny, m0, l2, L;
    double tau0, length;  // m0 / L and L in doubles (LeafChecker's torques)
  };
  explicit LeafEdges(const Polygon& P);
  std::vector<E> e;
  std::vector<int> direction;  // per edge: normal_direction_classes (grasp/polygon.hpp)
  DI rho;
};

// Data of one assignment and pattern for leaf checks: the facet algebra in double
// intervals, and (built on first need, by the one thread using the checker) in MPFI
// from the exact rationals.
class LeafChecker {
 public:
  LeafChecker(const Polygon& P, const LeafEdges& E, const Assignment& a, int sigma, unsigned long prec);
  // The same assignment's checker for pattern sigma: the facet algebra of `other` with
  // its determinants negated where the pattern differs (the same doubles as a fresh one).
  LeafChecker(const LeafChecker& other, int sigma);
  ~LeafChecker();
  // Is the maximum over the box of the leaf function g(s) at level k below
  // -threshold? Decided in double intervals when they can, else in MPFI at
  // precision() bits; "false" means not proved.
  bool refutes(const ProofNode& leaf, const std::array<Rational, 4>& lo, const std::array<Rational, 4>& hi,
               const Interval& k, double threshold) const;
  // A rough positive scale of the terms of g (a double), for relative margins.
  double scale(const ProofNode& leaf, double k) const;
  // Converts float multipliers in wrench space (mw_problem.hpp) to a leaf: mu_i is
  // lambda_i / (rho L_a L_b L_c), v_i rounded to rationals with v_i . v_i <= 1 exactly;
  // decimals > 0: to multiples of 10^-decimals (short), 0: to multiples of 2^-60.
  std::shared_ptr<ProofNode> make_leaf(const Dual& d, int decimals = 0) const;
  // Flat pairs (issue 13): fingers a < b on edges with the same outward normal (one
  // edge, or two parallel ones). Their wrench segments lie on one line parallel to the
  // torque axis, and so does every edge's: the facets through both fingers have a
  // distance that does not depend on s at all, and where the two wrenches coincide
  // (the pair's diagonal, equal unit torques tau_a(s_a) = tau_b(s_b)) the leaf terms of
  // those facets vanish. There the facets opposite a and b are one plane with opposite
  // orientations (det_a / |Kt_a| = -det_b / |Kt_b|), so with weights 1/|Kt_i| and
  // v_i = Kt_i / |Kt_i| their terms sum to -2 k. with_flat_pair adds eps times that sum
  // to the leaf, Kt_i taken at the box's diagonal point nearest its centre: what makes a
  // box that meets the diagonal refutable at a level just above the optimum.
  struct Pair {
    int a = -1, b = -1;
  };
  const std::vector<Pair>& flat_pairs() const { return pairs_; }
  double torque_slope(int j) const { return tauL_[j]; }  // d tau_j / d s_j = L_j
  // tau_a(s_a) - tau_b(s_b) over the box: its least and largest value (floats: a search
  // decision).
  std::array<double, 2> pair_delta(const Pair& q, const std::array<Rational, 4>& lo,
                                   const std::array<Rational, 4>& hi) const;
  ProofNode with_flat_pair(const ProofNode& leaf, const Pair& q, const std::array<Rational, 4>& lo,
                           const std::array<Rational, 4>& hi, const Rational& eps) const;
  // The first eps = 2^-e (e = 4, 10, ..., 400) for which with_flat_pair(base, q, ...,
  // eps) refutes k on the box below -margin times its scale (kd: k as a double), into
  // *out; false if none does. The candidates are screened by linearity in eps.
  bool refutes_with_pair(const ProofNode& base, const Pair& q, const std::array<Rational, 4>& lo,
                         const std::array<Rational, 4>& hi, const Interval& k, double margin, double kd,
                         ProofNode* out) const;
  unsigned long precision() const { return prec_; }
  const Polygon& polygon() const { return P_; }

 private:
  struct Mp;  // the MPFI facet algebra
  const Mp& mp() const;
  Interval leaf_max_mp(const ProofNode& leaf, const std::array<Rational, 4>& lo, const std::array<Rational, 4>& hi,
                       const Interval& k) const;
  std::array<Interval, 5> leaf_coefs_mp(const ProofNode& leaf, const Interval& k) const;  // g's constant, d/ds_j
  Interval box_max(const std::array<Interval, 5>& coef, const std::array<Rational, 4>& lo,
                   const std::array<Rational, 4>& hi) const;
  const Polygon& P_;
  Assignment a_;
  int sigma_;
  unsigned long prec_;
  DI rho_;
  std::array<std::array<DI, 5>, 4> det_;               // sgn_i det'_i(s): constant, then d/ds_j
  std::array<std::array<std::array<DI, 5>, 3>, 4> K_;  // K_i(s) components, same layout
  std::array<double, 4> facet_scale_;                  // rho L_a L_b L_c (double)
  std::array<double, 4> tau0_, tauL_;                  // unit torque m0/L + s L (double)
  std::vector<Pair> pairs_;
  mutable std::unique_ptr<Mp> mp_;
};

struct ProveStats {
  std::size_t leaves = 0, splits = 0, solves = 0, failures = 0, precise = 0, nodes = 0;
};

constexpr double kDefaultGap = 1e-15;  // default relative certificate gap (issue 13)
// Boxes one proof may visit (a cost limit: a level that cannot be refuted within it
// fails, and the caller raises the gap); deep trees are allowed where they are narrow.
constexpr std::size_t kProofNodeBudget = 6000;

// A proof tree that refutes level K (as a rational and a double) for the assignment
// and pattern on the whole box [0,1]^4, or nullptr if none was found within
// max_depth splits (and kProofNodeBudget boxes). *better receives a point of quality
// > K if the solver met one.
// poly (optional): enables leaves from KKT multipliers polished in high precision
// (mw_exact.hpp) where the float ones fail: needed for levels within ~1e-12 of
// the assignment's optimum. A leaf is accepted when its verified box maximum is
// below -margin * (the scale of its terms).
// A float value above K counts as a better grasp only when the kernel's enclosure of that
// grasp's M_w (on chk's polygon) lies above K: near a degenerate diagonal a float quality
// can be off by more than its rounding (issue 10's slivers); otherwise the box goes on.
// Ki: K as an MPFI interval of at least 256 bits and chk.precision() (the caller builds it
// once per level).
std::shared_ptr<ProofNode> prove(const Problem& p, const LeafChecker& chk, const Rational& K, const Interval& Ki,
                                 double Kd, int max_depth, ProveStats& st, Vec4* better = nullptr,
                                 const Polygon* poly = nullptr, double margin = 0x1p-44);

struct MwFinish;
// The certificate of --method global (issues 11, 13), written to
// OptimizeOptions::certificate_path: epsilon = the requested relative gap
// (OptimizeOptions::gap; default 1e-15, or 2^-100 when fin holds the exact optimum)
// of the value, raised x100 up to 1e-3 when a proof fails (a note says so); fills
// r.cert_epsilon, r.cert_gap, r.certificate. Throws std::runtime_error if a proof meets
// a grasp above a proven exact optimum (a bug), or when no level up to 1e-3 holds.
// adopt_better: a proof that meets a grasp above the level throws BetterGrasp; otherwise
// (the caller's last attempt) that level counts as failed and the next, wider one is tried.
void mw_certificate_gap(const Polygon& poly, const OptimizeOptions& o, const FastPolygon& F, const MwFinish& fin,
                        OptimizeResult& r, bool adopt_better = true);
// Thrown by mw_certificate_gap when a proof meets a grasp whose exact M_w enclosure lies
// above the level (the kernel decides): the float optimum was short of the true one by
// more than the gap (a float optimum is good to ~1e-12 relative, the default gap is
// 1e-15). The caller adopts the grasp and writes the certificate again (issue 10's sweep:
// thin polygons whose optimum is a ridge of two tied facets).
struct BetterGrasp {
  Assignment a;
  int sigma = 0;
  Vec4 s{};
  double value = 0;
  std::string where;
};

}  // namespace grasp::optimizer::mw
