// grasp_certify: the independent checker of certificates (docs/CERTIFICATE.md). It trusts only
// the kernel's Polygon and number types, GMP, MPFR/MPFI, simdjson (reading), nlohmann (--json
// output) and its own code in certify/; it never calls the kernel's grasp evaluation nor any optimizer.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <istream>
#include <memory>
#include <string>
#include <vector>

#include "grasp/number.hpp"
#include "grasp/polygon.hpp"

namespace grasp::certify {

struct Result {
  bool certified = false;
  std::string check;  // the first failed check (empty when certified): format, polygon,
                      // metric, fingers, force-closure, quality, assignments, proof, coverage
  std::string data;   // what failed, with its numbers
  bool have_interval = false;  // lo, hi, epsilon were read
  Rational lo, hi, epsilon;    // as claimed; the certified interval is [lo, hi + epsilon)
  std::size_t assignments_checked = 0;  // (assignment, pattern) pairs examined
  std::size_t refuted_by_cheap_bound = 0, refuted_by_proof = 0;  // format 1; format 2: proof records
  std::size_t direction_records = 0, nodes = 0;  // format 2: direction records, arc nodes traversed
  std::size_t leaves = 0, interval_fallbacks = 0;  // proof leaves evaluated; those the double filter left to MPFI
  double seconds = 0;

  std::string summary() const;  // "CERTIFIED [lo, hi+epsilon) gap epsilon" or "REJECTED: check: data"
  std::string json() const;     // the `grasp certify --json` object
};

// Check a certificate. A file that cannot be read, is not JSON or does not have the
// documented shape throws InputError (exit 2 on the command line); every other
// failure is a REJECTED result.
// threads: format 2's records are verified by this many threads (the verdict is the same).
Result certify_file(const std::string& path, unsigned threads = 1);
Result certify_text(const std::string& json_text, unsigned threads = 1);
Result certify_stream(std::istream& in, unsigned threads = 1);  // line by line: format 2 is never held whole

// The cheap bounds of docs/CERTIFICATE.md at level k > 0 for metric 'w' or 'f',
// as the checker applies them. refutes(edges) is true only when it is proved that no
// grasp on these edges (either sign pattern) reaches quality k. Optimizers may use it
// to decide which assignments need a listed proof.
class CheapBounds {
 public:
  CheapBounds(const Polygon& poly, char metric, const Rational& k);
  bool refutes(const std::array<std::size_t, 4>& edges) const;

 private:
  std::size_t n_;
  std::vector<int> rank_;         // angular rank of each edge's normal direction
  std::vector<signed char> turn_; // [p*n+q] sign of cross(N_p, N_q)
  std::vector<char> bad_;         // [p*n+q] force-plane bound refutes chord p->q
  std::vector<char> u_low_, l_low_;  // torque bound refutes on this edge's side
};

// Format 2's traversal (docs/CERTIFICATE.md, "Format 2"), for the checker and for
// writers alike: a table of directions d gives each edge e a bit per direction, set
// unless both ends of e's wrench segment are surely below the level-k threshold
// (M_w: d . w < k, with d . d >= 1; M_f: d . w < -k d . w_v for the table's choice of v);
// the traversal splits arc tuples by a fixed rule and skips every tuple whose edges
// leave a bit unset. What it does not skip, the single assignments ("survivors"),
// need a record each.
using Direction = std::array<Rational, 3>;
class Frontier {
 public:
  Frontier(const Polygon& poly, char metric, const Rational& k, const std::vector<Direction>& table);
  const std::string& invalid() const { return invalid_; }  // why the table is unusable ("" if fine)
  // f(edges) for every survivor, in the traversal's order, until f returns false.
  // Returns the number of arc nodes visited.
  std::size_t for_each_survivor(const std::function<bool(const std::array<std::size_t, 4>&)>& f) const;
  // A direction record: d (M_w: d . d >= 1, vertex -1; M_f: with the adversary vertex
  // v = 2j + e) refutes level k on these edges (proved in interval arithmetic).
  bool refutes(const std::array<std::size_t, 4>& edges, const Direction& d, long vertex) const;
  const struct Fields& fields() const { return *fs_; }  // the polygon's numbers at level k

 private:
  bool mw_;
  Rational k_;
  std::size_t n_, words_;
  std::string invalid_;
  std::vector<std::uint64_t> full_;
  std::vector<std::vector<std::uint64_t>> table_;  // table_[l][e * words + w]: OR of edges e .. e + 2^l - 1
  std::shared_ptr<const struct Fields> fs_;
};

// Every canonical assignment (non-decreasing edges, none more than twice), one at a time.
void for_each_canonical(std::size_t n, const std::function<void(const std::array<std::size_t, 4>&)>& f);

}  // namespace grasp::certify
