// Seeded mutator and fuzz plumbing (see fuzz_mutator.hpp).
#include "tests/fuzz/fuzz_mutator.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

namespace drum::fuzz {

namespace {

// Values that sit on the edges of parsers and validators.
const char* const kSpecial[] = {
    "nan", "+nan", "-nan", "inf", "+inf", "-inf", "NaN", "Infinity", "1e308", "1e309", "-1e309",
    "1.7976931348623157e308", "4.9e-324", "2.2250738585072014e-308", "1e-400", "0", "-0", "0.0", "-0.0",
    "1", "-1", "0.5", "1.0000000000000002", "0.9999999999999999", "2147483647", "2147483648", "-2147483648",
    "-2147483649", "9223372036854775807", "9223372036854775808", "-9223372036854775808", "0x7fffffff",
    "0xffffffffffffffff", "0o777", "0b101", "1_000", "1__0", "01", "1.", ".5", "1e", "+", "-", "true",
    "false", "\"text\"", "''", "\"\"", "\"nan\"", "[1, 2]", "[]", "{ a = 1 }", "{}", "1979-05-27",
    "07:32:00", "1979-05-27T07:32:00Z", "\"\\u0000\"", "\"\\ud800\"", "'''multi\nline'''", "\"\"\"\n\"\"\"",
    "1e-3", "3", "8", "7", "9", "4096", "4097", "65536", "65537", "100000", "1e4", "1e5", "10", "0.1",
};
// Bytes that change TOML's structure.
const char kStructural[] = "=[].\"'#\n\\,{}+-_ eE0123456789\t\r";
// 1/2/4/8-byte values that HDF5's size and offset fields choke on.
const std::uint64_t kInteresting[] = {0, 1, 0x7f, 0x80, 0xff, 0x7fff, 0x8000, 0xffff, 0x7fffffff,
                                      0x80000000, 0xffffffff, 0x7fffffffffffffffull, 0x8000000000000000ull,
                                      0xffffffffffffffffull, 4096, 65536};

std::vector<std::string> split_lines(const std::string& s) {
  std::vector<std::string> lines;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

std::string join_lines(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

// "key = value" -> position of the value, or npos.
size_t value_pos(const std::string& line) {
  const size_t eq = line.find('=');
  if (eq == std::string::npos) return eq;
  const size_t v = line.find_first_not_of(' ', eq + 1);
  return v == std::string::npos ? line.size() : v;
}

// Signal-safe copy of the watchdog's message.
char g_watchdog_msg[1024];

extern "C" void on_alarm(int) {
  const ssize_t w = ::write(2, g_watchdog_msg, std::strlen(g_watchdog_msg));
  (void)w;
  std::_Exit(70);
}

}  // namespace

std::string Mutator::random_double() {
  std::uniform_real_distribution<double> mant(1.0, 10.0);
  std::uniform_int_distribution<int> expo(-330, 330);
  const double x = mant(rng_) * std::pow(10.0, expo(rng_)) * (below(3) == 0 ? -1 : 1);
  char buf[40];
  std::snprintf(buf, sizeof buf, below(2) ? "%.17g" : "%g", x);
  return buf;
}

std::string Mutator::random_value() {
  switch (below(6)) {
    case 0:
    case 1: return kSpecial[below(sizeof kSpecial / sizeof kSpecial[0])];
    case 2: return random_double();
    case 3: return std::to_string(std::int64_t(rng_()));
    case 4: return std::to_string(std::int64_t(below(200)) - 20);
    default: {  // a modest real in the physical range
      char buf[40];
      std::snprintf(buf, sizeof buf, "%.6g", std::uniform_real_distribution<double>(-2.0, 3.0)(rng_));
      return buf;
    }
  }
}

std::string Mutator::random_bytes(size_t n) {
  std::string s(n, '\0');
  for (char& ch : s) ch = char(rng_() & 0xff);
  return s;
}

size_t Mutator::offset(const std::string& s) {
  if (s.empty()) return 0;
  const std::uint64_t n = s.size();
  switch (below(4)) {
    case 0: return size_t(below(std::min<std::uint64_t>(n, 512)));          // headers live at the start
    case 1: return size_t(n - 1 - below(std::min<std::uint64_t>(n, 512)));  // and at the end
    default: return size_t(below(n));
  }
}

void Mutator::byte_edit(std::string& s) {
  if (s.empty()) {
    s = random_bytes(1 + below(8));
    return;
  }
  const size_t at = offset(s);
  const size_t len = std::min<size_t>(s.size() - at, 1 + below(below(4) == 0 ? 256 : 8));
  switch (below(8)) {
    case 0: s[at] = char(s[at] ^ (1u << below(8))); break;
    case 1: s[at] = char(rng_() & 0xff); break;
    case 2: s.insert(at, random_bytes(1 + below(16))); break;
    case 3: s.erase(at, len); break;
    case 4: s.insert(offset(s), s.substr(at, len)); break;  // duplicate a chunk elsewhere
    case 5: s.resize(at); break;                              // truncation
    case 6: s.replace(at, len, std::string(len, below(2) ? '\0' : '\xff')); break;
    default: {  // an interesting little-endian integer of 1, 2, 4 or 8 bytes
      const std::uint64_t v = kInteresting[below(sizeof kInteresting / sizeof kInteresting[0])];
      const size_t width = size_t(1) << below(4);
      for (size_t b = 0; b < width && at + b < s.size(); ++b) s[at + b] = char((v >> (8 * b)) & 0xff);
    }
  }
}

void Mutator::line_edit(std::vector<std::string>& lines, const std::vector<std::string>& donors,
                        const std::vector<std::string>& keys) {
  if (lines.empty()) lines.push_back("");
  const size_t a = size_t(below(lines.size())), b = size_t(below(lines.size()));
  switch (below(7)) {
    case 0: lines.insert(lines.begin() + long(b), lines[a]); break;  // duplicate a line
    case 1: lines.erase(lines.begin() + long(a)); break;
    case 2: {  // swap the values of two keys
      const size_t va = value_pos(lines[a]), vb = value_pos(lines[b]);
      if (va == std::string::npos || vb == std::string::npos) break;
      const std::string x = lines[a].substr(va), y = lines[b].substr(vb);
      lines[a] = lines[a].substr(0, va) + y;
      lines[b] = lines[b].substr(0, vb) + x;
      break;
    }
    case 3:
    case 4: {  // a random value for an existing key
      const size_t v = value_pos(lines[a]);
      if (v != std::string::npos) lines[a] = lines[a].substr(0, v) + random_value();
      break;
    }
    case 5: {  // a known key, possibly under its own section header, with a random value
      if (keys.empty()) break;
      const std::string& k = keys[size_t(below(keys.size()))];
      const size_t dot = k.find('.');
      std::string line = (dot == std::string::npos ? k : k.substr(dot + 1)) + " = " + random_value();
      if (dot != std::string::npos && below(2)) line = "[" + k.substr(0, dot) + "]\n" + line;
      lines.insert(lines.begin() + long(b), line);
      break;
    }
    default: {  // splice a line of another text
      if (donors.empty()) break;
      const auto d = split_lines(donors[size_t(below(donors.size()))]);
      if (!d.empty()) lines.insert(lines.begin() + long(b), d[size_t(below(d.size()))]);
    }
  }
}

void Mutator::text_edit(std::string& s, const std::vector<std::string>& donors, const std::vector<std::string>& keys) {
  if (below(3) == 0) {
    if (below(2)) {
      byte_edit(s);
    } else if (!s.empty()) {  // a structural character in, or one out
      const size_t at = offset(s);
      if (below(2)) s.insert(at, 1, kStructural[below(sizeof kStructural - 1)]);
      else s.erase(at, 1);
    }
    return;
  }
  std::vector<std::string> lines = split_lines(s);
  line_edit(lines, donors, keys);
  s = join_lines(lines);
}

std::string Mutator::mutate_text(const std::string& text, const std::vector<std::string>& donors,
                                 const std::vector<std::string>& keys) {
  std::string s = text;
  const int edits = 1 + int(below(4));
  for (int e = 0; e < edits; ++e) text_edit(s, donors, keys);
  return s;
}

std::string Mutator::mutate_bytes(const std::string& bytes) {
  std::string s = bytes;
  const int edits = 1 + int(below(4));
  for (int e = 0; e < edits; ++e) byte_edit(s);
  return s;
}

FuzzConfig fuzz_config(long default_iterations) {
  FuzzConfig c;
  c.seed = 20261213;
  c.iterations = default_iterations;
  c.out_dir = ".";
  if (const char* v = std::getenv("DRUM_FUZZ_SEED"); v && *v) c.seed = std::strtoull(v, nullptr, 0);
  if (const char* v = std::getenv("DRUM_FUZZ_ITERATIONS"); v && *v) c.iterations = std::strtol(v, nullptr, 10);
  if (const char* v = std::getenv("DRUM_FUZZ_OUT"); v && *v) c.out_dir = v;
  return c;
}

void save_input(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), std::streamsize(bytes.size()));
}

Watchdog::Watchdog(unsigned seconds, const std::string& input_path) : seconds_(seconds) {
  std::snprintf(g_watchdog_msg, sizeof g_watchdog_msg,
                "fuzz: an input ran longer than %u s (a hang); it is saved in %s\n", seconds, input_path.c_str());
  std::signal(SIGALRM, on_alarm);
  kick();
}

Watchdog::~Watchdog() {
  ::alarm(0);
  std::signal(SIGALRM, SIG_DFL);
}

void Watchdog::kick() { ::alarm(seconds_); }

}  // namespace drum::fuzz
