// Multigrid building blocks on one block of one level (no MPI here; the
// host-side hierarchy in core/pressure/ exchanges halos between calls):
//
//   smooth_red_black   Gauss-Seidel on one colour, colour = (gi+gj+gk) mod 2
//                      with GLOBAL indices so that any rank count sweeps the
//                      same cells in the same order (identical results).
//   restrict_*         coarse value = mean of the children (r_a = 2 or 1 per
//                      axis: semi-coarsening once an axis is exhausted);
//                      couplings: c_F = mean(c_f over the sub-faces)/r_f^2,
//                      i.e. mean(a beta)/H_f^2 (the rediscretised operator on
//                      the coarse grid, apertures coarsened consistently).
//   prolong_add        cell-centred (bi/tri)linear interpolation, weights 3/4
//                      and 1/4 per refined axis, renormalised over ACTIVE
//                      coarse cells so that walls and closed cells never feed
//                      the correction (HPGMG-FV / Basilisk style).
//   operator-dependent (operator_transfer.cpp): along a refined axis the
//                      coarse coupling is the series combination of the
//                      fine faces between the two coarse centres, and the
//                      prolongation weights follow the same resistances
//                      (weight of the far parent per fine cell and axis).
#pragma once

#include "core/repro_sum.hpp"
#include "kernels/poisson/poisson_point.hpp"

namespace drum::mg {

using poisson::PoissonCoef;

// Fine/coarse pair: coarse local cell I has children r_a I + s, s < r_a.
struct Transfer {
  Grid fine, coarse;
  Int3 ratio{{2, 2, 1}};
  Int3 periodic{{0, 0, 0}};  // box sides along a are periodic (no boundary face)
};

void smooth_red_black(const Grid& g, const PoissonCoef& A, const ScalarField& x, const ScalarField& b, int colour);
// set_zero(x) followed by smooth_red_black(colour), the same bits in one
// pass that does not read x (the first half-sweep of a cycle from zero).
void smooth_red_black_zero(const Grid& g, const PoissonCoef& A, const ScalarField& x, const ScalarField& b,
                           int colour);

void restrict_cells(const Transfer& t, const ScalarField& fine, const ScalarField& coarse);
// coarse = restrict_cells of b - A x, without storing the fine residual (the
// same bits as compute_residual then restrict_cells).
void restrict_residual(const Transfer& t, const PoissonCoef& A, const ScalarField& x, const ScalarField& b,
                       const ScalarField& coarse);
void restrict_coefficients(const Transfer& t, const PoissonCoef& fine, const PoissonCoef& coarse);
// wfar[a]: weight of the far parent along refined axis a per fine cell
// (operator-dependent); empty Views give the linear weights 1/4.
void prolong_add(const Transfer& t, const ScalarField& x_coarse, const ScalarField& mask_coarse,
                 const ScalarField& x_fine, const ScalarField& mask_fine, const ScalarField wfar[3] = nullptr);

// Operator-dependent pieces along refined axis f. T: each fine cell holds
// the coupling of its parent's inner face in its own row (interior cells;
// the caller exchanges T before the two readers).
void parent_inner_coupling(const Transfer& t, const PoissonCoef& fine, int f, const ScalarField& T);
void restrict_coefficients_series(const Transfer& t, const PoissonCoef& fine, int f, const ScalarField& T,
                                  const PoissonCoef& coarse);
void prolong_weights(const Transfer& t, const PoissonCoef& fine, int f, const ScalarField& T,
                     const ScalarField& wfar);
// Restriction = P^T of the operator-dependent prolongation (/ prod r):
// den = the prolongation's renormalisation per fine cell (once per
// coefficient update), r = (b - A x) / den fused with the residual, then
// (after the caller exchanges r) the coarse sums.
void restrict_od_den(const Transfer& t, const ScalarField& mask_coarse, const ScalarField wfar[3],
                     const ScalarField& den);
void residual_over_den(const Grid& g, const PoissonCoef& A, const ScalarField& x, const ScalarField& b,
                       const ScalarField& den, const ScalarField& r);
void restrict_od_gather(const Transfer& t, const ScalarField& r, const ScalarField& mask_coarse,
                        const ScalarField wfar[3], const ScalarField& coarse);

// Vector kernels over interior cells (local partial sums; the caller reduces).
void set_zero(const Grid& g, const ScalarField& x);
Real dot(const Grid& g, const ScalarField& a, const ScalarField& b);
// q = A p; returns max |p q| over the block, the scale pass of the
// reproducible sum of p q (repro::sums_scaled), so that CG's dot reads p
// and q once more instead of twice.
repro::MaxAbs<1> apply_dot(const Grid& g, const PoissonCoef& A, const ScalarField& p, const ScalarField& q);
// x += alpha p, r -= alpha q; returns max r^2 (the scale of sum r^2).
repro::MaxAbs<1> cg_update(const Grid& g, Real alpha, const ScalarField& p, const ScalarField& q,
                           const ScalarField& x, const ScalarField& r);
// p = (z - shift mask) + beta p, and z -= shift mask.
void cg_direction(const Grid& g, const ScalarField& z, Real shift, const ScalarField& mask, Real beta,
                  const ScalarField& p);
// The five terms of the projected flexible CG step's sums, {z r, z q,
// z mask, q mask, r mask}, for repro::sums<5> (PoissonSolver::solve_cg and
// its kernel line in perf/bench_repro.cpp).
struct CgSumTerms {
  ScalarField z, r, q, mask;
  KOKKOS_INLINE_FUNCTION void operator()(int i, int j, int k, Real* t) const {
    const Real mm = mask(i, j, k), zz = z(i, j, k), qq = q(i, j, k), rv = r(i, j, k);
    t[0] = zz * rv;
    t[1] = zz * qq;
    t[2] = zz * mm;
    t[3] = qq * mm;
    t[4] = rv * mm;
  }
};
// y = a x + y over interior cells.
void axpy(const Grid& g, Real a, const ScalarField& x, const ScalarField& y);
// Jacobi-preconditioned copy z = r / D (coarsest-level CG).
void diag_scale(const Grid& g, const PoissonCoef& A, const ScalarField& r, const ScalarField& z);
// x -= shift mask (removing the null-space component of a singular problem).
void shift_masked(const Grid& g, Real shift, const ScalarField& mask, const ScalarField& x);

}  // namespace drum::mg
