// Vector kernels of the viscous Krylov/multigrid on face fields.
#include "core/par_for.hpp"
#include "kernels/viscous/viscous_ops.hpp"

namespace drum::viscous {

void set_zero(const Grid& g, const FaceField& x) {
  for (int f = 0; f < g.dim; ++f) Kokkos::deep_copy(x[f], Real(0));
}

void axpby(const Grid& g, Real a, const FaceField& x, Real b, const FaceField& y) {
  for (int f = 0; f < g.dim; ++f) {
    const ScalarField xf = x[f], yf = y[f];
    par_for("viscous::axpby", g.all_faces(f), KOKKOS_LAMBDA(const int i, const int j, const int k) {
      yf(i, j, k) = a * xf(i, j, k) + b * yf(i, j, k);
    });
  }
}

}  // namespace drum::viscous
