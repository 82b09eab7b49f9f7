#include "core/stepper/stepper.hpp"

#include <mpi.h>

#include <cmath>
#include <stdexcept>

#include "core/par_for.hpp"
#include "core/repro_sum.hpp"
#include "kernels/momentum/emptied_point.hpp"
#include "core/pressure/bench_metric.hpp"
#include "kernels/rheology/barker_gray.hpp"
#include "kernels/rheology/strain_rate.hpp"

namespace drum {

namespace {
// A cell is pure air at alpha <= kAirAlpha: the VoF's round-off leaves ~1e-17.
constexpr Real kAirAlpha = 1e-6;
}  // namespace

momentum::EmptiedMode emptied_mode(const std::string& name) {
  if (name == "keep") return momentum::EmptiedMode::keep;
  if (name == "reset") return momentum::EmptiedMode::reset;
  if (name == "air") return momentum::EmptiedMode::air;
  if (name == "scale") return momentum::EmptiedMode::scale;
  if (name == "blend") return momentum::EmptiedMode::blend;
  throw std::invalid_argument("solver.emptied_pressure = '" + name + "': must be keep, reset, air, scale or blend");
}

StepperOptions stepper_options(const Scene& scene) {
  StepperOptions o;
  o.co = scene.time.co;
  o.co_alpha = scene.time.co_alpha;
  o.dt_max = scene.time.dt_max;
  o.poisson_tol = scene.solver.poisson_tol;
  o.viscous_tol = scene.solver.viscous_tol;
  o.start_rotating = scene.init.motion == "solid-body";
  o.picard = scene.solver.picard;
  o.emptied_pressure = emptied_mode(scene.solver.emptied_pressure);
  o.emptied_blend_alpha = scene.solver.emptied_blend_alpha;
  o.vof_open_polygon = scene.solver.vof_open_polygon;
  o.poisson_max_iterations = scene.solver.poisson_max_iterations;
  o.viscous_max_cycles = scene.solver.viscous_max_cycles;
  o.viscous.pre_sweeps = o.viscous.post_sweeps = scene.solver.viscous_sweeps;
  o.viscous.corner_sweeps = scene.solver.viscous_block_sweeps;
  o.viscous.stiff_sweeps = scene.solver.viscous_stiff_sweeps;
  o.viscous.restart = scene.solver.viscous_restart;
  o.viscous.odd_coarsening = scene.solver.viscous_odd_coarsening;
  o.viscous.side_transfer = scene.solver.viscous_side_transfer;
  o.viscous.plane_shear = scene.solver.viscous_plane_shear;
  o.viscous.scaled_guess = scene.solver.viscous_scaled_guess;
  o.viscous.wall_layers = scene.solver.viscous_wall_layers;
  o.viscous.wall_band = scene.solver.viscous_wall_band;
  o.viscous.coarse_direct = scene.solver.viscous_coarse_direct ? 1 : 0;
  o.viscous.coarse_direct_max = scene.solver.viscous_coarse_direct_max;
  return o;
}

rheology::MixtureParams mixture_params(const Scene& scene) {
  rheology::MixtureParams m;
  const auto& mt = scene.material;
  m.g1 = rheology::GrainParams{mt.rho_p, mt.d_p, mt.mu_s, mt.mu_2, mt.i0, mt.eta_max};
  m.g2 = m.g1;
  if (scene.species2) {
    const Species& s2 = *scene.species2;
    m.g2 = rheology::GrainParams{s2.rho_p, s2.d_p, s2.mu_s, s2.mu_2, mt.i0, mt.eta_max};
  }
  // The loader has checked that both curves have an I_N (scene_validate.cpp).
  if (scene.rheology.law == "barker-gray" && !(rheology::barker_gray_setup(m.g1) && rheology::barker_gray_setup(m.g2)))
    throw std::invalid_argument("rheology.law = 'barker-gray': a mu(I) curve without a well-posed range");
  m.phi = mt.phi;
  m.rho_air = scene.air.rho;
  m.eta_air = scene.air.eta;
  return m;
}

Stepper::Stepper(DrumSetup& s, const Scene& scene)
    : Stepper(s, stepper_options(scene), mixture_params(scene), scene.drum.omega) {}

namespace {

// Drum: the PLIC plane of a cut cell in its open polygon (VofAdvector(dec,
// geom), the default: no wall film, less air in the bed, docs/vof.md), or
// in the whole rectangular cell (solver.vof_open_polygon = false).
vof::VofAdvector make_vof(const DrumSetup& s, bool open_polygon) {
  if (s.box) return vof::VofAdvector(*s.dec);
  if (open_polygon) return vof::VofAdvector(*s.dec, s.geom);
  return vof::VofAdvector(*s.dec, s.geom.kappa, s.geom.aperture);
}

// The viscous solve is for w, which vanishes on every no-slip wall: its
// domain is the drum at rest, or the box with its sides.
viscous::ViscousDomain viscous_domain(const DrumSetup& s) {
  if (!s.box) return viscous::drum_domain(s.shape.radius, 0, s.shape.cx, s.shape.cy);
  viscous::ViscousDomain d;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 2; ++b) d.side[a][b] = s.box_spec.side[a][b];
  return d;
}

pressure::BoxBoundary poisson_boundary(const DrumSetup& s) {
  pressure::BoxBoundary bc;
  if (s.box)
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 2; ++b)
        if (s.box_spec.periodic(a)) bc.side[a][b] = pressure::BoundaryType::periodic;
  return bc;
}

}  // namespace

Stepper::Stepper(DrumSetup& s, const StepperOptions& opt, const rheology::MixtureParams& mix, Real omega)
    : s_(s), opt_(opt), mix_(mix), omega_(s.box ? Real(0) : omega), vof_(make_vof(s, opt.vof_open_polygon)),
      visc_(*s.dec, viscous_domain(s), opt.viscous) {
  const Grid& g = s.local();
  pressure::MgOptions mg;
  mg.tol = opt.poisson_tol;
  mg.max_iterations = opt.poisson_max_iterations;
  const pressure::PoissonMetric metric = s.box ? pressure::PoissonMetric{} : pressure::poisson_metric(s.geom);
  poisson_ = std::make_unique<pressure::PoissonSolver>(*s.dec, metric, poisson_boundary(s), mg);
  rho_ = make_cell_field(g, "stepper::rho");
  eta_ = make_cell_field(g, "stepper::eta");
  gd_ = make_cell_field(g, "stepper::gd");
  q_ = make_cell_field(g, "stepper::q");
  div_ = make_cell_field(g, "stepper::div");
  air_w_ = make_cell_field(g, "stepper::air_w");
  phi_ = make_cell_field(g, "stepper::phi");
  rho_f_ = FaceField(g, "stepper::rho_f");
  beta_f_ = FaceField(g, "stepper::beta_f");
  rhs_ = FaceField(g, "stepper::rhs");
  urig_ = FaceField(g, "stepper::U");
  w_ = FaceField(g, "stepper::w");
  if (opt.consistent_transport) {
    vof_.record_fluxes(s.state.bidisperse());
    mass_old_ = make_cell_field(g, "stepper::mass_old");
    mass_new_ = make_cell_field(g, "stepper::mass_new");
    mflux_ = FaceField(g, "stepper::mass_flux");
    w_tilde_ = FaceField(g, "stepper::w_tilde");
    w_tmp_ = FaceField(g, "stepper::w_tmp");
  }
  if (opt.picard > 0) w_prev_ = FaceField(g, "stepper::w_prev");
  if (s.box) {
    box_body_force();  // U = 0: urig_ stays zero
    return;
  }
  momentum::rigid_rotation(g, s.geom.metric, omega, urig_);
  momentum::body_potential(g, s.geom.metric, omega, opt.gravity, phi_);
}

// g_a x_a is not periodic along a periodic axis: that component drives the
// flow as the face force rho_f g_a; the others are the balanced potential.
void Stepper::box_body_force() {
  const BoxSpec& b = s_.box_spec;
  Real g_pot[3] = {0, 0, 0};
  for (int a = 0; a < s_.local().dim; ++a) {
    (b.periodic(a) ? accel_[a] : g_pot[a]) = b.gravity[a];
    for (int k = 0; k < 2; ++k) sides_[a][k] = int(b.side[a][k]);
  }
  momentum::box_potential(s_.local(), g_pot, phi_);
}

void Stepper::strain_rate() {
  if (s_.box) momentum::reflect_wall_ghosts(s_.local(), sides_, w_);
  rheology::strain_rate(s_.local(), w_, gd_);
}

void Stepper::split_velocity() {
  const Grid& g = s_.local();
  for (int f = 0; f < g.dim; ++f) {
    const ScalarField u = s_.state.u[f], U = urig_[f], w = w_[f];
    par_for("stepper::split_velocity", g.all_faces(f), KOKKOS_LAMBDA(int i, int j, int k) {
      w(i, j, k) = u(i, j, k) - U(i, j, k);
    });
  }
}

void Stepper::cell_mass(const ScalarField& mass) {
  const Grid& g = s_.local();
  rheology::compute_density(g, mix_, s_.state.alpha, s_.state.c, rho_);
  const ScalarField rho = rho_, kappa = s_.geom.kappa;
  if (s_.box) {
    Kokkos::deep_copy(mass, rho);
    return;
  }
  par_for("stepper::cell_mass", g.all_cells(), KOKKOS_LAMBDA(int i, int j, int k) {
    mass(i, j, k) = kappa(i, j, k) * rho(i, j, k);
  });
}

// Sub-steps so that sum_a |u_a| dt/h of each stays below 0.9 (the upwind
// bound of the unsplit transport).
void Stepper::transport(Real dt, Real cfl) {
  const Grid& g = s_.local();
  momentum::MassFluxInputs mf;
  mf.u = s_.state.u;
  mf.F = vof_.granular_flux();
  if (s_.state.bidisperse()) mf.Fq = vof_.species_flux();
  for (int a = 0; a < g.dim; ++a) mf.aperture[a] = s_.geom.aperture[a];
  mf.dt = dt;
  mf.rho_g1 = mix_.phi * mix_.g1.rho_p;
  mf.rho_g2 = mix_.phi * mix_.g2.rho_p;
  mf.rho_air = mix_.rho_air;
  momentum::mass_fluxes(g, mf, mflux_);
  const int nsub = std::max(1, int(std::ceil(g.dim * cfl / Real(0.9))));
  momentum::TransportInputs in;
  in.M = mflux_;
  in.mass_old = mass_old_;
  in.mass_new = mass_new_;
  FaceField src = w_, dst = w_tilde_;
  for (int n = 0; n < nsub; ++n) {
    in.w = src;
    momentum::transport_step(g, in, n, nsub, dst);
    s_.dec->exchange(dst);
    src = dst;
    dst = (n % 2 == 0) ? w_tmp_ : w_tilde_;
  }
  if (src[0].data() != w_tilde_[0].data())
    for (int f = 0; f < g.dim; ++f) Kokkos::deep_copy(w_tilde_[f], src[f]);
}

// The implicit viscous solve; each Picard pass recomputes eta from |gd|(w*)
// (with p^n, as the first pass) and solves again from w*. out.viscous_iterations
// collects the cycles of the earlier passes; the last pass's stats are returned.
viscous::SolveStats Stepper::predictor(Real dt, StepStats& out) {
  const Grid& g = s_.local();
  State& st = s_.state;
  viscous::SolveStats vs = visc_.solve(w_, rhs_, dt, opt_.viscous_tol, opt_.viscous_max_cycles);
  for (int k = 0; k < opt_.picard; ++k) {
    out.viscous_iterations += vs.iterations;
    for (int f = 0; f < g.dim; ++f) Kokkos::deep_copy(w_prev_[f], w_[f]);
    strain_rate();
    rheology::compute_viscosity(g, mix_, st.alpha, st.c, gd_, st.p, eta_);
    visc_.update(rho_f_, eta_);
    vs = visc_.solve(w_, rhs_, dt, opt_.viscous_tol, opt_.viscous_max_cycles);
    for (int f = 0; f < g.dim; ++f) {
      const ScalarField a = w_prev_[f], b = w_[f];
      par_for("stepper::picard_change", g.faces(f), KOKKOS_LAMBDA(int i, int j, int kk) { a(i, j, kk) = b(i, j, kk) - a(i, j, kk); });
    }
    const Real dw = s_.dec->max(momentum::max_abs(g, w_prev_, s_.geom.aperture));
    const Real wm = s_.dec->max(momentum::max_abs(g, w_, s_.geom.aperture));
    out.picard = k + 1;
    out.picard_change = wm > 0 ? dw / wm : dw;
  }
  return vs;
}

momentum::PredictorInputs Stepper::predictor_inputs() const {
  momentum::PredictorInputs in;
  in.u = s_.state.u;
  in.w = w_;
  in.rho_f = rho_f_;
  in.p = s_.state.p;
  in.phi = phi_;
  in.cpl = couplings();
  in.omega = omega_;
  for (int a = 0; a < 3; ++a) in.accel[a] = accel_[a];
  return in;
}

momentum::Couplings Stepper::couplings() const {
  momentum::Couplings c;
  for (int f = 0; f < s_.local().dim; ++f) c.c[f] = poisson_->level(0).A.c[f];
  return c;
}

// Step 3: rho (all cells), rho_f, beta_f, eta from |gd|(u) and p; the
// Poisson and viscous operators follow.
void Stepper::update_properties() {
  const Grid& g = s_.local();
  State& st = s_.state;
  vof_.fill_ghosts(st.alpha);
  if (st.bidisperse()) vof_.fill_ghosts(st.c);
  rheology::compute_density(g, mix_, st.alpha, st.c, rho_);
  momentum::face_density(g, rho_, rho_f_, beta_f_);
  strain_rate();
  rheology::compute_viscosity(g, mix_, st.alpha, st.c, gd_, st.p, eta_);
  poisson_->set_beta(beta_f_.comp);
  visc_.update(rho_f_, eta_);
}

Real Stepper::time_step() const {
  const ScalarField phase = opt_.co_alpha > 0 ? s_.state.alpha : ScalarField();
  const Real umax = s_.dec->max(momentum::max_abs(s_.local(), s_.state.u, s_.geom.aperture, phase, opt_.co_alpha));
  const Real h = s_.local().h;
  Real dt = opt_.dt_max;
  if (umax > 0) dt = std::min(dt, opt_.co * h / umax);
  if (omega_ != 0) dt = std::min(dt, opt_.co * h / (std::fabs(omega_) * s_.shape.radius));
  return dt;
}

// Step 5: L q = div u / dt, u -= dt beta grad q, p += q, gauge, halos.
pressure::SolveStats Stepper::project(Real dt) {
  const Grid& g = s_.local();
  State& st = s_.state;
  momentum::divergence_rhs(g, st.u, s_.geom.kappa, s_.geom.aperture, dt, div_);
  Kokkos::deep_copy(q_, Real(0));
  const pressure::SolveStats ps = poisson_->solve(div_, q_);
  s_.dec->exchange(q_);
  momentum::correct_velocity(g, st.u, q_, beta_f_, couplings(), dt);
  const ScalarField p = st.p, q = q_;
  par_for("stepper::add_pressure", g.cells(), KOKKOS_LAMBDA(int i, int j, int k) { p(i, j, k) += q(i, j, k); });
  set_gauge();
  s_.dec->exchange(st.p);
  s_.dec->exchange(st.u);
  return ps;
}

// Pure-air cells (alpha <= kAirAlpha) weighted by their open volume; a drum without
// air falls back to the mean over all open cells.
void Stepper::set_gauge() {
  const Grid& g = s_.local();
  const ScalarField a = s_.state.alpha, kappa = s_.geom.kappa, w = air_w_;
  const Real air_alpha = kAirAlpha;
  const bool cut = !s_.box;  // a box has no kappa: every cell open
  const Real air = s_.dec->sum(par_sum("stepper::air_weight", g.cells(), KOKKOS_LAMBDA(int i, int j, int k) {
    const Real v = a(i, j, k) <= air_alpha ? (cut ? kappa(i, j, k) : Real(1)) : Real(0);
    w(i, j, k) = v;
    return v;
  }));
  if (!(air > 0)) {
    if (cut) Kokkos::deep_copy(w, kappa);
    else Kokkos::deep_copy(w, Real(1));
  }
  poisson_->shift_to_zero_mean(s_.state.p, w);
}

pressure::SolveStats Stepper::initialise_pressure() {
  const Grid& g = s_.local();
  State& st = s_.state;
  if (opt_.start_rotating)
    for (int f = 0; f < g.dim; ++f) Kokkos::deep_copy(st.u[f], urig_[f]);
  s_.dec->exchange(st.u);
  s_.dec->exchange(st.p);
  split_velocity();
  update_properties();
  // rhs_ holds the acceleration a; projecting a with "dt" = 1 gives the q
  // with beta grad q = the gradient part of a.
  momentum::explicit_acceleration(g, predictor_inputs(), rhs_);
  s_.dec->exchange(rhs_);
  momentum::divergence_rhs(g, rhs_, s_.geom.kappa, s_.geom.aperture, 1, div_);
  Kokkos::deep_copy(q_, Real(0));
  const pressure::SolveStats ps = poisson_->solve(div_, q_);
  const ScalarField p = st.p, q = q_;
  par_for("stepper::add_pressure", g.cells(), KOKKOS_LAMBDA(int i, int j, int k) { p(i, j, k) += q(i, j, k); });
  set_gauge();
  s_.dec->exchange(st.p);
  initialised_ = true;
  return ps;
}

// The VoF step, then p^n of the cells it emptied (kernels/momentum/
// emptied_pressure.cpp). Only a density jump makes that p^n stale: with air
// of the grains' density (solid-body-bed) p = rho Phi + C holds across the
// interface whatever alpha does.
void Stepper::advect(Real dt, StepStats& out) {
  State& st = s_.state;
  const Real rho_g2 = (st.bidisperse() ? mix_.g2.rho_p : mix_.g1.rho_p) * mix_.phi;
  const bool jump = mix_.phi * mix_.g1.rho_p != mix_.rho_air || rho_g2 != mix_.rho_air;
  const bool relax = jump && opt_.emptied_pressure != momentum::EmptiedMode::keep;
  if (relax) {
    if (!alpha_old_.data()) alpha_old_ = make_cell_field(s_.local(), "stepper::alpha_old");
    Kokkos::deep_copy(alpha_old_, st.alpha);
  }
  vof_.set_sequence(st.step);
  out.vof_substeps = vof_.advect(st.alpha, st.c, st.u, dt).substeps;
  if (!relax) return;
  momentum::EmptiedInputs in;
  in.alpha_old = alpha_old_;
  in.alpha_new = st.alpha;
  in.phi = phi_;
  in.mode = opt_.emptied_pressure;
  in.air_alpha = kAirAlpha;
  in.rho_air = mix_.rho_air;
  in.blend_alpha = opt_.emptied_blend_alpha;
  if (in.mode != momentum::EmptiedMode::reset) {
    // As repro::sums: the same bits on any rank count (core/repro_sum.hpp).
    // air: <Phi> over the pure-air cells of alpha^n; blend: its continuous
    // gauge <p^n - rho_air Phi> (emptied_point.hpp).
    Real sums[2];
    const ScalarField a = alpha_old_, kap = s_.geom.kappa, ph = phi_, pp = st.p;
    const bool cut = kap.size() > 0, blend = in.mode == momentum::EmptiedMode::blend;
    const Real tol = kAirAlpha, r = mix_.rho_air;
    repro::sums<2>(
        *s_.dec, "stepper::air_gauge", s_.local().cells(),
        KOKKOS_LAMBDA(int i, int j, int k, Real* t) {
          const Real open = cut ? kap(i, j, k) : Real(1);
          if (blend) momentum::air_gauge_terms(a(i, j, k), open, pp(i, j, k), ph(i, j, k), r, tol, t);
          else momentum::air_potential_terms(a(i, j, k), open, ph(i, j, k), tol, t);
        },
        sums);
    const Real mean = sums[0] > 0 ? sums[1] / sums[0] : Real(0);
    if (blend) in.air_gauge = mean;
    else in.phi_air = mean;
  }
  out.emptied = long(s_.dec->sum(Real(momentum::relax_emptied_pressure(s_.local(), in, st.p))));
  s_.dec->exchange(st.p);
}

StepStats Stepper::step() {
  const Grid& g = s_.local();
  State& st = s_.state;
  // A restarted state (step > 0) carries its own pressure.
  if (!initialised_ && st.step == 0) initialise_pressure();
  initialised_ = true;
  StepStats out;
  double t0 = MPI_Wtime();
  const auto lap = [&t0](double& acc) {
    Kokkos::fence();
    const double t1 = MPI_Wtime();
    acc += t1 - t0;
    t0 = t1;
  };
  out.dt = time_step();
  const bool consistent = opt_.consistent_transport;
  if (consistent) cell_mass(mass_old_);
  advect(out.dt, out);
  lap(out.seconds.vof);
  split_velocity();
  update_properties();
  lap(out.seconds.rheology);
  momentum::PredictorInputs in = predictor_inputs();
  if (consistent) {
    cell_mass(mass_new_);
    const Real umax = s_.dec->max(momentum::max_abs(g, st.u, s_.geom.aperture));
    transport(out.dt, umax * out.dt / g.h);
    in.w_tilde = w_tilde_;
  }
  momentum::momentum_rhs(g, in, out.dt, rhs_);
  lap(out.seconds.momentum);
  const viscous::SolveStats vs = predictor(out.dt, out);
  for (int f = 0; f < g.dim; ++f) {
    const ScalarField u = st.u[f], U = urig_[f], w = w_[f];
    par_for("stepper::join_velocity", g.all_faces(f), KOKKOS_LAMBDA(int i, int j, int k) {
      u(i, j, k) = U(i, j, k) + w(i, j, k);
    });
  }
  lap(out.seconds.viscous);
  out.viscous_iterations += vs.iterations;
  out.viscous_residual = vs.final_residual;
  const pressure::SolveStats ps = project(out.dt);
  lap(out.seconds.pressure);
  out.poisson_iterations = ps.iterations;
  out.poisson_residual = ps.final_residual;
  out.max_u = s_.dec->max(momentum::max_abs(g, st.u, s_.geom.aperture));
  out.nonfinite = long(s_.dec->sum(Real(momentum::count_nonfinite(g, st.u, st.p))));
  st.t += out.dt;
  st.step += 1;
  return out;
}

}  // namespace drum
