// Shear-rate magnitude |gd| = sqrt(2 D:D), D = (grad u + grad u^T)/2, at a
// cell centre of the 2D MAC grid (DESIGN.md §1): normal rates from the two
// faces of the cell, the shear rate du/dy + dv/dx on the four cell corners
// (where the MAC grid defines it exactly) averaged to the centre. Exact for
// linear velocity fields (a rigid rotation gives 0).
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

}  // namespace drum::rheology
