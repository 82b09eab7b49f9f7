// The exact coarsest-level solve of the viscous V-cycle (CoarseDirect,
// ViscousOptions::coarse_direct): it zeroes the residual of a real coarse
// level, and it makes the hierarchy and the iterates independent of the
// rank count (santos 2D 80: 1 rank used to coarsen to 5 x 5, 2 ranks only
// to 10 x 10).
#include <catch2/catch.hpp>

#include <cstdio>

#include "core/viscous/global_dot.hpp"
#include "tests/viscous/viscous_test_util.hpp"

using namespace drum;
using namespace drum::viscous;
using namespace drum::viscous::test;

namespace {

// The bed step of the cycle tables on dec (one solve, so that set_dt has
// set the coarse levels' rho / dt); returns the solver.
std::unique_ptr<ViscousSolver> bed_solver(const Decomposition& dec, FaceField& u, SolveStats& st,
                                          ViscousOptions opt = {}) {
  BedProblem p;
  const Grid& g = dec.local_grid();
  auto s = std::make_unique<ViscousSolver>(dec, drum_domain(p.R, p.omega), opt);
  FaceField rho_f(g, "rho_f"), rhs(g, "rhs");
  ScalarField eta("eta", g.extent(0), g.extent(1), g.extent(2));
  bed_coefficients(g, p, rho_f, eta);
  s->update(rho_f, eta);
  bed_step_fields(g, p, u, rhs);
  st = s->solve(u, rhs, p.dt, 1e-8, 40);
  return s;
}

}  // namespace

TEST_CASE("viscous: the direct coarsest solve zeroes the residual of the santos bed's coarse level",
          "[viscous][mpi]") {
  for (int N : {64, 80}) {
    auto dec = drum_decomposition(MPI_COMM_WORLD, 2, N, BedProblem{}.R);
    FaceField u(dec->local_grid(), "u");
    SolveStats st;
    auto s = bed_solver(*dec, u, st);
    REQUIRE(s->coarse_direct() != nullptr);
    const int l = s->levels() - 1;
    const Grid& g = s->grid(l);
    const ViscousCoef& c = s->coef(l);
    REQUIRE(s->level_unknowns(l) <= ViscousOptions{}.coarse_direct_max);
    REQUIRE(s->level_unknowns(l - 1) > ViscousOptions{}.coarse_direct_max);
    // A right-hand side of every scale on the unknowns, 0 elsewhere.
    FaceField b(g, "b"), x(g, "x"), r(g, "r");
    for (int f = 0; f < g.dim; ++f) {
      auto bh = Kokkos::create_mirror_view(b[f]);
      auto ah = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), c.act[f]);
      for (int j = 0; j < int(bh.extent(1)); ++j)
        for (int i = 0; i < int(bh.extent(0)); ++i) {
          const int gi = g.global_index(0, i), gj = g.global_index(1, j);
          bh(i, j, 0) = ah(i, j, 0) ? std::sin(0.37 * gi + 1.3 * gj + f) * std::pow(10.0, (gi * 7 + gj) % 5) : 0;
        }
      Kokkos::deep_copy(b[f], bh);
    }
    ViscousStencil rows = allocate_stencil(g);
    assemble_stencil(g, c, rows);
    CoarseDirect direct(*dec, g, c);
    direct.factor(rows);
    direct.solve(b, x);
    residual(g, c, x, b, r);  // matrix-free: the operator itself, not the rows the factor read
    const Real rel = std::sqrt(global_dot(*dec, g, r, r) / global_dot(*dec, g, b, b));
    if (dec->rank() == 0)
      std::printf("viscous direct N=%d ranks=%d: level %d (%d x %d), %ld unknowns, band %d / %d, |b - A x| / |b| "
                  "= %.3e; the bed step in %d cycles\n",
                  N, dec->size(), l, g.n_global[0], g.n_global[1], direct.unknowns(), direct.lower(),
                  direct.upper(), rel, st.iterations);
    CHECK(direct.unknowns() == s->level_unknowns(l));
    CHECK(rel < 1e-12);
    CHECK(st.iterations <= 10);
  }
}

TEST_CASE("viscous: with the direct coarsest solve 1, 2 and 4 ranks build the same levels and give the same bits",
          "[viscous][mpi][viscous-edges]") {
  BedProblem p;
  for (int N : {64, 80}) {
    auto par = drum_decomposition(MPI_COMM_WORLD, 2, N, p.R);
    auto ser = drum_decomposition(MPI_COMM_SELF, 2, N, p.R);
    FaceField up(par->local_grid(), "u_par"), us(ser->local_grid(), "u_ser");
    SolveStats sp, ss;
    auto a = bed_solver(*par, up, sp);
    auto b = bed_solver(*ser, us, ss);
    REQUIRE(a->levels() == b->levels());
    REQUIRE(sp.iterations == ss.iterations);
    const auto [diff, scale] = rank_difference(*par, up, ser->local_grid(), us);
    if (par->rank() == 0)
      std::printf("viscous direct N=%d ranks=%d: %d levels, %d cycles, max |u_par - u_ser| = %.3e (max |u| %.3e)\n", N,
                  par->size(), a->levels(), sp.iterations, diff, scale);
    CHECK(diff == 0);
  }
}
