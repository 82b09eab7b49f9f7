// Mixture density and viscosity at cell centres (DESIGN.md §1, jfp_point.hpp):
//   rho = alpha phi rho_p + (1 - alpha) rho_air            (every stored cell)
//   eta = alpha eta_gp(|gd|, p) + (1 - alpha) eta_air      (interior cells)
// bi-disperse (c non-empty): the species mix inside the granular phase.
#pragma once

#include "core/fields.hpp"
#include "kernels/rheology/jfp_point.hpp"

namespace drum::rheology {

struct MixtureParams {
  GrainParams g1, g2;   // g2 used only when c is non-empty
  Real phi = 0.6;       // solid fraction of the granular phase
  Real rho_air = 1.2, eta_air = 1.8e-5;
};

void compute_density(const Grid& g, const MixtureParams& m, const ScalarField& alpha, const ScalarField& c,
                     const ScalarField& rho);
void compute_viscosity(const Grid& g, const MixtureParams& m, const ScalarField& alpha, const ScalarField& c,
                       const ScalarField& gd, const ScalarField& p, const ScalarField& eta);

}  // namespace drum::rheology
