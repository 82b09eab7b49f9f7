// The time loop of `drum_kokkos run` (docs/run.md):
//
//   from t0 (0, or the checkpoint's t) while t < time.end: Stepper::step(),
//   then the instability test (instability.hpp), the step's row in
//   steps.csv, the outputs whose clock is due (run_outputs.hpp), the stop
//   signal agreed over all ranks (run_signals.hpp) and the progress line.
//
// The loop does not shorten the last step: it ends at the first step end
// t >= time.end (the overshoot is below one dt <= Co h / (|Omega| R); the
// summary reports the t reached). Capping dt would need a hook inside the
// Stepper's dt choice, and every output clock already keys on step ends.
//
// Ends: completed (status 0); interrupted by SIGTERM/SIGINT (checkpoint and
// summary written, status 0); unstable (status 3: the bad state is not
// checkpointed, summary "failed: ...", regime "unknown"). An IoError while
// writing propagates (the main reports it, status 4); the files written
// before stay complete.
#pragma once

#include <string>

#include "core/cli/options.hpp"
#include "core/io/checkpoint.hpp"
#include "core/run/drum_setup.hpp"
#include "core/stepper/stepper.hpp"

namespace drum {

// What a restart brings besides the state (checkpoint metadata; defaults for
// a fresh run).
struct RunStart {
  bool restart = false;
  io::Metadata metadata;
};

// Collective over the setup's communicator; returns the exit status.
// scene_text: what the checkpoints record as their scene (the restart check).
int run_loop(const RunOptions& o, DrumSetup& s, Stepper& stepper, const RunStart& start,
             const std::string& scene_text);

}  // namespace drum
