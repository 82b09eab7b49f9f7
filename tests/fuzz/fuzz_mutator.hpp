// A seeded random mutator for the input readers (scene TOML, checkpoint.h5).
//
// No fuzzing engine: std::mt19937_64 drives structure-unaware byte edits
// (bit flips, insertions, deletions, duplications, truncation, overwrites
// with "interesting" integers) plus, for text, line-aware edits (duplicate,
// drop or splice a line, swap the values of two keys, put a random value --
// huge, tiny, negative, NaN, inf, wrong type -- or a random known key in).
// The same seed gives the same sequence of inputs, so a failure reported
// with its seed and iteration replays exactly.
//
// Environment: DRUM_FUZZ_SEED (default 20261213), DRUM_FUZZ_ITERATIONS
// (inputs per fuzz test case; CI default given by each test), DRUM_FUZZ_OUT
// (folder for the last input and failing inputs; default: the current one).
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace drum::fuzz {

class Mutator {
 public:
  explicit Mutator(std::uint64_t seed) : rng_(seed) {}

  // 1..4 edits mixing line-aware and byte edits; `donors` are other texts
  // whose lines may be spliced in, `keys` known "section.key" paths.
  std::string mutate_text(const std::string& text, const std::vector<std::string>& donors,
                          const std::vector<std::string>& keys);
  // 1..4 byte edits of a binary file.
  std::string mutate_bytes(const std::string& bytes);
  // A random value as TOML-ish text: numbers of every size and sign,
  // nan/inf spellings, integers at the int32/int64 edges, wrong types.
  std::string random_value();
  // Uniform in [0, n) (n > 0).
  std::uint64_t below(std::uint64_t n) { return std::uniform_int_distribution<std::uint64_t>(0, n - 1)(rng_); }

 private:
  void text_edit(std::string& s, const std::vector<std::string>& donors, const std::vector<std::string>& keys);
  void byte_edit(std::string& s);
  void line_edit(std::vector<std::string>& lines, const std::vector<std::string>& donors,
                 const std::vector<std::string>& keys);
  std::string random_bytes(size_t n);
  std::string random_double();
  size_t offset(const std::string& s);  // a position in s, biased to both ends

  std::mt19937_64 rng_;
};

struct FuzzConfig {
  std::uint64_t seed = 0;
  long iterations = 0;
  std::string out_dir;
};

// Reads the environment; default_iterations is the CI count.
FuzzConfig fuzz_config(long default_iterations);

// Writes bytes to path (plain write, not atomic: it must exist even if the
// next call crashes the process).
void save_input(const std::string& path, const std::string& bytes);

// While alive, an input that runs longer than `seconds` ends the process
// with a line naming the file that holds it (a hang is a failure too).
class Watchdog {
 public:
  Watchdog(unsigned seconds, const std::string& input_path);
  ~Watchdog();
  void kick();  // restart the clock: call before each input
  Watchdog(const Watchdog&) = delete;
  Watchdog& operator=(const Watchdog&) = delete;

 private:
  unsigned seconds_;
};

}  // namespace drum::fuzz
