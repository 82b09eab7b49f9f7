// Regime classifier (regime.hpp).
#include "core/diagnostics/regime.hpp"

#include <algorithm>
#include <cmath>

namespace drum {

std::vector<std::string> mellmann_regimes(Real fr) {
  std::vector<std::string> r;
  if (fr > 1e-5 && fr < 1e-3) r.push_back("slumping");
  if (fr >= 1e-4 && fr <= 1e-2) r.push_back("rolling");
  if (fr >= 1e-3 && fr < 1e-1) r.push_back("cascading");
  if (fr >= 1e-1 && fr < 1) r.push_back("cataracting");
  if (fr >= 1) r.push_back("centrifuging");
  return r;
}

namespace {

io::Json criterion(const char* test, double value, double threshold, bool holds) {
  io::Json c = io::Json::object();
  c.set("test", test).set("value", value).set("threshold", threshold).set("holds", holds);
  return c;
}

}  // namespace

RegimeVerdict classify_regime(const RegimeInputs& in, const RegimeThresholds& th) {
  const bool centrifuging = in.wall_coverage >= th.wall_coverage;
  const bool cataracting = in.airborne_fraction >= th.airborne_fraction;
  const Oscillation& o = in.oscillation;
  const bool slumping = o.detected && std::min(o.maxima, o.minima) >= th.avalanches;
  const bool cascading = !std::isnan(in.s_shape) && in.s_shape >= th.s_shape;
  RegimeVerdict v;
  v.regime = centrifuging ? "centrifuging"
             : cataracting ? "cataracting"
             : slumping    ? "slumping"
             : cascading   ? "cascading"
                           : "rolling";
  io::Json e = io::Json::object();
  e.set("centrifuging", criterion("wall_coverage >= threshold", in.wall_coverage, th.wall_coverage, centrifuging));
  e.set("cataracting",
        criterion("airborne_fraction >= threshold", in.airborne_fraction, th.airborne_fraction, cataracting));
  io::Json s = criterion("avalanches (min of maxima, minima) >= threshold", std::min(o.maxima, o.minima),
                         th.avalanches, slumping);
  s.set("amplitude_deg", o.detected ? io::Json(o.amplitude_deg()) : io::Json());
  s.set("period", o.detected ? io::Json(o.period) : io::Json());
  e.set("slumping", s);
  e.set("cascading", criterion("s_shape >= threshold", in.s_shape, th.s_shape, cascading));
  io::Json r = io::Json::object();
  r.set("test", "none of the above holds").set("holds", v.regime == "rolling");
  e.set("rolling", r);
  e.set("order", "centrifuging, cataracting, slumping, cascading, rolling: the first that holds");
  e.set("froude", in.froude);
  const std::vector<std::string> expected = mellmann_regimes(in.froude);
  e.set("mellmann_expected", expected);
  e.set("agrees_with_mellmann", std::find(expected.begin(), expected.end(), v.regime) != expected.end());
  v.evidence = e;
  return v;
}

}  // namespace drum
