// JSON -> Certificate (simdjson's DOM). Shape errors throw InputError(BadSyntax /
// BadNumber) naming the place, e.g. "assignments[3].proof.low: ...".
#include <algorithm>
#include <cstring>
#include <simdjson.h>

#include "certificate.hpp"
#include "grasp/error.hpp"

namespace grasp::certify {
namespace {

using E = simdjson::dom::element;

// A place in the JSON, e.g. "record 3.proofs.+.low.mu[2]" (up's name, key, then "[i]" if
// i >= 0), spelled out only for an error: records parse without building names.
struct Where {
  const Where* up; const char* key; long i;
  Where(const char* k, long ix = -1) : up(nullptr), key(k), i(ix) {}
  Where(const Where& u, const char* k, long ix = -1) : up(&u), key(k), i(ix) {}
  std::string str() const { return (up ? up->str() : "") + key + (i < 0 ? "" : "[" + std::to_string(i) + "]"); }
};

[[noreturn]] void bad(const Where& where, const std::string& what) {
  throw InputError(ErrorCode::BadSyntax, "certificate: " + where.str() + ": " + what);
}

bool has(E o, const char* key) { return o.is_object() && !o.get_object().at_key(key).error(); }

E member(E o, const char* key, const Where& where) {
  if (!has(o, key)) bad(where, o.is_object() ? std::string("missing \"") + key + "\"" : "expected an object");
  return o[key].value_unsafe();
}

void rat(E j, const Where& where, Rational& out) {  // in place: out's memory is reused
  if (!j.is_string()) bad(where, "expected a rational as a string \"p/q\"");
  const std::string_view s = j.get_string().value_unsafe();
  if (const char* why = read_rational(s, out)) throw_bad_number(s, where.str(), why, "certificate: ");  // (parse_rational's message)
}
Rational rat(E j, const Where& where) { Rational q; rat(j, where, q); return q; }

std::size_t index(E j, const Where& where) {
  if (!j.is_uint64()) bad(where, "expected a non-negative integer");
  return j.get_uint64().value_unsafe();
}

simdjson::dom::array list(E j, const Where& where) {  // an array of any length
  if (!j.is_array()) bad(where, "expected an array");
  return j.get_array().value_unsafe();
}
template <std::size_t N>
std::array<E, N> entries(E j, const Where& where) {  // the entries of an array of exactly N
  if (!j.is_array() || j.get_array().value_unsafe().size() != N) bad(where, "expected an array of " + std::to_string(N));
  std::array<E, N> out;
  std::size_t i = 0;
  for (E x : simdjson::dom::array(j)) out[i++] = x;
  return out;
}

void direction(E j, const Where& where, Direction& out) {  // also a leaf's v[i]
  const std::array<E, 3> d = entries<3>(j, where);
  for (int x = 0; x < 3; ++x) rat(d[x], where, out[x]);
}

void node(E j, Node* out, const Where& where, int depth) {
  if (depth > kMaxDepth) bad(where, "proof tree deeper than " + std::to_string(kMaxDepth));
  if (!j.is_object()) bad(where, "expected a proof node (object)");
  out->split = has(j, "split"), out->mw_leaf = has(j, "mu"), out->lambda.clear();  // (*out may be reused, its children too)
  if (int(out->split) + int(out->mw_leaf) + int(has(j, "lambda")) != 1) bad(where, "a node has exactly one of \"split\", \"mu\", \"lambda\"");
  if (out->split) {
    const E s = member(j, "split", where);
    const Where ws(where, ".split");
    out->finger = index(member(s, "finger", ws), Where(ws, ".finger"));
    rat(member(s, "at", ws), Where(ws, ".at"), out->at);
    if (!out->low) out->low = std::make_unique<Node>(), out->high = std::make_unique<Node>();
    node(member(j, "low", where), out->low.get(), Where(where, ".low"), depth + 1);
    node(member(j, "high", where), out->high.get(), Where(where, ".high"), depth + 1);
  } else if (out->mw_leaf) {
    const Where wm(where, ".mu"), wv(where, ".v");
    const std::array<E, 4> mu = entries<4>(member(j, "mu", where), wm), v = entries<4>(member(j, "v", where), wv);
    for (int i = 0; i < 4; ++i) rat(mu[i], Where(wm, "", i), out->mu[i]), direction(v[i], Where(wv, "", i), out->v[i]);
  } else {
    const Where wl(where, ".lambda");
    long t = 0;
    for (E x : list(member(j, "lambda", where), wl)) {
      const Where w(wl, "", t++);
      out->lambda.push_back({index(member(x, "facet", w), Where(w, ".facet")), index(member(x, "vertex", w), Where(w, ".vertex")),
                             rat(member(x, "weight", w), Where(w, ".weight"))});
    }
  }
}

// Strict JSON: a key twice in one object is malformed (simdjson keeps both).
void no_duplicate_keys(E j, const char* what) {
  thread_local std::vector<std::string_view> keys;  // (one object's, checked before the recursion)
  if (j.is_array()) for (E x : simdjson::dom::array(j)) if (!x.is_string()) no_duplicate_keys(x, what);
  if (!j.is_object()) return;
  if (keys.clear(), keys.capacity() > 4096) keys.shrink_to_fit();  // (a thread keeps little memory)
  for (const auto& kv : simdjson::dom::object(j)) keys.push_back(kv.key);
  std::sort(keys.begin(), keys.end());
  if (const auto t = std::adjacent_find(keys.begin(), keys.end()); t != keys.end()) bad(what, "duplicate key \"" + echo(std::string(*t)) + "\"");
  for (const auto& kv : simdjson::dom::object(j)) no_duplicate_keys(kv.value, what);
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

  long i = 0;  // (the index of the entry at hand, in each list below)
  for (E v : list(member(root, "vertices", "top level"), "vertices")) {
    const Where w("vertices", i++);
    const std::array<E, 2> xy = entries<2>(v, w);
    c->vertices.push_back({rat(xy[0], w), rat(xy[1], w)});
  }
  const E m = member(root, "metric", "top level");
  if (!m.is_string()) bad("metric", "expected a string");
  c->metric = std::string(m.get_string().value_unsafe());
  i = 0;
  for (E g : list(member(root, "fingers", "top level"), "fingers")) {
    const Where w("fingers", i++);
    c->fingers.push_back({index(member(g, "edge", w), Where(w, ".edge")), rat(member(g, "s", w), Where(w, ".s"))});
  }
  const E q = member(root, "quality", "top level");
  c->lo = rat(member(q, "lo", "quality"), "quality.lo");
  c->hi = rat(member(q, "hi", "quality"), "quality.hi");
  c->epsilon = rat(member(root, "epsilon", "top level"), "epsilon");
  if (has(root, "algebraic")) {
    const E al = member(root, "algebraic", "top level");
    c->algebraic = true;
    for (E p : list(member(al, "polynomial", "algebraic"), "algebraic.polynomial")) c->poly.push_back(rat(p, "algebraic.polynomial"));
    const Where wi("algebraic.isolating_interval");
    const std::array<E, 2> iv = entries<2>(member(al, "isolating_interval", "algebraic"), wi);
    rat(iv[0], wi, c->iso_lo), rat(iv[1], wi, c->iso_hi);
  }
  if (c->format == 3) return rat(member(root, "friction", "top level"), "friction", c->mu), true;
  i = 0;
  if (c->format == 2) {
    for (E d : list(member(root, "directions", "top level"), "directions")) direction(d, Where("directions", i++), c->directions.emplace_back());
    return true;
  }
  for (E a : list(member(root, "assignments", "top level"), "assignments")) {
    const Where w("assignments", i++), we(w, ".edges"), wp(w, ".pattern");
    Listed& l = c->assignments.emplace_back();
    const std::array<E, 4> e = entries<4>(member(a, "edges", w), we);
    for (int j = 0; j < 4; ++j) l.edges[j] = index(e[j], we);
    const E p = member(a, "pattern", w);
    if (!p.is_string() || (p.get_string().value_unsafe() != "+" && p.get_string().value_unsafe() != "-")) bad(wp, "expected \"+\" or \"-\"");
    l.sigma = p.get_string().value_unsafe() == "+" ? 1 : -1;
    node(member(a, "proof", w), &l.proof, Where(w, ".proof"), 0);
  }
  return true;
}

void parse_record(const std::string& line, const std::string& where, Record* r) {
  simdjson::dom::parser own;  // a line past 64 KB gets a parser of its own, freed here: the thread's keeps little memory
  const E j = parse_json(line.size() > (1u << 16) ? own : line_parser, line, where.c_str());
  const Where w(where.c_str()), we(w, ".edges");
  const std::array<E, 4> e = entries<4>(member(j, "edges", w), we);
  for (int k = 0; k < 4; ++k) r->edges[k] = index(e[k], we);
  if ((r->direction = has(j, "direction"))) {  // (*r may be reused)
    direction(member(j, "direction", w), Where(w, ".direction"), r->d);
    r->vertex = has(j, "vertex") ? long(index(member(j, "vertex", w), Where(w, ".vertex"))) : -1;
    return;
  }
  const E p = member(j, "proofs", w);
  const Where wp(w, ".proofs");
  node(member(p, "+", wp), &r->proof[0], Where(wp, ".+"), 0);
  node(member(p, "-", wp), &r->proof[1], Where(wp, ".-"), 0);
}

void parse_tree_line(const std::string& line, const std::string& where, TreeLine* t) {
  const E j = parse_json(line_parser, line, where.c_str());
  const Where w(where.c_str());
  if ((t->split = has(j, "split"))) {
    t->finger = index(member(j, "split", w), Where(w, ".split"));
    rat(member(j, "at", w), Where(w, ".at"), t->at);
  } else {
    direction(member(j, "direction", w), Where(w, ".direction"), t->d);
  }
}

long parse_end(const std::string& line) {
  if (!memmem(line.data(), line.size(), "\"end\"", 5)) return -1;  // a record: no key "end"
  E j;
  if (line_parser.parse(line).get(j) || !j.is_object() || j.get_object().value_unsafe().size() != 1 || !j["end"].is_uint64()) return -1;
  return long(j["end"].get_uint64().value_unsafe());
}

}  // namespace grasp::certify
