// The pieces of the run loop (core/run): output clocks, the instability
// test, the statistics and their round trip through checkpoint metadata,
// the progress text, and the kinetic energy / granular mass reductions
// against the exact values of a full drum in rigid rotation.
#include <catch2/catch.hpp>
#include <mpi.h>

#include <cmath>

#include "core/io/atomic_file.hpp"
#include "core/par_for.hpp"
#include "core/run/flow_figures.hpp"
#include "core/run/instability.hpp"
#include "core/run/progress.hpp"
#include "core/run/run_outputs.hpp"
#include "core/run/run_stats.hpp"
#include "core/scene/scene.hpp"
#include "core/stepper/stepper.hpp"

using namespace drum;

namespace {

Scene santos(int cells, const char* fill = "0.314") {
  const std::vector<SceneOverride> o = {{"grid.dim", "2"}, {"grid.cells", std::to_string(cells)},
                                        {"drum.omega", "1.45"}, {"drum.fill", fill}, {"time.end", "0.5"}};
  return load_scene("santos", o, scene_search_dirs(DRUM_SCENE_DIR));
}

StepStats good_step() {
  StepStats st;
  st.dt = 1e-3;
  st.poisson_iterations = 7;
  st.poisson_residual = 5e-9;
  st.viscous_iterations = 10;
  st.viscous_residual = 4e-9;
  st.max_u = 0.5;
  return st;
}

StateFigures good_figures() {
  StateFigures f;
  f.alpha_min = -1e-17;
  f.alpha_max = 1 + 2e-16;
  return f;
}

}  // namespace

TEST_CASE("run: output clocks fire at the first step end past each multiple", "[run][unit]") {
  OutputClock c(0.1, 0.0);
  CHECK(c.next() == Approx(0.1));
  CHECK_FALSE(c.due(0.09));
  CHECK(c.due(0.1 - 1e-13));  // a sum of dt a hair short of 0.1 counts as 0.1
  CHECK(c.due(0.13));
  c.advance(0.13);
  CHECK(c.next() == Approx(0.2));
  c.advance(0.47);  // a long step skips 0.3 and 0.4
  CHECK(c.next() == Approx(0.5));
  // A restart at t reproduces the uninterrupted clock: a function of t only.
  OutputClock r(0.1, 0.47);
  CHECK(r.next() == c.next());
}

TEST_CASE("run: instability test names the first failed bound", "[run][unit]") {
  const Scene scene = santos(32);
  const InstabilityLimits lim = instability_limits(scene);
  const Real R = scene.drum.radius;
  CHECK(lim.u_bound == Approx(100 * (1.45 * R + std::sqrt(9.81 * R))).epsilon(1e-14));
  CHECK(lim.poisson_residual == Approx(1e3 * scene.solver.poisson_tol));
  CHECK(instability(good_step(), good_figures(), lim).empty());

  StepStats st = good_step();
  st.nonfinite = 3;
  CHECK(instability(st, good_figures(), lim).find("3 non-finite") != std::string::npos);
  st = good_step();
  st.max_u = 1.01 * lim.u_bound;
  CHECK(instability(st, good_figures(), lim).find("max |u|") != std::string::npos);
  st.max_u = NAN;
  CHECK_FALSE(instability(st, good_figures(), lim).empty());
  StateFigures f = good_figures();
  f.alpha_min = -5e-7;  // inside the slack
  CHECK(instability(good_step(), f, lim).empty());
  f.alpha_min = -2e-6;
  CHECK(instability(good_step(), f, lim).find("alpha left") != std::string::npos);
  f = good_figures();
  f.alpha_max = 1 + 2e-6;
  CHECK(instability(good_step(), f, lim).find("alpha left") != std::string::npos);
  st = good_step();
  st.poisson_residual = 0.5 * lim.poisson_residual;  // short of the tolerance, not diverged
  CHECK(instability(st, good_figures(), lim).empty());
  st.poisson_residual = 2 * lim.poisson_residual;
  CHECK(instability(st, good_figures(), lim).find("Poisson solve diverged") != std::string::npos);
  st = good_step();
  st.viscous_residual = INFINITY;
  CHECK(instability(st, good_figures(), lim).find("viscous solve returned a non-finite") != std::string::npos);
}

TEST_CASE("run: statistics aggregate and round-trip through checkpoint metadata", "[run][unit]") {
  RunStats s;
  StepStats a = good_step(), b = good_step();
  b.dt = 3e-3;
  b.poisson_iterations = 11;
  b.poisson_residual = 9e-9;
  b.vof_substeps = 2;
  a.vof_substeps = 1;
  s.add(a);
  s.add(b);
  CHECK(s.steps == 2);
  CHECK(s.dt_min == 1e-3);
  CHECK(s.dt_max == 3e-3);
  CHECK(s.dt_mean() == Approx(2e-3).epsilon(1e-15));
  CHECK(s.poisson.iterations_mean() == 9.0);
  CHECK(s.poisson.iterations_max == 11);
  CHECK(s.poisson.residual_max == 9e-9);
  CHECK(s.vof_substeps_max == 2);
  s.wall_time_before = 1.0 / 3.0;

  io::Metadata m;
  s.to_metadata(m);
  const RunStats r = RunStats::from_metadata(m);
  CHECK(r.steps == s.steps);
  CHECK(r.dt_sum == s.dt_sum);  // bitwise
  CHECK(r.dt_min == s.dt_min);
  CHECK(r.poisson.iterations_sum == s.poisson.iterations_sum);
  CHECK(r.poisson.residual_max == s.poisson.residual_max);
  CHECK(r.viscous.solves == 2);
  CHECK(r.wall_time_before == s.wall_time_before);
  CHECK(RunStats::from_metadata({}).steps == 0);  // a checkpoint from before the first step

  b.viscous_residual = NAN;  // a non-finite residual sticks in the aggregate
  s.add(b);
  s.add(a);
  CHECK(std::isnan(s.viscous.residual_max));
  io::Metadata m2;
  s.to_metadata(m2);
  CHECK(std::isnan(RunStats::from_metadata(m2).viscous.residual_max));
  io::Metadata bad = {{"run.steps", "12x"}};
  CHECK_THROWS_AS(RunStats::from_metadata(bad), io::IoError);
}

TEST_CASE("run: progress text", "[run][unit]") {
  CHECK(format_duration(5.4) == "5s");
  CHECK(format_duration(185) == "3m05s");
  CHECK(format_duration(3720) == "1h02m");
  CHECK(format_duration(NAN) == "?");
  Progress p(false, 0.0, 2.0, 3.14159265358979);
  const std::string s = p.line(0.5, 100, 10.0, true);
  CHECK(s.find("25%") != std::string::npos);
  CHECK(s.find("t = 0.5/2 s") != std::string::npos);
  CHECK(s.find("0.25/1 rev") != std::string::npos);  // Omega = pi: one revolution in 2 s
  CHECK(s.find("[######..................]") != std::string::npos);
  CHECK(s.find("ETA 30s") != std::string::npos);  // 10 s for a quarter
  CHECK(p.line(0.5, 100, 10.0, false).find('[') == std::string::npos);
}

// A full drum (alpha = 1) in rigid rotation u = Omega x r:
//   KE = (pi/4) rho_gp Omega^2 R^4 per metre, mass = rho_gp pi R^2.
// The face sum converges to it as the cut cells resolve the wall; 1 and N
// ranks agree to round-off (the same faces, summed once).
TEST_CASE("run: kinetic energy and granular mass of a full drum in rigid rotation", "[run][unit][mpi]") {
  Real err_prev = 1;
  for (int n : {32, 64, 128}) {
    const Scene scene = santos(n);
    DrumSetup s = make_drum_setup(scene, MPI_COMM_WORLD);
    Kokkos::deep_copy(s.state.alpha, Real(1));
    const Grid g = s.local();
    const Real om = 1.45, cx = s.shape.cx, cy = s.shape.cy;
    const ScalarField ux = s.state.u[0], uy = s.state.u[1];
    par_for("test::rigid_x", g.faces(0), KOKKOS_LAMBDA(int i, int j, int k) {
      ux(i, j, k) = -om * (g.cell_centre(1, j) - cy);
      (void)k;
      (void)i;
    });
    par_for("test::rigid_y", g.faces(1), KOKKOS_LAMBDA(int i, int j, int k) {
      uy(i, j, k) = om * (g.cell_centre(0, i) - cx);
      (void)k;
      (void)j;
    });
    const FlowFigureMeter meter(s, mixture_params(scene));
    const FlowFigures f = meter.compute(s);
    const Real R = s.shape.radius, rho_gp = scene.material.phi * scene.material.rho_p;
    const Real ke = M_PI / 4 * rho_gp * om * om * R * R * R * R, mass = rho_gp * M_PI * R * R;
    const Real err = std::fabs(f.kinetic_energy - ke) / ke;
    INFO("n = " << n << ": KE " << f.kinetic_energy << " exact " << ke << ", error " << err);
    CHECK(err < 0.03);
    CHECK(err < err_prev);  // converging with the resolution
    err_prev = err;
    // The cut-cell volumes are exact: the mass of a full drum to round-off.
    CHECK(f.granular_mass == Approx(mass).epsilon(1e-12));

    // The same drum summed on one rank alone.
    DrumSetup one = make_drum_setup(scene, MPI_COMM_SELF);
    Kokkos::deep_copy(one.state.alpha, Real(1));
    const Grid g1 = one.local();
    const ScalarField vx = one.state.u[0], vy = one.state.u[1];
    par_for("test::rigid_x1", g1.faces(0), KOKKOS_LAMBDA(int i, int j, int k) {
      vx(i, j, k) = -om * (g1.cell_centre(1, j) - cy);
      (void)k;
      (void)i;
    });
    par_for("test::rigid_y1", g1.faces(1), KOKKOS_LAMBDA(int i, int j, int k) {
      vy(i, j, k) = om * (g1.cell_centre(0, i) - cx);
      (void)k;
      (void)j;
    });
    const FlowFigures f1 = FlowFigureMeter(one, mixture_params(scene)).compute(one);
    // Reordered sums of ~1e4 terms: a few 1e-13 apart at most.
    CHECK(f.kinetic_energy == Approx(f1.kinetic_energy).epsilon(1e-12));
    CHECK(f.granular_mass == Approx(f1.granular_mass).epsilon(1e-12));
  }
}
