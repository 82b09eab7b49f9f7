// Statistics of a run accumulated step by step (issue 5: "every step's
// solver statistics"): iterations and achieved relative residuals of the
// Poisson and viscous solves, dt and VoF substeps. Every step's values go to
// steps.csv (run_outputs.hpp); these aggregates go to summary.json and into
// the checkpoint's metadata, so that a restarted run reports the whole run,
// not only its last segment. Host-only bookkeeping (the StepStats are
// already global reductions, equal on every rank).
#pragma once

#include <string>

#include "core/io/checkpoint.hpp"
#include "core/io/json_writer.hpp"
#include "core/stepper/stepper.hpp"

namespace drum {

struct SolverTally {
  long solves = 0;
  long iterations_sum = 0;
  int iterations_max = 0;
  double residual_max = 0;  // NaN once any residual was not finite

  void add(int iterations, double residual);
  double iterations_mean() const { return solves > 0 ? double(iterations_sum) / double(solves) : 0.0; }
  // {iterations_mean, iterations_max, residual_max} (INTERFACE.md names).
  io::Json json() const;
};

struct RunStats {
  long steps = 0;  // steps of the whole run (restarts included)
  SolverTally poisson, viscous;
  double dt_min = 0, dt_max = 0, dt_sum = 0;
  long vof_substeps_sum = 0;
  int vof_substeps_max = 0;
  double wall_time_before = 0;  // wall seconds of the segments before a restart
  // Wall seconds per phase of this segment (not checkpointed): the stepper's
  // vof, rheology, momentum, viscous, pressure (StepStats::seconds) and the
  // run loop's diagnostics (state figures, instability check) and output
  // (steps/time-series rows, snapshots, pictures, checkpoints); summary.json
  // "phase_seconds" (perf/README.md).
  static constexpr int kPhases = 7;
  double phase_s[kPhases] = {0, 0, 0, 0, 0, 0, 0};
  static const char* phase_name(int i);

  void add(const StepStats& st);
  double dt_mean() const { return steps > 0 ? dt_sum / double(steps) : 0.0; }

  // Round-trip text of every field as "run.*" checkpoint metadata, and back
  // (missing keys: a checkpoint written before any step; zero stats).
  void to_metadata(io::Metadata& m) const;
  static RunStats from_metadata(const io::Metadata& m);
};

// A round-trip number from metadata; `fallback` when absent; IoError if not a number.
double metadata_number(const io::Metadata& m, const std::string& key, double fallback);

}  // namespace drum
