// `drum_kokkos run`: one scene, from its validated RunOptions to the output
// folder. The time stepper is not wired in yet; this body is to be replaced
// by the one that builds the grid, the initial state and the outputs.
#include <cstdio>

#include "core/app/run_app.hpp"

namespace drum {

int run_command(const RunOptions& o, MPI_Comm comm) {
  (void)o;
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  if (rank == 0) std::fprintf(stderr, "drum_kokkos: time stepping is not yet available\n");
  return 1;
}

}  // namespace drum
