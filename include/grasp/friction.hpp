// Frictional point contacts (Coulomb, MATH.md §9): exact force closure, the epsilon
// quality eps_mu with its facets, and the minimal friction mu* of a grasp.
//
// Contact j = (edge i, s), E = v_{i+1} - v_i, L = |E|, N = (-E.y, E.x). Its primitive
// forces are f = (N + sigma mu E) / L, sigma = +1, -1 (normal component 1; a single
// force when mu = 0), with true wrench w = (f.x, f.y, cross(p - c, f) / rho).
// Primitive wrench index: 2j (sigma = +1) and 2j + 1 (sigma = -1) when mu > 0, j when
// mu = 0. The kernel works with the rational rows
//   r = (N + sigma mu E, cross(p - c, N + sigma mu E)) = L diag(1, 1, rho) w,
// and with q = r / L = diag(1, 1, rho) w (a linear image of W, so conv(Q) has the
// facets of conv(W); but q is irrational unless L is rational).
//
// What is exact:
//  - force_closure: exact (signs of rational 3x3 determinants of the rows r: a
//    certified double filter, then GMP; positive scalings do not change it).
//  - the facets of conv(W) (which primitive wrenches span each facet): exact; the side
//    of a point is the sign of a sum of <= 4 terms det' * L, decided by a certified
//    double interval filter, then exactly by repeated squaring (no rounding).
//  - eps_sq (eps_mu^2) and every facet's squared distance: exact rationals when the
//    polygon is rational-normal; eps / facet distances are MPFI enclosures always.
//  - mu*: exact. A rational, or the unique root of an integer polynomial of degree
//    <= 3 (irreducible over Q) in a rational isolating interval; or +inf.
//  - doubles (wrenches, eps_double(), friction_eps_double()) are floats, never used
//    for a decision.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "grasp/grasp.hpp"
#include "grasp/interval.hpp"
#include "grasp/number.hpp"
#include "grasp/polygon.hpp"

namespace grasp {

constexpr std::size_t kMinFrictionFingers = 2;
constexpr std::size_t kMaxFrictionFingers = 6;

// The primitive wrenches of contacts at friction mu (rows r as above).
struct PrimitiveWrenches {
  std::vector<Row> rows;
  std::vector<std::size_t> contact;  // contact index j of each primitive wrench
  std::vector<int> side;             // sigma: +1, -1, or 0 when mu = 0
};
PrimitiveWrenches primitive_wrenches(const Polygon& poly, const std::vector<Finger>& fingers,
                                     const Rational& mu);

// Exact: is the origin strictly interior to conv(rows) (do the rows positively span R^3)?
bool positively_spanning(const std::vector<Row>& rows);
bool friction_force_closure(const Polygon& poly, const std::vector<Finger>& fingers, const Rational& mu);

struct FrictionFacet {
  std::vector<std::size_t> wrenches;  // primitive wrenches on the facet plane, increasing
  Interval distance;                  // enclosure of the distance from the origin
  bool exact = false;                 // rational-normal polygon: distance_sq is exact
  Rational distance_sq;
};

// mu* = inf { mu >= 0 : force closure at mu } (force closure is monotone in mu).
struct MuStar {
  bool infinite = false;    // no mu gives force closure
  bool attained = false;    // force closure already at mu = 0 (then value = 0)
  bool is_rational = false;
  Rational value;           // when is_rational
  // When irrational: the unique root in the open interval (lo, hi) of the polynomial
  // with integer coefficients `polynomial` (highest degree first, irreducible over Q).
  std::vector<Integer> polynomial;
  Rational lo, hi;
  double approx = 0;        // a float near mu* (+inf when infinite)
};

struct FrictionQuality {
  std::vector<Finger> fingers;
  Rational mu;
  std::vector<Point> points;
  PrimitiveWrenches prim;
  std::vector<std::array<double, 3>> wrenches;  // floats: the true primitive wrenches
  bool force_closure = false;
  std::vector<FrictionFacet> facets;  // facets of conv(W), when force closure
  unsigned long precision = kDefaultPrecision;
  Interval eps;                        // enclosure of eps_mu (0 without force closure)
  bool exact = false;                  // eps_sq exact (rational-normal and force closure)
  Rational eps_sq;
  std::size_t eps_facet = 0;           // a facet attaining eps (by enclosure midpoints)
  bool has_mu_star = false;
  MuStar mu_star;
  double eps_double() const { return force_closure ? eps.mid() : 0.0; }
};

// Throws InputError(BadFinger/BadOption) for fewer than 2 or more than 6 fingers, mu < 0.
FrictionQuality evaluate_friction(const Polygon& poly, const std::vector<Finger>& fingers, const Rational& mu,
                                  unsigned long prec = kDefaultPrecision, bool with_mu_star = true);

MuStar minimal_friction(const Polygon& poly, const std::vector<Finger>& fingers);

// The two-finger grasp needing the least friction (optimize --objective mustar, K = 2):
// inf over all 2-finger grasps of mu*(G). For contacts p on edge i and q on edge j,
// mu*(G) = max(tan of the angles between d = q - p and n_i, -n_j) (squeezing; pushing apart:
// -n_i, n_j) depends only on the direction of d, which ranges over a closed arc (the
// directions of edge_j - edge_i); the best direction is the bisector b of the two targets
// when it lies in the arc, with value tan(gamma/2) = (N_i . N_j + L_i L_j) / |N_i x N_j|
// (a root of k^2 v^2 - 2 k e v - k^2, e = N_i . N_j, k = |N_i x N_j|: rational iff L_i L_j
// is), else the nearer arc end (a vertex difference: a rational). Exact: the arc tests and
// the comparisons between edge pairs are signs of sums of square roots.
struct LeastFriction {
  bool found = false;       // some pair of contacts closes for a large enough mu
  MuStar value;             // the infimum over grasps (is_rational / polynomial as in MuStar)
  std::vector<Finger> fingers;  // a grasp with mu*(G) = the infimum
  bool fingers_exact = false;   // false: the optimal contact line has an irrational slope;
                                // the fingers are then rationals near it (mu*(fingers) >= value)
  bool squeeze = true;          // squeezing (true) or pushing apart (a non-convex polygon)
};
LeastFriction least_friction_two_fingers(const Polygon& poly);
// The same over the grasps with one finger on edge i and one on edge j (i != j; i == j:
// not found). The frictional optimizer's seed where its box search cannot find a thin
// polygon's antipodal band (src/optimize/friction_opt.cpp).
LeastFriction least_friction_two_fingers(const Polygon& poly, std::size_t i, std::size_t j);

// The three-finger grasp needing the least friction (optimize --objective mustar --fingers 3,
// src/kernel/friction_least.cpp): inf over all 3-finger grasps of mu*(G).
//  1. The two-finger optimum (least_friction_two_fingers) plus a third finger: its exact
//     mu* is at most the two-finger value (more wrenches, a larger hull).
//  2. Exact zero test: mu*(G) = 0 when the three normal lines meet in one point X and the
//     normals positively span R^2 (torques about X vanish; the friction directions add the
//     third dimension for every mu > 0). Per edge triple whose normals positively span
//     (exact signs), X exists iff the three closed slabs {X : foot of X on edge j lies on
//     the edge} meet; a rational X is found among the pairwise intersections of their
//     boundary lines (exact), and the grasp is verified by minimal_friction.
//  3. Otherwise a best-first branch and bound over edge triples (i <= j <= k, no edge three
//     times) and boxes of finger parameters: at a given mu, no grasp of a box is force
//     closure if the rows of its box-corner primitive wrenches (the segment end points) do not
//     positively span R^3, and closure is monotone in mu, so the box's lower bound is the
//     largest mu (bisection, floats, conservative: a separating plane is accepted only with a
//     margin) at which a separating plane is found. Incumbents: the float mu* at box centres.
// The result: the best grasp found and its exact mu* (kernel), and the search's float lower
// bound on the infimum (not certified). With three fingers no grasp closes at mu = 0 (three
// wrenches never positively span R^3), and no grasp closes at the infimum (closure is open
// in mu: a grasp closing at mu closes a little below it too), so the infimum is never
// "attained" as closure; it is reached as a value mu*(G) when the best grasp's mu* is 0.
struct LeastFrictionOptions {
  double rel_tol = 1e-7;          // stop when the bound is within this relative gap ...
  double abs_tol = 1e-9;          // ... or this absolute gap of the incumbent (floats)
  std::size_t max_boxes = 2000000;  // work limit (boxes taken from the queue)
  bool exact_zero_test = true;    // step 2 (off: the branch and bound alone; for tests)
  bool two_finger_start = true;   // step 1 (off: for tests)
  // Only these edge triples (each sorted; empty: all). Step 1 is then skipped (its grasp
  // may use other edges) and step 2 runs on the given triples of distinct edges.
  std::vector<std::array<std::size_t, 3>> triples;
};
struct LeastFrictionThree {
  bool found = false;             // some 3-finger grasp closes for a large enough mu
  std::vector<Finger> fingers;    // the best grasp found (exact rationals)
  MuStar value;                   // its exact mu* (kernel minimal_friction)
  double lower_bound = 0;         // float lower bound on the infimum over all grasps (search)
  bool infimum_reached = false;   // proven: value is the infimum (value = 0 exactly)
  std::string how;                // "two-finger optimum", "concurrent normals", "branch and bound"
  std::size_t triples = 0, triples_pruned = 0, boxes = 0;
  bool capped = false;            // stopped at max_boxes (lower_bound is then the queue's least)
  double seconds = 0;
  std::vector<std::string> notes;  // the search frame (optimize_least_friction_three)
};
LeastFrictionThree least_friction_three_fingers(const Polygon& poly, const LeastFrictionOptions& options = {});

// Float path (doubles only, no certificate): eps_mu by brute-force facet enumeration.
// Near the force-closure boundary it may be wrong; for optimizer fast paths and benches.
double friction_eps_double(const Polygon& poly, const std::vector<Finger>& fingers, double mu);

// The same float path with the polygon's doubles converted once (for many evaluations on one
// polygon: benches, searches). eps(fingers, mu) == friction_eps_double(poly, fingers, mu),
// bit for bit (the same operations on the same doubles). Both throw InputError(BadFinger) for
// more than 6 fingers.
// force_closure(fingers, mu) is the exact verdict, == friction_force_closure(poly, fingers, mu)
// always: the same certified interval filter on the polygon's numbers converted once, then
// the same exact decision where the filter cannot decide. The polygon must outlive it.
class FrictionFloatPolygon {
 public:
  explicit FrictionFloatPolygon(const Polygon& poly);
  double eps(const std::vector<Finger>& fingers, double mu) const;
  bool force_closure(const std::vector<Finger>& fingers, const Rational& mu) const;

 private:
  struct E {
    double ax, ay, dx, dy, unx, uny;
  };
  const Polygon* poly_;
  std::vector<E> e_;
  double cx_, cy_, rho_;
  // outward [lo, hi] of a_x, a_y, d_x, d_y per edge and of the centroid (the filter's inputs)
  std::vector<std::array<std::array<double, 2>, 4>> ie_;
  std::array<double, 2> icx_{}, icy_{};
  bool filter_ok_ = true;
};

}  // namespace grasp
