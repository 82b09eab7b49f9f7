// drum::InputError: bad user input (scene file, --set value, command line).
//
// The message is ONE line naming the offending value and what is allowed,
// e.g. "drum.fill = 1.2: must be in (0, 1)"; drum_kokkos prints it as
// "drum_kokkos: error: <message>" and exits with status 2 (INTERFACE.md).
#pragma once

#include <stdexcept>
#include <string>

namespace drum {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(one_line(message)) {}

 private:
  // Messages from libraries (toml++ parse errors) may span lines; the
  // contract is one line, so newlines and tabs become spaces.
  static std::string one_line(std::string s) {
    for (char& ch : s)
      if (ch == '\n' || ch == '\r' || ch == '\t') ch = ' ';
    return s;
  }
};

}  // namespace drum
