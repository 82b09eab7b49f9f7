// Right-hand side of the implicit viscous solve (core/viscous):
//   (rho_f/dt) u* - div(2 eta D u*) = rho_f (u^n/dt - u^n.grad u^n) + rho_f g - grad p^n.
// The lagged pressure gradient makes the predictor incremental: at rest in
// hydrostatic balance the right-hand side is rho_f u^n / dt exactly.
#include "core/par_for.hpp"
#include "kernels/momentum/momentum_ops.hpp"
#include "kernels/momentum/momentum_point.hpp"

namespace drum::momentum {

void momentum_rhs(const Grid& g, const FaceField& u, const ScalarField& p, const FaceField& rho_f,
                  const Couplings& cpl, Real gravity_y, Real dt, const FaceField& rhs) {
  const Real inv_h = 1 / g.h, inv_dt = 1 / dt;
  const ScalarField ux = u[0], uy = u[1];
  for (int f = 0; f < 2; ++f) {
    const ScalarField b = rhs[f], rf = rho_f[f], c = cpl.c[f], uf = u[f];
    const Real gf = f == 1 ? gravity_y : Real(0);
    par_for("momentum::rhs", g.faces(f), KOKKOS_LAMBDA(int i, int j, int k) {
      const Real adv = f == 0 ? advection_x(ux, uy, i, j, k, inv_h) : advection_y(ux, uy, i, j, k, inv_h);
      const Real plo = f == 0 ? p(i - 1, j, k) : p(i, j - 1, k);
      b(i, j, k) = rf(i, j, k) * (uf(i, j, k) * inv_dt - adv) +
                   face_force(c(i, j, k), rf(i, j, k), gf, plo, p(i, j, k), inv_h);
    });
  }
}

void explicit_acceleration(const Grid& g, const FaceField& u, const ScalarField& p, const FaceField& rho_f,
                           const Couplings& cpl, Real gravity_y, const FaceField& acc) {
  const Real inv_h = 1 / g.h;
  const ScalarField ux = u[0], uy = u[1];
  for (int f = 0; f < 2; ++f) {
    const ScalarField a = acc[f], rf = rho_f[f], c = cpl.c[f];
    const Real gf = f == 1 ? gravity_y : Real(0);
    par_for("momentum::explicit_acceleration", g.faces(f), KOKKOS_LAMBDA(int i, int j, int k) {
      const Real adv = f == 0 ? advection_x(ux, uy, i, j, k, inv_h) : advection_y(ux, uy, i, j, k, inv_h);
      const Real plo = f == 0 ? p(i - 1, j, k) : p(i, j - 1, k);
      const Real force = face_force(c(i, j, k), rf(i, j, k), gf, plo, p(i, j, k), inv_h);
      a(i, j, k) = c(i, j, k) > 0 ? force / rf(i, j, k) - adv : Real(0);
    });
  }
}

}  // namespace drum::momentum
