#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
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

InputError too_many_vertices() {
  return InputError(ErrorCode::TooLarge, "polygon has more than " + std::to_string(kMaxPolygonVertices) + " vertices");
}

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// Length of the longest JSON number (-?(0|[1-9][0-9]*)(.[0-9]+)?([eE][+-]?[0-9]+)?) at
// text[i], or 0 when none starts there.
std::size_t json_number_length(const std::string& t, std::size_t i) {
  std::size_t j = i;
  const std::size_t n = t.size();
  if (j < n && t[j] == '-') ++j;
  if (j < n && t[j] == '0') {
    ++j;
  } else if (j < n && is_digit(t[j])) {
    while (j < n && is_digit(t[j])) ++j;
  } else {
    return 0;
  }
  if (j + 1 < n && t[j] == '.' && is_digit(t[j + 1])) {
    j += 2;
    while (j < n && is_digit(t[j])) ++j;
  }
  if (j < n && (t[j] == 'e' || t[j] == 'E')) {
    std::size_t k = j + 1;
    if (k < n && (t[k] == '+' || t[k] == '-')) ++k;
    if (k < n && is_digit(t[k])) {
      while (k < n && is_digit(t[k])) ++k;
      j = k;
    }
  }
  return j - i;
}

// nlohmann's parser turns every number into a double first and rejects those beyond the
// double range, so bare numbers are rewritten as strings holding their lexeme before
// parsing: no number goes through a double. Only well-formed JSON numbers are quoted; any
// other character is left for the parser to reject (a malformed number such as "01" or
// "1." leaves an adjacent value or a stray character, which stays invalid JSON). The
// offsets of the inserted quotes (in the output) are recorded.
std::string quote_numbers(const std::string& t, std::vector<std::size_t>* inserted) {
  std::string out;
  out.reserve(t.size() + t.size() / 4);
  bool in_string = false;
  for (std::size_t i = 0; i < t.size();) {
    const char c = t[i];
    if (in_string) {
      out += c;
      if (c == '\\' && i + 1 < t.size()) {
        out += t[i + 1];
        i += 2;
        continue;
      }
      if (c == '"') in_string = false;
      ++i;
      continue;
    }
    if (c == '"') {
      in_string = true;
      out += c;
      ++i;
      continue;
    }
    const std::size_t len = (c == '-' || is_digit(c)) ? json_number_length(t, i) : 0;
    if (len == 0) {
      out += c;
      ++i;
      continue;
    }
    inserted->push_back(out.size());
    out += '"';
    out.append(t, i, len);
    inserted->push_back(out.size());
    out += '"';
    i += len;
  }
  return out;
}

}  // namespace

std::vector<Point> parse_vertices_text(const std::string& text) {
  std::vector<Point> v;
  std::istringstream in(text);
  std::string line;
  std::size_t lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.size() > kMaxTextLineChars)
      throw InputError(ErrorCode::TooLarge, "line " + std::to_string(lineno) + " is longer than " +
                                                std::to_string(kMaxTextLineChars) + " characters", {lineno});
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
    for (const std::string& t : tok)
      if (t.size() > kMaxNumberChars)
        throw InputError(ErrorCode::TooLarge, where + ": a number of more than " + std::to_string(kMaxNumberChars) +
                                                  " characters ('" + echo(t) + "')", {lineno});
    if (v.size() == kMaxPolygonVertices) throw too_many_vertices();
    try {
      v.push_back(Point{parse_rational(tok[0], "x"), parse_rational(tok[1], "y")});
    } catch (const InputError& e) {
      throw InputError(ErrorCode::BadNumber, where + ": " + e.what(), {lineno});
    }
  }
  return v;
}

std::vector<Point> parse_vertices_json(const std::string& text) {
  std::vector<std::size_t> inserted;
  const std::string quoted = quote_numbers(text, &inserted);
  // After quote_numbers() the document holds no bare number, so the plain parser
  // reads it exactly; an error offset is mapped back past the inserted quotes.
  nlohmann::json root;
  // A key twice in one object is an error (not "the last wins"); so is deep nesting.
  std::vector<std::set<std::string>> keys;
  const nlohmann::json::parser_callback_t strict = [&](int depth, nlohmann::json::parse_event_t ev, nlohmann::json& j) {
    using E = nlohmann::json::parse_event_t;
    if (depth > kMaxPolygonJsonDepth)
      throw InputError(ErrorCode::TooLarge, "JSON polygon nested deeper than " + std::to_string(kMaxPolygonJsonDepth) + " levels");
    if (ev == E::object_start) keys.emplace_back();
    if (ev == E::object_end) keys.pop_back();
    if (ev == E::key && !keys.back().insert(j.get<std::string>()).second)
      throw InputError(ErrorCode::BadSyntax, "JSON polygon has the key \"" + echo(j.get<std::string>()) + "\" twice");
    if (ev == E::value && j.is_string() && j.get_ref<const std::string&>().size() > kMaxNumberChars)
      throw InputError(ErrorCode::TooLarge, "JSON polygon: a value of more than " + std::to_string(kMaxNumberChars) + " characters");
    return true;
  };
  try {
    root = nlohmann::json::parse(quoted, strict);
  } catch (const nlohmann::json::parse_error& e) {
    std::size_t shift = 0;
    while (shift < inserted.size() && inserted[shift] < e.byte) ++shift;
    throw InputError(ErrorCode::BadSyntax, "invalid JSON near byte " + std::to_string(e.byte - shift));
  }
  if (!root.is_object() || !root.contains("vertices") || !root["vertices"].is_array())
    throw InputError(ErrorCode::BadSyntax, "JSON polygon must be an object with a \"vertices\" array");
  std::vector<Point> v;
  std::size_t i = 0;
  if (root["vertices"].size() > kMaxPolygonVertices) throw too_many_vertices();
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
  if (std::filesystem::is_directory(path, ec))
    throw InputError(ErrorCode::FileNotFound, "cannot read polygon file '" + echo(path) + "': it is a directory");
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(ErrorCode::FileNotFound, "cannot read polygon file '" + echo(path) + "': no such file");
  if (std::filesystem::file_size(path, ec) > kMaxPolygonFileBytes && !ec)
    throw InputError(ErrorCode::TooLarge, "polygon file '" + echo(path) + "' is larger than " +
                                              std::to_string(kMaxPolygonFileBytes >> 20) + " MB");
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(ErrorCode::FileNotFound, "cannot open polygon file '" + echo(path) + "'");
  std::ostringstream ss;
  ss << f.rdbuf();
  std::string text = ss.str();
  std::string t = trim(text);
  if (t.empty()) throw InputError(ErrorCode::EmptyInput, "polygon file '" + echo(path) + "' is empty");
  if (t[0] == '{') return parse_vertices_json(text);
  return parse_vertices_text(text);
}

Polygon load_polygon(const std::string& path) { return Polygon::from_vertices(read_vertices(path)); }

}  // namespace grasp
