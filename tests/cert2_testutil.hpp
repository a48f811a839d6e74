// Format-2 certificates read and checked by the tests with their own code (namespace
// cert2): the JSON lines, direction records re-verified in MPFI, and coverage recomputed
// per canonical assignment (every one either has a record or is refuted by a table
// direction, tested here in doubles with a margin) instead of the checker's traversal.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "grasp/assignment.hpp"
#include "grasp/polygon.hpp"

namespace cert2 {

using json = nlohmann::json;
using Edges = std::array<std::size_t, 4>;

inline grasp::Rational q(const json& j) { return grasp::parse_rational(j.get<std::string>()); }

struct File {
  json header;
  std::vector<json> records;
  json end;
};

inline File read(const std::string& path) {
  File f;
  std::ifstream in(path);
  std::string line;
  std::vector<json> all;
  while (std::getline(in, line))
    if (!line.empty()) all.push_back(json::parse(line));
  EXPECT_GE(all.size(), 2u);
  if (all.size() < 2) return f;
  f.header = all.front();
  f.end = all.back();
  f.records.assign(all.begin() + 1, all.end() - 1);
  return f;
}

// The index of the first record (line after the header) with `key`.
inline std::size_t first_with(const File& f, const char* key) {
  for (std::size_t i = 0; i < f.records.size(); ++i)
    if (f.records[i].contains(key)) return i;
  ADD_FAILURE() << "no record with " << key;
  return 0;
}

inline void write(const std::string& path, const File& f) {
  std::ofstream out(path);
  out << f.header.dump() << "\n";
  for (const auto& r : f.records) out << r.dump() << "\n";
  out << f.end.dump() << "\n";
}

// d . w(e, t) as an enclosure, w = (N / L, M / (L rho)), M = m0 + t L^2.
inline grasp::Interval dw(const grasp::Polygon& P, const std::array<grasp::Rational, 3>& d, std::size_t e, int t,
                          unsigned long prec) {
  const grasp::Edge& E = P.edge(e);
  const grasp::Interval L = P.length(e, prec);
  const grasp::Rational M = t ? grasp::Rational(E.m0 + E.len2) : E.m0;
  return (grasp::Interval(grasp::Rational(d[0] * E.nx + d[1] * E.ny), prec) +
          grasp::Interval(d[2], prec) * grasp::Interval(M, prec) / P.rho(prec)) /
         L;
}

// A direction record verified in MPFI at 256 bits: every end of the four edges below
// the level (M_w: d . w < k with d . d >= 1; M_f: d . w < -k d . w_v).
inline bool direction_refutes(const grasp::Polygon& P, bool mw, const grasp::Rational& k, const json& rec) {
  const std::array<grasp::Rational, 3> d{q(rec["direction"][0]), q(rec["direction"][1]), q(rec["direction"][2])};
  grasp::Interval thr(k, 256);
  if (mw) {
    if (d[0] * d[0] + d[1] * d[1] + d[2] * d[2] < 1 || rec.contains("vertex")) return false;
  } else {
    const std::size_t v = rec["vertex"].get<std::size_t>();
    if (v >= 2 * P.size()) return false;
    thr = -grasp::Interval(k, 256) * dw(P, d, v / 2, int(v % 2), 256);
  }
  for (int j = 0; j < 4; ++j)
    for (int t = 0; t < 2; ++t)
      if (!(dw(P, d, rec["edges"][j].get<std::size_t>(), t, 256) - thr).negative()) return false;
  return true;
}

// Does some direction of the table refute level k on these edges? (doubles, with a
// relative margin of 1e-9: a "yes" is safe, a "no" may be a near miss)
inline bool table_refutes(const grasp::Polygon& P, bool mw, const json& table, const Edges& e, double k) {
  auto w = [&](std::size_t j, int t) {
    const grasp::Edge& E = P.edge(j);
    const double M = grasp::to_double(E.m0) + t * grasp::to_double(E.len2);
    return std::array<double, 3>{E.unx, E.uny, M / (E.L * P.rho_double())};
  };
  for (const auto& dj : table) {
    const double d[3] = {grasp::to_double(q(dj[0])), grasp::to_double(q(dj[1])), grasp::to_double(q(dj[2]))};
    double thr = k;
    if (!mw) {  // the best adversary for this direction
      thr = -1e300;
      for (std::size_t v = 0; v < 2 * P.size(); ++v) {
        const auto x = w(v / 2, int(v % 2));
        thr = std::max(thr, -k * (d[0] * x[0] + d[1] * x[1] + d[2] * x[2]));
      }
    }
    bool all = true;
    for (int j = 0; j < 4 && all; ++j)
      for (int t = 0; t < 2 && all; ++t) {
        const auto x = w(e[j], t);
        all = d[0] * x[0] + d[1] * x[1] + d[2] * x[2] < thr - 1e-9 * std::fabs(thr);
      }
    if (all) return true;
  }
  return false;
}

// "" when every canonical assignment has exactly one record or is refuted by the
// table; check(rec) verifies one record (returns "" or why not).
template <class Check>
std::string coverage(const grasp::Polygon& P, bool mw, const File& f, Check check) {
  const double k = grasp::to_double(q(f.header["quality"]["hi"]) + q(f.header["epsilon"]));
  std::map<Edges, const json*> rec;
  for (const auto& r : f.records) {
    Edges e;
    for (int j = 0; j < 4; ++j) e[j] = r["edges"][j].get<std::size_t>();
    if (!rec.emplace(e, &r).second) return "two records for one assignment";
  }
  if (f.end.value("end", -1L) != long(f.records.size())) return "end line";
  std::string why;
  grasp::for_each_assignment(P.size(), [&](const grasp::Assignment& a) {
    if (!why.empty()) return;
    auto it = rec.find(a.edges);
    if (it == rec.end()) {
      if (!table_refutes(P, mw, f.header["directions"], a.edges, k)) why = "an assignment neither recorded nor refuted";
      return;
    }
    why = check(*it->second);
    rec.erase(it);
  });
  if (why.empty() && !rec.empty()) why = "a record for a non-canonical assignment";
  return why;
}

}  // namespace cert2
