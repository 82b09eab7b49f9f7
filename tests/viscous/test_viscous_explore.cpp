// Hidden exploration case (not in ctest; tag [.viscous-explore]): cycle
// counts against parameters from the environment (X_N, X_DIM, X_EDGE,
// X_ETA_AIR, ... below), the source of the impulsive-start table of
// docs/viscous.md. It only checks that the solve stays finite and that the
// independently recomputed residual agrees with the reported one.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "tests/viscous/viscous_test_util.hpp"

using namespace drum;
using namespace drum::viscous;
using namespace drum::viscous::test;

namespace {
Real env(const char* n, Real d) { const char* v = std::getenv(n); return v ? std::atof(v) : d; }
}

TEST_CASE("viscous: exploration", "[.viscous-explore]") {
  BedProblem p;
  p.eta_bed = env("X_ETA_BED", 1550);
  p.eta_air = env("X_ETA_AIR", 1.8e-5);
  p.fill = env("X_FILL", 0.314);
  const int N = int(env("X_N", 64)), dim = int(env("X_DIM", 2));
  ViscousOptions opt;
  opt.pre_sweeps = int(env("X_PRE", 2));
  opt.post_sweeps = int(env("X_POST", 2));
  opt.gamma = int(env("X_GAMMA", 1));
  opt.eta_coarsening = int(env("X_ETAC", 0));
  opt.edge_mean = int(env("X_EDGE", 0));
  opt.coarse_sweeps = int(env("X_CS", 40));
  opt.min_coarse = int(env("X_MINC", 4));
  auto dec = drum_decomposition(MPI_COMM_WORLD, dim, N, p.R, N / 2);
  const Grid& g = dec->local_grid();
  ViscousSolver s(*dec, drum_domain(p.R, p.omega), opt);
  s.set_cross_theta_min(env("X_THMIN", 0));
  FaceField rho_f(g, "rho_f"), rhs(g, "rhs"), u(g, "u");
  ScalarField eta("eta", g.extent(0), g.extent(1), g.extent(2));
  bed_coefficients(g, p, rho_f, eta);
  s.update(rho_f, eta);
  fill_faces(g, rhs, [&](int f, Real, Real, Real) { return f == 1 ? -9.81 * 1000 : 0.0; });
  const SolveStats st = s.solve(u, rhs, p.dt, 1e-8, 60);
  REQUIRE(std::isfinite(st.final_residual));
  // Recomputed from u = u' + Omega x r: the round-off of that sum (1e-16 of
  // |u| times the operator) is ~1e-10 of ||rhs|| here, hence the margin.
  REQUIRE(s.relative_residual(u, rhs, p.dt) <= 1.5 * st.final_residual + 1e-9);
  std::printf("explore N=%d levels=%d it=%d r0=%.3e r=%.3e\n", N, s.levels(), st.iterations, st.initial_residual,
              st.final_residual);
}
