// Reading back the JSON files our own writer makes (summary.json of a run,
// the sweep's records): RFC 8259 text parsed into a flat, ordered list of
// scalars. Nested objects are flattened with dotted keys ("poisson" {
// "iterations_mean" } -> "poisson.iterations_mean"); arrays are parsed and
// skipped (summary.json's cells [nx, ny, nz] is not a table column). Order
// is the file's, so sweep.csv lists figures as summary.json does.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace drum::sweep {

struct FlatValue {
  enum class Kind { Null, Bool, Number, String } kind = Kind::Null;
  double number = 0;
  bool boolean = false;
  std::string text;
};

struct FlatJson {
  std::vector<std::pair<std::string, FlatValue>> items;
  const FlatValue* find(const std::string& key) const;
  std::optional<double> number(const std::string& key) const;
  std::optional<std::string> text(const std::string& key) const;
};

// Throws std::runtime_error (one line with the byte offset) on malformed
// text, e.g. a file cut short; the top level must be an object.
FlatJson parse_flat_json(const std::string& text);

}  // namespace drum::sweep
