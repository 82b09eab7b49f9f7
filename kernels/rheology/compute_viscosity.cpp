#include "kernels/rheology/compute_viscosity.hpp"

#include "core/par_for.hpp"

namespace drum::rheology {

void compute_density(const Grid& g, const MixtureParams& m, const ScalarField& alpha, const ScalarField& c,
                     const ScalarField& rho) {
  const Real r1 = m.phi * m.g1.rho_p, r2 = m.phi * m.g2.rho_p, ra = m.rho_air;
  const bool bi = c.size() > 0;
  par_for("rheology::compute_density", g.all_cells(), KOKKOS_LAMBDA(int i, int j, int k) {
    const Real a = alpha(i, j, k);
    rho(i, j, k) = bi ? mixture_density(a, c(i, j, k), r1, r2, ra) : mixture_density(a, r1, ra);
  });
}

void compute_viscosity(const Grid& g, const MixtureParams& m, const ScalarField& alpha, const ScalarField& c,
                       const ScalarField& gd, const ScalarField& p, const ScalarField& eta) {
  const GrainParams g1 = m.g1, g2 = m.g2;
  const Real ea = m.eta_air;
  const bool bi = c.size() > 0;
  par_for("rheology::compute_viscosity", g.cells(), KOKKOS_LAMBDA(int i, int j, int k) {
    const Real a = alpha(i, j, k), s = gd(i, j, k), q = p(i, j, k);
    eta(i, j, k) = bi ? mixture_viscosity(a, c(i, j, k), s, q, g1, g2, ea) : mixture_viscosity(a, s, q, g1, ea);
  });
}

}  // namespace drum::rheology
