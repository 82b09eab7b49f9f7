// y = A x and the active-cell mask (poisson_point.hpp).
#include "core/par_for.hpp"
#include "kernels/poisson/poisson_ops.hpp"

namespace drum::poisson {

void apply_poisson(const Grid& g, const PoissonCoef& A, const ScalarField& x, const ScalarField& y) {
  par_for("poisson::apply", g.cells(), KOKKOS_LAMBDA(int i, int j, int k) { y(i, j, k) = apply_at(A, x, i, j, k); });
}

void active_mask(const Grid& g, const PoissonCoef& A, const ScalarField& mask) {
  par_for("poisson::active_mask", g.cells(),
          KOKKOS_LAMBDA(int i, int j, int k) { mask(i, j, k) = diag_at(A, i, j, k) > 0 ? Real(1) : Real(0); });
}

}  // namespace drum::poisson
