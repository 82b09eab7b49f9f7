// LIST parsing (see list_parser.hpp). A range's end points are exact (the
// last value is b itself, not a + (n-1) step with its round-off), so a sweep
// over 0.2:16:8 really contains 16; inner values are rounded to 15
// significant digits, so 0.2:0.4:3 gives 0.3, not 0.30000000000000004 (the
// value names the sweep's case folder, omega0.3_fill...).
#include "core/cli/list_parser.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/scene/input_error.hpp"
#include "core/scene/text_values.hpp"

namespace drum {

namespace {

constexpr int kMaxListValues = 10000;

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::string::size_type start = 0;
  while (true) {
    const auto pos = s.find(sep, start);
    parts.push_back(s.substr(start, pos == std::string::npos ? std::string::npos : pos - start));
    if (pos == std::string::npos) return parts;
    start = pos + 1;
  }
}

Real round_digits(Real x, int digits) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, double(x));
  return Real(std::strtod(buf, nullptr));
}

std::vector<Real> parse_range(const std::vector<std::string>& f, const std::string& text,
                              const std::string& what) {
  const std::string ctx = what + " " + text;
  if (f.size() != 3 && f.size() != 4)
    throw InputError(ctx + ": a range is A:B:N or A:B:N:log");
  const bool log = f.size() == 4;
  if (log && f[3] != "log") throw InputError(ctx + ": the 4th field of a range must be 'log', not '" + f[3] + "'");
  const Real a = parse_real_text(f[0], ctx + " start");
  const Real b = parse_real_text(f[1], ctx + " end");
  const long long n = parse_integer_text(f[2], ctx + " count");
  if (n < 2 || n > kMaxListValues)
    throw InputError(ctx + ": the count must be in [2, " + std::to_string(kMaxListValues) + "]");
  if (log && !(a > 0 && b > 0)) throw InputError(ctx + ": a log range needs both ends > 0");
  std::vector<Real> v(static_cast<std::size_t>(n));
  for (long long i = 0; i < n; ++i) {
    const Real t = Real(i) / Real(n - 1);
    v[i] = round_digits(log ? a * std::pow(b / a, t) : a + (b - a) * t, 15);
  }
  v.front() = a;
  v.back() = b;
  return v;
}

}  // namespace

std::vector<Real> parse_real_list(const std::string& text, const std::string& what) {
  if (text.empty()) throw InputError(what + " '': empty LIST (e.g. 1.45,4.08 or 0.2:16:8)");
  if (text.find(':') != std::string::npos) {
    if (text.find(',') != std::string::npos)
      throw InputError(what + " " + text + ": give either a comma list or one range A:B:N[:log], not both");
    return parse_range(split(text, ':'), text, what);
  }
  std::vector<Real> v;
  for (const auto& item : split(text, ',')) {
    if (item.empty()) throw InputError(what + " " + text + ": empty item in the comma list");
    v.push_back(parse_real_text(item, what + " " + text + " item"));
  }
  if (v.size() > std::size_t(kMaxListValues)) throw InputError(what + " " + text + ": too many values");
  return v;
}

std::vector<int> parse_int_list(const std::string& text, const std::string& what, int lo, int hi) {
  if (text.empty()) throw InputError(what + " '': empty LIST (e.g. 16,32,64)");
  std::vector<int> v;
  for (const auto& item : split(text, ',')) {
    if (item.empty()) throw InputError(what + " " + text + ": empty item in the comma list");
    const long long n = parse_integer_text(item, what + " " + text + " item");
    if (n < lo || n > hi)
      throw InputError(what + " " + text + ": " + item + " is outside [" + std::to_string(lo) + ", " +
                       std::to_string(hi) + "]");
    v.push_back(static_cast<int>(n));
  }
  return v;
}

}  // namespace drum
