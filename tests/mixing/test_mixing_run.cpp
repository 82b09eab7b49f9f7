// Bi-disperse time steps (core/stepper with c): each species' volume
// sum kappa alpha c h^d and sum kappa alpha (1 - c) h^d (its mass over
// phi rho_p) is conserved to round-off over a few hundred steps, on 1 and on
// several ranks, and the ranks agree with one rank; a bed of two identical
// species (mix-colour) steps exactly like the same bed without species.
#include <catch2/catch.hpp>

#include <algorithm>

#include "core/stepper/stepper.hpp"
#include "tests/mixing/mixing_test_util.hpp"
#include "tests/field_difference.hpp"

using namespace drum;
using namespace drum::test;

namespace {

struct SpeciesVolumes {
  Real v1 = 0, v2 = 0, c_min = 1, c_max = 0;
};

SpeciesVolumes species_volumes(const DrumSetup& s) {
  const Grid g = s.local();
  const ScalarField a = s.state.alpha, c = s.state.c, kappa = s.geom.kappa;
  const Real dv = g.cell_volume();
  SpeciesVolumes v;
  v.v1 = s.dec->sum(par_sum("test::species1", g.cells(), KOKKOS_LAMBDA(int i, int j, int k) {
    return kappa(i, j, k) * a(i, j, k) * c(i, j, k) * dv;
  }));
  v.v2 = s.dec->sum(par_sum("test::species2", g.cells(), KOKKOS_LAMBDA(int i, int j, int k) {
    return kappa(i, j, k) * a(i, j, k) * (1 - c(i, j, k)) * dv;
  }));
  Real lo = 0, hi = 0;
  par_reduce("test::c_min", g.cells(), KOKKOS_LAMBDA(int i, int j, int k, Real& m) {
    if (kappa(i, j, k) > 0 && a(i, j, k) > 1e-9 && c(i, j, k) < m) m = c(i, j, k);
  }, Kokkos::Min<Real>(lo));
  par_reduce("test::c_max", g.cells(), KOKKOS_LAMBDA(int i, int j, int k, Real& m) {
    if (kappa(i, j, k) > 0 && a(i, j, k) > 1e-9 && c(i, j, k) > m) m = c(i, j, k);
  }, Kokkos::Max<Real>(hi));
  v.c_min = s.dec->min(lo);
  v.c_max = s.dec->max(hi);
  return v;
}

using test::relative_difference;

// alpha, c, u_x, u_y, p gathered after `steps` steps (c empty when mono-disperse).
std::vector<std::vector<Real>> run_and_gather(const Scene& sc, MPI_Comm comm, int steps, MixingFigures* mix = nullptr) {
  DrumSetup s = make_drum_setup(sc, comm);
  Stepper st(s, sc);
  for (int n = 0; n < steps; ++n) st.step();
  std::vector<std::vector<Real>> out;
  out.push_back(gather_global(*s.dec, s.state.alpha));
  out.push_back(s.state.bidisperse() ? gather_global(*s.dec, s.state.c) : std::vector<Real>());
  for (int f = 0; f < 2; ++f) out.push_back(gather_global(*s.dec, s.state.u[f], f));
  out.push_back(gather_global(*s.dec, s.state.p));
  if (mix) *mix = MixingDiagnostics(s, sc).compute(s.state);
  return out;
}

}  // namespace

TEST_CASE("mixing: species volumes conserved to round-off over 300 steps", "[mixing][verification][mpi]") {
  // The VoF's dilatation term conserves only when div u = 0: with the default
  // poisson_tol = 1e-8 the drift is ~1e-11 per 0.3 s, with 1e-12 round-off.
  const Scene sc = mix_scene("mix-density", 32, {{"time.end", "100"}, {"solver.poisson_tol", "1e-12"}});
  DrumSetup s = make_drum_setup(sc, MPI_COMM_WORLD);
  Stepper st(s, sc);
  const SpeciesVolumes v0 = species_volumes(s);
  REQUIRE(v0.v1 > 0);
  REQUIRE(v0.v2 > 0);
  Real worst1 = 0, worst2 = 0, t = 0;
  SpeciesVolumes v;
  for (int n = 0; n < 300; ++n) {
    t += st.step().dt;
    v = species_volumes(s);
    worst1 = std::max(worst1, std::fabs(v.v1 - v0.v1) / v0.v1);
    worst2 = std::max(worst2, std::fabs(v.v2 - v0.v2) / v0.v2);
  }
  INFO("t = " << t << " s, drift species 1 " << worst1 << ", species 2 " << worst2 << ", c in [" << v.c_min
              << ", " << v.c_max << "] on " << s.dec->size() << " ranks");
  CHECK(t > 1.5);  // the drum has turned 0.4 revolutions (dt = Co h / (Omega R) = 5.9 ms)
  CHECK(worst1 <= 1e-12);
  CHECK(worst2 <= 1e-12);
  CHECK(v.c_min >= -1e-9);
  CHECK(v.c_max <= 1 + 1e-9);
  const MixingFigures f = MixingDiagnostics(s, sc).compute(s.state);
  CHECK(f.mixing_index > 0.1);  // the split bed (M = 0) has begun to mix
}

TEST_CASE("mixing: two identical species step exactly like the mono-disperse bed", "[mixing][verification]") {
  const Scene bi = mix_scene("mix-colour", 32, {{"drum.fill", "0.4"}});
  Scene mono = bi;
  mono.species2.reset();
  REQUIRE(bi.bidisperse());
  REQUIRE_FALSE(mono.bidisperse());
  const int steps = 100;
  const auto a = run_and_gather(bi, MPI_COMM_SELF, steps);
  const auto b = run_and_gather(mono, MPI_COMM_SELF, steps);
  const char* names[] = {"alpha", "c", "u_x", "u_y", "p"};
  for (std::size_t q : {0, 2, 3, 4}) {
    REQUIRE(a[q].size() == b[q].size());
    const Real d = relative_difference(a[q], b[q], q == 0 ? 1 : 1e-3);
    INFO(names[q] << ": max relative difference " << d << " after " << steps << " steps");
    CHECK(d <= 1e-13);
  }
  Real umax = 0;
  for (const Real x : b[2]) umax = std::max(umax, Real(std::fabs(x)));
  CHECK(umax > 1e-3);  // the beds are moving, not at rest
}

// Emptied cells (docs/stepper.md): with p^n kept, the ranks differ by the
// solver reductions' summation order only (4 ranks: u 7e-12, c 7e-12); the
// reset option for p in cells the VoF step emptied is a threshold on alpha,
// so a cell whose alpha lands beside it on one rank count and not on the
// other is reset on one only: 4 ranks u 3.2e-10 (measured 2026-12-13).
// blend (the default since session 12) has no threshold and sums its gauge
// with repro::sums: every field bitwise on 2 and 4 ranks; the figures are
// plain diagnostic sums, 4e-15 apart at most (measured 2026-12-24).
static void check_rank_agreement(const char* emptied_pressure, Real tol) {
  const Scene sc = mix_scene("mix-density", 32, {{"solver.poisson_tol", "1e-12"}, {"solver.viscous_tol", "1e-12"},
                                                 {"solver.emptied_pressure", emptied_pressure}});
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  const int steps = 20;
  std::vector<std::vector<Real>> serial;
  MixingFigures fs, fp;
  if (rank == 0) serial = run_and_gather(sc, MPI_COMM_SELF, steps, &fs);
  const auto parallel = run_and_gather(sc, MPI_COMM_WORLD, steps, &fp);
  if (rank != 0) return;
  const char* names[] = {"alpha", "c", "u_x", "u_y", "p"};
  const Real floors[] = {1, 1, 1e-3, 1e-3, 1};
  for (std::size_t q = 0; q < serial.size(); ++q) {
    REQUIRE(parallel[q].size() == serial[q].size());
    const Real d = relative_difference(parallel[q], serial[q], floors[q]);
    INFO(emptied_pressure << " " << names[q] << ": ranks vs 1 rank max relative difference " << d);
    CHECK(d <= tol);  // solver reductions sum in another order (tests/stepper/test_stepper_ranks.cpp)
  }
  CHECK(std::fabs(fp.mixing_index - fs.mixing_index) <= tol);
  CHECK(std::fabs(fp.segregation_intensity - fs.segregation_intensity) <= tol);
  CHECK(std::fabs(fp.gyration_ratio - fs.gyration_ratio) <= tol);
  CHECK(std::fabs(fp.species1_volume - fs.species1_volume) <= 1e-13 * fs.species1_volume);
}

TEST_CASE("mixing: 20 bi-disperse steps give the same c and figures on 1 rank and on all ranks", "[mixing][mpi]") {
  check_rank_agreement("keep", 1e-10);
  check_rank_agreement("reset", 1e-9);
  check_rank_agreement("blend", 1e-13);
}
