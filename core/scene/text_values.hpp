// Text to value and back, for --set values, command-line numbers and LISTs.
//
// Parsing is strict: the whole text must be the value (no trailing junk),
// numbers must be finite (NaN and inf are rejected everywhere, DESIGN.md
// asks for no NaN anywhere), integers must be integers ("1.5" and "1e3"
// are not). Errors are InputError lines "WHAT = TEXT: <what is allowed>".
// format_real prints the shortest text that reads back to the same double.
#pragma once

#include <string>

#include "core/types.hpp"

namespace drum {

Real parse_real_text(const std::string& text, const std::string& what);
long long parse_integer_text(const std::string& text, const std::string& what);
bool parse_bool_text(const std::string& text, const std::string& what);

std::string format_real(Real x);  // "0.314", "1e-08", "nan", "inf"; always reads back as a float

}  // namespace drum
