#include "kernels/rheology/strain_rate.hpp"

#include "core/par_for.hpp"
#include "kernels/rheology/strain_rate_point.hpp"

namespace drum::rheology {

void strain_rate(const Grid& g, const FaceField& u, const ScalarField& gd) {
  const ScalarField ux = u[0], uy = u[1];
  const Real inv_h = 1 / g.h;
  if (g.dim == 3) {
    const ScalarField uz = u[2];
    par_for("rheology::strain_rate_3d", g.cells(), KOKKOS_LAMBDA(int i, int j, int k) {
      gd(i, j, k) = shear_rate_3d(ux, uy, uz, i, j, k, inv_h);
    });
    return;
  }
  par_for("rheology::strain_rate", g.cells(), KOKKOS_LAMBDA(int i, int j, int k) {
    gd(i, j, k) = shear_rate_2d(ux, uy, i, j, k, inv_h);
  });
}

}  // namespace drum::rheology
