// Pointwise momentum-predictor terms on the 2D MAC grid (DESIGN.md §2 step 4):
//
//   face density   rho_f = (rho_L + rho_R)/2 (arithmetic, the Poisson default)
//   advection      (u.grad u)_f, advective form, first-order upwind in each
//                  direction with the transverse velocity averaged from the
//                  four neighbouring faces: bounded for (|u|+|v|) dt/h <= 1,
//                  exact for linear fields (solid-body rotation)
//   face force     F_f = rho_f g_f - grad_f p on faces the Poisson operator
//                  couples (c_f > 0), 0 elsewhere: gravity and pressure use
//                  one face density and one gradient, so a hydrostatic p
//                  cancels rho_f g exactly.
// Face of family f with index i lies on the lower side of cell i.
#pragma once

#include "core/grid.hpp"

namespace drum::momentum {

KOKKOS_INLINE_FUNCTION Real upwind_diff(Real vel, Real lo, Real mid, Real hi, Real inv_h) {
  return vel > 0 ? (mid - lo) * inv_h : (hi - mid) * inv_h;
}

// (u.grad u) on the x face (i, j, k).
KOKKOS_INLINE_FUNCTION Real advection_x(const ScalarField& u, const ScalarField& v, int i, int j, int k, Real inv_h) {
  const Real uc = u(i, j, k);
  const Real vc = Real(0.25) * (v(i - 1, j, k) + v(i, j, k) + v(i - 1, j + 1, k) + v(i, j + 1, k));
  return uc * upwind_diff(uc, u(i - 1, j, k), uc, u(i + 1, j, k), inv_h) +
         vc * upwind_diff(vc, u(i, j - 1, k), uc, u(i, j + 1, k), inv_h);
}

// (u.grad v) on the y face (i, j, k).
KOKKOS_INLINE_FUNCTION Real advection_y(const ScalarField& u, const ScalarField& v, int i, int j, int k, Real inv_h) {
  const Real vc = v(i, j, k);
  const Real uc = Real(0.25) * (u(i, j - 1, k) + u(i + 1, j - 1, k) + u(i, j, k) + u(i + 1, j, k));
  return uc * upwind_diff(uc, v(i - 1, j, k), vc, v(i + 1, j, k), inv_h) +
         vc * upwind_diff(vc, v(i, j - 1, k), vc, v(i, j + 1, k), inv_h);
}

// rho_f g_f - (p_R - p_L)/h where the face is coupled, else 0.
KOKKOS_INLINE_FUNCTION Real face_force(Real coupling, Real rho_f, Real g_f, Real p_lo, Real p_hi, Real inv_h) {
  return coupling > 0 ? rho_f * g_f - (p_hi - p_lo) * inv_h : Real(0);
}

}  // namespace drum::momentum
