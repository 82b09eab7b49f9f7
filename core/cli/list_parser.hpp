// LIST values of `drum_kokkos sweep --omega LIST --fill LIST` (INTERFACE.md):
//   1.45,4.08        a comma list of numbers
//   0.2:16:8         8 values from 0.2 to 16, linearly spaced, both ends included
//   0.2:16:8:log     8 values geometrically spaced (both ends > 0)
// and the integer ladders of `converge --cells N1,N2,...`.
// Every malformed LIST is an InputError naming the option and the LIST.
#pragma once

#include <string>
#include <vector>

#include "core/types.hpp"

namespace drum {

// what names the option in messages ("--omega").
std::vector<Real> parse_real_list(const std::string& text, const std::string& what);
// A comma list of integers in [lo, hi].
std::vector<int> parse_int_list(const std::string& text, const std::string& what, int lo, int hi);

}  // namespace drum
