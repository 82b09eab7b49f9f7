// The command line of drum_kokkos (INTERFACE.md, "drum_kokkos"):
//
//   drum_kokkos [run] [--scene NAME|FILE.toml] [--omega RAD_S] [--fill F]
//               [--dim 2|3] [--cells N] [--time T | --revs N] [--out DIR]
//               [--set KEY=VALUE ...] [--quiet] [--restart DIR]
//   drum_kokkos sweep --omega LIST --fill LIST [run options] [--jobs N] --out DIR
//               [--group-size G] [--case K | --merge | --list] [--retry-failed]
//   drum_kokkos converge CASE [--cells N1,N2,...] --out DIR
//   drum_kokkos scenes
//
// Short options are aliases of scene keys (--omega = drum.omega, --fill =
// drum.fill, --dim = grid.dim, --cells = grid.cells, --time = time.end,
// --revs = time.revs); they apply before the --set values, which apply in
// their order, all on top of the scene file. The default --out of a run is
// out/<scene name> in the current folder.
//
// parse_command_line validates everything (scene, values, LISTs, converge
// case, output folder) and writes nothing; bad input is an InputError.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/scene/scene.hpp"

namespace drum {

enum class Command { run, sweep, converge, scenes };

struct RunOptions {
  Command command = Command::run;
  std::string scene_arg = "default";       // --scene as given
  std::vector<SceneOverride> overrides;    // short options then --set, in order
  Scene scene;                             // run: the scene; sweep: its first case
  std::vector<std::string> scene_dirs;     // where built-in scenes were looked up
  std::string out_dir;
  bool quiet = false;
  std::string restart_dir;                 // empty: a fresh start
  std::string converge_case;
  std::vector<int> converge_cells;         // empty: the case's default ladder
  std::vector<Real> sweep_omega, sweep_fill;
  int jobs = 1;
  int group_size = 0;        // sweep: ranks per case under mpirun; 0 = default (2D 1, 3D all)
  int sweep_case = -1;       // sweep --case K: run only case K (job arrays); -1 = all
  bool sweep_merge = false;  // sweep --merge: only build sweep.csv and regime_map.png
  bool retry_failed = false; // sweep --retry-failed: rerun cases recorded as failed
  bool sweep_list = false;   // sweep --list: print the cases, run and write nothing
};

struct ParsedCommandLine {
  std::optional<std::string> help;  // --help was asked for: print this, exit 0
  RunOptions options;
};

// args excludes the program name. scene_dirs: see scene_search_dirs().
ParsedCommandLine parse_command_line(const std::vector<std::string>& args,
                                     const std::vector<std::string>& scene_dirs);

// The verification cases `converge` accepts: those registered in
// core/converge (converge_cases()) and the names INTERFACE.md fixes.
std::vector<std::string> known_converge_cases();

}  // namespace drum
