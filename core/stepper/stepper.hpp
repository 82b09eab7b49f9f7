// The fractional-step time step of the drum (DESIGN.md §2), 2D and 3D, for
// the deviation w = u - U from the rigid rotation U = Omega x r
// (kernels/momentum/momentum_point.hpp has the equation):
//
//   1. dt = min(Co h / max|u|, Co h / (|Omega| R), dt_max)
//   2. VoF advection of alpha (and c) with the divergence-free u^n = U + w^n
//   3. rho, eta from the new alpha; eta from |gd|(w^n) and p^n (lagged)
//   4. predictor (rho_f/dt) w* - div(2 eta D w*) = rho_f (w^n/dt - u^n.grad w^n
//      - Omega x w^n) + rho_f grad Phi - grad p^n, w* = 0 on every no-slip wall
//      (implicit viscous solve, incremental pressure)
//   5. L q = div u*/dt, u = u* - dt beta_f grad q, p = p^n + q, gauge: the
//      volume-weighted mean of p over pure-air cells is 0 (all open cells
//      when there is no air)
// U is discretely divergence free in the cut cells and D(U) = 0 is dropped,
// so a rigid rotation of one fluid (p = rho Phi) is kept to round-off; the
// body force and the pressure share the face density and the gradient on
// the coupled faces, and p^0 is the projection of the initial acceleration,
// so a bed at rest with a flat interface stays at rest to round-off.
// Box domains (DrumSetup::box, make_box_setup): the same step with U = 0,
// Omega = 0, no cut-cell data (empty kappa / apertures read as all open),
// the box's sides in the viscous and Poisson solves, and gravity g split:
// the components along non-periodic axes as the balanced potential
// Phi = g.r, those along periodic axes (an incline's downslope g_x) as the
// constant face force rho_f g_a. Tangential ghosts beyond plane walls are
// mirrored before the strain rate (kernels/momentum/reflect_wall_ghosts.cpp).
// docs/stepper.md lists what is still left out.
#pragma once

#include <memory>

#include "core/pressure/poisson_solver.hpp"
#include "core/run/drum_setup.hpp"
#include "core/viscous/viscous_solver.hpp"
#include "core/vof/advect_vof.hpp"
#include "kernels/momentum/momentum_ops.hpp"
#include "kernels/rheology/compute_viscosity.hpp"

namespace drum {

struct StepStats {
  Real dt = 0;
  int vof_substeps = 0;
  int poisson_iterations = 0;
  Real poisson_residual = 0;
  int viscous_iterations = 0;
  Real viscous_residual = 0;
  Real max_u = 0;     // max |u_f| over the faces after the step (global)
  long nonfinite = 0;  // NaN/inf values of u and p after the step (global)
  int picard = 0;          // extra viscous solves with eta from the latest w* (solver.picard)
  Real picard_change = 0;  // max |w*_k - w*_{k-1}| / max |w*_k| of the last one (0 without Picard)
  long emptied = 0;        // cells the VoF step emptied of grains (global; counted unless keep or no density jump)
  // Wall seconds of the phases on this rank (device fenced at each phase end).
  struct Phases {
    double vof = 0, rheology = 0, momentum = 0, viscous = 0, pressure = 0;
  } seconds;
};

struct StepperOptions {
  Real co = 0.8, dt_max = 0.01;
  // The Courant number's faces: those beside a cell of alpha >= co_alpha; 0:
  // every open face, the air's too (time.co_alpha, docs/stepper.md).
  Real co_alpha = 0;
  Real gravity = 9.81;
  Real poisson_tol = 1e-8, viscous_tol = 1e-8;
  int poisson_max_iterations = 200, viscous_max_cycles = 100;
  bool start_rotating = false;  // step 0 replaces u by the rigid rotation U (init.motion = solid-body)
  bool consistent_transport = true;
  int picard = 0;  // extra predictor solves per step with eta recomputed from w* (solver.picard)  // momentum carried with the VoF mass fluxes (false: advective form)
  // p^n of the cells the VoF step emptied (solver.emptied_pressure, docs/stepper.md).
  momentum::EmptiedMode emptied_pressure = momentum::EmptiedMode::air;
  Real emptied_blend_alpha = 0.1;  // blend's a_e (solver.emptied_blend_alpha)
  // Drum: the PLIC plane of a cut cell in its open polygon (solver.vof_open_polygon,
  // docs/vof.md "Cut cells"; the default); false: in the whole rectangular cell.
  bool vof_open_polygon = true;
  viscous::ViscousOptions viscous;  // multigrid/FGMRES settings of the predictor solve (docs/viscous.md)
};
StepperOptions stepper_options(const Scene& scene);
momentum::EmptiedMode emptied_mode(const std::string& name);  // keep | reset | air | scale | blend
rheology::MixtureParams mixture_params(const Scene& scene);

class Stepper {
 public:
  // s must outlive the stepper (its Decomposition, geometry and state are used in place).
  Stepper(DrumSetup& s, const Scene& scene);
  Stepper(DrumSetup& s, const StepperOptions& opt, const rheology::MixtureParams& mix, Real omega);

  // p from the projection of the initial acceleration (done by the first step).
  pressure::SolveStats initialise_pressure();
  StepStats step();
  Real time_step() const;  // step 1, global
  Real granular_volume() const { return vof_.granular_volume(s_.state.alpha); }
  const vof::VofAdvector& vof() const { return vof_; }
  const ScalarField& density() const { return rho_; }
  const ScalarField& viscosity() const { return eta_; }
  const FaceField& rigid_rotation() const { return urig_; }

 private:
  DrumSetup& s_;
  StepperOptions opt_;
  rheology::MixtureParams mix_;
  Real omega_;
  bool initialised_ = false;
  Real accel_[3] = {0, 0, 0};  // box: gravity along the periodic axes (face force)
  int sides_[3][2] = {{0, 0}, {0, 0}, {0, 0}};  // box: viscous::Side per axis and side
  vof::VofAdvector vof_;
  viscous::ViscousSolver visc_;
  std::unique_ptr<pressure::PoissonSolver> poisson_;
  ScalarField rho_, eta_, gd_, q_, div_, air_w_, phi_, mass_old_, mass_new_, alpha_old_;
  FaceField rho_f_, beta_f_, rhs_, urig_, w_, mflux_, w_tilde_, w_tmp_, w_prev_;

  void update_properties();
  void box_body_force();  // box: Phi over the non-periodic axes, accel_ along the periodic ones
  void strain_rate();     // gd_ from w_ (box: wall ghosts mirrored first)
  void split_velocity();  // w = u - U, ghosts included
  void advect(Real dt, StepStats& out);  // VoF step, then p^n of the emptied cells (solver.emptied_pressure)
  void cell_mass(const ScalarField& mass);  // kappa rho(alpha, c), every stored cell
  void transport(Real dt, Real cfl);        // w_tilde_ from w_ and the VoF fluxes
  viscous::SolveStats predictor(Real dt, StepStats& out);  // w_ = w*, with the Picard passes
  momentum::Couplings couplings() const;
  momentum::PredictorInputs predictor_inputs() const;
  pressure::SolveStats project(Real dt);
  void set_gauge();
};

}  // namespace drum
