// The 2D time step (core/stepper): a bed at rest stays at rest to round-off
// (gravity/pressure balance), a rigid rotation of one fluid stays rigid, and
// a short santos run stays finite, conservative, bounded and rolls the bed
// towards x > 0.
#include <catch2/catch.hpp>
#include <mpi.h>

#include <cmath>

#include "core/kokkos_compat.hpp"
#include "core/par_for.hpp"
#include "core/scene/scene.hpp"
#include "core/stepper/stepper.hpp"

using namespace drum;

namespace {

Scene santos_2d(int cells, Real omega, Real fill, const char* poisson_tol = "1e-8") {
  const std::vector<SceneOverride> o = {{"grid.dim", "2"},
                                        {"grid.cells", std::to_string(cells)},
                                        {"drum.omega", std::to_string(omega)},
                                        {"drum.fill", std::to_string(fill)},
                                        {"time.end", "0.5"},
                                        {"solver.poisson_tol", poisson_tol}};
  return load_scene("santos", o, scene_search_dirs(DRUM_SCENE_DIR));
}

// Granular centre of mass x (sum kappa alpha x / sum kappa alpha), global.
Real bed_centre_x(const DrumSetup& s) {
  const Grid g = s.local();
  const ScalarField a = s.state.alpha, kappa = s.geom.kappa;
  const Real m = s.dec->sum(par_sum("test::bed_mass", g.cells(), KOKKOS_LAMBDA(int i, int j, int k) {
    return kappa(i, j, k) * a(i, j, k);
  }));
  const Real mx = s.dec->sum(par_sum("test::bed_moment", g.cells(), KOKKOS_LAMBDA(int i, int j, int k) {
    return kappa(i, j, k) * a(i, j, k) * g.cell_centre(0, i);
  }));
  return mx / m;
}

// max over open faces of |u - Omega x r|, global.
Real max_deviation(const DrumSetup& s, const FaceField& rigid) {
  Real m = 0;
  for (int f = 0; f < 2; ++f) {
    const ScalarField u = s.state.u[f], r = rigid[f], a = s.geom.aperture[f];
    Real mf = 0;
    par_reduce("test::deviation", s.local().faces(f), KOKKOS_LAMBDA(int i, int j, int k, Real& acc) {
      const Real d = a(i, j, k) > 0 ? kmath::fabs(u(i, j, k) - r(i, j, k)) : Real(0);
      if (d > acc) acc = d;
    }, Kokkos::Max<Real>(mf));
    m = std::max(m, mf);
  }
  return s.dec->max(m);
}

}  // namespace

TEST_CASE("stepper: half-filled drum at rest stays at rest", "[stepper][verification]") {
  const Scene scene = santos_2d(32, 0, 0.5, "1e-12");
  DrumSetup s = make_drum_setup(scene, MPI_COMM_WORLD);
  Stepper st(s, scene);
  const Real m0 = st.granular_volume();
  Real umax = 0;
  long bad = 0;
  for (int n = 0; n < 200; ++n) {
    const StepStats ss = st.step();
    umax = std::max(umax, ss.max_u);
    bad += ss.nonfinite;
  }
  INFO("max|u| over 200 steps " << umax);
  CHECK(bad == 0);
  CHECK(umax < 1e-10);
  CHECK(std::fabs(st.granular_volume() - m0) <= 1e-12 * m0);
  // The total pressure at the bottom is the bed's hydrostatic head rho_gp g R
  // (air gauge 0): check the order of magnitude against p_max.
  const auto p_h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s.state.p);
  Real pmax = 0;
  const Range3 c = s.local().cells();
  for (int j = c.lo[1]; j < c.hi[1]; ++j)
    for (int i = c.lo[0]; i < c.hi[0]; ++i) pmax = std::max(pmax, Real(p_h(i, j, 0)));
  pmax = s.dec->max(pmax);
  const Real head = scene.material.phi * scene.material.rho_p * 9.81 * scene.drum.radius;
  INFO("p_max " << pmax << " head " << head);
  CHECK(pmax > 0.9 * head);
  CHECK(pmax < 1.05 * head);
}

// One fluid (alpha a passive tracer) started in rigid rotation: U, the
// stepper's open-face mean of Omega x r, is discretely divergence free and
// p = rho Phi balances it, so the deviation stays at the solvers' residual.
TEST_CASE("stepper: one fluid in solid-body rotation stays rigid", "[stepper][verification]") {
  const Scene scene = santos_2d(32, 1.45, 0.5, "1e-12");
  DrumSetup s = make_drum_setup(scene, MPI_COMM_WORLD);
  rheology::MixtureParams mix = mixture_params(scene);
  mix.g1.rho_p = mix.g2.rho_p = mix.rho_air / mix.phi;  // one density: alpha is a passive tracer
  StepperOptions opt = stepper_options(scene);
  opt.start_rotating = true;
  Stepper st(s, opt, mix, 1.45);
  const FaceField rigid = st.rigid_rotation();
  Real dmax = 0;
  for (int n = 0; n < 50; ++n) {
    const StepStats ss = st.step();
    CHECK(ss.nonfinite == 0);
    dmax = std::max(dmax, max_deviation(s, rigid));
  }
  INFO("max deviation from the rigid rotation over 50 steps " << dmax << " m/s (Omega R = " << 1.45 * s.shape.radius << ")");
  CHECK(dmax < 1e-10);
}

TEST_CASE("stepper: short santos 2D run rolls the bed", "[stepper][verification]") {
  const Scene scene = santos_2d(32, 1.45, 0.314);
  DrumSetup s = make_drum_setup(scene, MPI_COMM_WORLD);
  Stepper st(s, scene);
  const Real m0 = st.granular_volume(), x0 = bed_centre_x(s);
  long bad = 0;
  int steps = 0, pit = 0, vit = 0;
  Real pres = 0, vres = 0;
  while (s.state.t < 0.5 - 1e-12) {
    const StepStats ss = st.step();
    bad += ss.nonfinite;
    ++steps;
    pit = std::max(pit, ss.poisson_iterations);
    vit = std::max(vit, ss.viscous_iterations);
    pres = std::max(pres, ss.poisson_residual);
    vres = std::max(vres, ss.viscous_residual);
  }
  Real lo = 0, hi = 0;
  st.vof().bounds(s.state.alpha, lo, hi);
  const Real x1 = bed_centre_x(s);
  INFO("steps " << steps << " max poisson it " << pit << " res " << pres << " max viscous it " << vit << " res "
                << vres << " alpha [" << lo << ", " << hi << "] mass drift "
                << (st.granular_volume() - m0) / m0 << " bed x " << x0 << " -> " << x1);
  CHECK(bad == 0);
  CHECK(std::fabs(st.granular_volume() - m0) <= 1e-10 * m0);
  CHECK(lo >= -1e-12);
  CHECK(hi <= 1 + 1e-12);
  CHECK(x1 > x0 + 1e-4);
  CHECK(pres <= 1e-8);
  CHECK(vres <= 1e-8);
}

// solver.picard: each pass recomputes eta from the latest w* and solves
// again; the passes contract, slowly: in the first step from rest (eta from
// eta_max to mu p/|gd|) the last pass changes w* by 0.42 (relative, max
// norm) after 1 pass and 0.27 after 3 (measured, N = 32).
TEST_CASE("stepper: Picard passes on the lagged viscosity contract", "[stepper][verification]") {
  Real change[2] = {0, 0};
  int passes[2] = {0, 0};
  const int picard[2] = {1, 3};
  for (int n = 0; n < 2; ++n) {
    const Scene scene = santos_2d(32, 1.45, 0.314);
    DrumSetup s = make_drum_setup(scene, MPI_COMM_WORLD);
    StepperOptions opt = stepper_options(scene);
    opt.picard = picard[n];
    Stepper st(s, opt, mixture_params(scene), 1.45);
    for (int k = 0; k < 3; ++k) {
      const StepStats ss = st.step();
      CHECK(ss.nonfinite == 0);
      if (k == 0) { change[n] = ss.picard_change; passes[n] = ss.picard; }
    }
  }
  INFO("first step: change of w* in the last pass " << change[0] << " (1 pass), " << change[1] << " (3 passes)");
  CHECK(passes[0] == 1);
  CHECK(passes[1] == 3);
  CHECK(change[0] > 1e-6);
  CHECK(change[1] < 0.75 * change[0]);
}

TEST_CASE("stepper: the solver scene keys default to the solvers' own defaults and reach them", "[stepper][unit]") {
  // The scene holds copies of the solver defaults (scene.hpp stays free of
  // the solver headers); this is where a changed default must show.
  const StepperOptions so{};
  const viscous::ViscousOptions vo{};
  const StepperOptions d = stepper_options(santos_2d(32, 1.45, 0.314));
  CHECK(d.poisson_max_iterations == so.poisson_max_iterations);
  CHECK(d.emptied_pressure == so.emptied_pressure);
  CHECK(d.emptied_blend_alpha == so.emptied_blend_alpha);
  CHECK(so.emptied_blend_alpha == momentum::EmptiedInputs{}.blend_alpha);
  CHECK(d.vof_open_polygon == so.vof_open_polygon);
  CHECK(d.viscous_max_cycles == so.viscous_max_cycles);
  CHECK(d.viscous.pre_sweeps == vo.pre_sweeps);
  CHECK(d.viscous.post_sweeps == vo.post_sweeps);
  CHECK(d.viscous.corner_sweeps == vo.corner_sweeps);
  CHECK(d.viscous.stiff_sweeps == vo.stiff_sweeps);
  CHECK(d.viscous.restart == vo.restart);
  CHECK(d.viscous.odd_coarsening == vo.odd_coarsening);
  CHECK(d.viscous.side_transfer == vo.side_transfer);
  CHECK(d.viscous.plane_shear == vo.plane_shear);
  CHECK(d.viscous.scaled_guess == vo.scaled_guess);
  CHECK(d.viscous.wall_layers == vo.wall_layers);
  CHECK(d.viscous.wall_band == vo.wall_band);
  CHECK(d.viscous.coarse_direct == vo.coarse_direct);
  CHECK(d.viscous.coarse_direct_max == vo.coarse_direct_max);

  const std::vector<SceneOverride> o = {{"grid.cells", "32"},
                            {"solver.poisson_max_iterations", "77"},
                            {"solver.viscous_max_cycles", "9"},
                            {"solver.viscous_sweeps", "3"},
                            {"solver.viscous_block_sweeps", "0"},
                            {"solver.viscous_stiff_sweeps", "5"},
                            {"solver.viscous_restart", "12"},
                            {"solver.viscous_odd_coarsening", "false"},
                            {"solver.viscous_side_transfer", "false"},
                            {"solver.viscous_plane_shear", "false"},
                            {"solver.viscous_scaled_guess", "false"},
                            {"solver.viscous_wall_layers", "2.5"},
                            {"solver.viscous_wall_band", "3"},
                            {"solver.viscous_coarse_direct", "false"},
                            {"solver.viscous_coarse_direct_max", "99"},
                            {"solver.vof_open_polygon", "false"}};
  const StepperOptions s = stepper_options(load_scene("santos", o, scene_search_dirs(DRUM_SCENE_DIR)));
  CHECK(s.poisson_max_iterations == 77);
  CHECK(s.viscous_max_cycles == 9);
  CHECK(s.viscous.pre_sweeps == 3);
  CHECK(s.viscous.post_sweeps == 3);
  CHECK(s.viscous.corner_sweeps == 0);
  CHECK(s.viscous.stiff_sweeps == 5);
  CHECK(s.viscous.restart == 12);
  CHECK(s.viscous.odd_coarsening == 0);
  CHECK(s.viscous.side_transfer == 0);
  CHECK(s.viscous.plane_shear == 0);
  CHECK(s.viscous.scaled_guess == 0);
  CHECK(s.viscous.wall_layers == 2.5);
  CHECK(s.viscous.wall_band == 3);
  CHECK(s.viscous.coarse_direct == 0);
  CHECK(s.viscous.coarse_direct_max == 99);
  CHECK(!s.vof_open_polygon);
}
