// Launches of the momentum predictor and projection (momentum_point.hpp), one
// file per verb, for the deviation w = u - U from the rigid rotation U.
// Every launch runs on the default execution space; the caller keeps the
// ghost layers of u, w, p, phi and rho valid (halo exchange).
//
//   rigid_rotation    U on every stored face, discretely divergence free
//   body_potential    Phi = -g y + Omega^2 |r|^2 / 2 at the cell centres
//   face_density      rho_f and beta_f = 1/rho_f on every face with both cells stored
//   momentum_rhs      b = rho_f (w/dt - u.grad w - Omega x w) + rho_f grad Phi - grad p
//   explicit_acceleration   a = beta_f (rho_f grad Phi - grad p) - u.grad w - Omega x w
//   divergence_rhs    d = sum_f +-a_f u_f / (h dt) per open cell (Poisson rhs
//                     per full-cell volume, POISSON.md §4)
//   correct_velocity  u_f -= s beta_f (q_R - q_L)/h on coupled faces
//   max_abs / count_nonfinite  reductions over the interior faces (local)
#pragma once

#include "core/fields.hpp"
#include "core/geometry/drum_metric.hpp"

namespace drum::momentum {

// c: the Poisson couplings of the finest level (c_f > 0 marks coupled faces).
struct Couplings {
  ScalarField c[3];
};

// The terms of the predictor that do not depend on the unknown: u the whole
// velocity (advecting), w the deviation (advected), p^n, Phi, rho_f.
struct PredictorInputs {
  FaceField u, w, rho_f;
  ScalarField p, phi;
  Couplings cpl;
  Real omega = 0;
};

void rigid_rotation(const Grid& g, const geom::DrumMetric& m, Real omega, const FaceField& U);
void body_potential(const Grid& g, const geom::DrumMetric& m, Real omega, Real gravity, const ScalarField& phi);

void face_density(const Grid& g, const ScalarField& rho, const FaceField& rho_f, const FaceField& beta_f);

void momentum_rhs(const Grid& g, const PredictorInputs& in, Real dt, const FaceField& rhs);
// (for the initial pressure: the projection of a gives the p that balances it)
void explicit_acceleration(const Grid& g, const PredictorInputs& in, const FaceField& acc);

void divergence_rhs(const Grid& g, const FaceField& u, const ScalarField& kappa, const ScalarField aperture[3],
                    Real dt, const ScalarField& rhs);

void correct_velocity(const Grid& g, const FaceField& u, const ScalarField& q, const FaceField& beta_f,
                      const Couplings& cpl, Real scale);

Real max_abs(const Grid& g, const FaceField& u, const ScalarField aperture[3]);  // over open faces
long count_nonfinite(const Grid& g, const FaceField& u, const ScalarField& p);

}  // namespace drum::momentum
