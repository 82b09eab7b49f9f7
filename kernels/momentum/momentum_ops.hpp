// Launches of the 2D momentum predictor and projection (momentum_point.hpp),
// one file per verb. Every launch runs on the default execution space; the
// caller keeps the ghost layers of u, p and rho valid (halo exchange).
//
//   face_density      rho_f and beta_f = 1/rho_f on every face with both cells stored
//   momentum_rhs      b = rho_f (u/dt - u.grad u) + rho_f g - grad p (coupled faces)
//   divergence_rhs    d = sum_f +-a_f u_f / (h dt) per open cell (Poisson rhs
//                     per full-cell volume, POISSON.md §4)
//   correct_velocity  u_f -= s beta_f (q_R - q_L)/h on coupled faces
//   max_abs / count_nonfinite  reductions over the interior faces (local)
#pragma once

#include "core/fields.hpp"

namespace drum::momentum {

// c: the Poisson couplings of the finest level (c_f > 0 marks coupled faces).
struct Couplings {
  ScalarField c[3];
};

void face_density(const Grid& g, const ScalarField& rho, const FaceField& rho_f, const FaceField& beta_f);

void momentum_rhs(const Grid& g, const FaceField& u, const ScalarField& p, const FaceField& rho_f,
                  const Couplings& cpl, Real gravity_y, Real dt, const FaceField& rhs);

// The explicit acceleration a_f = beta_f (rho_f g - grad p) - u.grad u (for the
// initial pressure: the projection of a gives the p that balances it).
void explicit_acceleration(const Grid& g, const FaceField& u, const ScalarField& p, const FaceField& rho_f,
                           const Couplings& cpl, Real gravity_y, const FaceField& acc);

void divergence_rhs(const Grid& g, const FaceField& u, const ScalarField& kappa, const ScalarField aperture[3],
                    Real dt, const ScalarField& rhs);

void correct_velocity(const Grid& g, const FaceField& u, const ScalarField& q, const FaceField& beta_f,
                      const Couplings& cpl, Real scale);

Real max_abs(const Grid& g, const FaceField& u, const ScalarField aperture[3]);  // over open faces
long count_nonfinite(const Grid& g, const FaceField& u, const ScalarField& p);

}  // namespace drum::momentum
