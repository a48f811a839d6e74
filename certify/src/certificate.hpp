// The parsed certificate: a typed mirror of the JSON (docs/CERTIFICATE.md). Parsing
// checks shape only (malformed -> InputError); values are judged by the checks.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "grasp/number.hpp"
#include "grasp/polygon.hpp"

namespace grasp::certify {

struct Lambda {
  std::size_t facet, vertex;
  Rational weight;
};

struct Node {
  bool split = false;
  std::size_t finger = 0;  // split
  Rational at;
  std::unique_ptr<Node> low, high;
  bool mw_leaf = false;                           // leaf: "mu"/"v" (M_w) or "lambda" (M_f)
  std::array<Rational, 4> mu;
  std::array<std::array<Rational, 3>, 4> v;
  std::vector<Lambda> lambda;
};

struct Listed {
  std::array<std::size_t, 4> edges;
  int sigma;  // +1 or -1
  Node proof;
};

struct Certificate {
  std::vector<Point> vertices;
  std::string metric;
  std::vector<std::pair<std::size_t, Rational>> fingers;  // (edge, s)
  Rational lo, hi, epsilon;
  std::vector<Listed> assignments;
  bool algebraic = false;      // optional claim: the optimum is the root of `poly` in (iso_lo, iso_hi)
  std::vector<Rational> poly;  // lowest degree first
  Rational iso_lo, iso_hi;
};

constexpr const char* kFormat = "grasp-certificate-1";
constexpr int kMaxDepth = 200;  // proof trees deeper than this are rejected

// Returns false (and sets *format) when the "format" member is not kFormat.
bool parse_certificate(const std::string& text, Certificate* c, std::string* format);

}  // namespace grasp::certify
