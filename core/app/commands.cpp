// The subcommands other than run and sweep (core/app/sweep_command.cpp):
// scenes (a listing) and converge. Their options are fully validated by the
// parser before they are called.
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <string>
#ifdef __linux__
#include <sys/prctl.h>
#include <unistd.h>
#endif

#include "core/app/run_app.hpp"
#include "core/converge/converge.hpp"

namespace drum {

namespace {

int rank_of(MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  return rank;
}

// A case run by `sweep --jobs N` (DRUM_SWEEP_PARENT = the sweep's pid):
// ask for SIGTERM when the sweep dies, so a killed sweep leaves no orphan
// run writing into a folder that its resumed sweep clears and reruns.
void watch_sweep_parent() {
#ifdef __linux__
  const char* parent = std::getenv("DRUM_SWEEP_PARENT");
  if (!parent) return;
  ::prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (std::to_string(long(::getppid())) != parent) std::raise(SIGTERM);  // died before the prctl
#endif
}

}  // namespace

int scenes_command(const RunOptions& o, MPI_Comm comm) {
  // Loading validates every built-in scene: a broken file is an error here too.
  const auto scenes = builtin_scenes(o.scene_dirs);
  if (scenes.empty()) throw InputError("scenes: no built-in scene files found (set DRUM_SCENE_DIR)");
  if (rank_of(comm) != 0) return 0;
  for (const auto& s : scenes)
    std::printf("%-16s %dD  omega %-6g rad/s  fill %-6g  %s\n", s.name.c_str(), s.grid.dim, s.drum.omega,
                s.drum.fill, s.description.c_str());
  return 0;
}

int converge_command(const RunOptions& o, MPI_Comm comm) {
  const ConvergeCase* c = find_converge_case(o.converge_case);
  if (!c) {
    if (rank_of(comm) == 0)
      std::fprintf(stderr, "drum_kokkos: converge case %s is not available yet\n", o.converge_case.c_str());
    return 2;
  }
  const std::vector<int> cells = o.converge_cells.empty() ? c->default_cells : o.converge_cells;
  run_converge(*c, cells, o.out_dir, comm);
  return 0;
}

int run_app(const RunOptions& o, MPI_Comm comm) {
  switch (o.command) {
    case Command::run: watch_sweep_parent(); return run_command(o, comm);
    case Command::sweep: return sweep_command(o, comm);
    case Command::converge: return converge_command(o, comm);
    case Command::scenes: return scenes_command(o, comm);
  }
  return 2;
}

}  // namespace drum
