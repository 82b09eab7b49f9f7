// The subcommands other than run: scenes (a listing), and the entry points
// of sweep and converge, whose work lands in later issues. Their options are
// fully validated by the parser before they are called.
#include <cstdio>
#include <string>

#include "core/app/run_app.hpp"
#include "core/converge/converge.hpp"

namespace drum {

namespace {

int rank_of(MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  return rank;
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

int sweep_command(const RunOptions& o, MPI_Comm comm) {
  (void)o;
  if (rank_of(comm) == 0) std::fprintf(stderr, "drum_kokkos: sweep is not available yet\n");
  return 2;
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
    case Command::run: return run_command(o, comm);
    case Command::sweep: return sweep_command(o, comm);
    case Command::converge: return converge_command(o, comm);
    case Command::scenes: return scenes_command(o, comm);
  }
  return 2;
}

}  // namespace drum
