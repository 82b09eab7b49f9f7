// summary.json of a run (INTERFACE.md "Output folder of a run"): the scene
// and its parameters, the grid, how the run went and its key figures.
#pragma once

#include <string>

#include "core/io/json_writer.hpp"
#include "core/run/drum_setup.hpp"
#include "core/run/run_stats.hpp"

namespace drum {

struct RunTally {
  long steps = 0;
  double sim_time = 0;
  double wall_time = 0;
  std::string regime;   // slumping | rolling | cascading | cataracting | centrifuging | initial | unknown
  std::string status;   // one line on how the run ended (completed | running | interrupted ... | failed: ...)
  // Per-step aggregates (run_stats.hpp): poisson/viscous {iterations_mean,
  // iterations_max, residual_max}, dt {min, mean, max}, vof_substeps; the
  // per-step values are in the CSV named by steps_csv (relative to the folder).
  RunStats stats;
  std::string steps_csv;
};

// The common head of every summary: scene, parameters, grid, ranks, backend,
// run tally and the state's conservation figures. Callers add their figures.
io::Json make_run_summary(const Scene& scene, const DrumSetup& s, const RunTally& tally, const StateFigures& now,
                          const StateFigures& start);

}  // namespace drum
