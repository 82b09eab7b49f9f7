// Hidden exploration harness ([.stepper-explore]): prints per step where the
// largest face speeds are (bed or air faces) for the santos section, to find
// spurious velocities. Not an assertion; run by hand:
//   build/tests/drum_tests "[.stepper-explore]"
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/scene/scene.hpp"
#include "core/stepper/stepper.hpp"

using namespace drum;

TEST_CASE("stepper explore: santos speeds by phase", "[.stepper-explore]") {
  const char* n_env = std::getenv("EXPLORE_N");
  const char* s_env = std::getenv("EXPLORE_STEPS");
  const std::string n = n_env ? n_env : "64";
  const int steps = s_env ? std::atoi(s_env) : 100;
  const char* d_env = std::getenv("EXPLORE_DIM");
  const std::vector<SceneOverride> o = {{"grid.dim", d_env ? d_env : "2"}, {"grid.cells", n}, {"drum.omega", "1.45"},
                                        {"drum.fill", "0.314"}, {"time.end", "10"}};
  std::vector<SceneOverride> oo = o;
  if (const char* e = std::getenv("EXPLORE_SET")) {
    const std::string kv = e;
    oo.push_back(parse_set_argument(kv));
  }
  const Scene scene = load_scene("santos", oo, scene_search_dirs(DRUM_SCENE_DIR));
  DrumSetup s = make_drum_setup(scene, MPI_COMM_SELF);
  Stepper st(s, scene);
  const Grid& g = s.local();
  StepStats::Phases tot;
  const Real vol0 = st.granular_volume();
  for (int it = 0; it < steps; ++it) {
    const StepStats ss = st.step();
    std::printf("volume drift %.3e\n", (st.granular_volume() - vol0) / vol0);
    tot.vof += ss.seconds.vof; tot.rheology += ss.seconds.rheology; tot.momentum += ss.seconds.momentum;
    tot.viscous += ss.seconds.viscous; tot.pressure += ss.seconds.pressure;
    auto rho = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), st.density());
    Real mb = 0, ma = 0;
    int loc[3] = {0, 0, 0};
    for (int f = 0; f < 2; ++f) {
      auto u = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s.state.u[f]);
      auto a = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s.geom.aperture[f]);
      const Range3 r = g.faces(f);
      const int kk = r.lo[2];
      for (int j = r.lo[1]; j < r.hi[1]; ++j)
        for (int i = r.lo[0]; i < r.hi[0]; ++i) {
          if (a(i, j, kk) <= 0) continue;
          const Real rf = 0.5 * (rho(i, j, kk) + (f == 0 ? rho(i - 1, j, kk) : rho(i, j - 1, kk)));
          const Real v = std::fabs(u(i, j, kk));
          if (rf > 100) { if (v > mb) mb = v; }
          else if (v > ma) { ma = v; loc[0] = f; loc[1] = i; loc[2] = j; }
        }
    }
    if (std::getenv("EXPLORE_DUMP") && ma > 0.5) {
      auto al = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s.state.alpha);
      auto ka = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s.geom.kappa);
      auto ux = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s.state.u[0]);
      auto uy = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s.state.u[1]);
      auto pp = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s.state.p);
      // The fastest air face itself: its aperture and the two cells it joins.
      auto af = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s.geom.aperture[loc[0]]);
      const int fi = loc[1], fj = loc[2], li = loc[0] == 0 ? fi - 1 : fi, lj = loc[0] == 1 ? fj - 1 : fj;
      std::printf("face f%d (%d,%d) aperture %.3e | lower cell kappa %.3e alpha %.3e p %.3f | upper kappa %.3e alpha %.3e p %.3f\n",
                  loc[0], fi, fj, af(fi, fj, 0), ka(li, lj, 0), al(li, lj, 0), pp(li, lj, 0), ka(fi, fj, 0), al(fi, fj, 0),
                  pp(fi, fj, 0));
      // A 7 x 7 window round the face, clipped to the cells with storage.
      const Range3 c = g.cells();
      const int i0 = std::max(loc[1] - 3, c.lo[0] - 1), i1 = std::min(loc[1] + 3, c.hi[0]);
      const int j0 = std::max(loc[2] - 3, c.lo[1] - 1), j1 = std::min(loc[2] + 3, c.hi[1]);
      for (int j = j1; j >= j0; --j) {
        for (int i = i0; i <= i1; ++i) std::printf(" %5.3f/%4.2f", al(i, j, 0), ka(i, j, 0));
        std::printf("   |");
        for (int i = i0; i <= i1; ++i) std::printf(" %+6.3f,%+6.3f", ux(i, j, 0), uy(i, j, 0));
        std::printf("   |");
        for (int i = i0; i <= i1; ++i) std::printf(" %7.1f", pp(i, j, 0));
        std::printf("\n");
      }
    }
    std::printf("step %3d t %.4f dt %.2e bed %.3e air %.3e at f%d (%d,%d) visc %d (%.1e) pois %d sub %d\n", it,
                s.state.t, ss.dt, mb, ma, loc[0], loc[1], loc[2], ss.viscous_iterations, ss.viscous_residual,
                ss.poisson_iterations, ss.vof_substeps);
  }
  std::printf("seconds: vof %.3f rheology %.3f momentum %.3f viscous %.3f pressure %.3f\n", tot.vof, tot.rheology,
              tot.momentum, tot.viscous, tot.pressure);
}

TEST_CASE("stepper explore: 3D VoF with u = 0", "[.stepper-explore3]") {
  const std::vector<SceneOverride> o = {{"grid.dim", "3"}, {"grid.cells", "24"}, {"drum.omega", "1.45"},
                                        {"drum.fill", "0.314"}, {"time.end", "10"}};
  const Scene scene = load_scene("santos", o, scene_search_dirs(DRUM_SCENE_DIR));
  DrumSetup s = make_drum_setup(scene, MPI_COMM_SELF);
  vof::VofAdvector v(*s.dec, s.geom.kappa, s.geom.aperture);
  const Real v0 = v.granular_volume(s.state.alpha);
  v.fill_ghosts(s.state.alpha);
  const Real v1 = v.granular_volume(s.state.alpha);
  v.advect(s.state.alpha, s.state.c, s.state.u, 0.01);
  const Real v2 = v.granular_volume(s.state.alpha);
  std::printf("3D vof: after fill_ghosts %.3e, after advect(u=0) %.3e, merged %ld\n", (v1 - v0) / v0, (v2 - v0) / v0, v.merged_cells());
}
