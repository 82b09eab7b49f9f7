// The weight of the lagged pressure p^n in a cell that lost grains
// (solver.emptied_pressure = blend; docs/stepper.md, "Emptied cells"):
//   p_used = p^n - L (p^n - p_air),   L = g(alpha^{n+1}) h(alpha^n, alpha^{n+1})
//   h = max(0, alpha^n - alpha^{n+1}) / max(alpha^n, a_w)  the fraction of grains lost
//   g = max(0, 1 - alpha^{n+1} / a_e)                      1 when emptied, 0 from a_e up
// L is Lipschitz in both alphas (no threshold decides which cells change):
// |dL/dalpha| <= 1/a_w + 1/a_e, so a round-off change of alpha moves p_used
// by round-off times (p^n - p_air) / a_w. L = 0 exactly (p^n bit for bit)
// where alpha did not fall or ends above a_e; L = 1 (p_air) where a cell
// holding more than a_w emptied completely; a cell with alpha^n < a_w (air
// round-off) moves by at most alpha^n / a_w of its (already air) excess.
#pragma once

#include "core/types.hpp"

namespace drum::momentum {

KOKKOS_INLINE_FUNCTION Real emptied_loss(Real a_old, Real a_new, Real a_w, Real a_e) {
  const Real lost = a_old > a_new ? a_old - a_new : Real(0);
  const Real h = lost / (a_old > a_w ? a_old : a_w);
  const Real g = a_new < a_e ? Real(1) - a_new / a_e : Real(0);
  return g * h;
}

// air's gauge terms of one cell: w and w Phi where alpha <= air_alpha (the
// cells pure air at step n), w = its open fraction (1 in a box); the caller
// sums them over all ranks (the stepper: repro::sums) for <Phi>_air.
KOKKOS_INLINE_FUNCTION void air_potential_terms(Real alpha, Real open, Real phi, Real air_alpha, Real* t) {
  t[0] = alpha <= air_alpha ? open : Real(0);
  t[1] = alpha <= air_alpha ? open * phi : Real(0);
}

// The air-ness weight of blend's gauge: 1 in pure air, 0 from alpha = a_w up.
KOKKOS_INLINE_FUNCTION Real air_weight(Real alpha, Real a_w) {
  return alpha < a_w ? Real(1) - (alpha > 0 ? alpha : Real(0)) / a_w : Real(0);
}

// blend's gauge terms of one cell: s and s (p - rho_air Phi), s = open
// air_weight(alpha, a_w), each continuous in alpha; the caller sums them over
// all ranks (the stepper: repro::sums) for C = <p^n - rho_air Phi>_air.
KOKKOS_INLINE_FUNCTION void air_gauge_terms(Real alpha, Real open, Real p, Real phi, Real rho_air, Real a_w,
                                            Real* t) {
  const Real s = open * air_weight(alpha, a_w);
  t[0] = s;
  t[1] = s > 0 ? s * (p - rho_air * phi) : Real(0);
}

}  // namespace drum::momentum
