// Implicit viscous solve: cycle counts of the santos drum with a sharp
// granular free surface (eta 1550 / 1.8e-5, dt 0.01), rigid rotation as an
// exact solution, and identical results on 1 and 2 ranks.
#include <catch2/catch.hpp>

#include <cstdio>

#include "tests/viscous/viscous_test_util.hpp"

using namespace drum;
using namespace drum::viscous;
using namespace drum::viscous::test;

namespace {

// One implicit step of the drum bed from u^n = Omega x r under gravity
// (no pressure): rhs = rho_f u^n / dt + rho_f g.
SolveStats bed_step(const Decomposition& dec, int dim, const BedProblem& p, FaceField& u, int max_cycles = 30,
                    ViscousSolver** keep = nullptr) {
  (void)keep;
  const Grid& g = dec.local_grid();
  ViscousSolver s(dec, drum_domain(p.R, p.omega));
  FaceField rho_f(g, "rho_f"), rhs(g, "rhs");
  ScalarField eta("eta", g.extent(0), g.extent(1), g.extent(2));
  bed_coefficients(g, p, rho_f, eta);
  s.update(rho_f, eta);
  bed_step_fields(g, p, u, rhs);
  const SolveStats st = s.solve(u, rhs, p.dt, 1e-8, max_cycles);
  const Real check = s.relative_residual(u, rhs, p.dt);
  if (dec.rank() == 0)
    std::printf("viscous bed dim=%d N=%d levels=%d unknowns=%ld: iterations=%d r0=%.3e r=%.3e check=%.3e\n", dim,
                dec.global_grid().n_global[0], s.levels(), s.unknowns(), st.iterations, st.initial_residual,
                st.final_residual, check);
  REQUIRE(check <= 1.01e-8);
  return st;
}

// One step of the layered bed (LayeredBed) as the stepper poses it: the
// deviation w from the drum's rotation, wall at rest, guess w^n = 0,
// rhs = rho_f g + rho_f w^n / dt.
SolveStats layered_step(int N, Real dt, const ViscousOptions& opt) {
  LayeredBed p;
  auto dec = drum_decomposition(MPI_COMM_WORLD, 2, N, p.bed.R);
  const Grid& g = dec->local_grid();
  ViscousSolver s(*dec, drum_domain(p.bed.R, 0), opt);
  FaceField rho_f(g, "rho_f"), rhs(g, "rhs"), w(g, "w");
  ScalarField eta("eta", g.extent(0), g.extent(1), g.extent(2));
  layered_coefficients(g, p, rho_f, eta);
  s.update(rho_f, eta);
  axpby(g, -p.g, rho_f, 0, rhs);  // rho_f g on the y faces only
  Kokkos::deep_copy(rhs[0], Real(0));
  const SolveStats st = s.solve(w, rhs, dt, 1e-8, 60);
  const Real check = s.relative_residual(w, rhs, dt);
  if (dec->rank() == 0)
    std::printf("viscous layered bed N=%d dt=%.0e stiff_sweeps=%d: iterations=%d r=%.3e check=%.3e\n", N, dt,
                opt.stiff_sweeps, st.iterations, st.final_residual, check);
  REQUIRE(check <= 1.01e-8);
  return st;
}

}  // namespace

TEST_CASE("viscous: layered bed (plug, flowing layer, free surface) in <= 15 cycles, 2D N = 64, 128",
          "[viscous][unit]") {
  for (int N : {64, 128}) {
    ViscousOptions none;
    none.stiff_sweeps = 0;
    const SolveStats plain = layered_step(N, 5e-3, none);  // for the record (docs/viscous.md)
    (void)plain;
    const SolveStats st = layered_step(N, 5e-3, ViscousOptions{});
    REQUIRE(st.converged);
    REQUIRE(st.iterations <= 15);
  }
}

TEST_CASE("viscous: santos bed converges in <= 15 cycles, 2D N = 64, 128", "[viscous][unit]") {
  BedProblem p;
  for (int N : {64, 128}) {
    auto dec = drum_decomposition(MPI_COMM_WORLD, 2, N, p.R);
    FaceField u(dec->local_grid(), "u");
    const SolveStats st = bed_step(*dec, 2, p, u);
    REQUIRE(st.converged);
    REQUIRE(st.iterations <= 15);
  }
}

TEST_CASE("viscous: santos bed converges in <= 15 cycles, 3D N = 32", "[viscous][unit]") {
  BedProblem p;
  auto dec = drum_decomposition(MPI_COMM_WORLD, 3, 32, p.R, 16);
  FaceField u(dec->local_grid(), "u");
  const SolveStats st = bed_step(*dec, 3, p, u);
  REQUIRE(st.converged);
  REQUIRE(st.iterations <= 15);
}

TEST_CASE("viscous: santos bed cycle counts at N = 256, 512 (2D), 64, 96 (3D)", "[viscous][verification]") {
  BedProblem p;
  for (int N : {256, 512}) {
    auto dec = drum_decomposition(MPI_COMM_WORLD, 2, N, p.R);
    FaceField u(dec->local_grid(), "u");
    const SolveStats st = bed_step(*dec, 2, p, u, 60);
    CHECK(st.converged);
    CHECK(st.iterations <= 15);
  }
  for (int N : {64, 96}) {
    auto dec = drum_decomposition(MPI_COMM_WORLD, 3, N, p.R, N / 2);
    FaceField u(dec->local_grid(), "u");
    const SolveStats st = bed_step(*dec, 3, p, u, 60);
    CHECK(st.converged);
    CHECK(st.iterations <= 15);
  }
}

TEST_CASE("viscous: 1 and 2 ranks give the same solution (2D, 3D)", "[viscous][mpi]") {
  BedProblem p;
  for (int dim : {2, 3}) {
    const int N = dim == 2 ? 64 : 32;
    auto par = drum_decomposition(MPI_COMM_WORLD, dim, N, p.R, N / 2);
    auto ser = drum_decomposition(MPI_COMM_SELF, dim, N, p.R, N / 2);
    FaceField up(par->local_grid(), "u_par"), us(ser->local_grid(), "u_ser");
    const SolveStats sp = bed_step(*par, dim, p, up);
    const SolveStats ss = bed_step(*ser, dim, p, us);
    REQUIRE(sp.iterations == ss.iterations);
    const auto [diff, scale] = rank_difference(*par, up, ser->local_grid(), us);
    if (par->rank() == 0)
      std::printf("viscous dim=%d ranks=%d: max |u_par - u_ser| = %.3e (max |u| %.3e)\n", dim, par->size(), diff, scale);
    REQUIRE(diff <= 1e-10 * scale);
  }
}
