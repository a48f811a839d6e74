#include "optimize/certificate.hpp"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <climits>
#include <cstring>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <thread>

#include "grasp/certify.hpp"
#include "grasp/error.hpp"
#include "grasp/output.hpp"

namespace grasp::optimizer {

namespace {

using json = nlohmann::ordered_json;

// Survivors handed to the threads at a time (records are written in order after each),
// in runs of kRun that one thread makes in order.
constexpr std::size_t kChunk = 1024;
constexpr std::size_t kRun = 64;

// A direction record of a run: its rounded direction (exact), its text, its adversary
// vertex (M_f).
struct HotRecord {
  certify::Direction d;
  std::string dj;
  long vertex = -1;
  W3 df{};  // d in doubles
};
// The run's last kHotRecords direction records, the one that refuted last first
// (neighbouring survivors share edges, so often a direction); the oldest drops out.
constexpr int kHotRecords = 4;
struct HotRecords {
  std::array<HotRecord, kHotRecords> r;  // in place; at(i) is the i-th most recent
  std::array<int, kHotRecords> order;
  int count = 0;
  HotRecords() { std::iota(order.begin(), order.end(), 0); }
  const HotRecord& at(int i) const { return r[std::size_t(order[std::size_t(i)])]; }
  void touch(int i) {  // record i refuted again: it moves to the front
    std::rotate(order.begin(), order.begin() + i, order.begin() + i + 1);
  }
  void push(HotRecord h) {  // into the oldest's place
    count = std::min(count + 1, kHotRecords);
    r[std::size_t(order[std::size_t(count - 1)])] = std::move(h);
    touch(count - 1);
  }
};
// May decide (floats, certificate shape only): how clearly a hot record's direction
// must refute a survivor in floats before the checker's test is asked (a miss costs that
// test, which may go on in MPFI).
constexpr double kHotMargin = 1e-6;

// May decide (certificate shape only, never a verdict): how far, relative to hi, the claimed
// quality bounds of a polygon that is not rational-normal lie outside the kernel's
// 128-bit enclosure (write_certificate_file). The certified gap grows by 2^-95 relative.
constexpr unsigned long kClaimWideningBits = 96;

// A rational as "Me-K" when 10^K q is an integer for some K <= 18 (the short leaves; K the
// least) and that is shorter, else "p/q"; quoted, as JSON. 10^K q is an integer when q's
// denominator is 2^a 5^b, K = max(a, b). Proof data are mostly 64-bit numerators over 2^k
// or 2^a 5^b: those take a path without GMP's strings. The GMP path (a numerator or
// 10^K q past 64 bits, which no leaf or direction has) keeps the older "Me-9" form, for
// denominators dividing 10^9.
void append_compact(std::string& out, const Rational& q) {
  out += '"';
  const bool small = mpz_fits_slong_p(q.get_num_mpz_t()) && mpz_fits_ulong_p(q.get_den_mpz_t());
  const long num = small ? mpz_get_si(q.get_num_mpz_t()) : 0;
  const unsigned long den = small ? mpz_get_ui(q.get_den_mpz_t()) : 1;
  int K = 0;  // den = 2^a 5^b (it divides 10^18): K = max(a, b)
  if (den != 1 && 1000000000000000000UL % den == 0) {
    const int a = __builtin_ctzl(den);
    int b = 0;
    for (unsigned long r = den >> a; r % 5 == 0; r /= 5) ++b;
    K = std::max(a, b);
  }
  const bool decimal = K > 0;
  unsigned long p10 = 1;
  for (int i = 0; i < K; ++i) p10 *= 10;
  const __int128 t = static_cast<__int128>(num) * static_cast<__int128>(p10 / den);
  if (small && (!decimal || (t >= LLONG_MIN && t <= LLONG_MAX))) {  // else GMP below
    // the two forms' lengths from digit counts, then only the shorter one formatted
    auto digits = [](unsigned long long x) {
      int d = 1;
      for (; x >= 10; x /= 10) ++d;
      return std::size_t(d);
    };
    auto magnitude = [](long long x) {
      const auto u = static_cast<unsigned long long>(x);
      return x < 0 ? 0ULL - u : u;
    };
    const std::size_t pq_len = (num < 0) + digits(magnitude(num)) + (den != 1 ? 1 + digits(den) : 0);
    const std::size_t m_len = decimal ? (t < 0) + digits(magnitude(static_cast<long long>(t))) + 2 + digits(unsigned(K)) : 0;
    char buf[48];
    char* e = buf;
    if (m_len && m_len < pq_len) {
      e = std::to_chars(buf, buf + 24, static_cast<long long>(t)).ptr;
      *e++ = 'e';
      *e++ = '-';
      e = std::to_chars(e, buf + sizeof buf, K).ptr;
    } else {
      // At most 20 characters each: the numerator in the first 24 bytes, then "/" and the
      // denominator (the bound also tells GCC that the "/" stays inside buf).
      e = std::to_chars(buf, buf + 24, num).ptr;
      if (den != 1) {
        *e++ = '/';
        e = std::to_chars(e, buf + sizeof buf, den).ptr;
      }
    }
    out.append(buf, static_cast<std::size_t>(e - buf));
    out += '"';
    return;
  }
  static const Integer billion(1000000000);
  std::string m;
  if (q.get_den() != 1 && mpz_divisible_p(billion.get_mpz_t(), q.get_den_mpz_t())) {
    Integer t = billion;
    mpz_divexact(t.get_mpz_t(), t.get_mpz_t(), q.get_den_mpz_t());
    t *= q.get_num();
    m = t.get_str() + "e-9";
  }
  // "p/q" has at least this many characters (mpz_sizeinbase is exact or one too many)
  const std::size_t pq_least = (mpz_sizeinbase(q.get_num_mpz_t(), 10) - 1) + (q < 0) +
                               (q.get_den() == 1 ? 0 : mpz_sizeinbase(q.get_den_mpz_t(), 10));
  if (!m.empty() && m.size() < pq_least) {
    out += m;
  } else {
    const std::string pq = to_string(q);
    out += !m.empty() && m.size() < pq.size() ? m : pq;
  }
  out += '"';
}

// A proof tree as compact JSON, written directly (the same bytes as nlohmann's ordered
// dump of the objects {"split":{"finger","at"},"low","high"}, {"mu","v"}, {"lambda"}:
// the strings hold digits, '-', '/' and 'e' only, nothing to escape).
void append_proof(std::string& out, const ProofNode& n, bool mw) {
  if (n.split_finger >= 0) {
    out += "{\"split\":{\"finger\":" + std::to_string(n.split_finger) + ",\"at\":\"" + to_string(n.split_at) + "\"},\"low\":";
    append_proof(out, *n.low, mw);
    out += ",\"high\":";
    append_proof(out, *n.high, mw);
    out += '}';
    return;
  }
  if (mw) {
    out += "{\"mu\":[";
    for (int i = 0; i < 4; ++i) {
      if (i) out += ',';
      append_compact(out, n.mu[i]);
    }
    out += "],\"v\":[";
    for (int i = 0; i < 4; ++i) {
      out += i ? ",[" : "[";
      for (int x = 0; x < 3; ++x) {
        if (x) out += ',';
        append_compact(out, n.v[i][x]);
      }
      out += ']';
    }
    out += "]}";
    return;
  }
  out += "{\"lambda\":[";
  for (std::size_t t = 0; t < n.lambda.size(); ++t) {
    const auto& w = n.lambda[t];
    out += (t ? ",{\"facet\":" : "{\"facet\":") + std::to_string(w.facet) + ",\"vertex\":" + std::to_string(w.vertex) +
           ",\"weight\":";
    append_compact(out, w.weight);
    out += '}';
  }
  out += "]}";
}

// x rounded to `digits` decimals (at most 18: 10^digits and the mantissa fit in 64
// bits), as an exact rational and its decimal string. m / 10^digits is put in lowest
// terms by removing common factors 2 and 5 (the only primes of 10^digits), no gcd.
std::pair<Rational, std::string> decimal(double x, int digits) {
  if (digits < 0 || digits > 18) throw std::logic_error("certificate: decimal() needs 0..18 digits");
  const long long m = std::llround(x * std::pow(10.0, digits));
  const std::string text = std::to_string(m) + "e-" + std::to_string(digits);
  if (m == 0) return {Rational(0), text};
  long long num = m, twos = digits, fives = digits;
  while (twos > 0 && num % 2 == 0) num /= 2, --twos;
  while (fives > 0 && num % 5 == 0) num /= 5, --fives;
  long long den = 1;
  for (long long t = 0; t < twos; ++t) den *= 2;
  for (long long t = 0; t < fives; ++t) den *= 5;
  Rational q;
  mpq_set_si(q.get_mpq_t(), num, static_cast<unsigned long>(den));
  return {q, text};
}

// A direction rounded to decimals; for M_w first lengthened by `grow` so that it stays
// at least 1 long (the checker tests d . d >= 1 exactly).
// How much an M_w direction is lengthened before rounding (table directions to 6
// digits, hull directions to 5, 9 or 16): enough that rounding keeps |d| >= 1. Decides
// nothing: the checker tests every rounded direction exactly.
constexpr double kGrowTableDirection = 1e-5;
constexpr double kGrowShortDirection = 1e-5;  // hull directions to 5 digits, tried first
constexpr double kGrowHullDirection = 1e-8;

// digits < 0: the doubles themselves, exactly (a sliver's direction has components of
// 1e-20 and less, which decimals round away).
std::pair<certify::Direction, json> rounded(const W3& d, int digits, double grow) {
  certify::Direction q;
  json j = json::array();
  for (int c = 0; c < 3; ++c) {
    if (digits < 0) {
      q[c] = Rational(d[c] * grow);
      j.push_back(exact_json(q[c]));
      continue;
    }
    auto [r, s] = decimal(d[c] * grow, digits);
    q[c] = r;
    j.push_back(s);
  }
  return {q, j};
}

}  // namespace

CertificateOutcome write_certificate_file(const std::string& path, const Polygon& P, Metric metric,
                                          const Grasp& fingers, const Rational& lo, const Rational& hi,
                                          const Rational& epsilon, const ArcGeometry& G,
                                          const PatternProver& prover, unsigned threads, const json& algebraic) {
  CertificateOutcome out;
  const bool mw = metric == Metric::W;
  const Rational k = hi + epsilon;
  const double kd = to_double(k);
  std::vector<certify::Direction> table;
  json dirs = json::array();
  for (const W3& d : direction_table(certificate_direction_count(P.size()))) {
    auto [q, j] = rounded(d, 6, mw ? 1 + kGrowTableDirection : 1);
    table.push_back(q);
    dirs.push_back(j);
  }
  const certify::Frontier fr(P, mw ? 'w' : 'f', k, table);
  if (!fr.invalid().empty()) throw std::logic_error("certificate: " + fr.invalid());

  json fj = json::array();
  for (const Finger& f : fingers) fj.push_back(json{{"edge", f.edge}, {"s", exact_json(f.s)}});
  // Not rational-normal: the claimed [lo, hi] are the kernel's 128-bit bounds, so tight that
  // the checker's own 128-bit enclosure of the grasp's quality could not decide them and it
  // built its fields again at 256 bits (an eighth of certify at n = 100, M_f). They are
  // widened by 2^-kClaimWideningBits hi, epsilon narrowed by as much: the level
  // k = hi + epsilon, and with it every bit and record, stays the same.
  Rational clo = lo, chi = hi, ceps = epsilon;
  if (!P.rational_normal()) {
    Rational w = hi;
    mpq_div_2exp(w.get_mpq_t(), w.get_mpq_t(), kClaimWideningBits);
    if (sgn(w) > 0 && epsilon >= w && lo >= w) clo -= w, chi += w, ceps -= w;
  }
  json header{{"format", "grasp-certificate-2"}, {"vertices", polygon_json(P)}, {"metric", metric_name(metric)},
              {"fingers", fj}, {"quality", {{"lo", exact_json(clo)}, {"hi", exact_json(chi)}}},
              {"epsilon", exact_json(ceps)}};
  if (!algebraic.is_null()) header["algebraic"] = algebraic;
  header["directions"] = dirs;
  const std::string tmp = path + ".tmp~";
  std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
  if (!f) throw InputError(ErrorCode::FileNotFound, "cannot write '" + path + "'");
  f << header.dump() << "\n";

  // Whether direction d (floats) refutes the survivor's tuple with a clear margin: every
  // finger's wrench ends below k |d| (M_w) or below -k d . w_v (M_f). A filter before the
  // checker's own test (which, where double intervals cannot tell, goes on in MPFI).
  auto float_refutes = [&](const std::array<std::size_t, 4>& e, const W3& d, long vertex) {
    const double thr = mw ? kd * std::sqrt(dot(d, d)) : (vertex >= 0 && std::size_t(vertex) < G.adversary.size()
                                                                  ? kd * dot(d, G.adversary[std::size_t(vertex)])
                                                                  : -std::numeric_limits<double>::infinity());
    for (int j = 0; j < G.k; ++j)
      for (const W3& w : G.points[e[j]])
        if (!(dot(d, w) < thr - kHotMargin * std::fabs(thr))) return false;
    return true;
  };
  // A direction record's line (the bytes of the ordered JSON dump).
  auto direction_line = [&](const std::array<std::size_t, 4>& e, const std::string& dj, long vertex) {
    std::string r = "{\"edges\":[" + std::to_string(e[0]) + "," + std::to_string(e[1]) + "," + std::to_string(e[2]) + "," +
                    std::to_string(e[3]) + "],\"direction\":" + dj;
    if (!mw) r += ",\"vertex\":" + std::to_string(vertex);
    return r + "}";
  };
  // One survivor's record; "" when it cannot be proved (why in *fail). `hot`: the
  // directions of the last kHotRecords direction records of this run of survivors (kRun,
  // in order, on one thread), tried first: neighbouring survivors are often refuted by one.
  auto record = [&](const std::array<std::size_t, 4>& e, std::string* fail, bool* better, bool* direction,
                    HotRecords& hot) {
    for (int i = 0; i < hot.count; ++i)
      if (float_refutes(e, hot.at(i).df, hot.at(i).vertex) && fr.refutes(e, hot.at(i).d, hot.at(i).vertex)) {
        hot.touch(i);
        *direction = true;
        return direction_line(e, hot.at(0).dj, hot.at(0).vertex);
      }
    const HullDirection h = hull_direction(G, e, kd);
    if (h.found)
      for (int digits : {5, 9, 16, -1}) {
        auto [d, dj] = rounded(h.d, digits, mw ? 1 + (digits == 5 ? kGrowShortDirection : kGrowHullDirection) : 1);
        long vertex = h.vertex;
        bool refuted = fr.refutes(e, d, vertex);
        // M_f: the float choice of the adversary vertex may not survive the rounding of d (a
        // sliver's 1e-20 components round away): then any vertex that refutes with the
        // rounded d (issue 10)
        for (long v = 0; !mw && !refuted && v < long(2 * P.size()); ++v)
          if (v != h.vertex && fr.refutes(e, d, v)) vertex = v, refuted = true;
        if (!refuted) continue;
        *direction = true;
        hot.push({d, dj.dump(), vertex, {to_double(d[0]), to_double(d[1]), to_double(d[2])}});
        return direction_line(e, hot.at(0).dj, vertex);
      }
    std::array<std::shared_ptr<ProofNode>, 2> proofs;
    if (!prover(Assignment{e}, proofs, better)) {
      *fail = "assignment [" + std::to_string(e[0]) + ", " + std::to_string(e[1]) + ", " + std::to_string(e[2]) + ", " +
              std::to_string(e[3]) + "]";
      return std::string();
    }
    *direction = false;
    std::string line = "{\"edges\":[" + std::to_string(e[0]) + "," + std::to_string(e[1]) + "," + std::to_string(e[2]) + "," +
                       std::to_string(e[3]) + "],\"proofs\":{\"+\":";
    append_proof(line, *proofs[0], mw);
    line += ",\"-\":";
    append_proof(line, *proofs[1], mw);
    line += "}}";
    return line;
  };

  std::vector<std::array<std::size_t, 4>> chunk;
  auto flush = [&] {
    std::vector<std::string> lines(chunk.size()), fails(chunk.size());
    std::vector<char> betters(chunk.size(), 0), dirs_used(chunk.size(), 0);
    // A record that cannot be proved ends the level: the records after the first such
    // are skipped (it only decreases, so every record before it is still done, and the
    // failure reported is the one a single thread reports).
    // Runs of kRun survivors, each on one thread in order (its hot directions start
    // empty): the records do not depend on the number of threads.
    std::atomic<std::size_t> next{0}, first_fail{chunk.size()};
    auto work = [&] {
      for (std::size_t run; (run = next.fetch_add(1)) * kRun < chunk.size();) {
        HotRecords hot;
        for (std::size_t i = run * kRun; i < std::min(chunk.size(), (run + 1) * kRun); ++i) {
          if (i > first_fail.load()) break;
          bool b = false, d = false;
          lines[i] = record(chunk[i], &fails[i], &b, &d, hot);
          betters[i] = b;
          dirs_used[i] = d;
          for (std::size_t f0 = first_fail.load(); lines[i].empty() && i < f0 && !first_fail.compare_exchange_weak(f0, i);) {
          }
        }
      }
    };
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads && t < chunk.size(); ++t) pool.emplace_back(work);
    work();
    for (auto& th : pool) th.join();
    for (std::size_t i = 0; i < chunk.size(); ++i) {
      if (lines[i].empty()) {
        out.failure = fails[i];
        out.better = betters[i];
        return false;
      }
      (dirs_used[i] ? out.directions : out.proofs)++;
      f << lines[i] << "\n";
    }
    chunk.clear();
    return true;
  };
  bool ok = true;
  out.nodes = fr.for_each_survivor([&](const std::array<std::size_t, 4>& e) {
    ++out.survivors;
    chunk.push_back(e);
    return chunk.size() < kChunk || (ok = flush());
  });
  ok = ok && flush();
  if (ok) {
    f << json{{"end", out.survivors}}.dump() << "\n";
    f.flush();
    out.bytes = static_cast<std::size_t>(f.tellp());
  }
  f.close();
  if (!ok || !f || std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    if (ok) throw InputError(ErrorCode::FileNotFound, "cannot write '" + path + "'");
    return out;
  }
  out.ok = true;
  return out;
}

}  // namespace grasp::optimizer
