// A small XML 1.0 well-formedness checker for the tests (no DTD support: a document
// with a DOCTYPE is rejected). It builds a tree of elements so that tests can count
// elements by name and class. Not a validating parser.
#pragma once

#include <cctype>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace grasp::testing {

struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attrs;  // values with entities expanded
  std::vector<std::unique_ptr<XmlElement>> children;
  std::string text;  // character data directly inside, entities expanded

  bool has_class(const std::string& c) const {
    auto it = attrs.find("class");
    if (it == attrs.end()) return false;
    const std::string& v = it->second;
    std::size_t p = 0;
    while (p <= v.size()) {
      std::size_t q = v.find(' ', p);
      if (q == std::string::npos) q = v.size();
      if (v.compare(p, q - p, c) == 0 && q - p == c.size()) return true;
      p = q + 1;
    }
    return false;
  }
  // Every descendant (and this) with the element name (empty: any) and class (empty: any).
  void find(const std::string& nm, const std::string& cls, std::vector<const XmlElement*>* out) const {
    if ((nm.empty() || name == nm) && (cls.empty() || has_class(cls))) out->push_back(this);
    for (const auto& c : children) c->find(nm, cls, out);
  }
  std::size_t count(const std::string& nm, const std::string& cls) const {
    std::vector<const XmlElement*> v;
    find(nm, cls, &v);
    return v.size();
  }
};

struct XmlDoc {
  bool ok = false;
  std::string error;  // with the byte offset
  std::unique_ptr<XmlElement> root;
};

class XmlChecker {
 public:
  explicit XmlChecker(const std::string& s) : s_(s) {}

  XmlDoc parse() {
    XmlDoc d;
    try {
      if (s_.compare(0, 5, "<?xml") == 0) pi();
      misc();
      if (p_ >= s_.size() || s_[p_] != '<') fail("no root element");
      d.root = element();
      misc();
      if (p_ != s_.size()) fail("content after the root element");
      d.ok = true;
    } catch (const std::string& e) {
      d.error = e;
      d.root.reset();
    }
    return d;
  }

 private:
  const std::string& s_;
  std::size_t p_ = 0;

  [[noreturn]] void fail(const std::string& why) { throw why + " at byte " + std::to_string(p_); }
  bool at(const char* t) const { return s_.compare(p_, std::char_traits<char>::length(t), t) == 0; }
  void expect(const char* t) {
    if (!at(t)) fail(std::string("expected '") + t + "'");
    p_ += std::char_traits<char>::length(t);
  }
  static bool space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
  void skip_space() {
    while (p_ < s_.size() && space(s_[p_])) ++p_;
  }
  static bool name_start(unsigned char c) { return std::isalpha(c) || c == '_' || c == ':' || c >= 0x80; }
  static bool name_char(unsigned char c) { return name_start(c) || std::isdigit(c) || c == '-' || c == '.'; }
  std::string name() {
    if (p_ >= s_.size() || !name_start(static_cast<unsigned char>(s_[p_]))) fail("expected a name");
    std::size_t a = p_;
    while (p_ < s_.size() && name_char(static_cast<unsigned char>(s_[p_]))) ++p_;
    return s_.substr(a, p_ - a);
  }
  void check_char(unsigned char c) {
    if (c < 0x20 && c != '\t' && c != '\n' && c != '\r') fail("control character in the document");
  }
  // An entity or character reference after '&'; appends its text.
  void reference(std::string* out) {
    ++p_;
    std::size_t semi = s_.find(';', p_);
    if (semi == std::string::npos || semi - p_ > 10) fail("'&' that does not start a reference");
    std::string r = s_.substr(p_, semi - p_);
    p_ = semi + 1;
    if (r == "lt") *out += '<';
    else if (r == "gt") *out += '>';
    else if (r == "amp") *out += '&';
    else if (r == "quot") *out += '"';
    else if (r == "apos") *out += '\'';
    else if (r.size() > 1 && r[0] == '#') {
      const bool hex = r[1] == 'x';
      const std::string digits = r.substr(hex ? 2 : 1);
      if (digits.empty() || digits.find_first_not_of(hex ? "0123456789abcdefABCDEF" : "0123456789") != std::string::npos)
        fail("bad character reference &" + r + ";");
      *out += '?';
    } else
      fail("undefined entity &" + r + ";");
  }
  void comment() {
    expect("<!--");
    std::size_t e = s_.find("--", p_);
    if (e == std::string::npos) fail("unterminated comment");
    if (s_.compare(e, 3, "-->") != 0) fail("'--' inside a comment");
    p_ = e + 3;
  }
  void pi() {
    expect("<?");
    std::string target = name();
    std::size_t e = s_.find("?>", p_);
    if (e == std::string::npos) fail("unterminated processing instruction");
    if (target == "xml" && p_ != 5) fail("XML declaration not at the start");
    p_ = e + 2;
  }
  void misc() {
    for (;;) {
      skip_space();
      if (at("<!--")) comment();
      else if (at("<?")) {
        if (at("<?xml ") || at("<?xml?")) fail("XML declaration not at the start");
        pi();
      } else if (at("<!DOCTYPE")) fail("DOCTYPE is not supported by this checker");
      else return;
    }
  }
  std::unique_ptr<XmlElement> element() {
    expect("<");
    auto el = std::make_unique<XmlElement>();
    el->name = name();
    for (;;) {
      const std::size_t before = p_;
      skip_space();
      if (at("/>")) {
        p_ += 2;
        return el;
      }
      if (at(">")) {
        ++p_;
        break;
      }
      if (p_ == before) fail("expected whitespace before an attribute");
      std::string an = name();
      skip_space();
      expect("=");
      skip_space();
      if (p_ >= s_.size() || (s_[p_] != '"' && s_[p_] != '\'')) fail("attribute value not quoted");
      const char q = s_[p_++];
      std::string v;
      while (p_ < s_.size() && s_[p_] != q) {
        if (s_[p_] == '<') fail("'<' in an attribute value");
        if (s_[p_] == '&') reference(&v);
        else {
          check_char(static_cast<unsigned char>(s_[p_]));
          v += s_[p_++];
        }
      }
      if (p_ >= s_.size()) fail("unterminated attribute value");
      ++p_;
      if (!el->attrs.emplace(an, v).second) fail("attribute '" + an + "' given twice");
    }
    // Content.
    for (;;) {
      if (p_ >= s_.size()) fail("element <" + el->name + "> not closed");
      if (at("</")) {
        p_ += 2;
        std::string n = name();
        if (n != el->name) fail("</" + n + "> closes <" + el->name + ">");
        skip_space();
        expect(">");
        return el;
      }
      if (at("<!--")) comment();
      else if (at("<![CDATA[")) {
        p_ += 9;
        std::size_t e = s_.find("]]>", p_);
        if (e == std::string::npos) fail("unterminated CDATA section");
        el->text += s_.substr(p_, e - p_);
        p_ = e + 3;
      } else if (at("<?")) pi();
      else if (at("<")) el->children.push_back(element());
      else if (s_[p_] == '&') reference(&el->text);
      else {
        if (at("]]>")) fail("']]>' in character data");
        check_char(static_cast<unsigned char>(s_[p_]));
        el->text += s_[p_++];
      }
    }
  }
};

inline XmlDoc parse_xml(const std::string& s) { return XmlChecker(s).parse(); }

}  // namespace grasp::testing
