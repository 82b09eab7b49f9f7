// regime_map.png: the cases of a sweep on the Froude-fill plane (Fr =
// Omega^2 R / g on a log axis, fill linear), each a marker coloured by the
// regime its run reported; failed cases are black crosses, cases without a
// result grey squares. Mellmann's regime ranges (CASES.md: slumping 1e-5 ..
// 1e-3, rolling 1e-4 .. 1e-2, cascading 1e-3 .. 1e-1, cataracting 0.1 .. 1,
// centrifuging >= 1) are drawn as bars in the regime colours above the
// fill range, and their boundaries as vertical grey lines, so a case that
// lands outside the range expected for its regime stands out.
#pragma once

#include <string>
#include <vector>

#include "core/io/canvas.hpp"
#include "core/sweep/sweep_table.hpp"

namespace drum::sweep {

struct RegimeRange {
  const char* name;
  double fr_lo, fr_hi;
  io::Rgb colour;
};
const std::vector<RegimeRange>& mellmann_ranges();

io::Canvas draw_regime_map(const std::vector<CaseRow>& rows, const std::string& title);
void write_regime_map(const std::string& path, const std::vector<CaseRow>& rows, const std::string& title);

}  // namespace drum::sweep
