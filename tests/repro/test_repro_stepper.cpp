// The santos time step on 1, 2 and 4 ranks gives the same bits: with every
// global sum of the solvers a repro::sum (core/repro_sum.hpp) and the
// smoothers ordered by global index, nothing in a step depends on the block
// split. The run_outputs case's drum (2D, 48 cells, default tolerances):
// alpha, u and p gathered after the initial pressure and after 1, 5 and 20
// steps (4 ranks: 1 and 5) on the world communicator against the same steps on one rank
// (MPI_COMM_SELF of rank 0), compared bit for bit.
#include <catch2/catch.hpp>
#include <mpi.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/gather.hpp"
#include "core/scene/scene.hpp"
#include "core/stepper/stepper.hpp"
#include "tests/field_difference.hpp"

using namespace drum;

namespace {

Scene santos48(const std::vector<SceneOverride>& extra) {
  std::vector<SceneOverride> o = {{"grid.dim", "2"}, {"grid.cells", "48"}, {"drum.omega", "1.45"}, {"drum.fill", "0.314"}};
  o.insert(o.end(), extra.begin(), extra.end());
  return load_scene("santos", o, scene_search_dirs(DRUM_SCENE_DIR));
}

using Fields = std::vector<std::vector<Real>>;

void gather(const DrumSetup& s, Fields& out) {
  out.push_back(gather_global(*s.dec, s.state.alpha, -1));
  for (int f = 0; f < 2; ++f) out.push_back(gather_global(*s.dec, s.state.u[f], f));
  out.push_back(gather_global(*s.dec, s.state.p, -1));
}

// Fields at every checkpoint: after the initial pressure, then after each
// step count in `at` (ascending).
std::vector<Fields> run(const Scene& scene, MPI_Comm comm, const std::vector<int>& at) {
  DrumSetup s = make_drum_setup(scene, comm);
  Stepper st(s, scene);
  std::vector<Fields> out(1);
  st.initialise_pressure();
  gather(s, out[0]);
  int done = 0;
  for (const int n : at) {
    for (; done < n; ++done) st.step();
    out.emplace_back();
    gather(s, out.back());
  }
  return out;
}

void compare(const std::vector<SceneOverride>& extra, std::vector<int> at) {
  const Scene scene = santos48(extra);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (size > 2) at.resize(2);  // 4 ranks share CI's 2 cores: 1 and 5 steps there
  std::vector<Fields> serial;
  if (rank == 0) serial = run(scene, MPI_COMM_SELF, at);
  const std::vector<Fields> parallel = run(scene, MPI_COMM_WORLD, at);
  if (rank != 0) return;
  const char* names[] = {"alpha", "u_x", "u_y", "p"};
  for (std::size_t c = 0; c < serial.size(); ++c)
    for (std::size_t q = 0; q < serial[c].size(); ++q) {
      REQUIRE(parallel[c][q].size() == serial[c][q].size());
      long differ = 0;
      for (std::size_t n = 0; n < serial[c][q].size(); ++n) differ += parallel[c][q][n] != serial[c][q][n];
      const Real d = test::relative_difference(parallel[c][q], serial[c][q], 1e-300);
      INFO(size << " ranks vs 1 after " << (c == 0 ? 0 : at[c - 1]) << " steps" << (c == 0 ? " (initial pressure)" : "")
                << ": " << names[q] << " " << differ << " values differ, max rel " << d);
      CHECK(differ == 0);
    }
}

}  // namespace

TEST_CASE("repro: santos 48 steps are bitwise the same on 1 and N ranks (defaults)", "[repro][mpi]") {
  compare({}, {1, 5, 20});
}

TEST_CASE("repro: santos 48 steps are bitwise the same on 1 and N ranks (emptied_pressure = reset)", "[repro][mpi]") {
  compare({{"solver.emptied_pressure", "reset"}}, {1, 5, 20});
}
