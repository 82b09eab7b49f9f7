// The Krylov method of the viscous solve (viscous_solver.hpp): GMRES with
// the one basis V and x = x0 + M^-1 (V y) against FGMRES with V and Z, on
// the santos bed (sharp free surface, eta 1550 / 1.8e-5). The V-cycle is a
// fixed linear operator within a solve, so both build the same Arnoldi
// basis bit for bit (the same iterations) and differ only in how the last
// update is summed: round-off, far below the 1e-8 tolerance.
#include <catch2/catch.hpp>

#include <cstdio>

#include "tests/viscous/viscous_test_util.hpp"

using namespace drum;
using namespace drum::viscous;
using namespace drum::viscous::test;

namespace {

struct KrylovRun {
  SolveStats st;
  int basis = 0;  // face vectors the Krylov method holds after the solve
  FaceField u;
};

// One implicit step of the bed from u^n = Omega x r under gravity (no pressure).
KrylovRun bed_solve(const Decomposition& dec, const BedProblem& p, const ViscousOptions& opt) {
  const Grid& g = dec.local_grid();
  ViscousSolver s(dec, drum_domain(p.R, p.omega), opt);
  FaceField rho_f(g, "rho_f"), rhs(g, "rhs");
  ScalarField eta("eta", g.extent(0), g.extent(1), g.extent(2));
  bed_coefficients(g, p, rho_f, eta);
  s.update(rho_f, eta);
  KrylovRun out;
  out.u = FaceField(g, "u");
  bed_step_fields(g, p, out.u, rhs);
  out.st = s.solve(out.u, rhs, p.dt, 1e-8, 60);
  REQUIRE(s.relative_residual(out.u, rhs, p.dt) <= 1.01e-8);
  out.basis = s.krylov_vectors();
  return out;
}

// max |a - b| over the local faces, global.
Real max_diff(const Decomposition& dec, const FaceField& a, const FaceField& b) {
  return dec.max(max_face_diff(dec.local_grid(), a, b).first);
}

Real max_abs(const Decomposition& dec, const FaceField& a) {
  FaceField zero(dec.local_grid(), "zero");
  return max_diff(dec, a, zero);
}

}  // namespace

TEST_CASE("viscous: GMRES with one basis = FGMRES to round-off, same iterations, half the vectors (2D, 3D)",
          "[viscous][unit]") {
  BedProblem p;
  for (int dim : {2, 3}) {
    const int N = dim == 2 ? 64 : 16;
    auto dec = drum_decomposition(MPI_COMM_WORLD, dim, N, p.R, N / 2);
    ViscousOptions gm, fg;
    fg.flexible = 1;
    // N = 16, nz = 8: the box-side band (5 h from each z plane) would cover the
    // whole bed and solve it in 3 cycles; the basis needs a few more.
    gm.wall_layers = fg.wall_layers = 0;
    const KrylovRun a = bed_solve(*dec, p, gm), b = bed_solve(*dec, p, fg);
    const Real d = max_diff(*dec, a.u, b.u), scale = max_abs(*dec, b.u);
    if (dec->rank() == 0)
      std::printf("viscous krylov dim=%d N=%d: GMRES %d its (%d vectors), FGMRES %d its (%d vectors), "
                  "max |du| = %.3e of %.3e\n", dim, N, a.st.iterations, a.basis, b.st.iterations, b.basis, d, scale);
    REQUIRE(a.st.converged);
    REQUIRE(a.st.iterations == b.st.iterations);  // the same Arnoldi basis
    REQUIRE(a.st.iterations > 3);
    // One cycle: V holds iterations + 1 vectors, FGMRES adds Z (iterations).
    REQUIRE(a.basis == a.st.iterations + 1);
    REQUIRE(b.basis == 2 * b.st.iterations + 1);
    // The two sums of the update agree to the round-off of the correction.
    REQUIRE(d <= 1e-12 * scale);
  }
}

TEST_CASE("viscous: GMRES restarted every 4 iterations converges like FGMRES(4)", "[viscous][unit]") {
  BedProblem p;
  auto dec = drum_decomposition(MPI_COMM_WORLD, 2, 64, p.R);
  ViscousOptions gm, fg;
  gm.restart = fg.restart = 4;
  fg.flexible = 1;
  const KrylovRun a = bed_solve(*dec, p, gm), b = bed_solve(*dec, p, fg);
  const Real d = max_diff(*dec, a.u, b.u), scale = max_abs(*dec, b.u);
  if (dec->rank() == 0)
    std::printf("viscous krylov restart 4: GMRES %d its, FGMRES %d its, max |du| = %.3e of %.3e\n", a.st.iterations,
                b.st.iterations, d, scale);
  REQUIRE(a.st.converged);
  REQUIRE(b.st.converged);
  REQUIRE(a.st.iterations > 4);  // restarted at least once
  // Round-off enters each restart's residual, so a count may move by one.
  REQUIRE(std::abs(a.st.iterations - b.st.iterations) <= 1);
  REQUIRE(a.basis == 5);  // the restart length bounds the basis
  // Each restart starts from the other sum's round-off, yet the residual
  // after the update is the same to round-off, so the next bases agree
  // (seen: 2.4e-16 of max |u|); 1e-12 leaves room for other compilers.
  REQUIRE(d <= 1e-12 * scale);
}
