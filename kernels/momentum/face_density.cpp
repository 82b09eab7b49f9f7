// rho_f = (rho_L + rho_R)/2 and beta_f = 1/rho_f on every face whose two
// cells are stored (block faces and the ghost faces between ghost cells).
#include "core/par_for.hpp"
#include "kernels/momentum/momentum_ops.hpp"

namespace drum::momentum {

void face_density(const Grid& g, const ScalarField& rho, const FaceField& rho_f, const FaceField& beta_f) {
  for (int f = 0; f < g.dim; ++f) {
    Range3 r = g.all_faces(f);
    r.lo[f] = 1;
    r.hi[f] -= 1;
    const ScalarField rf = rho_f[f], bf = beta_f[f];
    par_for("momentum::face_density", r, KOKKOS_LAMBDA(int i, int j, int k) {
      const int il = f == 0 ? i - 1 : i, jl = f == 1 ? j - 1 : j, kl = f == 2 ? k - 1 : k;
      const Real d = Real(0.5) * (rho(il, jl, kl) + rho(i, j, k));
      rf(i, j, k) = d;
      bf(i, j, k) = d > 0 ? 1 / d : Real(0);
    });
  }
}

}  // namespace drum::momentum
