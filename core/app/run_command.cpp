// `drum_kokkos run`: one scene, from its validated RunOptions to the output
// folder. Everything that can be refused is checked before the folder is
// created (bad input writes nothing): the grid and its decomposition, the
// checkpoint of --restart (another scene or a damaged file: status 2), and
// the Stepper itself.
// Then the time loop (core/run/run_loop.hpp, docs/run.md) writes the outputs.
#include <cstdio>
#include <stdexcept>

#include "core/app/run_app.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/checkpoint.hpp"
#include "core/run/drum_setup.hpp"
#include "core/run/run_loop.hpp"
#include "core/stepper/stepper.hpp"

namespace drum {

namespace {

// The scene as a checkpoint records it: everything but when the run ends
// (time.end, time.revs) and when it writes ([output]), which a restart may
// change (`--restart DIR --time 20` extends a run). Physics, grid, time step
// and solver settings must match.
std::string restart_scene_text(const Scene& scene) {
  Scene s = scene;
  s.time.end = 0;
  s.time.revs = 0;
  s.output = Scene::Output{};
  return s.canonical_toml();
}

// Replaces the flat bed by the checkpoint's state (t and step included); a
// checkpoint of another scene, grid or a damaged file is bad input.
io::Metadata restart_from(const std::string& dir, const Scene& scene, DrumSetup& s) {
  io::CheckpointInfo info;
  try {
    info = io::read_checkpoint(dir + "/checkpoint.h5", *s.dec, s.state, restart_scene_text(scene));
  } catch (const io::IoError& e) {
    throw InputError(std::string("--restart ") + dir + ": " + e.what());
  }
  s.dec->exchange(s.state.alpha);
  if (s.state.bidisperse()) s.dec->exchange(s.state.c);
  s.dec->exchange(s.state.p);
  s.dec->exchange(s.state.u);
  return info.metadata;
}

std::unique_ptr<Stepper> make_stepper(DrumSetup& s, const Scene& scene) {
  try {
    return std::make_unique<Stepper>(s, scene);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("scene ") + scene.name + ": " + e.what());
  }
}

}  // namespace

int run_command(const RunOptions& o, MPI_Comm comm) {
  const Scene& scene = o.scene;
  DrumSetup s = make_drum_setup(scene, comm);
  RunStart start;
  if (!o.restart_dir.empty()) {
    start.metadata = restart_from(o.restart_dir, scene, s);
    start.restart = true;
  }
  std::unique_ptr<Stepper> stepper = make_stepper(s, scene);
  if (s.dec->rank() == 0) {
    io::ensure_directory(o.out_dir);
    if (!o.quiet)
      std::fprintf(stderr, "drum_kokkos: %s, %dD, %d x %d x %d cells (%ld open), %d rank%s, t = %g .. %g s%s -> %s\n",
                   scene.name.c_str(), s.global.dim, s.global.n_global[0], s.global.n_global[1],
                   s.global.n_global[2], s.geom.open_cells, s.dec->size(), s.dec->size() > 1 ? "s" : "",
                   double(s.state.t), double(scene.time.end), start.restart ? " (restarted)" : "",
                   o.out_dir.c_str());
  }
  MPI_Barrier(comm);
  return run_loop(o, s, *stepper, start, restart_scene_text(scene));
}

}  // namespace drum
