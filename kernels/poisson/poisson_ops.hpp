// Launches of the cut-cell Poisson operator (poisson_point.hpp), one file per
// verb: apply_poisson.cpp, compute_residual.cpp, face_coefficients.cpp.
// Every launch runs on the default execution space over interior cells of
// the block; the caller fills the ghost layer (halo or boundary) first.
#pragma once

#include "kernels/poisson/poisson_point.hpp"

namespace drum::poisson {

// Cut-cell metric: volume fraction kappa (cells) and face apertures. Empty
// Views mean a box scene without cut cells (kappa = a = 1 everywhere).
struct PoissonMetric {
  ScalarField kappa;
  ScalarField aperture[3];
  bool has_cut_cells() const { return kappa.size() > 0; }
};

// Boundary type of each side of the global box.
enum class BoundaryType { wall = 0, dirichlet = 1, periodic = 2 };
struct BoxBoundary {
  BoundaryType side[3][2] = {{BoundaryType::wall, BoundaryType::wall},
                             {BoundaryType::wall, BoundaryType::wall},
                             {BoundaryType::wall, BoundaryType::wall}};
  bool any_dirichlet() const {
    for (int a = 0; a < 3; ++a)
      for (int s = 0; s < 2; ++s)
        if (side[a][s] == BoundaryType::dirichlet) return true;
    return false;
  }
};

// y = A x over the interior cells.
void apply_poisson(const Grid& g, const PoissonCoef& A, const ScalarField& x, const ScalarField& y);

// r = b - A x over the interior cells; returns the local sum of r^2.
Real compute_residual(const Grid& g, const PoissonCoef& A, const ScalarField& x, const ScalarField& b,
                      const ScalarField& r);

// c_f = a_f / (rho_f h^2) on every face of the block (block-boundary faces
// included) from cell densities rho whose ghost layer is valid. Faces touching
// a closed cell (kappa = 0) or a wall side get 0, Dirichlet sides 2 a / (rho h^2).
void face_coefficients(const Grid& g, const PoissonMetric& m, const BoxBoundary& bc, const ScalarField& rho,
                       bool harmonic, const PoissonCoef& A);

// Same from given face coefficients beta_f = 1/rho_f (e.g. from the face-
// averaged alpha of the VoF): c_f = a_f beta_f / h^2 with the same rules.
void face_coefficients_from_beta(const Grid& g, const PoissonMetric& m, const BoxBoundary& bc,
                                 const ScalarField beta[3], const PoissonCoef& A);

// mask = 1 where the cell is active (D_c > 0), else 0; interior cells only.
void active_mask(const Grid& g, const PoissonCoef& A, const ScalarField& mask);

}  // namespace drum::poisson
