// Pointwise momentum-predictor terms on the MAC grid (DESIGN.md §2 step 4),
// written for the deviation w = u - U from the drum's rigid rotation U =
// Omega x r (docs/stepper.md, "the rotating frame terms"):
//
//   rho (dw/dt + u.grad w + Omega x w) = -grad p + rho grad Phi + div(2 eta D(w))
//   Phi = g.r + Omega^2 |r_perp|^2 / 2        (gravity and centrifugal potential)
//
// since u.grad u = u.grad w + w.grad U + U.grad U with w.grad U = Omega x w and
// U.grad U = -Omega^2 r_perp = grad(-Omega^2 |r_perp|^2 / 2), and D(U) = 0.
//
//   advection   (u.grad w)_f, advective form, first-order upwind per axis,
//               the transverse advecting velocity averaged from the four
//               neighbouring faces: bounded for sum_a |u_a| dt/h <= 1
//   Coriolis    (Omega x w)_f with the transverse w averaged the same way
//   face force  F_f = rho_f (Phi_R - Phi_L)/h - (p_R - p_L)/h on the faces the
//               Poisson operator couples (c_f > 0), 0 elsewhere: the body
//               force and the pressure use one face density and one
//               gradient, so a p = rho Phi balance is exact.
// Face of family f with index (i, j, k) lies on the lower side of cell (i, j, k).
#pragma once

#include "core/grid.hpp"

namespace drum::momentum {

KOKKOS_INLINE_FUNCTION Real upwind_diff(Real vel, Real lo, Real mid, Real hi, Real inv_h) {
  return vel > 0 ? (mid - lo) * inv_h : (hi - mid) * inv_h;
}

// Mean of the four faces of family a around face (i, j, k) of family f (a != f).
KOKKOS_INLINE_FUNCTION Real transverse_mean(const ScalarField& ua, int f, int a, int i, int j, int k) {
  const int fi = f == 0, fj = f == 1, fk = f == 2, ai = a == 0, aj = a == 1, ak = a == 2;
  return Real(0.25) * (ua(i, j, k) + ua(i + ai, j + aj, k + ak) + ua(i - fi, j - fj, k - fk) +
                       ua(i - fi + ai, j - fj + aj, k - fk + ak));
}

// (u.grad w_f) on face (i, j, k) of family f; u[a], w[f] are the face fields.
KOKKOS_INLINE_FUNCTION Real advection(const ScalarField u[3], const ScalarField& wf, int dim, int f, int i, int j,
                                      int k, Real inv_h) {
  const Real mid = wf(i, j, k);
  Real s = 0;
  for (int a = 0; a < dim; ++a) {
    const Real ua = a == f ? u[f](i, j, k) : transverse_mean(u[a], f, a, i, j, k);
    const int ai = a == 0, aj = a == 1, ak = a == 2;
    s += ua * upwind_diff(ua, wf(i - ai, j - aj, k - ak), mid, wf(i + ai, j + aj, k + ak), inv_h);
  }
  return s;
}

// (Omega x w)_f for the rotation Omega about +z: (-Omega w_y, Omega w_x, 0).
KOKKOS_INLINE_FUNCTION Real coriolis(const ScalarField w[3], Real omega, int f, int i, int j, int k) {
  if (f == 0) return -omega * transverse_mean(w[1], 0, 1, i, j, k);
  if (f == 1) return omega * transverse_mean(w[0], 1, 0, i, j, k);
  return Real(0);
}

// rho_f (Phi_R - Phi_L)/h - (p_R - p_L)/h where the face is coupled, else 0.
KOKKOS_INLINE_FUNCTION Real face_force(Real coupling, Real rho_f, Real phi_lo, Real phi_hi, Real p_lo, Real p_hi,
                                       Real inv_h) {
  return coupling > 0 ? (rho_f * (phi_hi - phi_lo) - (p_hi - p_lo)) * inv_h : Real(0);
}

}  // namespace drum::momentum
