// Recursive-descent JSON reader (see flat_json.hpp).
#include "core/sweep/flat_json.hpp"

#include <cstdlib>
#include <stdexcept>

namespace drum::sweep {

namespace {

class Parser {
 public:
  explicit Parser(const std::string& s) : s_(s) {}

  FlatJson top() {
    FlatJson out;
    skip_ws();
    if (peek() != '{') fail("the top level is not an object");
    object("", out);
    skip_ws();
    if (i_ != s_.size()) fail("text after the top-level object");
    return out;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("JSON: " + what + " at byte " + std::to_string(i_));
  }
  char peek() const { return i_ < s_.size() ? s_[i_] : '\0'; }
  void skip_ws() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\n' || s_[i_] == '\r' || s_[i_] == '\t')) ++i_;
  }
  void expect(char ch) {
    skip_ws();
    if (peek() != ch) fail(std::string("expected '") + ch + "'");
    ++i_;
  }
  bool literal(const char* word) {
    const std::string w(word);
    if (s_.compare(i_, w.size(), w) != 0) return false;
    i_ += w.size();
    return true;
  }

  void object(const std::string& prefix, FlatJson& out) {
    expect('{');
    skip_ws();
    if (peek() == '}') {
      ++i_;
      return;
    }
    while (true) {
      skip_ws();
      const std::string key = string();
      expect(':');
      value(prefix.empty() ? key : prefix + "." + key, out);
      skip_ws();
      if (peek() == ',') {
        ++i_;
        continue;
      }
      expect('}');
      return;
    }
  }

  void array(FlatJson& scratch) {
    expect('[');
    skip_ws();
    if (peek() == ']') {
      ++i_;
      return;
    }
    while (true) {
      value("", scratch);
      skip_ws();
      if (peek() == ',') {
        ++i_;
        continue;
      }
      expect(']');
      return;
    }
  }

  void value(const std::string& key, FlatJson& out) {
    skip_ws();
    FlatValue v;
    const char ch = peek();
    if (ch == '{') return object(key, out);
    if (ch == '[') {
      FlatJson scratch;  // arrays are not columns
      return array(scratch);
    }
    if (ch == '"') {
      v.kind = FlatValue::Kind::String;
      v.text = string();
    } else if (literal("true")) {
      v.kind = FlatValue::Kind::Bool;
      v.boolean = true;
    } else if (literal("false")) {
      v.kind = FlatValue::Kind::Bool;
    } else if (literal("null")) {
      v.kind = FlatValue::Kind::Null;
    } else {
      v.kind = FlatValue::Kind::Number;
      v.number = number();
    }
    if (!key.empty()) out.items.emplace_back(key, v);
  }

  double number() {
    const char* begin = s_.c_str() + i_;
    char* end = nullptr;
    const double d = std::strtod(begin, &end);
    if (end == begin) fail("expected a value");
    i_ += static_cast<std::size_t>(end - begin);
    return d;
  }

  std::string string() {
    if (peek() != '"') fail("expected a string");
    ++i_;
    std::string out;
    while (true) {
      if (i_ >= s_.size()) fail("unterminated string");
      const char ch = s_[i_++];
      if (ch == '"') return out;
      if (ch != '\\') {
        out += ch;
        continue;
      }
      if (i_ >= s_.size()) fail("unterminated escape");
      const char e = s_[i_++];
      switch (e) {
        case 'n': out += '\n'; break;
        case 't': out += '\t'; break;
        case 'r': out += '\r'; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'u': out += unicode(); break;
        default: out += e;  // " \ /
      }
    }
  }

  // \uXXXX as UTF-8 (surrogate pairs are not produced by our writer).
  std::string unicode() {
    if (i_ + 4 > s_.size()) fail("short \\u escape");
    const unsigned cp = static_cast<unsigned>(std::strtoul(s_.substr(i_, 4).c_str(), nullptr, 16));
    i_ += 4;
    std::string out;
    if (cp < 0x80) {
      out += char(cp);
    } else if (cp < 0x800) {
      out += char(0xC0 | (cp >> 6));
      out += char(0x80 | (cp & 0x3F));
    } else {
      out += char(0xE0 | (cp >> 12));
      out += char(0x80 | ((cp >> 6) & 0x3F));
      out += char(0x80 | (cp & 0x3F));
    }
    return out;
  }

  const std::string& s_;
  std::size_t i_ = 0;
};

}  // namespace

const FlatValue* FlatJson::find(const std::string& key) const {
  for (const auto& [k, v] : items)
    if (k == key) return &v;
  return nullptr;
}

std::optional<double> FlatJson::number(const std::string& key) const {
  const FlatValue* v = find(key);
  if (!v || v->kind != FlatValue::Kind::Number) return std::nullopt;
  return v->number;
}

std::optional<std::string> FlatJson::text(const std::string& key) const {
  const FlatValue* v = find(key);
  if (!v || v->kind != FlatValue::Kind::String) return std::nullopt;
  return v->text;
}

FlatJson parse_flat_json(const std::string& text) { return Parser(text).top(); }

}  // namespace drum::sweep
