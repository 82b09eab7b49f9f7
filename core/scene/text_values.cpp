// Strict text to value conversions (see text_values.hpp).
#include "core/scene/text_values.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "core/scene/input_error.hpp"

namespace drum {

namespace {

std::string trimmed(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

}  // namespace

Real parse_real_text(const std::string& text, const std::string& what) {
  const std::string t = trimmed(text);
  if (t.empty()) throw InputError(what + " = '" + text + "': empty, a number is needed");
  char* end = nullptr;
  errno = 0;
  const double x = std::strtod(t.c_str(), &end);
  if (end == t.c_str() || *end != '\0')
    throw InputError(what + " = '" + text + "': not a number");
  if (!std::isfinite(x)) throw InputError(what + " = " + t + ": must be a finite number");
  if (errno == ERANGE && std::fabs(x) > 1.0)
    throw InputError(what + " = " + t + ": out of the range of a double");
  return x;
}

long long parse_integer_text(const std::string& text, const std::string& what) {
  const std::string t = trimmed(text);
  if (t.empty()) throw InputError(what + " = '" + text + "': empty, an integer is needed");
  char* end = nullptr;
  errno = 0;
  const long long n = std::strtoll(t.c_str(), &end, 10);
  if (end == t.c_str() || *end != '\0')
    throw InputError(what + " = '" + text + "': must be an integer");
  if (errno == ERANGE) throw InputError(what + " = " + t + ": integer out of range");
  return n;
}

bool parse_bool_text(const std::string& text, const std::string& what) {
  const std::string t = trimmed(text);
  if (t == "true") return true;
  if (t == "false") return false;
  throw InputError(what + " = '" + text + "': must be true or false");
}

std::string format_real(Real x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[40];
  // Shortest of %.15g .. %.17g that reads back exactly.
  for (int prec = 15; prec <= 17; ++prec) {
    std::snprintf(buf, sizeof buf, "%.*g", prec, x);
    if (std::strtod(buf, nullptr) == x) break;
  }
  std::string s = buf;
  if (s.find_first_of(".eE") == std::string::npos) s += ".0";  // a TOML float, not an integer
  return s;
}

}  // namespace drum
