// Shear-rate magnitude |gd| = sqrt(2 D:D), D = (grad u + grad u^T)/2, at a
// cell centre of the MAC grid (DESIGN.md §1): normal rates from the two
// faces of the cell, each shear rate d_b u_a + d_a u_b on the four cell edges
// of its plane (2D: the corners), where the MAC grid defines it exactly,
// averaged to the centre. Exact for linear velocity fields (a rigid rotation
// gives 0).
#pragma once

#include "core/kokkos_compat.hpp"
#include "core/types.hpp"

namespace drum::rheology {

// du/dy + dv/dx on the corner at the lower-left of cell (i, j).
KOKKOS_INLINE_FUNCTION Real corner_shear(const ScalarField& u, const ScalarField& v, int i, int j, int k,
                                         Real inv_h) {
  return (u(i, j, k) - u(i, j - 1, k) + v(i, j, k) - v(i - 1, j, k)) * inv_h;
}

KOKKOS_INLINE_FUNCTION Real shear_rate_2d(const ScalarField& u, const ScalarField& v, int i, int j, int k,
                                          Real inv_h) {
  const Real dxx = (u(i + 1, j, k) - u(i, j, k)) * inv_h;
  const Real dyy = (v(i, j + 1, k) - v(i, j, k)) * inv_h;
  const Real s = Real(0.25) * (corner_shear(u, v, i, j, k, inv_h) + corner_shear(u, v, i + 1, j, k, inv_h) +
                               corner_shear(u, v, i, j + 1, k, inv_h) + corner_shear(u, v, i + 1, j + 1, k, inv_h));
  // 2 D:D = 2 (dxx^2 + dyy^2) + s^2 with D_xy = s/2.
  return kmath::sqrt(2 * (dxx * dxx + dyy * dyy) + s * s);
}

// d_b u_a + d_a u_b on the edge at the lower a- and b-side of cell (i, j, k).
KOKKOS_INLINE_FUNCTION Real edge_shear(const ScalarField& ua, const ScalarField& ub, int a, int b, int i, int j,
                                       int k, Real inv_h) {
  const int ib = b == 0, jb = b == 1, kb = b == 2, ia = a == 0, ja = a == 1, ka = a == 2;
  return (ua(i, j, k) - ua(i - ib, j - jb, k - kb) + ub(i, j, k) - ub(i - ia, j - ja, k - ka)) * inv_h;
}

// The mean of edge_shear over the four edges of plane (a, b) around cell (i, j, k).
KOKKOS_INLINE_FUNCTION Real cell_shear(const ScalarField& ua, const ScalarField& ub, int a, int b, int i, int j,
                                       int k, Real inv_h) {
  const int ib = b == 0, jb = b == 1, kb = b == 2, ia = a == 0, ja = a == 1, ka = a == 2;
  return Real(0.25) * (edge_shear(ua, ub, a, b, i, j, k, inv_h) + edge_shear(ua, ub, a, b, i + ia, j + ja, k + ka, inv_h) +
                       edge_shear(ua, ub, a, b, i + ib, j + jb, k + kb, inv_h) +
                       edge_shear(ua, ub, a, b, i + ia + ib, j + ja + jb, k + ka + kb, inv_h));
}

KOKKOS_INLINE_FUNCTION Real shear_rate_3d(const ScalarField& u, const ScalarField& v, const ScalarField& w, int i,
                                          int j, int k, Real inv_h) {
  const Real dxx = (u(i + 1, j, k) - u(i, j, k)) * inv_h;
  const Real dyy = (v(i, j + 1, k) - v(i, j, k)) * inv_h;
  const Real dzz = (w(i, j, k + 1) - w(i, j, k)) * inv_h;
  const Real sxy = cell_shear(u, v, 0, 1, i, j, k, inv_h);
  const Real sxz = cell_shear(u, w, 0, 2, i, j, k, inv_h);
  const Real syz = cell_shear(v, w, 1, 2, i, j, k, inv_h);
  return kmath::sqrt(2 * (dxx * dxx + dyy * dyy + dzz * dzz) + sxy * sxy + sxz * sxz + syz * syz);
}

}  // namespace drum::rheology
