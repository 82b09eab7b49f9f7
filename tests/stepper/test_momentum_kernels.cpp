// Kernels of the time step tested alone: the rigid rotation U is discretely
// divergence free in the cut cells (2D and the 3D half drum); the strain rate
// is exact for linear fields and 0 for a rigid rotation (2D and 3D); the VoF
// conserves the 3D half drum's grains through its merge groups, and the mass
// fluxes it records are exactly the change of every cell's mass (the
// consistency the momentum transport relies on).
#include <catch2/catch.hpp>
#include <mpi.h>

#include <cmath>
#include <string>

#include "core/kokkos_compat.hpp"
#include "core/par_for.hpp"
#include "core/scene/scene.hpp"
#include "core/stepper/stepper.hpp"
#include "kernels/rheology/strain_rate.hpp"

using namespace drum;

namespace {

Scene santos(int dim, int cells, Real fill = 0.314) {
  const std::vector<SceneOverride> o = {{"grid.dim", std::to_string(dim)}, {"grid.cells", std::to_string(cells)},
                                        {"drum.omega", "1.45"}, {"drum.fill", std::to_string(fill)},
                                        {"time.end", "1"}};
  return load_scene("santos", o, scene_search_dirs(DRUM_SCENE_DIR));
}

// max over open cells of |sum_f +-a_f U_f| h / (Omega R h): the relative
// divergence of the face field, global.
Real relative_divergence(const DrumSetup& s, const FaceField& U, Real omega) {
  const Grid& g = s.local();
  ScalarField d = make_cell_field(g, "test::div");
  momentum::divergence_rhs(g, U, s.geom.kappa, s.geom.aperture, 1, d);
  Real m = 0;
  par_reduce("test::max_div", g.cells(), KOKKOS_LAMBDA(int i, int j, int k, Real& acc) {
    const Real v = kmath::fabs(d(i, j, k));
    if (v > acc) acc = v;
  }, Kokkos::Max<Real>(m));
  return s.dec->max(m) * g.h / (omega * s.shape.radius);
}

}  // namespace

TEST_CASE("momentum: the rigid rotation is discretely divergence free in the cut cells", "[stepper][unit]") {
  for (int dim : {2, 3}) {
    for (int n : {24, 33, 64}) {
      if (dim == 3 && n == 64) continue;
      const Scene scene = santos(dim, n);
      DrumSetup s = make_drum_setup(scene, MPI_COMM_WORLD);
      FaceField U(s.local(), "test::U");
      momentum::rigid_rotation(s.local(), s.geom.metric, 1.45, U);
      const Real d = relative_divergence(s, U, 1.45);
      // Face-centre values of Omega x r, for contrast: O(h) off in cut cells.
      FaceField Uc(s.local(), "test::Uc");
      viscous::rigid_motion(s.local(), viscous::drum_domain(s.shape.radius, 1.45, s.shape.cx, s.shape.cy), Uc);
      const Real dc = relative_divergence(s, Uc, 1.45);
      INFO(dim << "D N = " << n << ": open-face means " << d << ", face centres " << dc);
      CHECK(d < 1e-14);
      CHECK(dc > 1e-6);
    }
  }
}

TEST_CASE("rheology: strain rate exact for linear fields, zero for a rigid rotation", "[rheology][unit]") {
  for (int dim : {2, 3}) {
    const Grid g = make_global_grid(dim, Int3{{8, 7, dim == 3 ? 6 : 1}}, 0.1, Real3{{-0.3, -0.2, 0}}, 2);
    FaceField u(g, "test::u");
    // u_a = sum_b G_ab x_b on the face centres; |gd| = sqrt(2 D:D), D = (G + G^T)/2.
    const Real G[3][3] = {{0.3, -1.2, 0.7}, {0.4, -0.5, 2.0}, {-0.9, 1.1, 0.2}};
    Real dd = 0;
    for (int a = 0; a < dim; ++a)
      for (int b = 0; b < dim; ++b) {
        const Real D = 0.5 * (G[a][b] + G[b][a]);
        dd += 2 * D * D;
      }
    const Real expect = std::sqrt(dd);
    for (int rigid = 0; rigid < 2; ++rigid) {
      for (int a = 0; a < dim; ++a) {
        const ScalarField ua = u[a];
        Real Ga[3] = {G[a][0], G[a][1], G[a][2]};
        if (rigid) Ga[0] = a == 1 ? 1.3 : 0, Ga[1] = a == 0 ? -1.3 : 0, Ga[2] = 0;
        const Grid gg = g;
        par_for("test::linear_u", g.all_faces(a), KOKKOS_LAMBDA(int i, int j, int k) {
          const Real x = a == 0 ? gg.face_coord(0, i) : gg.cell_centre(0, i);
          const Real y = a == 1 ? gg.face_coord(1, j) : gg.cell_centre(1, j);
          const Real z = dim == 3 ? (a == 2 ? gg.face_coord(2, k) : gg.cell_centre(2, k)) : Real(0);
          ua(i, j, k) = Ga[0] * x + Ga[1] * y + Ga[2] * z;
        });
      }
      ScalarField gd = make_cell_field(g, "test::gd");
      rheology::strain_rate(g, u, gd);
      const Real want = rigid ? 0 : expect;
      Real err = 0;
      par_reduce("test::gd_err", g.cells(), KOKKOS_LAMBDA(int i, int j, int k, Real& acc) {
        const Real e = kmath::fabs(gd(i, j, k) - want);
        if (e > acc) acc = e;
      }, Kokkos::Max<Real>(err));
      INFO(dim << "D " << (rigid ? "rigid rotation" : "linear field") << ": max error " << err);
      CHECK(err < 1e-12 * (1 + expect));
    }
  }
}

TEST_CASE("vof: the recorded mass fluxes are each cell's mass change; 3D merge groups conserve", "[stepper][vof][unit]") {
  for (int dim : {2, 3}) {
    const Scene scene = santos(dim, dim == 2 ? 48 : 20);
    DrumSetup s = make_drum_setup(scene, MPI_COMM_WORLD);
    const Grid& g = s.local();
    const rheology::MixtureParams mix = mixture_params(scene);
    vof::VofAdvector vof(*s.dec, s.geom.kappa, s.geom.aperture);
    vof.record_fluxes(false);
    FaceField U(g, "test::U");
    momentum::rigid_rotation(g, s.geom.metric, 1.45, U);
    const Real dt = 0.4 * g.h / (1.45 * s.shape.radius);  // CFL 0.4 at the wall
    ScalarField rho = make_cell_field(g, "test::rho"), m0 = make_cell_field(g, "test::m0");
    FaceField M(g, "test::M");
    const ScalarField kappa = s.geom.kappa;
    const Real v0 = vof.granular_volume(s.state.alpha);
    Real worst = 0;
    for (int n = 0; n < 40; ++n) {
      rheology::compute_density(g, mix, s.state.alpha, s.state.c, rho);
      Kokkos::deep_copy(m0, rho);
      vof.advect(s.state.alpha, s.state.c, U, dt);
      rheology::compute_density(g, mix, s.state.alpha, s.state.c, rho);
      momentum::MassFluxInputs in;
      in.u = U;
      in.F = vof.granular_flux();
      for (int a = 0; a < g.dim; ++a) in.aperture[a] = s.geom.aperture[a];
      in.dt = dt;
      in.rho_g1 = in.rho_g2 = mix.phi * mix.g1.rho_p;
      in.rho_air = mix.rho_air;
      momentum::mass_fluxes(g, in, M);
      const ScalarField Mx = M[0], My = M[1], Mz = g.dim == 3 ? M[2] : ScalarField();
      const int d3 = g.dim == 3;
      const Real scale = mix.phi * mix.g1.rho_p;
      Real e = 0;
      // Full cells away from merge groups: kappa (rho1 - rho0) = -div M exactly.
      par_reduce("test::mass_balance", g.cells(), KOKKOS_LAMBDA(int i, int j, int k, Real& acc) {
        bool full = true;
        for (int q = -1; q <= 1; ++q)
          for (int p = -1; p <= 1; ++p) full = full && kappa(i + p, j + q, k) >= 1;
        if (!full) return;
        Real div = Mx(i + 1, j, k) - Mx(i, j, k) + My(i, j + 1, k) - My(i, j, k);
        if (d3) div += Mz(i, j, k + 1) - Mz(i, j, k);
        const Real r = kmath::fabs(rho(i, j, k) - m0(i, j, k) + div) / scale;
        if (r > acc) acc = r;
      }, Kokkos::Max<Real>(e));
      worst = std::max(worst, s.dec->max(e));
    }
    const Real drift = std::fabs(vof.granular_volume(s.state.alpha) - v0) / v0;
    INFO(dim << "D: worst cell mass imbalance " << worst << " (of rho_g), volume drift " << drift << " over 40 steps, "
             << vof.merged_cells() << " merged cells");
    CHECK(worst < 1e-13);
    CHECK(drift < 1e-13);
    CHECK(vof.merged_cells() > 0);
  }
}
