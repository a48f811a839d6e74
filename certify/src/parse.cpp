// JSON -> Certificate (simdjson's DOM). Shape errors throw InputError(BadSyntax /
// BadNumber) naming the place, e.g. "assignments[3].proof.low: ...".
#include <algorithm>
#include <simdjson.h>

#include "certificate.hpp"
#include "grasp/error.hpp"

namespace grasp::certify {
namespace {

using E = simdjson::dom::element;

[[noreturn]] void bad(const std::string& where, const std::string& what) {
  throw InputError(ErrorCode::BadSyntax, "certificate: " + where + ": " + what);
}

bool has(E o, const char* key) { return o.is_object() && !o.get_object().at_key(key).error(); }

E member(E o, const char* key, const std::string& where) {
  if (!has(o, key)) bad(where, o.is_object() ? std::string("missing \"") + key + "\"" : "expected an object");
  return o[key].value_unsafe();
}

void rat(E j, const std::string& where, Rational& out) {  // in place: out's memory is reused
  if (!j.is_string()) bad(where, "expected a rational as a string \"p/q\"");
  try {
    parse_rational(std::string(j.get_string().value_unsafe()), where, out);
  } catch (const InputError& e) {
    throw InputError(ErrorCode::BadNumber, std::string("certificate: ") + e.what());
  }
}
Rational rat(E j, const std::string& where) { Rational q; rat(j, where, q); return q; }

std::size_t index(E j, const std::string& where) {
  if (!j.is_uint64()) bad(where, "expected a non-negative integer");
  return j.get_uint64().value_unsafe();
}

// The entries of an array (of exactly n when n > 0), in order.
std::vector<E> array(E j, std::size_t n, const std::string& where) {
  if (!j.is_array() || (n && j.get_array().value_unsafe().size() != n))
    bad(where, n ? "expected an array of " + std::to_string(n) : "expected an array");
  std::vector<E> out;
  out.reserve(n);
  for (E x : simdjson::dom::array(j)) out.push_back(x);
  return out;
}

void node(E j, Node* out, const std::string& where, int depth) {
  if (depth > kMaxDepth) bad(where, "proof tree deeper than " + std::to_string(kMaxDepth));
  if (!j.is_object()) bad(where, "expected a proof node (object)");
  const int kinds = int(has(j, "split")) + int(has(j, "mu")) + int(has(j, "lambda"));
  if (kinds != 1) bad(where, "a node has exactly one of \"split\", \"mu\", \"lambda\"");
  out->split = has(j, "split"), out->mw_leaf = has(j, "mu"), out->lambda.clear();  // (*out may be reused)
  if (out->split) {
    const E s = member(j, "split", where);
    out->finger = index(member(s, "finger", where + ".split"), where + ".split.finger");
    rat(member(s, "at", where + ".split"), where + ".split.at", out->at);
    out->low = std::make_unique<Node>(), out->high = std::make_unique<Node>();
    node(member(j, "low", where), out->low.get(), where + ".low", depth + 1);
    node(member(j, "high", where), out->high.get(), where + ".high", depth + 1);
  } else if (out->mw_leaf) {
    const std::vector<E> mu = array(member(j, "mu", where), 4, where + ".mu"), v = array(member(j, "v", where), 4, where + ".v");
    for (int i = 0; i < 4; ++i) {
      const std::string w = "[" + std::to_string(i) + "]", wv = where + ".v" + w;
      rat(mu[i], where + ".mu" + w, out->mu[i]);
      const std::vector<E> vi = array(v[i], 3, wv);
      for (int x = 0; x < 3; ++x) rat(vi[x], wv, out->v[i][x]);
    }
  } else {
    const std::vector<E> lam = array(member(j, "lambda", where), 0, where + ".lambda");
    for (std::size_t t = 0; t < lam.size(); ++t) {
      const std::string w = where + ".lambda[" + std::to_string(t) + "]";
      out->lambda.push_back({index(member(lam[t], "facet", w), w + ".facet"),
                             index(member(lam[t], "vertex", w), w + ".vertex"),
                             rat(member(lam[t], "weight", w), w + ".weight")});
    }
  }
}

// Strict JSON: a key twice in one object is malformed (simdjson keeps both).
void no_duplicate_keys(E j, const char* what) {
  std::vector<std::string_view> keys;
  if (j.is_array()) for (E x : simdjson::dom::array(j)) no_duplicate_keys(x, what);
  if (j.is_object()) for (const auto& kv : simdjson::dom::object(j)) keys.push_back(kv.key), no_duplicate_keys(kv.value, what);
  std::sort(keys.begin(), keys.end());
  if (const auto t = std::adjacent_find(keys.begin(), keys.end()); t != keys.end()) bad(what, "duplicate key \"" + echo(std::string(*t)) + "\"");
}

// Nesting deeper than kMaxJsonDepth (a proof tree of kMaxDepth levels needs 2 per
// level) is malformed. The element lives until p's next parse.
constexpr int kMaxJsonDepth = 2 * kMaxDepth + 16;
E parse_json(simdjson::dom::parser& p, const std::string& text, const char* what) {
  if (p.max_depth() != kMaxJsonDepth && p.allocate(4096, kMaxJsonDepth)) throw std::bad_alloc();
  E j;
  const auto err = p.parse(text).get(j);
  if (err == simdjson::DEPTH_ERROR) bad(what, "nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
  if (err) throw InputError(ErrorCode::BadSyntax, std::string(what) + " is not JSON: " + simdjson::error_message(err));
  no_duplicate_keys(j, what);
  return j;
}
thread_local simdjson::dom::parser line_parser;  // records and tree lines: one per thread, reused

void direction(E j, const std::string& where, Direction& out) {
  const std::vector<E> d = array(j, 3, where);
  for (int x = 0; x < 3; ++x) rat(d[x], where, out[x]);
}

}  // namespace

bool is_json(const std::string& text) { simdjson::dom::parser p; return !p.parse(text).error(); }

bool parse_certificate(const std::string& text, Certificate* c, std::string* format) {
  simdjson::dom::parser parser;
  const E root = parse_json(parser, text, "certificate");
  if (!root.is_object()) bad("top level", "expected an object");
  const E f = member(root, "format", "top level");
  *format = f.is_string() ? std::string(f.get_string().value_unsafe()) : simdjson::minify(f);
  c->format = *format == kFormat1 ? 1 : (*format == kFormat2 ? 2 : (*format == kFormat3 ? 3 : 0));
  if (!c->format) return false;

  const std::vector<E> vs = array(member(root, "vertices", "top level"), 0, "vertices");
  for (std::size_t i = 0; i < vs.size(); ++i) {
    const std::string w = "vertices[" + std::to_string(i) + "]";
    const std::vector<E> xy = array(vs[i], 2, w);
    c->vertices.push_back({rat(xy[0], w), rat(xy[1], w)});
  }
  const E m = member(root, "metric", "top level");
  if (!m.is_string()) bad("metric", "expected a string");
  c->metric = std::string(m.get_string().value_unsafe());
  const std::vector<E> fs = array(member(root, "fingers", "top level"), 0, "fingers");
  for (std::size_t i = 0; i < fs.size(); ++i) {
    const std::string w = "fingers[" + std::to_string(i) + "]";
    c->fingers.push_back({index(member(fs[i], "edge", w), w + ".edge"), rat(member(fs[i], "s", w), w + ".s")});
  }
  const E q = member(root, "quality", "top level");
  c->lo = rat(member(q, "lo", "quality"), "quality.lo");
  c->hi = rat(member(q, "hi", "quality"), "quality.hi");
  c->epsilon = rat(member(root, "epsilon", "top level"), "epsilon");
  if (has(root, "algebraic")) {
    const E al = member(root, "algebraic", "top level");
    c->algebraic = true;
    for (E p : array(member(al, "polynomial", "algebraic"), 0, "algebraic.polynomial")) c->poly.push_back(rat(p, "algebraic.polynomial"));
    const std::vector<E> iv = array(member(al, "isolating_interval", "algebraic"), 2, "algebraic.isolating_interval");
    c->iso_lo = rat(iv[0], "algebraic.isolating_interval");
    c->iso_hi = rat(iv[1], "algebraic.isolating_interval");
  }
  if (c->format == 3) c->mu = rat(member(root, "friction", "top level"), "friction");
  if (c->format == 3) return true;
  if (c->format == 2) {
    const std::vector<E> ds = array(member(root, "directions", "top level"), 0, "directions");
    for (std::size_t i = 0; i < ds.size(); ++i) direction(ds[i], "directions[" + std::to_string(i) + "]", c->directions.emplace_back());
    return true;
  }
  const std::vector<E> as = array(member(root, "assignments", "top level"), 0, "assignments");
  c->assignments.resize(as.size());
  for (std::size_t t = 0; t < as.size(); ++t) {
    const std::string w = "assignments[" + std::to_string(t) + "]";
    Listed& l = c->assignments[t];
    const std::vector<E> e = array(member(as[t], "edges", w), 4, w + ".edges");
    for (int j = 0; j < 4; ++j) l.edges[j] = index(e[j], w + ".edges");
    const E p = member(as[t], "pattern", w);
    if (!p.is_string() || (p.get_string().value_unsafe() != "+" && p.get_string().value_unsafe() != "-")) bad(w + ".pattern", "expected \"+\" or \"-\"");
    l.sigma = p.get_string().value_unsafe() == "+" ? 1 : -1;
    node(member(as[t], "proof", w), &l.proof, w + ".proof", 0);
  }
  return true;
}

void parse_record(const std::string& line, const std::string& where, Record* r) {
  simdjson::dom::parser own;  // a line past 64 KB gets a parser of its own, freed here: the thread's keeps little memory
  const E j = parse_json(line.size() > (1u << 16) ? own : line_parser, line, where.c_str());
  const std::vector<E> e = array(member(j, "edges", where), 4, where + ".edges");
  for (int k = 0; k < 4; ++k) r->edges[k] = index(e[k], where + ".edges");
  if ((r->direction = has(j, "direction"))) {  // (*r may be reused)
    direction(member(j, "direction", where), where + ".direction", r->d);
    r->vertex = has(j, "vertex") ? long(index(member(j, "vertex", where), where + ".vertex")) : -1;
    return;
  }
  const E p = member(j, "proofs", where);
  node(member(p, "+", where + ".proofs"), &r->proof[0], where + ".proofs.+", 0);
  node(member(p, "-", where + ".proofs"), &r->proof[1], where + ".proofs.-", 0);
}

void parse_tree_line(const std::string& line, const std::string& where, TreeLine* t) {
  const E j = parse_json(line_parser, line, where.c_str());
  if ((t->split = has(j, "split"))) {
    t->finger = index(member(j, "split", where), where + ".split");
    rat(member(j, "at", where), where + ".at", t->at);
  } else {
    direction(member(j, "direction", where), where + ".direction", t->d);
  }
}

long parse_end(const std::string& line) {
  if (line.find("\"end\"") == std::string::npos) return -1;  // a record: no key "end"
  E j;
  if (line_parser.parse(line).get(j) || !j.is_object() || j.get_object().value_unsafe().size() != 1 || !j["end"].is_uint64()) return -1;
  return long(j["end"].get_uint64().value_unsafe());
}

}  // namespace grasp::certify
