// The optimizer for frictional grasps (issue 12, docs/FRICTION.md), owned by
// grasp_optimize (src/optimize/friction_opt.cpp).
#pragma once

#include <atomic>
#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "grasp/friction.hpp"
#include "grasp/polygon.hpp"

namespace grasp {

// Frictional grasps (issue 12, docs/FRICTION.md; src/optimize/friction_opt.cpp): the
// global optimum of eps_mu over K-finger grasps (K = 2..4) by the arc search with a
// frictional hull bound and a box branch and bound per assignment. A float search
// (relative accuracy ~1e-7, not certified); the grasp is then evaluated exactly.
struct FrictionOptimizeOptions {
  Rational mu;
  int fingers = 3;
  unsigned threads = 1;
  bool progress = false;
  unsigned long precision = kDefaultPrecision;
  // Write the optimality certificate there (format grasp-friction-certificate-1,
  // docs/CERTIFICATE.md "Frictional certificates"); "" = none.
  std::string certificate_path;
  const std::atomic<bool>* cancel = nullptr;  // true: stop (throws grasp::Cancelled)
};
// The certificate written (FrictionOptimizeOptions::certificate_path): it claims that the
// optimum of eps_mu over every K-finger grasp lies in [lo, k) (exact rationals; `grasp
// certify` checks it independently).
struct FrictionCertificate {
  bool written = false;
  Rational lo, k;
  std::size_t nodes = 0, leaves = 0, bytes = 0, attempts = 0;
};
struct FrictionOptimizeResult {
  bool found = false;
  std::vector<Finger> fingers;  // exact rational positions
  FrictionQuality quality;      // the kernel's exact evaluation of `fingers` (with mu*)
  double float_value = 0;       // the search's float optimum (before polishing)
  double rel_tolerance = 0;     // the leaf's relative stopping gap (float search)
  // A float upper bound on the optimum from the search (not certified): the search value
  // times (1 + rel_tolerance), or more where a leaf stopped at its box cap.
  double upper_bound = 0;
  std::size_t nodes = 0, rounds = 0, singles = 0, leaf_boxes = 0;
  double seconds = 0;
  FrictionCertificate certificate;
  std::vector<std::string> notes;
};
// Throws InputError(BadOption) for fingers outside 2..4 or mu < 0.
FrictionOptimizeResult optimize_friction(const Polygon& poly, const FrictionOptimizeOptions& options);

// `grasp optimize --objective mustar --fingers 3` (src/optimize/optimize.cpp): the kernel's
// least_friction_three_fingers (grasp/friction.hpp) run on the similar frame of
// optimize(): its float branch and bound needs coordinates in the doubles' safe range (a
// polygon scaled by 1e-200 crashed it, issue 10), and mu* and the fingers (edge, s) are
// invariant under similarities. The best grasp's mu* is then evaluated exactly on the
// original; `notes` says which frame was searched.
LeastFrictionThree optimize_least_friction_three(const Polygon& poly, const LeastFrictionOptions& options = {});

// The result as `grasp optimize --friction --json` prints it (src/optimize/friction_json.cpp):
// exact numbers as "p/q", enclosures as {lo, hi}, floats; an `exactness` key says which is which.
nlohmann::ordered_json friction_optimum_json(const Polygon& poly, const FrictionOptimizeOptions& options,
                                             const FrictionOptimizeResult& result);

}  // namespace grasp
