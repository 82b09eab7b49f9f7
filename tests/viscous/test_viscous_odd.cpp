// Coarse levels of an odd cell count (ViscousOptions::odd_coarsening): an
// axis ending in a no-slip wall coarsens n -> ceil(n / 2), the wall plane
// hi = n_fine / 2^l cutting the coarse level's last cell. Checks: the shape
// of the hierarchy, the coarse operator exact for a linear field that
// vanishes on the cut plane (Shortley-Weller at theta = the plane's
// distance), and the santos bed on an odd nz (one level without it).
#include <catch2/catch.hpp>

#include <cstdio>

#include "tests/viscous/viscous_test_util.hpp"

using namespace drum;
using namespace drum::viscous;
using namespace drum::viscous::test;

namespace {

// Box 16 x 16 x nz of h = 1/16: x, y periodic, z symmetry below, no-slip above.
std::unique_ptr<Decomposition> odd_box(int nz) {
  const Grid g = make_global_grid(3, {{16, 16, nz}}, 1.0 / 16, {{0, 0, 0}});
  return std::make_unique<Decomposition>(MPI_COMM_SELF, g, Int3{{1, 1, 0}});
}

ViscousDomain odd_box_domain() {
  ViscousDomain d;
  for (int a = 0; a < 2; ++a) d.side[a][0] = d.side[a][1] = Side::periodic;
  d.side[2][0] = Side::free_slip;
  d.side[2][1] = Side::no_slip;
  return d;
}

}  // namespace

TEST_CASE("viscous: an odd count at a no-slip end coarsens to ceil(n / 2), the wall cutting the last cell",
          "[viscous][unit]") {
  auto dec = odd_box(13);
  ViscousSolver s(*dec, odd_box_domain());
  ViscousOptions off;
  off.odd_coarsening = 0;
  ViscousSolver s0(*dec, odd_box_domain(), off);
  REQUIRE(s0.levels() == 1);  // 13 is odd: no coarse level without it
  REQUIRE(s.levels() == 3);   // 16 x 16 x 13 -> 8 x 8 x 7 -> 4 x 4 x 4
  CHECK(s.grid(1).n_global[2] == 7);
  CHECK(s.grid(2).n_global[2] == 4);
  CHECK(s.coef(1).walls.hi[2] == 6.5);
  CHECK(s.coef(2).walls.hi[2] == 3.25);
  // Level 2: the last cell (3 .. 4) has its centre 3.5 beyond the plane 3.25,
  // so its x faces are no unknowns; its lower z face (3) is one.
  const Grid& g2 = s.grid(2);
  auto ax = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s.coef(2).act[0]);
  auto az = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s.coef(2).act[2]);
  const int i = g2.ng[0] + 1, j = g2.ng[1] + 1;
  CHECK(ax(i, j, g2.ng[2] + 2) == 1);
  CHECK(ax(i, j, g2.ng[2] + 3) == 0);
  CHECK(az(i, j, g2.ng[2] + 3) == 1);
  CHECK(az(i, j, g2.ng[2] + 4) == 0);
  // An even count keeps the hierarchy of before.
  auto even = odd_box(12);
  ViscousSolver se(*even, odd_box_domain());
  CHECK(se.levels() == 2);  // 12 -> 6 -> 3 < min_coarse
  CHECK(se.coef(1).walls.hi[2] == 6);
}

TEST_CASE("viscous: the coarse operator of a cut end wall is exact for a linear field vanishing on it",
          "[viscous][unit]") {
  auto dec = odd_box(13);
  ViscousSolver s(*dec, odd_box_domain());
  const Grid& g = dec->local_grid();
  FaceField rho(g, "rho");
  ScalarField eta("eta", g.extent(0), g.extent(1), g.extent(2));
  fill_faces(g, rho, [](int, Real, Real, Real) { return 1.0; });
  fill_cells(g, eta, [](Real, Real, Real) { return 2.3; });
  s.update(rho, eta);
  const Real z_wall = 13.0 / 16;
  for (int l = 1; l < s.levels(); ++l) {
    const Grid& gl = s.grid(l);
    ViscousCoef c = s.coef(l);
    c.inv_dt = 0;  // A x = -div(2 eta D(x)) on the unknowns
    FaceField x(gl, "x"), y(gl, "y");
    // u = w = z_wall - z, v = 0: D constant, zero on no face near the wall;
    // the stress is constant, so the force vanishes on every row that sees
    // the plane (the rows near z = 0 see the mirror, which this field does not obey).
    fill_faces(gl, x, [&](int f, Real, Real, Real z) { return f == 1 ? 0.0 : z_wall - z; });
    apply(gl, c, x, y);
    Real worst = 0;
    long rows = 0;
    for (int f = 0; f < 3; ++f) {
      auto yh = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), y[f]);
      auto ah = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), c.act[f]);
      const Range3 r = gl.faces(f);
      for (int k = r.lo[2]; k < r.hi[2]; ++k)
        for (int jj = r.lo[1]; jj < r.hi[1]; ++jj)
          for (int ii = r.lo[0]; ii < r.hi[0]; ++ii) {
            const Real z = face_pos(gl, f, 2, k);
            if (!ah(ii, jj, k) || z < z_wall / 2) continue;
            worst = std::max(worst, std::fabs(yh(ii, jj, k)));
            ++rows;
          }
    }
    // Stress 2.3 / h ~ 20; a wrong wall distance leaves O(eta / h^2) ~ 1e2.
    INFO("level " << l << " rows " << rows);
    CHECK(rows > 50);
    CHECK(worst < 1e-10);
  }
}

TEST_CASE("viscous: santos bed on an odd nz (3D N = 32, nz = 21) coarsens and converges", "[viscous][unit]") {
  BedProblem p;
  auto dec = drum_decomposition(MPI_COMM_WORLD, 3, 32, p.R, 21);
  const Grid& g = dec->local_grid();
  int cycles[2] = {0, 0}, levels[2] = {0, 0};
  for (int odd : {0, 1}) {
    ViscousOptions opt;
    opt.odd_coarsening = odd;
    ViscousSolver s(*dec, drum_domain(p.R, p.omega), opt);
    FaceField rho_f(g, "rho_f"), rhs(g, "rhs"), u(g, "u");
    ScalarField eta("eta", g.extent(0), g.extent(1), g.extent(2));
    bed_coefficients(g, p, rho_f, eta);
    s.update(rho_f, eta);
    bed_step_fields(g, p, u, rhs);
    const SolveStats st = s.solve(u, rhs, p.dt, 1e-8, 40);
    REQUIRE(st.converged);
    REQUIRE(s.relative_residual(u, rhs, p.dt) <= 1.01e-8);
    cycles[odd] = st.iterations;
    levels[odd] = s.levels();
  }
  if (dec->rank() == 0)
    std::printf("viscous bed 3D N=32 nz=21: odd coarsening %d levels %d cycles, without %d levels %d cycles\n",
                levels[1], cycles[1], levels[0], cycles[0]);
  CHECK(levels[0] == 1);
  CHECK(levels[1] == 3);  // 32 x 32 x 21 -> 16 x 16 x 11 -> 8 x 8 x 6 (3 < min_coarse)
  CHECK(cycles[1] <= 9);  // measured 7 (one level: 10)
  CHECK(cycles[1] < cycles[0]);
}
