// The parsed certificate: a typed mirror of the JSON (docs/CERTIFICATE.md). Parsing
// checks shape only (malformed -> InputError); values are judged by the checks.
#pragma once

#include <array>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "grasp/certify.hpp"
#include "grasp/number.hpp"
#include "grasp/polygon.hpp"

namespace grasp::certify {

struct Lambda { std::size_t facet, vertex; Rational weight; };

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

using Edges = std::array<std::size_t, 4>;

struct Listed {
  Edges edges;
  int sigma;  // +1 or -1
  Node proof;
};

struct Certificate {
  int format = 0;  // 1, 2 or 3 (frictional)
  std::vector<Point> vertices;
  std::string metric;
  std::vector<std::pair<std::size_t, Rational>> fingers;  // (edge, s)
  Rational lo, hi, epsilon, mu;  // mu: format 3's friction coefficient
  std::vector<Listed> assignments;  // format 1
  std::vector<Direction> directions;  // format 2: the table
  bool algebraic = false;      // optional claim: the optimum is the root of `poly` in (iso_lo, iso_hi)
  std::vector<Rational> poly;  // lowest degree first
  Rational iso_lo, iso_hi;
};

// A format-2 record: the survivor's edges and a direction (M_f: with the adversary
// vertex) or a proof tree per pattern.
struct Record {
  Edges edges;
  bool direction = false;
  Direction d;
  long vertex = -1;
  Node proof[2];  // patterns + and -
};

constexpr const char* kFormat1 = "grasp-certificate-1";
constexpr const char* kFormat2 = "grasp-certificate-2";
constexpr const char* kFormat3 = "grasp-friction-certificate-1";
constexpr int kMaxDepth = 200;  // proof trees deeper than this are rejected

bool is_json(const std::string& text);  // one JSON value (a header line: formats 2 and 3)
// A whole format-1 document, or a format-2 header line. Returns false (and sets
// *format) when the "format" member is neither format.
bool parse_certificate(const std::string& text, Certificate* c, std::string* format);
// One format-2 record line (`where` names it in errors).
void parse_record(const std::string& line, const std::string& where, Record* r);
// The end line's record count; -1 when the line is not an end line.
long parse_end(const std::string& line);

// A format-3 line: a split of finger `finger` at `at`, or a direction leaf.
struct TreeLine {
  bool split = false;
  std::size_t finger = 0;
  Rational at;
  Direction d;
};
void parse_tree_line(const std::string& line, const std::string& where, TreeLine* t);

struct Reject {  // a failed check: thrown inside the checker, caught by certify_stream
  std::string check, data;
};
[[noreturn]] inline void reject(const std::string& check, const std::string& data) { throw Reject{check, data}; }
void check_friction(std::istream& in, const Certificate& c, const Polygon& P, Result& r);  // friction.cpp

}  // namespace grasp::certify
