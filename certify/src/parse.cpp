// JSON -> Certificate. Shape errors throw InputError(BadSyntax / BadNumber) naming
// the place, e.g. "assignments[3].proof.low: ...".
#include <nlohmann/json.hpp>
#include <set>

#include "certificate.hpp"
#include "grasp/error.hpp"

namespace grasp::certify {
namespace {

using json = nlohmann::json;

[[noreturn]] void bad(const std::string& where, const std::string& what) {
  throw InputError(ErrorCode::BadSyntax, "certificate: " + where + ": " + what);
}

const json& member(const json& o, const char* key, const std::string& where) {
  if (!o.is_object()) bad(where, "expected an object");
  auto it = o.find(key);
  if (it == o.end()) bad(where, std::string("missing \"") + key + "\"");
  return *it;
}

Rational rat(const json& j, const std::string& where) {
  if (!j.is_string()) bad(where, "expected a rational as a string \"p/q\"");
  try {
    return parse_rational(j.get_ref<const std::string&>(), where);
  } catch (const InputError& e) {
    throw InputError(ErrorCode::BadNumber, std::string("certificate: ") + e.what());
  }
}

std::size_t index(const json& j, const std::string& where) {
  if (!j.is_number_unsigned()) bad(where, "expected a non-negative integer");
  return j.get<std::size_t>();
}

const json& array(const json& j, std::size_t n, const std::string& where) {
  if (!j.is_array() || (n && j.size() != n))
    bad(where, n ? "expected an array of " + std::to_string(n) : "expected an array");
  return j;
}

void node(const json& j, Node* out, const std::string& where, int depth) {
  if (depth > kMaxDepth) bad(where, "proof tree deeper than " + std::to_string(kMaxDepth));
  if (!j.is_object()) bad(where, "expected a proof node (object)");
  const int kinds = int(j.contains("split")) + int(j.contains("mu")) + int(j.contains("lambda"));
  if (kinds != 1) bad(where, "a node has exactly one of \"split\", \"mu\", \"lambda\"");
  if (j.contains("split")) {
    const json& s = member(j, "split", where);
    out->split = true;
    out->finger = index(member(s, "finger", where + ".split"), where + ".split.finger");
    out->at = rat(member(s, "at", where + ".split"), where + ".split.at");
    out->low = std::make_unique<Node>();
    out->high = std::make_unique<Node>();
    node(member(j, "low", where), out->low.get(), where + ".low", depth + 1);
    node(member(j, "high", where), out->high.get(), where + ".high", depth + 1);
  } else if (j.contains("mu")) {
    out->mw_leaf = true;
    const json& mu = array(member(j, "mu", where), 4, where + ".mu");
    const json& v = array(member(j, "v", where), 4, where + ".v");
    for (int i = 0; i < 4; ++i) {
      const std::string w = "[" + std::to_string(i) + "]";
      out->mu[i] = rat(mu[i], where + ".mu" + w);
      array(v[i], 3, where + ".v" + w);
      for (int x = 0; x < 3; ++x) out->v[i][x] = rat(v[i][x], where + ".v" + w);
    }
  } else {
    const json& lam = array(member(j, "lambda", where), 0, where + ".lambda");
    for (std::size_t t = 0; t < lam.size(); ++t) {
      const std::string w = where + ".lambda[" + std::to_string(t) + "]";
      out->lambda.push_back({index(member(lam[t], "facet", w), w + ".facet"),
                             index(member(lam[t], "vertex", w), w + ".vertex"),
                             rat(member(lam[t], "weight", w), w + ".weight")});
    }
  }
}

// Strict JSON: a key twice in one object, or nesting deeper than kMaxJsonDepth (a
// proof tree of kMaxDepth levels needs 2 per level), is malformed.
constexpr int kMaxJsonDepth = 2 * kMaxDepth + 16;
json parse_json(const std::string& text, const char* what) {
  std::vector<std::set<std::string>> keys;  // per open object
  const json::parser_callback_t cb = [&](int depth, json::parse_event_t ev, json& j) {
    if (depth > kMaxJsonDepth) bad(what, "nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    if (ev == json::parse_event_t::object_start) keys.emplace_back();
    if (ev == json::parse_event_t::object_end) keys.pop_back();
    if (ev == json::parse_event_t::key && !keys.back().insert(j.get<std::string>()).second)
      bad(what, "duplicate key \"" + echo(j.get<std::string>()) + "\"");
    return true;
  };
  try {
    return json::parse(text, cb);
  } catch (const json::exception& e) {
    throw InputError(ErrorCode::BadSyntax, std::string(what) + " is not JSON: " + e.what());
  }
}

Direction direction(const json& j, const std::string& where) {
  array(j, 3, where);
  return {rat(j[0], where), rat(j[1], where), rat(j[2], where)};
}

}  // namespace

bool parse_certificate(const std::string& text, Certificate* c, std::string* format) {
  const json root = parse_json(text, "certificate");
  if (!root.is_object()) bad("top level", "expected an object");
  const json& f = member(root, "format", "top level");
  *format = f.is_string() ? f.get<std::string>() : f.dump();
  c->format = *format == kFormat1 ? 1 : (*format == kFormat2 ? 2 : (*format == kFormat3 ? 3 : 0));
  if (!c->format) return false;

  const json& vs = array(member(root, "vertices", "top level"), 0, "vertices");
  for (std::size_t i = 0; i < vs.size(); ++i) {
    const std::string w = "vertices[" + std::to_string(i) + "]";
    array(vs[i], 2, w);
    c->vertices.push_back({rat(vs[i][0], w), rat(vs[i][1], w)});
  }
  const json& m = member(root, "metric", "top level");
  if (!m.is_string()) bad("metric", "expected a string");
  c->metric = m.get<std::string>();
  const json& fs = array(member(root, "fingers", "top level"), 0, "fingers");
  for (std::size_t i = 0; i < fs.size(); ++i) {
    const std::string w = "fingers[" + std::to_string(i) + "]";
    c->fingers.push_back({index(member(fs[i], "edge", w), w + ".edge"), rat(member(fs[i], "s", w), w + ".s")});
  }
  const json& q = member(root, "quality", "top level");
  c->lo = rat(member(q, "lo", "quality"), "quality.lo");
  c->hi = rat(member(q, "hi", "quality"), "quality.hi");
  c->epsilon = rat(member(root, "epsilon", "top level"), "epsilon");
  if (root.contains("algebraic")) {
    const json& al = root["algebraic"];
    c->algebraic = true;
    const json& pc = array(member(al, "polynomial", "algebraic"), 0, "algebraic.polynomial");
    for (std::size_t i = 0; i < pc.size(); ++i) c->poly.push_back(rat(pc[i], "algebraic.polynomial"));
    const json& iv = array(member(al, "isolating_interval", "algebraic"), 2, "algebraic.isolating_interval");
    c->iso_lo = rat(iv[0], "algebraic.isolating_interval");
    c->iso_hi = rat(iv[1], "algebraic.isolating_interval");
  }
  if (c->format == 3) c->mu = rat(member(root, "friction", "top level"), "friction");
  if (c->format == 3) return true;
  if (c->format == 2) {
    const json& ds = array(member(root, "directions", "top level"), 0, "directions");
    for (std::size_t i = 0; i < ds.size(); ++i) c->directions.push_back(direction(ds[i], "directions[" + std::to_string(i) + "]"));
    return true;
  }
  const json& as = array(member(root, "assignments", "top level"), 0, "assignments");
  c->assignments.resize(as.size());
  for (std::size_t t = 0; t < as.size(); ++t) {
    const std::string w = "assignments[" + std::to_string(t) + "]";
    Listed& l = c->assignments[t];
    const json& e = array(member(as[t], "edges", w), 4, w + ".edges");
    for (int j = 0; j < 4; ++j) l.edges[j] = index(e[j], w + ".edges");
    const json& p = member(as[t], "pattern", w);
    if (p != "+" && p != "-") bad(w + ".pattern", "expected \"+\" or \"-\"");
    l.sigma = p == "+" ? 1 : -1;
    node(member(as[t], "proof", w), &l.proof, w + ".proof", 0);
  }
  return true;
}

void parse_record(const std::string& line, const std::string& where, Record* r) {
  const json j = parse_json(line, where.c_str());
  const json& e = array(member(j, "edges", where), 4, where + ".edges");
  for (int k = 0; k < 4; ++k) r->edges[k] = index(e[k], where + ".edges");
  if (j.contains("direction")) {
    r->direction = true;
    r->d = direction(j["direction"], where + ".direction");
    if (j.contains("vertex")) r->vertex = long(index(j["vertex"], where + ".vertex"));
    return;
  }
  const json& p = member(j, "proofs", where);
  node(member(p, "+", where + ".proofs"), &r->proof[0], where + ".proofs.+", 0);
  node(member(p, "-", where + ".proofs"), &r->proof[1], where + ".proofs.-", 0);
}

void parse_tree_line(const std::string& line, const std::string& where, TreeLine* t) {
  const json j = parse_json(line, where.c_str());
  if ((t->split = j.contains("split"))) {
    t->finger = index(j["split"], where + ".split");
    t->at = rat(member(j, "at", where), where + ".at");
  } else {
    t->d = direction(member(j, "direction", where), where + ".direction");
  }
}

long parse_end(const std::string& line) {
  if (line.find("\"end\"") == std::string::npos) return -1;  // a record: no key "end"
  const json j = json::parse(line, nullptr, false);
  if (!j.is_object() || j.size() != 1 || !j.contains("end") || !j["end"].is_number_unsigned()) return -1;
  return j["end"].get<long>();
}

}  // namespace grasp::certify
