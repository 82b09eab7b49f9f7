// The time step on box domains (make_box_setup, no cut cells): bad box
// specs are refused with InputError, the mirrored wall ghosts make the
// strain rate exact for a linear shear at a no-slip floor, a layer at rest
// under vertical gravity in a closed box stays at rest to round-off, and a
// tilted x-periodic layer accelerates down the slope at the rate the
// momentum balance gives, identically on 1 and N ranks.
#include <catch2/catch.hpp>
#include <mpi.h>

#include <cmath>

#include "core/kokkos_compat.hpp"
#include "core/par_for.hpp"
#include "core/run/drum_setup.hpp"
#include "core/scene/input_error.hpp"
#include "core/stepper/stepper.hpp"
#include "kernels/rheology/strain_rate.hpp"

using namespace drum;

namespace {

rheology::MixtureParams santos_mix() {
  rheology::MixtureParams m;
  m.g1 = rheology::GrainParams{2460, 1.09e-3, 0.39, 0.55, 0.279, 1550};
  m.g2 = m.g1;
  return m;
}

// 16 x 20 cells of 1 mm, a 12-row layer; x periodic or walls.
DrumSetup layer_box(MPI_Comm comm, bool periodic, Real3 gravity) {
  BoxSpec b;
  b.cells = {{16, 20, 1}};
  b.h = 1e-3;
  if (periodic) b.side[0][0] = b.side[0][1] = viscous::Side::periodic;
  b.side[1][1] = viscous::Side::free_slip;
  b.gravity = gravity;
  DrumSetup s = make_box_setup(b, comm);
  const Grid g = s.local();
  const ScalarField a = s.state.alpha;
  par_for("test::layer", g.all_cells(), KOKKOS_LAMBDA(int i, int j, int k) {
    a(i, j, k) = g.global_index(1, j) < 12 ? Real(1) : Real(0);
  });
  return s;
}

Real max_abs_u(const DrumSetup& s) { return s.dec->max(momentum::max_abs(s.local(), s.state.u, s.geom.aperture)); }

// Global mean of u on the x faces of the granular rows.
Real granular_mean_u(const DrumSetup& s) {
  const Grid g = s.local();
  const ScalarField u = s.state.u[0];
  const Real sum = s.dec->sum(par_sum("test::mean_u", g.cells(), KOKKOS_LAMBDA(int i, int j, int k) {
    return g.global_index(1, j) < 12 ? u(i, j, k) : Real(0);
  }));
  return sum / (12 * g.n_global[0]);
}

}  // namespace

TEST_CASE("box setup: bad specs are input errors, no cut-cell storage", "[box][unit]") {
  BoxSpec b;
  b.h = 1e-3;
  b.cells = {{16, 16, 1}};
  b.side[0][0] = b.side[0][1] = viscous::Side::periodic;
  const DrumSetup s = make_box_setup(b, MPI_COMM_WORLD);
  CHECK(s.box);
  CHECK(s.geom.kappa.size() == 0);
  CHECK(s.geom.aperture[0].size() == 0);
  CHECK(s.geom.open_cells == 256);
  CHECK(s.dec->periodic()[0] == 1);
  CHECK(s.dec->periodic()[1] == 0);
  BoxSpec odd = b;
  odd.cells[0] = 15;
  CHECK_THROWS_AS(make_box_setup(odd, MPI_COMM_WORLD), InputError);
  BoxSpec one_side = b;
  one_side.side[0][1] = viscous::Side::no_slip;
  CHECK_THROWS_AS(make_box_setup(one_side, MPI_COMM_WORLD), InputError);
  BoxSpec flat = b;
  flat.h = 0;
  CHECK_THROWS_AS(make_box_setup(flat, MPI_COMM_WORLD), InputError);
  BoxSpec thin = b;
  thin.cells[1] = 3;
  CHECK_THROWS_AS(make_box_setup(thin, MPI_COMM_WORLD), InputError);
}

TEST_CASE("box walls: mirrored ghosts give the exact wall shear of u = G y", "[box][unit]") {
  DrumSetup s = layer_box(MPI_COMM_WORLD, true, {{0, -9.81, 0}});
  const Grid g = s.local();
  const Real G = 3.5;
  const ScalarField u = s.state.u[0];
  par_for("test::shear", g.all_faces(0), KOKKOS_LAMBDA(int i, int j, int k) { u(i, j, k) = G * g.cell_centre(1, j); });
  const int side[3][2] = {{0, 0}, {1, 2}, {0, 0}};  // periodic x, no-slip floor, free-slip lid
  momentum::reflect_wall_ghosts(g, side, s.state.u);
  ScalarField gd = make_cell_field(g, "test::gd");
  rheology::strain_rate(g, s.state.u, gd);
  // Rows 0 .. n-2 see G exactly: the floor ghost mirrors u(h/2) = G h/2 to
  // -G h/2, which is u = G y continued. The top row sees the free-slip lid
  // (zero shear there): (G + 0)/2 from its two corner rows.
  const Real ny = g.n_global[1];
  Real err = 0, top = 0;
  par_reduce("test::gd_err", g.cells(), KOKKOS_LAMBDA(int i, int j, int k, Real& acc) {
    const Real e = g.global_index(1, j) < ny - 1 ? kmath::fabs(gd(i, j, k) - G) : Real(0);
    if (e > acc) acc = e;
  }, Kokkos::Max<Real>(err));
  par_reduce("test::gd_top", g.cells(), KOKKOS_LAMBDA(int i, int j, int k, Real& acc) {
    if (g.global_index(1, j) == ny - 1) acc = kmath::fabs(gd(i, j, k) - G / 2) > acc ? kmath::fabs(gd(i, j, k) - G / 2) : acc;
  }, Kokkos::Max<Real>(top));
  CHECK(s.dec->max(err) < 1e-12 * G);
  CHECK(s.dec->max(top) < 1e-12 * G);
}

TEST_CASE("box stepper: a closed box with a layer at rest stays at rest", "[box][unit]") {
  DrumSetup s = layer_box(MPI_COMM_WORLD, false, {{0, -9.81, 0}});
  StepperOptions o;
  o.poisson_tol = 1e-12;
  Stepper st(s, o, santos_mix(), 0);
  const Real v0 = st.granular_volume();
  Real umax = 0;
  for (int k = 0; k < 100; ++k) {
    const StepStats ss = st.step();
    REQUIRE(ss.nonfinite == 0);
    umax = std::max(umax, ss.max_u);
  }
  INFO("max |u| over 100 steps of " << s.state.t / 100 << " s: " << umax << " m/s");
  CHECK(umax < 1e-10);  // round-off: the hydrostatic balance is exact for a flat interface on a grid line
  CHECK(std::fabs(st.granular_volume() - v0) <= 1e-14 * v0);
  // Bottom pressure = rho_g g (12 - 1/2) h + the air above (gauge: air at 0).
  auto p_h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s.state.p);
  const Grid& g = s.local();
  if (g.offset[1] == 0) CHECK(p_h(g.ng[0], g.ng[1], 0) == Approx(0.6 * 2460 * 9.81 * 11.5e-3).epsilon(2e-3));
}

// A tilted x-periodic layer from rest: in the first step nothing opposes
// gravity along the slope but the wall stress, so the mean granular
// velocity after the first step is close to g sin(theta) dt; several ranks
// must give the same numbers as one.
TEST_CASE("box stepper: a tilted periodic layer accelerates, the same on 1 and N ranks", "[box][mpi]") {
  const Real th = 0.44, g0 = 9.81;
  const Real3 grav{{g0 * std::sin(th), -g0 * std::cos(th), 0}};
  DrumSetup a = layer_box(MPI_COMM_WORLD, true, grav);
  DrumSetup b = layer_box(MPI_COMM_SELF, true, grav);
  StepperOptions o;
  o.poisson_tol = 1e-12;
  o.viscous_tol = 1e-12;
  o.dt_max = 2e-3;
  Stepper sa(a, o, santos_mix(), 0), sb(b, o, santos_mix(), 0);
  for (int k = 0; k < 20; ++k) {
    const StepStats x = sa.step(), y = sb.step();
    REQUIRE(x.nonfinite == 0);
    REQUIRE(y.nonfinite == 0);
  }
  const Real ua = granular_mean_u(a), ub = granular_mean_u(b);
  INFO("mean granular u after 20 steps: world " << ua << " self " << ub << " m/s, t = " << a.state.t);
  CHECK(ua > 0);
  CHECK(ua < g0 * std::sin(th) * a.state.t);  // below free acceleration: friction and the floor hold it back
  CHECK(std::fabs(ua - ub) <= 1e-10 * std::fabs(ub));
  CHECK(std::fabs(max_abs_u(a) - max_abs_u(b)) <= 1e-10 * max_abs_u(b));
}

// time.co_alpha: the Courant number's max |u| over the faces beside a cell
// of alpha >= co_alpha only. Layer rows j < 12 (alpha 1), air above; u_x = 1
// in the layer and 5 in the air, u_y = 3 everywhere: the y faces of row 12
// touch the layer's top row, so the masked max is 3, the unmasked one 5.
TEST_CASE("max_abs: the Courant velocity over the granular faces only", "[box][unit]") {
  DrumSetup s = layer_box(MPI_COMM_WORLD, true, Real3{{0, -9.81, 0}});
  const Grid g = s.local();
  const ScalarField ux = s.state.u[0], uy = s.state.u[1];
  par_for("test::ux", g.all_faces(0), KOKKOS_LAMBDA(int i, int j, int k) {
    ux(i, j, k) = g.global_index(1, j) < 12 ? Real(1) : Real(5);
  });
  Kokkos::deep_copy(uy, Real(3));
  const auto umax = [&](Real alpha_min) {
    return s.dec->max(momentum::max_abs(g, s.state.u, s.geom.aperture, s.state.alpha, alpha_min));
  };
  CHECK(s.dec->max(momentum::max_abs(g, s.state.u, s.geom.aperture)) == Real(5));
  CHECK(umax(0.5) == Real(3));
  CHECK(umax(1.5) == Real(0));  // no cell reaches it: no face counts
  Kokkos::deep_copy(uy, Real(0.5));
  CHECK(umax(0.5) == Real(1));
}
