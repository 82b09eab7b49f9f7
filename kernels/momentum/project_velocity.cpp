// The two halves of the projection (DESIGN.md §2 step 5) around the Poisson
// solve L q = div u*/dt with L the operator of core/pressure (couplings
// c_f = a_f beta_f / h^2): the correction u -= dt beta_f grad q on exactly
// the coupled faces makes sum_f +-a_f u_f vanish to the Poisson residual.
#include "core/kokkos_compat.hpp"
#include "core/par_for.hpp"
#include "kernels/momentum/momentum_ops.hpp"

namespace drum::momentum {

void divergence_rhs(const Grid& g, const FaceField& u, const ScalarField& kappa, const ScalarField aperture[3],
                    Real dt, const ScalarField& rhs) {
  const Real s = 1 / (g.h * dt);
  const ScalarField ux = u[0], uy = u[1], ax = aperture[0], ay = aperture[1];
  const ScalarField uz = g.dim == 3 ? u[2] : ScalarField(), az = g.dim == 3 ? aperture[2] : ScalarField();
  const int dim = g.dim;
  if (kappa.size() == 0) {  // box: every cell and face open
    par_for("momentum::divergence_rhs_box", g.cells(), KOKKOS_LAMBDA(int i, int j, int k) {
      Real d = ux(i + 1, j, k) - ux(i, j, k) + uy(i, j + 1, k) - uy(i, j, k);
      if (dim == 3) d += uz(i, j, k + 1) - uz(i, j, k);
      rhs(i, j, k) = d * s;
    });
    return;
  }
  par_for("momentum::divergence_rhs", g.cells(), KOKKOS_LAMBDA(int i, int j, int k) {
    Real d = ax(i + 1, j, k) * ux(i + 1, j, k) - ax(i, j, k) * ux(i, j, k) + ay(i, j + 1, k) * uy(i, j + 1, k) -
             ay(i, j, k) * uy(i, j, k);
    if (dim == 3) d += az(i, j, k + 1) * uz(i, j, k + 1) - az(i, j, k) * uz(i, j, k);
    rhs(i, j, k) = kappa(i, j, k) > 0 ? d * s : Real(0);
  });
}

void correct_velocity(const Grid& g, const FaceField& u, const ScalarField& q, const FaceField& beta_f,
                      const Couplings& cpl, Real scale) {
  const Real s = scale / g.h;
  for (int f = 0; f < g.dim; ++f) {
    const ScalarField uf = u[f], bf = beta_f[f], c = cpl.c[f];
    par_for("momentum::correct_velocity", g.faces(f), KOKKOS_LAMBDA(int i, int j, int k) {
      const int il = f == 0 ? i - 1 : i, jl = f == 1 ? j - 1 : j, kl = f == 2 ? k - 1 : k;
      if (c(i, j, k) > 0) uf(i, j, k) -= s * bf(i, j, k) * (q(i, j, k) - q(il, jl, kl));
    });
  }
}

Real max_abs(const Grid& g, const FaceField& u, const ScalarField aperture[3], const ScalarField& alpha,
             Real alpha_min) {
  Real m = 0;
  const bool phase = alpha.size() > 0;  // empty: every open face counts
  for (int f = 0; f < g.dim; ++f) {
    const ScalarField uf = u[f], af = aperture[f], al = alpha;
    const bool cut = af.size() > 0;  // empty: a box, every face open
    const int di = f == 0, dj = f == 1, dk = f == 2;
    Real mf = 0;
    par_reduce("momentum::max_abs", g.faces(f), KOKKOS_LAMBDA(int i, int j, int k, Real& acc) {
      const bool open = !cut || af(i, j, k) > 0;
      const bool counted = !phase || kmath::max(al(i, j, k), al(i - di, j - dj, k - dk)) >= alpha_min;
      const Real a = open && counted ? kmath::fabs(uf(i, j, k)) : Real(0);
      if (a > acc) acc = a;
    }, Kokkos::Max<Real>(mf));
    m = mf > m ? mf : m;
  }
  return m;
}

long count_nonfinite(const Grid& g, const FaceField& u, const ScalarField& p) {
  long n = 0;
  for (int f = -1; f < g.dim; ++f) {
    const ScalarField v = f < 0 ? p : u[f];
    long nf = 0;
    par_reduce("momentum::count_nonfinite", f < 0 ? g.cells() : g.faces(f), KOKKOS_LAMBDA(int i, int j, int k, long& acc) {
      const Real x = v(i, j, k);
      if (!(x - x == 0)) acc += 1;  // NaN and +-inf
    }, Kokkos::Sum<long>(nf));
    n += nf;
  }
  return n;
}

}  // namespace drum::momentum
