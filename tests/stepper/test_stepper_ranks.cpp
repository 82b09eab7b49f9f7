// The 2D time step is independent of the block decomposition: 100 steps of
// the rotating santos drum on the world communicator give alpha, u and p
// (gathered with gather_global) that differ from the same 100 steps on one
// rank (MPI_COMM_SELF of rank 0) by no more than round-off does. The
// solvers' reductions sum in another order on several blocks (and the
// pressure hierarchy has one agglomerated level more), so the iterates
// differ by round-off, which the iterative solves and the dynamics carry
// on: after 100 steps at tolerances 1e-12 the 2-rank fields differ by
// 1.3e-11 (alpha), 2.4e-11 / 2.6e-11 (u_x / u_y), 9.9e-12 (p), and a 1-rank
// run whose alpha was changed by 1e-15 a (1 - a) at the start differs from
// the plain one by more (1.7e-11, 3.2e-11 / 3.5e-11, 1.3e-11). The test
// asserts exactly that comparison: the decomposition moves the result no
// further than a round-off perturbation of the initial state (within 3x),
// and below 1e-9; a halo or seam error would show as 1e-3 or more.
#include <catch2/catch.hpp>
#include <mpi.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/gather.hpp"
#include "core/par_for.hpp"
#include "core/scene/scene.hpp"
#include "core/stepper/stepper.hpp"
#include "tests/field_difference.hpp"

using namespace drum;

namespace {

Scene santos_rotating() {
  const std::vector<SceneOverride> o = {{"grid.dim", "2"},           {"grid.cells", "32"},
                                        {"drum.omega", "1.45"},      {"drum.fill", "0.314"},
                                        {"time.end", "0.5"},         {"solver.poisson_tol", "1e-12"},
                                        {"solver.viscous_tol", "1e-12"}};
  return load_scene("santos", o, scene_search_dirs(DRUM_SCENE_DIR));
}

// alpha, u_x, u_y, p after `steps` steps on comm, gathered on rank 0 of comm;
// alpha first changed by perturb alpha (1 - alpha) (keeps it in [0, 1]).
std::vector<std::vector<Real>> run_and_gather(const Scene& scene, MPI_Comm comm, int steps, Real perturb = 0) {
  DrumSetup s = make_drum_setup(scene, comm);
  if (perturb != 0) {
    const ScalarField a = s.state.alpha;
    par_for("test::perturb_alpha", s.local().cells(), KOKKOS_LAMBDA(int i, int j, int k) {
      a(i, j, k) += perturb * a(i, j, k) * (1 - a(i, j, k));
    });
  }
  Stepper st(s, scene);
  for (int n = 0; n < steps; ++n) st.step();
  std::vector<std::vector<Real>> out;
  out.push_back(gather_global(*s.dec, s.state.alpha, -1));
  for (int f = 0; f < 2; ++f) out.push_back(gather_global(*s.dec, s.state.u[f], f));
  out.push_back(gather_global(*s.dec, s.state.p, -1));
  return out;
}

using test::relative_difference;

}  // namespace

TEST_CASE("stepper: 100 (30) santos steps on 2 (4) ranks differ from 1 rank by round-off only", "[stepper][mpi]") {
  const Scene scene = santos_rotating();
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  // 100 steps on 2 ranks (issue 5); 4 ranks share CI's 2 cores, 30 steps there.
  const int steps = size <= 2 ? 100 : 30;
  std::vector<std::vector<Real>> serial, bumped;
  if (rank == 0) {
    serial = run_and_gather(scene, MPI_COMM_SELF, steps);
    bumped = run_and_gather(scene, MPI_COMM_SELF, steps, 1e-15);
  }
  const std::vector<std::vector<Real>> parallel = run_and_gather(scene, MPI_COMM_WORLD, steps);
  if (rank != 0) return;
  REQUIRE(serial.size() == parallel.size());
  const char* names[] = {"alpha", "u_x", "u_y", "p"};
  const Real floors[] = {1, 1e-3, 1e-3, 1};
  for (std::size_t q = 0; q < serial.size(); ++q) {
    REQUIRE(parallel[q].size() == serial[q].size());
    REQUIRE(!serial[q].empty());
    const Real d = relative_difference(parallel[q], serial[q], floors[q]);
    const Real r = relative_difference(bumped[q], serial[q], floors[q]);
    INFO(size << " ranks vs 1 rank after " << steps << " steps: " << names[q] << " max rel difference " << d
              << "; 1 rank with alpha perturbed by 1e-15: " << r);
    CHECK(d <= 1e-9);
    CHECK(d <= std::max(3 * r, Real(1e-13)));
  }
  // The comparison is not between two fields at rest. (Measured max |u| =
  // 3.0 m/s, far above Omega R = 0.14 m/s: spurious air speeds next to the
  // surface, an open question of the stepper, not of the decomposition;
  // docs/stepper.md.)
  Real umax = 0;
  for (std::size_t q = 1; q <= 2; ++q)
    for (const Real v : serial[q]) umax = std::max(umax, Real(std::fabs(v)));
  INFO("max |u| after " << steps << " steps " << umax);
  CHECK(umax > 1e-2);
}
