// The time-step verification cases of CASES.md (issue 5 item 4), each one
// rung of `drum_kokkos converge CASE` on the 2D santos section
// (R = 0.0975 m, cells across the diameter n):
//
//   spin-up     a drum full of one Newtonian fluid started impulsively at
//               Omega, against the Fourier–Bessel series (spin_up_exact.hpp)
//   solid-body  one fluid (or a half bed of matched density) started at
//               u = Omega x r, which must stay exact: |u - Omega x r|
//   rest        a half-filled santos bed (density ratio 1230) at Omega = 0
//               must stay at rest: |u|
//
// Each returns the converge row plus what the tests check besides the norms.
#pragma once

#include <mpi.h>

#include "core/converge/converge.hpp"

namespace drum::converge {

struct StepperCaseResult {
  ConvergeRow row;
  long steps = 0;
  double t = 0, dt = 0;        // simulated time reached, last dt
  double mass_drift = 0;       // |V_grains(t) - V_grains(0)| / V_grains(0) (0 without grains)
  int poisson_max = 0, viscous_max = 0;  // most iterations in one step
  double core_l1 = 0, core_max = 0;      // the norms over r < R - 3h (spin-up), to locate the error
};

// dt_factor: dt = dt_factor h^2 / nu (the stepper is first order in time).
StepperCaseResult run_spin_up(int n, MPI_Comm comm, double dt_factor = 0.0625);
// bed = false: one fluid (the scene's air) fills the drum; true: a half bed
// of JFP grains whose density equals the air's (alpha a passive tracer).
StepperCaseResult run_solid_body(int n, MPI_Comm comm, bool bed = false);
StepperCaseResult run_rest(int n, MPI_Comm comm, long steps = 1000);

}  // namespace drum::converge
