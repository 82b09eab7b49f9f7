// Launches of the momentum predictor and projection (momentum_point.hpp), one
// file per verb, for the deviation w = u - U from the rigid rotation U.
// Every launch runs on the default execution space; the caller keeps the
// ghost layers of u, w, p, phi and rho valid (halo exchange).
//
//   rigid_rotation    U on every stored face, discretely divergence free
//   body_potential    Phi = -g y + Omega^2 |r|^2 / 2 at the cell centres
//   face_density      rho_f and beta_f = 1/rho_f on every face with both cells stored
//   relax_emptied_pressure  p^n of cells the VoF step emptied (reset / air / scale)
//   mass_fluxes, transport_step   consistent transport of w with the VoF mass fluxes
//   momentum_rhs      b = rho_f (w/dt - u.grad w - Omega x w) + rho_f grad Phi - grad p
//   explicit_acceleration   a = beta_f (rho_f grad Phi - grad p) - u.grad w - Omega x w
//   divergence_rhs    d = sum_f +-a_f u_f / (h dt) per open cell (Poisson rhs
//                     per full-cell volume, POISSON.md §4)
//   correct_velocity  u_f -= s beta_f (q_R - q_L)/h on coupled faces
//   max_abs / count_nonfinite  reductions over the interior faces (local)
//   box_potential     Phi = g.r over the non-periodic axes (box domains)
//   reflect_wall_ghosts  tangential ghost faces beyond box walls mirrored
//                     (odd no-slip, even free-slip) for the strain rate
// Box domains pass EMPTY kappa / aperture Views: every launch then reads
// kappa = a_f = 1 (no cut-cell storage).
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
// w_tilde: w transported consistently with the VoF (transport_step); when
// empty, the advective form u.grad w (first-order upwind) is used instead.
// accel: a constant body acceleration per face family added as rho_f accel_f
// on the coupled faces (gravity along a periodic axis, which has no
// periodic potential); 0 in drums.
struct PredictorInputs {
  FaceField u, w, w_tilde, rho_f;
  ScalarField p, phi;
  Couplings cpl;
  Real omega = 0;
  Real accel[3] = {0, 0, 0};
};

// The VoF step's face fluxes (core/vof record_fluxes: F granular, Fq
// species-1 volume, units h^d; Fq[0] empty when mono-disperse) and the face
// velocity it used; rho_g = phi rho_p per species.
struct MassFluxInputs {
  FaceField u, F, Fq;
  ScalarField aperture[3];
  Real dt = 0, rho_g1 = 0, rho_g2 = 0, rho_air = 0;
};
// M: mass flux through every stored face, kg / h^d (transport_momentum.cpp).
void mass_fluxes(const Grid& g, const MassFluxInputs& in, const FaceField& M);

// Staggered consistent transport of w (transport_momentum.cpp): mass_old and
// mass_new are kappa rho per cell before and after the VoF step (ghosts
// valid), M the mass fluxes, w the deviation (ghost faces valid).
struct TransportInputs {
  FaceField M, w;
  ScalarField mass_old, mass_new;
};
// Sub-step `sub` of `nsub`: w_new from in.w (interior faces of the block).
void transport_step(const Grid& g, const TransportInputs& in, int sub, int nsub, const FaceField& w_new);

void rigid_rotation(const Grid& g, const geom::DrumMetric& m, Real omega, const FaceField& U);
void body_potential(const Grid& g, const geom::DrumMetric& m, Real omega, Real gravity, const ScalarField& phi);

// Phi = sum_a g_pot[a] x_a at the cell centres (every stored cell).
void box_potential(const Grid& g, const Real g_pot[3], const ScalarField& phi);
// side[a][s]: 0 periodic (left alone), 1 no-slip, 2 free-slip, as viscous::Side.
void reflect_wall_ghosts(const Grid& g, const int side[3][2], const FaceField& w);

void face_density(const Grid& g, const ScalarField& rho, const FaceField& rho_f, const FaceField& beta_f);

// p^n of the cells the VoF step emptied (emptied_pressure.cpp): keep it,
// reset it to the air gauge 0, set it to the air at rest rho_air (Phi -
// phi_air), or scale its excess over that air value by alpha^{n+1}/alpha^n
// where alpha fell. alpha_old: alpha^n; phi_air: <Phi> over the pure-air
// cells of alpha^n (air_potential_terms of emptied_point.hpp, summed by the caller).
// blend (continuous in alpha^n and alpha^{n+1}, no threshold): p = p_air +
// (1 - L) (p^n - p_air), p_air = rho_air Phi + air_gauge, L of emptied_point.hpp.
enum class EmptiedMode { keep, reset, air, scale, blend };
struct EmptiedInputs {
  ScalarField alpha_old, alpha_new, phi;
  EmptiedMode mode = EmptiedMode::air;
  Real air_alpha = 1e-6, rho_air = 0, phi_air = 0;
  Real air_gauge = 0;      // blend: <p^n - rho_air Phi>_air (air_gauge_terms, summed by the caller)
  Real blend_alpha = 0.1;  // blend: cells ending above it keep p^n bit for bit
};
// Returns the block's emptied cells (alpha^n > air_alpha >= alpha^{n+1});
// interior cells only, the caller exchanges p.
long relax_emptied_pressure(const Grid& g, const EmptiedInputs& in, const ScalarField& p);

void momentum_rhs(const Grid& g, const PredictorInputs& in, Real dt, const FaceField& rhs);
// (for the initial pressure: the projection of a gives the p that balances it)
void explicit_acceleration(const Grid& g, const PredictorInputs& in, const FaceField& acc);

void divergence_rhs(const Grid& g, const FaceField& u, const ScalarField& kappa, const ScalarField aperture[3],
                    Real dt, const ScalarField& rhs);

void correct_velocity(const Grid& g, const FaceField& u, const ScalarField& q, const FaceField& beta_f,
                      const Couplings& cpl, Real scale);

// max |u_f| over the open faces; with alpha given, only over the faces beside
// a cell of alpha >= alpha_min (the granular Courant number, time.co_phase).
Real max_abs(const Grid& g, const FaceField& u, const ScalarField aperture[3], const ScalarField& alpha = {},
             Real alpha_min = 0);
long count_nonfinite(const Grid& g, const FaceField& u, const ScalarField& p);

}  // namespace drum::momentum
