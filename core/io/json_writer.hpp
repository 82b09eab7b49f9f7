// A small ordered JSON builder for summary.json and --json output.
//
// Objects keep their keys in insertion order (a person reads summary.json
// top to bottom); setting an existing key replaces its value in place.
// Numbers are written with the shortest of %.15g/%.16g/%.17g that reads
// back to the same double, so every value round-trips bit for bit; NaN and
// +-inf have no JSON spelling and are written as null. Integers are written
// exactly. Strings are escaped per RFC 8259 (quote, backslash, control
// characters; UTF-8 passes through unchanged).
#pragma once

#include <cstdint>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace drum::io {

class Json {
 public:
  enum class Kind { Null, Bool, Integer, Number, String, Array, Object };

  Json() = default;  // null
  Json(bool b) : kind_(Kind::Bool), b_(b) {}
  Json(const char* s) : kind_(Kind::String), s_(s) {}
  Json(std::string s) : kind_(Kind::String), s_(std::move(s)) {}
  template <class T, std::enable_if_t<std::is_integral_v<T> && !std::is_same_v<T, bool>, int> = 0>
  Json(T v) : kind_(Kind::Integer), i_(static_cast<long long>(v)) {}
  template <class T, std::enable_if_t<std::is_floating_point_v<T>, int> = 0>
  Json(T v) : kind_(Kind::Number), d_(static_cast<double>(v)) {}
  template <class T>
  Json(const std::vector<T>& v) : kind_(Kind::Array) {
    for (const auto& x : v) items_.emplace_back(Json(x));
  }

  static Json object();
  static Json array();

  Kind kind() const { return kind_; }
  // Object: insert or replace `key` (keeps its position); returns *this so
  // calls chain.
  Json& set(const std::string& key, Json value);
  // Object: the value of `key`, inserted as null if absent.
  Json& operator[](const std::string& key);
  // Object: the value of `key` or nullptr.
  const Json* find(const std::string& key) const;
  // Array: appends; returns *this.
  Json& push(Json value);
  size_t size() const { return kind_ == Kind::Object ? keys_.size() : items_.size(); }

  // Text with `indent` spaces per level (0: one line).
  std::string dump(int indent = 2) const;

 private:
  void dump_to(std::string& out, int indent, int level) const;

  Kind kind_ = Kind::Null;
  bool b_ = false;
  long long i_ = 0;
  double d_ = 0;
  std::string s_;
  std::vector<std::string> keys_;  // objects: keys_[n] names items_[n]
  std::vector<Json> items_;
};

// JSON text of one number / one string (used by the CSV writer too).
std::string json_number(double v);
std::string json_string(const std::string& s);

// Shortest %.{15,16,17}g spelling of v that strtod reads back exactly.
std::string format_roundtrip(double v);

// Writes j (pretty-printed, trailing newline) to path atomically.
void write_json(const std::string& path, const Json& j);

}  // namespace drum::io
