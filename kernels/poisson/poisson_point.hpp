// Pointwise variable-coefficient finite-volume Poisson operator on the
// cut-cell grid (DESIGN.md §2 step 5, POISSON.md §4):
//
//   (L p)_c = sum_f c_f (p_nb - p_c),   c_f = a_f / (rho_f h_f^2) >= 0,
//
// cell-centred p, one coupling per face (face of family f with index i lies
// on the lower side of cell i). The kernels work with the SPD matrix A = -L:
//   (A p)_c = D_c p_c - sum_f c_f p_nb,  D_c = sum_f c_f.
// Walls and closed cells have c_f = 0 (zero flux). A homogeneous Dirichlet
// face on the box boundary carries 2 c_f with a zero ghost value (the mirror
// ghost p_g = -p_c folded into the diagonal), so no branch is needed here.
// A cell is active iff D_c > 0; inactive cells are never updated.
#pragma once

#include "core/grid.hpp"

namespace drum::poisson {

// Couplings of one level; trivially copyable, captured by value in kernels.
struct PoissonCoef {
  ScalarField c[3];  // c[2] empty in 2D
  int dim = 2;
};

KOKKOS_INLINE_FUNCTION Real diag_at(const PoissonCoef& A, int i, int j, int k) {
  Real d = A.c[0](i, j, k) + A.c[0](i + 1, j, k) + A.c[1](i, j, k) + A.c[1](i, j + 1, k);
  if (A.dim == 3) d += A.c[2](i, j, k) + A.c[2](i, j, k + 1);
  return d;
}

// sum_f c_f p_nb: the off-diagonal part with the sign of L.
KOKKOS_INLINE_FUNCTION Real neighbour_sum(const PoissonCoef& A, const ScalarField& p, int i, int j, int k) {
  Real s = A.c[0](i, j, k) * p(i - 1, j, k) + A.c[0](i + 1, j, k) * p(i + 1, j, k) +
           A.c[1](i, j, k) * p(i, j - 1, k) + A.c[1](i, j + 1, k) * p(i, j + 1, k);
  if (A.dim == 3) s += A.c[2](i, j, k) * p(i, j, k - 1) + A.c[2](i, j, k + 1) * p(i, j, k + 1);
  return s;
}

KOKKOS_INLINE_FUNCTION Real apply_at(const PoissonCoef& A, const ScalarField& p, int i, int j, int k) {
  return diag_at(A, i, j, k) * p(i, j, k) - neighbour_sum(A, p, i, j, k);
}

// Gauss-Seidel value of cell c for A p = b (inactive cells stay 0).
KOKKOS_INLINE_FUNCTION Real gauss_seidel_at(const PoissonCoef& A, const ScalarField& p, const ScalarField& b,
                                            int i, int j, int k) {
  const Real d = diag_at(A, i, j, k);
  return d > 0 ? (b(i, j, k) + neighbour_sum(A, p, i, j, k)) / d : Real(0);
}

// Face density of two cell densities: arithmetic mean (the usual VoF choice,
// POISSON.md §3) or harmonic mean.
KOKKOS_INLINE_FUNCTION Real face_density(Real rho_l, Real rho_r, bool harmonic) {
  return harmonic ? 2 * rho_l * rho_r / (rho_l + rho_r) : Real(0.5) * (rho_l + rho_r);
}

}  // namespace drum::poisson
