// When a run has become unstable (INTERFACE.md: status 3). After every step:
//
//   nonfinite   any NaN/inf in u or p (StepStats.nonfinite, counted on the device)
//   velocity    max |u_f| > u_bound = 100 (|Omega| R + sqrt(g R)): a hundred
//               times the larger of the wall speed and the free-fall speed
//               over the radius, which no granular flow in the drum reaches
//   alpha       min alpha < -1e-6 or max alpha > 1 + 1e-6 (the VoF is bounded
//               to ~1e-12; 1e-6 flags a broken advection, not round-off)
//   solver      a Poisson or viscous residual that is not finite or above
//               1e3 x its scene tolerance: the solve diverged, not merely
//               stopped a little short of the tolerance
// The first failed test is reported as one line naming the value and the
// bound.
#pragma once

#include <string>

#include "core/run/drum_setup.hpp"
#include "core/scene/scene.hpp"
#include "core/stepper/stepper.hpp"

namespace drum {

struct InstabilityLimits {
  Real u_bound = 0;
  Real alpha_slack = 1e-6;
  Real poisson_residual = 0, viscous_residual = 0;
};

InstabilityLimits instability_limits(const Scene& scene, Real gravity = 9.81);

// "" when the step is fine, else the reason ("max |u| = 3e4 m/s above the bound 27.1 m/s").
std::string instability(const StepStats& st, const StateFigures& fig, const InstabilityLimits& lim);

}  // namespace drum
