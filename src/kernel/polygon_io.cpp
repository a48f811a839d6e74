#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "grasp/error.hpp"
#include "grasp/polygon.hpp"

namespace grasp {

namespace {

std::string trim(const std::string& s) {
  std::size_t a = s.find_first_not_of(" \t\r\n");
  if (a == std::string::npos) return "";
  std::size_t b = s.find_last_not_of(" \t\r\n");
  return s.substr(a, b - a + 1);
}

// SAX handler that builds a DOM in which every number is kept as its exact source
// text (a JSON string), so that decimals are read exactly.
class ExactSax {
 public:
  using json = nlohmann::json;
  json root;

  bool null() { return put(json()); }
  bool boolean(bool b) { return put(json(b)); }
  bool number_integer(json::number_integer_t v) { return put(json(std::to_string(v))); }
  bool number_unsigned(json::number_unsigned_t v) { return put(json(std::to_string(v))); }
  bool number_float(json::number_float_t, const json::string_t& s) { return put(json(s)); }
  bool string(json::string_t& s) { return put(json(s)); }
  bool binary(json::binary_t&) { return put(json()); }
  bool start_object(std::size_t) { return open(json::object()); }
  bool key(json::string_t& k) {
    key_ = k;
    return true;
  }
  bool end_object() { return close(); }
  bool start_array(std::size_t) { return open(json::array()); }
  bool end_array() { return close(); }
  bool parse_error(std::size_t pos, const std::string&, const nlohmann::detail::exception&) {
    throw InputError(ErrorCode::BadSyntax, "invalid JSON near byte " + std::to_string(pos));
  }

 private:
  std::vector<json*> stack_;
  std::vector<std::string> keys_;
  std::string key_;

  json* insert(json v) {
    if (stack_.empty()) {
      root = std::move(v);
      return &root;
    }
    json& top = *stack_.back();
    if (top.is_array()) {
      top.push_back(std::move(v));
      return &top.back();
    }
    json& slot = top[key_];
    slot = std::move(v);
    return &slot;
  }
  bool put(json v) {
    insert(std::move(v));
    return true;
  }
  bool open(json v) {
    stack_.push_back(insert(std::move(v)));
    return true;
  }
  bool close() {
    stack_.pop_back();
    return true;
  }
};

}  // namespace

std::vector<Point> parse_vertices_text(const std::string& text) {
  std::vector<Point> v;
  std::istringstream in(text);
  std::string line;
  std::size_t lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    auto hash = line.find('#');
    if (hash != std::string::npos) line = line.substr(0, hash);
    for (char& c : line)
      if (c == ',' || c == '\t' || c == '\r') c = ' ';
    std::istringstream ls(line);
    std::vector<std::string> tok;
    for (std::string t; ls >> t;) tok.push_back(t);
    if (tok.empty()) continue;
    const std::string where = "line " + std::to_string(lineno);
    if (tok.size() != 2)
      throw InputError(ErrorCode::BadSyntax,
                       where + ": expected 'x y', found " + std::to_string(tok.size()) + " fields",
                       {lineno});
    try {
      v.push_back(Point{parse_rational(tok[0], "x"), parse_rational(tok[1], "y")});
    } catch (const InputError& e) {
      throw InputError(ErrorCode::BadNumber, where + ": " + e.what(), {lineno});
    }
  }
  return v;
}

std::vector<Point> parse_vertices_json(const std::string& text) {
  ExactSax sax;
  nlohmann::json::sax_parse(text, &sax);
  const auto& root = sax.root;
  if (!root.is_object() || !root.contains("vertices") || !root["vertices"].is_array())
    throw InputError(ErrorCode::BadSyntax, "JSON polygon must be an object with a \"vertices\" array");
  std::vector<Point> v;
  std::size_t i = 0;
  for (const auto& p : root["vertices"]) {
    const std::string where = "vertices[" + std::to_string(i) + "]";
    if (!p.is_array() || p.size() != 2 || !p[0].is_string() || !p[1].is_string())
      throw InputError(ErrorCode::BadSyntax, where + ": expected [x, y] with two numbers", {i});
    try {
      v.push_back(Point{parse_rational(p[0].get<std::string>(), "x"),
                        parse_rational(p[1].get<std::string>(), "y")});
    } catch (const InputError& e) {
      throw InputError(ErrorCode::BadNumber, where + ": " + e.what(), {i});
    }
    ++i;
  }
  return v;
}

std::vector<Point> read_vertices(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(ErrorCode::FileNotFound, "cannot read polygon file '" + path + "': no such file");
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(ErrorCode::FileNotFound, "cannot open polygon file '" + path + "'");
  std::ostringstream ss;
  ss << f.rdbuf();
  std::string text = ss.str();
  std::string t = trim(text);
  if (t.empty()) throw InputError(ErrorCode::EmptyInput, "polygon file '" + path + "' is empty");
  if (t[0] == '{') return parse_vertices_json(text);
  return parse_vertices_text(text);
}

Polygon load_polygon(const std::string& path) { return Polygon::from_vertices(read_vertices(path)); }

}  // namespace grasp
