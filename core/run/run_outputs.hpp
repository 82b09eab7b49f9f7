// The files a running drum writes (INTERFACE.md "Output folder of a run"),
// each on its own clock of simulated time:
//
//   timeseries.csv  a row every timeseries interval (snapshot_interval / 10,
//                   at most every step) and at the end; columns from
//                   timeseries_columns() (t first: restart trims by t), then the
//                   diagnostics' columns (core/diagnostics)
//   steps.csv       a row every step: step, t, dt and the solver statistics
//   fields/         HDF5 snapshot every output.snapshot_interval and at the end
//   section_*.png   every output.picture_interval and at the end
//   checkpoint.h5   every output.checkpoint_interval, on a stop signal and at
//                   the end; summary.json is rewritten with it
// A clock is due at the first step end t >= k interval; the next one is the
// first multiple of the interval above t. The clocks are functions of t only,
// so a restarted run writes its outputs at the same steps as an
// uninterrupted one. Every file is replaced atomically (core/io). Rank 0
// writes the CSV and JSON files; an IoError there is raised on every rank.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/io/csv_writer.hpp"
#include "core/io/hdf5_snapshot.hpp"
#include "core/run/drum_setup.hpp"
#include "core/stepper/stepper.hpp"

namespace drum {

class OutputClock {
 public:
  OutputClock(double interval, double t) : interval_(interval) { advance(t); }
  bool due(double t) const { return t >= next_ - 1e-9 * interval_; }
  void advance(double t);  // next = the first multiple of the interval above t
  double next() const { return next_; }

 private:
  double interval_, next_ = 0;
};

// Extend the time series here: a name in timeseries_columns() and its value
// at the same position in timeseries_values().
struct TimeseriesPoint {
  double t = 0, dt = 0, kinetic_energy = 0, granular_mass = 0, mass_drift = 0;
  double alpha_min = 0, alpha_max = 0, max_u = 0;
  std::vector<double> drum;  // the diagnostics' columns (core/diagnostics timeseries_values)
};
std::vector<std::string> timeseries_columns(const std::vector<std::string>& drum_columns);
std::vector<double> timeseries_values(const TimeseriesPoint& p);
std::vector<std::string> steps_columns();

// Runs f on rank 0; an IoError it throws there is thrown on every rank
// (collective: call it on all ranks).
void root_io(const Decomposition& d, const std::function<void()>& f);

class RunFiles {
 public:
  // resume: a restart continuing at state (t, step); the CSV files found in
  // out_dir keep their rows up to it. snapshot_index: the next snapshot's number.
  RunFiles(const std::string& out_dir, const DrumSetup& s, bool resume, double t, long step, int snapshot_index);

  void timeseries_row(const TimeseriesPoint& p);  // rank 0 keeps it; may flush
  void steps_row(long step, double t, const StepStats& st);
  void snapshot(const DrumSetup& s, const Stepper& stepper);  // collective
  void flush_tables();                                         // collective
  int next_snapshot() const { return snapshots_.next_index(); }
  const std::string& dir() const { return dir_; }

 private:
  std::string dir_;
  const Decomposition* dec_;
  std::unique_ptr<io::TimeSeriesWriter> timeseries_, steps_;  // rank 0 only
  io::SnapshotWriter snapshots_;
};

}  // namespace drum
