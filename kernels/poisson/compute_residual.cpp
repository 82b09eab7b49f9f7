// r = b - A x with the squared norm accumulated in the same pass, so that a
// residual check costs one sweep over memory.
#include "core/par_for.hpp"
#include "kernels/poisson/poisson_ops.hpp"

namespace drum::poisson {

Real compute_residual(const Grid& g, const PoissonCoef& A, const ScalarField& x, const ScalarField& b,
                      const ScalarField& r) {
  Real rr = 0;
  par_reduce(
      "poisson::residual", g.cells(),
      KOKKOS_LAMBDA(int i, int j, int k, Real& acc) {
        const Real v = b(i, j, k) - apply_at(A, x, i, j, k);
        r(i, j, k) = v;
        acc += v * v;
      },
      Kokkos::Sum<Real>(rr));
  return rr;
}

}  // namespace drum::poisson
