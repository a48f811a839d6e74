// The M_w optimum of one assignment and sign pattern beyond double precision
// (issue 13, docs/MW.md "Exact optimum"):
//
//  * polish_kkt: the KKT system of the active set (types 1-4 of the paper: active
//    facets equal, fingers at box bounds fixed, the other fingers free) solved by
//    Newton's method in GMP floats (mpf, hundreds to thousands of bits), starting
//    from the float optimum of mw_solver.cpp. A search result, not a proof.
//  * exact_mw (rational-normal polygons): M_w^2 as a real algebraic number and a
//    PROOF that it is the assignment's maximum: the KKT point is written exactly in
//    the number field Q(alpha), alpha = M_w^2, and every condition is checked by
//    exact arithmetic modulo the minimal polynomial candidate P and by exact signs
//    at alpha (grasp/algebraic.hpp). P and the coordinates are *found* by integer
//    relations (LLL on the high-precision point) and then *verified*; a wrong guess
//    fails the verification, never the result.
//  * kkt_leaf: a certificate leaf (docs/CERTIFICATE.md) from the high-precision
//    multipliers, tight enough for levels 2^-100 above the optimum.
#pragma once

#include <gmpxx.h>

#include <array>
#include <string>
#include <vector>

#include "grasp/algebraic.hpp"
#include "grasp/optimize.hpp"
#include "grasp/polygon.hpp"
#include "optimize/mw_problem.hpp"
#include "optimize/proof.hpp"

namespace grasp::optimizer::mw {

using Big = mpf_class;

// Facet algebra of one assignment and pattern over a number type T (Rational on
// rational-normal polygons, Big otherwise), in the facet scale of grasp.hpp:
//   det_i(s) = sgn_i det'_i(s)            affine, > 0 at a force-closure grasp of pattern sigma
//   K_i(s)                                 affine (K_z constant)
//   Q_i(s) = K_x^2 + K_y^2 + rho^2 K_z^2   so that the squared facet distance is det_i^2 / Q_i
//   F_i(s, m) = det_i(s)^2 - m Q_i(s)      >= 0 iff facet i is at distance >= sqrt(m)
// Affine functions are {c, d/ds_0, .., d/ds_3}.
template <class T>
struct FacetAlgebra {
  std::array<std::array<T, 5>, 4> det;
  std::array<std::array<std::array<T, 5>, 3>, 4> K;
  T rho2;
};
FacetAlgebra<Rational> facet_algebra_exact(const Polygon& P, const Assignment& a, int sigma);  // rational-normal only
FacetAlgebra<Big> facet_algebra_big(const Polygon& P, const Assignment& a, int sigma, unsigned prec);

// A KKT point of max_s min_i sqrt(det_i^2/Q_i) on a box, in high precision:
//   F_i(s, m) = 0                              (i in `active`)
//   sum_i nu_i dF_i/ds_j (s, m) = 0            (j free)
//   sum_i nu_i = 1
// with the fixed fingers at fixed[j] (their box bound, or for a finger no active
// facet depends on, any value of the box). Facets outside `active` may tie (a
// subset is chosen whose system is regular). Conditions for a maximum (checked
// exactly by exact_mw, in floats by polish_kkt): every det_i > 0, every F_i >= 0,
// F_i = 0 where nu_i > 0, nu >= 0, and g_j = sum_i nu_i dF_i/ds_j <= 0 at a lower
// bound, >= 0 at an upper bound, = 0 at an interior fixed value. Then the affine
// Lagrangian h(s) = sum_i 2 nu_i det_i(s*) (det_i(s) - k v_i . Kt_i(s)), with
// v_i = Kt_i(s*)/|Kt_i(s*)|, Kt = (K_x, K_y, rho K_z), k = sqrt(m), has gradient g
// and h(s*) = 0, so h <= 0 on the box, and no grasp of the box exceeds k (MATH.md §7).
struct KktPoint {
  bool ok = false;
  std::string note;
  Assignment a;
  int sigma = 1;
  unsigned prec = 0;
  std::array<bool, 4> active{};  // facets in the square system (nu_i may be > 0)
  std::array<bool, 4> tied{};    // facets at the optimal value (active ones included)
  std::array<int, 4> fixed{};    // 0: free; 1: fixed at s[j]
  std::array<Rational, 4> fixed_at;  // the fixed value (exact)
  std::array<Big, 4> s, nu;
  Big m;  // M_w^2
};

// From a float optimum s (value ~ q) of the problem on `box` (rational bounds lo, hi);
// `warm`: a KKT point of the same problem at lower precision to start Newton from.
KktPoint polish_kkt(const Polygon& P, const Problem& p, const Vec4& s, const std::array<Rational, 4>& lo,
                    const std::array<Rational, 4>& hi, unsigned prec = 1024, const KktPoint* warm = nullptr);

// The exact optimum on a rational-normal polygon (from a successful polish).
struct ExactMw {
  bool ok = false;
  std::string note;
  complex::Algebraic sq;  // M_w^2: root of a squarefree integer polynomial
  complex::Algebraic mw;  // M_w itself: root of sq's polynomial in x^2 (reduced)
  bool irreducible = false;  // proven irreducible (degree <= 3 without a rational root)
  std::array<Rational, 4> s;  // the optimal point if rational, else a rational point within 2^-110 of it
  bool point_exact = false;
  bool budget = false;  // not derived: beyond the tiers below (the note says so)
};
// The exact derivation's tiers: Newton to `prec` bits, then integer relations of
// degree 1..dmax; the last tier bounds the work (never a hang: beyond it the optimum
// stays the float one with its certified gap, and the output says why).
struct ExactTier {
  unsigned prec;
  int dmax;
};
inline constexpr std::array<ExactTier, 5> kExactTiers{{{1024, 3}, {3072, 4}, {6144, 7}, {12288, 10}, {16384, 14}}};
// Polishes the float optimum s0 of p (box [0,1]^4) at the tiers' precisions until an
// integer-relation guess verifies; *kkt receives the last KKT point.
ExactMw exact_mw(const Polygon& P, const Problem& p, const Vec4& s0, KktPoint* kkt = nullptr);

// Isolating interval of an algebraic number for output: (lo, hi) with hi - lo <= 2^-110
// (a rational value r is reported as (r - 2^-110, r + 2^-110)).
void output_interval(const complex::Algebraic& x, Rational* lo, Rational* hi);

// Certificate leaf from a KKT point (facet-scale multipliers mu_i = nu_i det_i(s*),
// normalised to max 1, and v_i = Kt_i(s*)/|Kt_i(s*)|, both rounded to multiples of
// 2^-bits, v shrunk until v . v <= 1 exactly).
// With `level` (the certificate's level K and the leaf's box): v_i is taken at the
// point s_K of the box where the leaf's Lagrangian at level K,
//   L_K(s) = sum_i mu_i (det_i(s) - K |Kt_i(s)|)      (concave: det_i affine, |Kt_i| convex),
// is largest, instead of at s*. The leaf's affine function is L_K's tangent plane at
// s_K, so its maximum over the box is L_K(s_K) < 0 for K above the box's optimum. The
// tangent at s* overshoots that by about (K - opt) |grad |Kt|| times the box width,
// which at a level 2^-100 above the optimum can exceed the margin on boxes no finite
// split depth makes small enough (issue 13: the triangles' flat optima).
struct LeafLevel {
  Rational K;
  std::array<Rational, 4> lo, hi;
};
ProofNode kkt_leaf(const Polygon& P, const KktPoint& k, int bits = 240, const LeafLevel* level = nullptr);

// Integer relation (heuristic, fplll's LLL on (I | 2^scale x)): c with sum c_i x_i ~ 0
// (the reduced basis's first vector; integer_relations: all of them), or empty when
// LLL fails. Exposed for the tests; every use is verified exactly.
std::vector<Integer> integer_relation(const std::vector<Big>& x, long scale);
std::vector<std::vector<Integer>> integer_relations(const std::vector<Big>& x, long scale);

// A relation is taken only when its height is far below the lattice's generic
// 2^(scale/n): log2 max|c_i| + n + kRelationMargin < scale / n. (A heuristic filter;
// what it lets through is verified.)
constexpr long kRelationMargin = 16;  // may decide: which relations are tried (never a result)
bool relation_significant(const std::vector<Integer>& c, long scale);

// P (integer coefficients, lowest degree first) is irreducible over Q: degree 1, or
// P mod p irreducible over F_p (Ben-Or) for one of the first kIrreduciblePrimes primes
// above 1000 not dividing the leading coefficient. false: not proven (a polynomial
// reducible mod every prime, e.g. x^4 + 1, stays unproven).
constexpr int kIrreduciblePrimes = 24;  // may decide: whether irreducibility is proven (never wrongly)
bool proven_irreducible(std::vector<Integer> c);

// The simplest rational within 2^-bits of x, clamped to [0, 1].
Rational rational_near(const Big& x, long bits);

// Candidates within this relative distance of the float optimum are solved exactly
// (rational-normal) or polished in high precision and compared.
constexpr double kNearTie = 1e-9;  // may decide: which near-tied optima are compared exactly

// The finishing part of --method global (issue 13): the near-tied optima solved
// exactly and compared exactly (rational-normal polygons), or polished in 512-bit
// floats (others); the reported fingers are the winner's rational point within
// 2^-110 of its optimal point (exact when that point is rational), unless the
// float search's own rational grasp is better by exact M_w.
struct MwFinish {
  Grasp fingers;
  bool polished = false;  // kkt is valid
  KktPoint kkt;
  bool requested = false;  // the exact optimum was asked for (OptimizeOptions::exact_mw)
  bool exact = false;      // e is valid (the proven optimum)
  ExactMw e;
  std::size_t failed = 0;  // candidates that could not be solved
  std::string why;         // the last failure
};
MwFinish finish_mw_exact(const Polygon& P, const OptimizeOptions& o, const FastPolygon& F,
                         const std::vector<NearOptimum>& near, double best, const Grasp& float_grasp);

// Fills r's algebraic members and notes from a finish (after finish_result).
void set_mw_algebraic(const Polygon& P, const MwFinish& fin, OptimizeResult& r);

}  // namespace grasp::optimizer::mw
