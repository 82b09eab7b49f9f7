// The scaled initial guess (ViscousOptions::scaled_guess): the solve starts
// from c (u - Omega x r) with c = (A x, b') / (A x, A x). Case: the santos
// bed at rest in the rotating drum (u^n = 0, rhs = rho_f g), the first step
// of a start from rest. Its solution is nearly the rigid rotation (dt eta /
// (rho h^2) ~ 1e3 in the bed), while the caller's guess u^n = 0 carries the
// wall shear of the whole bed (docs/viscous.md "Session 9").
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>

#include "tests/viscous/viscous_test_util.hpp"

using namespace drum;
using namespace drum::viscous;
using namespace drum::viscous::test;

namespace {

struct GuessRun {
  SolveStats st;
  Real scale = 0;
};

GuessRun rest_step(const Decomposition& dec, const BedProblem& p, int scaled, Real wall_layers = 5) {
  const Grid& g = dec.local_grid();
  ViscousOptions opt;
  opt.scaled_guess = scaled;
  opt.wall_layers = wall_layers;
  ViscousSolver s(dec, drum_domain(p.R, p.omega), opt);
  FaceField rho_f(g, "rho_f"), rhs(g, "rhs"), u(g, "u");
  ScalarField eta("eta", g.extent(0), g.extent(1), g.extent(2));
  bed_coefficients(g, p, rho_f, eta);
  s.update(rho_f, eta);
  axpby(g, -9.81, rho_f, 0, rhs);  // rho_f g on the y faces only
  for (int f = 0; f < g.dim; ++f)
    if (f != 1) Kokkos::deep_copy(rhs[f], Real(0));
  GuessRun r;
  r.st = s.solve(u, rhs, p.dt, 1e-8, 40);
  r.scale = s.guess_scale();
  const Real check = s.relative_residual(u, rhs, p.dt);
  if (dec.rank() == 0)
    std::printf("viscous rest step dim=%d N=%d scaled_guess=%d wall_layers=%g: c=%.4f r0=%.3e iterations=%d "
                "check=%.3e\n", g.dim, dec.global_grid().n_global[0], scaled, wall_layers, r.scale,
                r.st.initial_residual, r.st.iterations, check);
  REQUIRE(check <= 1.01e-8);
  return r;
}

}  // namespace

TEST_CASE("viscous: the scaled guess starts a bed at rest near the rigid rotation (2D N = 64, 3D N = 32)",
          "[viscous][unit]") {
  BedProblem p;
  for (int dim : {2, 3}) {
    const int N = dim == 2 ? 64 : 32;
    auto dec = drum_decomposition(MPI_COMM_WORLD, dim, N, p.R, N / 2);
    const GuessRun plain = rest_step(*dec, p, 0);
    const GuessRun scaled = rest_step(*dec, p, 1);
    REQUIRE(plain.st.converged);
    REQUIRE(scaled.st.converged);
    REQUIRE(plain.scale == 1);
    REQUIRE(scaled.scale > 0);
    REQUIRE(scaled.scale < 0.1);
    // measured: r0 8.4e3 / 2.1e3 -> 1.49 / 1.48, cycles 8 / 8 -> 7 / 7 (2D / 3D)
    REQUIRE(plain.st.initial_residual >= 100);
    REQUIRE(scaled.st.initial_residual <= 2);
    REQUIRE(scaled.st.iterations < plain.st.iterations);
  }
}

// The boundary relaxation (ViscousOptions::wall_layers): mark_wall_band
// adds exactly the bed faces within 5 h of the symmetry plane z = 0 or the
// end wall (recounted here from the face coordinates), none in the air, and
// none in 2D (a drum has no box sides there).
TEST_CASE("viscous: the box-side band marks the bed faces within 5 h of the z planes", "[viscous][unit]") {
  BedProblem p;
  for (int dim : {2, 3}) {
    auto dec = drum_decomposition(MPI_COMM_WORLD, dim, 32, p.R, 16);
    const Grid& g = dec->local_grid();
    ViscousSolver s(*dec, drum_domain(p.R, p.omega));
    FaceField rho_f(g, "rho_f"), rhs(g, "rhs"), u(g, "u");
    ScalarField eta("eta", g.extent(0), g.extent(1), g.extent(2));
    bed_coefficients(g, p, rho_f, eta);
    s.update(rho_f, eta);
    axpby(g, -9.81, rho_f, 0, rhs);
    s.solve(u, rhs, p.dt, 1e-8, 40);  // assembles the rows: inv_diag of this dt
    const ViscousCoef& c = s.coef(0);
    const Real z_end = dec->global_grid().n_global[2] * g.h;
    for (int f = 0; f < dim; ++f) {
      IntField mask("mask", g.face_extent(f, 0), g.face_extent(f, 1), g.face_extent(f, 2));
      const long n = dec->sum(mark_wall_band(g, c, f, 5, 2, 10, mask));
      auto act = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), c.act[f]);
      auto d = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), c.inv_diag[f]);
      auto rho = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), c.rho_f[f]);
      auto m = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), mask);
      long expect = 0, wrong = 0;
      const Range3 q = g.faces(f);
      for (int k = q.lo[2]; k < q.hi[2]; ++k)
        for (int j = q.lo[1]; j < q.hi[1]; ++j)
          for (int i = q.lo[0]; i < q.hi[0]; ++i) {
            const Real z = dim == 3 ? face_pos(g, f, 2, k) : Real(0);
            const bool near = dim == 3 && std::min(z, z_end - z) < 5 * g.h * (1 - 1e-12);
            const bool bed = 1 / d(i, j, k) > 10 * rho(i, j, k) / p.dt;
            const bool in = act(i, j, k) && near && bed;
            expect += in ? 1 : 0;
            wrong += (m(i, j, k) != 0) != in ? 1 : 0;
          }
      expect = dec->sum(expect);
      wrong = dec->sum(wrong);
      if (dec->rank() == 0) std::printf("viscous band dim=%d f=%d: marked %ld expected %ld\n", dim, f, n, expect);
      REQUIRE(wrong == 0);
      REQUIRE(n == expect);
      if (dim == 3) REQUIRE(n > 0);
      else REQUIRE(n == 0);
    }
  }
}
