// Regime of a drum run from its figures (Mellmann 2001; CASES.md), with the
// evidence for summary.json. Tests in this order, the first that holds wins:
//
//   centrifuging  wall_coverage >= 0.95: a bed at rest of fill f <= 0.9 wets
//                 at most 74% of the wall (arc of the segment of area f pi R^2),
//                 and tilting it does not lengthen that arc; only a ring
//                 carried round by the wall covers it all.
//   cataracting   airborne_fraction >= 0.01: grains thrown off the bed and
//                 detached in their column; a continuous rolling layer has
//                 none, VoF debris is orders of magnitude below 1%.
//   slumping      an angle oscillation (AngleTracker) with >= 2 avalanches of
//                 >= swing_min_deg each (Balmforth & McElwaine: a few degrees).
//   cascading     s_shape >= 0.02: the ends of the surface leave the
//                 mid-chord line by >= 2% of the chord (about one cell at 64
//                 cells; the column heights resolve far less).
//   rolling       otherwise: a steady, flat surface.
//
// Mellmann's Froude ranges (Fr = Omega^2 R / g, overlapping) go into the
// evidence as the expected regimes, never into the verdict.
#pragma once

#include <string>
#include <vector>

#include "core/diagnostics/angle_tracker.hpp"
#include "core/io/json_writer.hpp"

namespace drum {

struct RegimeThresholds {
  Real wall_coverage = 0.95;
  Real airborne_fraction = 0.01;
  int avalanches = 2;
  Real s_shape = 0.02;
};

struct RegimeInputs {
  Real froude = 0;
  Real wall_coverage = 0, airborne_fraction = 0, s_shape = 0;  // s_shape may be NaN (no surface)
  Oscillation oscillation;
};

struct RegimeVerdict {
  std::string regime;  // slumping | rolling | cascading | cataracting | centrifuging
  io::Json evidence;
};

// Mellmann's regimes whose Froude range holds fr (CASES.md), in order.
std::vector<std::string> mellmann_regimes(Real fr);

RegimeVerdict classify_regime(const RegimeInputs& in, const RegimeThresholds& th = {});

}  // namespace drum
