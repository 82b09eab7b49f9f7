#include "core/run/run_loop.hpp"

#include <fmt/format.h>
#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <exception>
#include <fstream>
#include <memory>
#include <utility>

#include "core/diagnostics/diagnostics_output.hpp"
#include "core/diagnostics/mixing_diagnostics.hpp"
#include "core/diagnostics/tracker_replay.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/line_plot.hpp"
#include "core/io/json_writer.hpp"
#include "core/run/flow_figures.hpp"
#include "core/run/instability.hpp"
#include "core/run/progress.hpp"
#include "core/run/run_outputs.hpp"
#include "core/run/run_signals.hpp"
#include "core/run/run_stats.hpp"
#include "core/run/run_summary.hpp"
#include "core/run/section_pictures.hpp"

namespace drum {

namespace {

constexpr double kTwoPi = 6.283185307179586;

// Steady-state window: half a revolution (a drum at rest: 1 s).
TrackerOptions tracker_options(const Scene& scene) {
  TrackerOptions t;
  t.steady_window = scene.drum.omega != 0 ? kTwoPi / 2 / std::fabs(scene.drum.omega) : 1.0;
  return t;
}

class RunLoop {
 public:
  RunLoop(const RunOptions& o, DrumSetup& s, Stepper& stepper, const RunStart& start, std::string scene_text);
  int run();

 private:
  void begin_fresh();
  void restore_tracker();
  void after_step(const StepStats& st, bool last);
  int fail(const StepStats& st, const std::string& reason);
  int interrupt(int sig);
  void write_checkpoint();
  void write_summary(const std::string& status, const std::string& regime);
  void write_pictures();
  void write_drum_outputs(io::Json& summary, bool completed);
  void write_angle_plot() const;
  void timeseries_row(double dt, Real max_u);
  bool at_end() const { return !(s_.state.t < end_ - 1e-12 * end_); }
  double wall_time() const { return stats_.wall_time_before + (MPI_Wtime() - wall0_); }

  const RunOptions& o_;
  const Scene& scene_;
  const std::string scene_text_;
  DrumSetup& s_;
  Stepper& stepper_;
  const bool root_;
  const double end_, wall0_;
  RunStats stats_;
  StateFigures start_fig_, fig_;
  double mass0_ = 0;
  int picture_index_ = 0;
  FlowFigureMeter meter_;
  DrumDiagnostics diag_;
  AngleTracker tracker_;
  DrumFigures drum_;
  bool have_drum_ = false;
  std::unique_ptr<MixingDiagnostics> mixing_;  // bi-disperse scenes only (docs/mixing.md)
  MixingFigures mix0_, mix_;
  bool have_mix_ = false;
  InstabilityLimits limits_;
  RunFiles files_;
  OutputClock ts_clock_, snap_clock_, pic_clock_, ckpt_clock_, rev_clock_;
  Progress progress_;
};

RunLoop::RunLoop(const RunOptions& o, DrumSetup& s, Stepper& stepper, const RunStart& start,
                 std::string scene_text)
    : o_(o), scene_(o.scene), scene_text_(std::move(scene_text)), s_(s), stepper_(stepper), root_(s.dec->rank() == 0), end_(o.scene.time.end),
      wall0_(MPI_Wtime()), stats_(RunStats::from_metadata(start.metadata)), fig_(state_figures(s)),
      meter_(s, mixture_params(o.scene)), diag_(s, o.scene), tracker_(tracker_options(o.scene)),
      limits_(instability_limits(o.scene)),
      files_(o.out_dir, s, start.restart, s.state.t, s.state.step,
             int(metadata_number(start.metadata, "run.snapshot_index", 0))),
      ts_clock_(std::min(o.scene.output.snapshot_interval, o.scene.output.picture_interval) / 10, s.state.t),
      snap_clock_(o.scene.output.snapshot_interval, s.state.t),
      pic_clock_(o.scene.output.picture_interval, s.state.t),
      ckpt_clock_(o.scene.output.checkpoint_interval, s.state.t),
      rev_clock_(o.scene.drum.omega != 0 ? kTwoPi / std::fabs(o.scene.drum.omega) : 1e30, s.state.t),
      progress_(root_ && !o.quiet, s.state.t, o.scene.time.end, o.scene.drum.omega) {
  start_fig_ = fig_;
  start_fig_.granular_volume = metadata_number(start.metadata, "run.granular_volume_0", fig_.granular_volume);
  mass0_ = metadata_number(start.metadata, "run.granular_mass_0", meter_.compute(s_).granular_mass);
  picture_index_ = int(metadata_number(start.metadata, "run.picture_index", 0));
  if (o.scene.bidisperse()) {
    mixing_ = std::make_unique<MixingDiagnostics>(s, o.scene);
    mix_ = mixing_->compute(s.state);
    have_mix_ = true;
    mix0_ = mix_;  // the drift reference: t = 0, or the checkpoint's record of it
    mix0_.species1_volume = metadata_number(start.metadata, "run.species1_volume_0", mix0_.species1_volume);
    mix0_.species2_volume = metadata_number(start.metadata, "run.species2_volume_0", mix0_.species2_volume);
  }
  if (start.restart) restore_tracker();
}

// A restart rebuilds the angle tracker (oscillation, steadiness, angle
// statistics) from the time-series rows up to the checkpoint time
// (core/diagnostics/tracker_replay.hpp): those of the output folder, or of
// the restart folder when the output goes to a new one. The drum figures of
// the restored state are those of the row at the checkpoint time, so a
// restart that has nothing left to run still writes the full summary.
void RunLoop::restore_tracker() {
  std::string path = o_.out_dir + "/timeseries.csv";
  if (!std::ifstream(path).good() && !o_.restart_dir.empty()) path = o_.restart_dir + "/timeseries.csv";
  replay_timeseries(tracker_, path, s_.state.t);
  drum_ = diag_.compute(s_.state, s_.state.t);
  have_drum_ = true;
}

// t = 0: the checkpoint of the state as built (a restart from it is a fresh
// run), then the initial projection (p balances gravity; eta from it), then
// the first snapshot, pictures and time-series row.
void RunLoop::begin_fresh() {
  write_checkpoint();
  stepper_.initialise_pressure();
  files_.snapshot(s_, stepper_);
  if (scene_.output.pictures) write_pictures();
  timeseries_row(0, 0);
  write_summary("running", "unknown");
}

void RunLoop::timeseries_row(double dt, Real max_u) {
  const FlowFigures ff = meter_.compute(s_);
  TimeseriesPoint p;
  p.t = s_.state.t;
  p.dt = dt;
  p.kinetic_energy = ff.kinetic_energy;
  p.granular_mass = ff.granular_mass;
  p.mass_drift = mass0_ > 0 ? (ff.granular_mass - mass0_) / mass0_ : 0.0;
  p.alpha_min = fig_.alpha_min;
  p.alpha_max = fig_.alpha_max;
  p.max_u = max_u;
  drum_ = diag_.compute(s_.state, s_.state.t);
  have_drum_ = true;
  tracker_.add(s_.state.t, drum_.angle_deg, ff.kinetic_energy, drum_.airborne_fraction);
  p.drum = timeseries_values(drum_, s_.global.dim);
  if (mixing_) {
    mix_ = mixing_->compute(s_.state);
    have_mix_ = true;
    const std::vector<double> mv = mixing_values(mix_, mix0_);
    p.drum.insert(p.drum.end(), mv.begin(), mv.end());
  }
  files_.timeseries_row(p);
}

void RunLoop::write_pictures() {
  const double t = s_.state.t;
  std::string title = fmt::format("{}: t = {:.3f} s", scene_.name, t);
  if (scene_.drum.omega != 0) title += fmt::format(" ({:.2f} rev)", std::fabs(scene_.drum.omega) * t / kTwoPi);
  write_section_pictures(s_, o_.out_dir, fmt::format("{:05d}", picture_index_), title);
  ++picture_index_;
}

// The loop's own state travels in the checkpoint's metadata, so that a
// restart continues the numbering, the statistics and the drift reference.
void RunLoop::write_checkpoint() {
  files_.flush_tables();  // rows up to this t are on disk before the checkpoint says t
  io::Metadata m;
  RunStats st = stats_;
  st.wall_time_before = wall_time();
  st.to_metadata(m);
  m.emplace_back("run.snapshot_index", std::to_string(files_.next_snapshot()));
  // The whole scene (end time and outputs too), so that `--restart DIR`
  // alone continues this run; scene_text_ is the part a restart must match.
  m.emplace_back("run.scene", scene_.canonical_toml());
  m.emplace_back("run.picture_index", std::to_string(picture_index_));
  m.emplace_back("run.granular_volume_0", io::format_roundtrip(start_fig_.granular_volume));
  m.emplace_back("run.granular_mass_0", io::format_roundtrip(mass0_));
  if (mixing_) {
    m.emplace_back("run.species1_volume_0", io::format_roundtrip(mix0_.species1_volume));
    m.emplace_back("run.species2_volume_0", io::format_roundtrip(mix0_.species2_volume));
  }
  io::write_checkpoint(o_.out_dir + "/checkpoint.h5", *s_.dec, s_.state, scene_text_, m);
}

void RunLoop::write_summary(const std::string& status, const std::string& regime) {
  RunTally tally;
  tally.steps = stats_.steps;
  tally.sim_time = s_.state.t;
  tally.wall_time = wall_time();
  tally.regime = regime;
  tally.status = status;
  tally.stats = stats_;
  tally.steps_csv = "steps.csv";
  io::Json j = make_run_summary(scene_, s_, tally, fig_, start_fig_);
  if (have_drum_) write_drum_outputs(j, status == "completed");
  if (have_mix_) add_mixing_figures(j, mix_, mix0_, mixing_->sampling_cell_size());
  root_io(*s_.dec, [&] {
    // A running summary is rewritten at every checkpoint; only the final one
    // carries the (long) per-step columns. Tables are flushed before every
    // final summary (checkpoint or fail()), so steps.csv holds every step.
    if (status != "running") {
      try {
        j.set("per_step", per_step_table(o_.out_dir + "/steps.csv"));
      } catch (const io::IoError& e) {
        j.set("per_step_error", std::string(e.what()));
      }
    }
    io::write_json(o_.out_dir + "/summary.json", j);
  });
}

// The regime and the drum figures (core/diagnostics) of the latest
// time-series row, profiles.csv and angle.png. Only a completed run has a
// regime; a running, interrupted or failed one says "unknown" and gives the
// classifier's verdict so far as regime_so_far.
void RunLoop::write_drum_outputs(io::Json& j, bool completed) {
  const RegimeVerdict v = classify_run(drum_, tracker_, scene_.froude());
  add_figures(j, drum_, tracker_, v, s_.global.dim);
  if (!completed) {
    j.set("regime_so_far", j["regime"]);
    j.set("regime", io::Json("unknown"));
  }
  root_io(*s_.dec, [&] {
    write_profiles_csv(o_.out_dir + "/profiles.csv", drum_);
    if (scene_.output.pictures) write_angle_plot();
  });
}

void RunLoop::write_angle_plot() const {
  io::LinePlot plot;
  plot.title = fmt::format("{}: dynamic angle of repose", scene_.name);
  plot.x_label = "t [s]";
  plot.y_label = "angle [deg]";
  io::Series sr;
  sr.name = "alpha = 1/2 surface, middle half of the chord";
  for (size_t n = 0; n < tracker_.times().size(); ++n) {
    sr.x.push_back(tracker_.times()[n]);
    sr.y.push_back(tracker_.angles()[n]);
  }
  sr.marker = io::Marker::None;
  plot.series.push_back(sr);
  io::write_line_plot_png(o_.out_dir + "/angle.png", plot);
}


void RunLoop::after_step(const StepStats& st, bool last) {
  if (ts_clock_.due(s_.state.t) || last) {
    timeseries_row(st.dt, st.max_u);
    ts_clock_.advance(s_.state.t);
  }
  if (snap_clock_.due(s_.state.t) || last) {
    files_.snapshot(s_, stepper_);
    snap_clock_.advance(s_.state.t);
  }
  if (pic_clock_.due(s_.state.t) || last) {
    if (scene_.output.pictures) write_pictures();
    pic_clock_.advance(s_.state.t);
  }
  // Bi-disperse: the sections after every whole revolution (section_*_revNN.png).
  if (mixing_ && rev_clock_.due(s_.state.t)) {
    const int rev = int(std::lround(std::fabs(scene_.drum.omega) * s_.state.t / kTwoPi));
    if (scene_.output.pictures)
      write_section_pictures(s_, o_.out_dir, fmt::format("rev{:02d}", rev),
                             fmt::format("{}: after {} revolution{}", scene_.name, rev, rev == 1 ? "" : "s"));
    rev_clock_.advance(s_.state.t);
  }
  if (ckpt_clock_.due(s_.state.t) && !last) {
    write_checkpoint();
    write_summary("running", "unknown");
    ckpt_clock_.advance(s_.state.t);
  }
}

// The bad state is neither checkpointed nor snapshotted: the last good
// checkpoint and every file written so far stay as they are.
int RunLoop::fail(const StepStats& st, const std::string& reason) {
  progress_.finish();
  const std::string what = fmt::format("step {}, t = {:.6g} s: {}", s_.state.step, s_.state.t, reason);
  files_.flush_tables();
  write_summary("failed: unstable at " + what, "unknown");
  if (root_)
    std::fprintf(stderr, "drum_kokkos: unstable run stopped at %s (dt = %.3g s); the last good checkpoint is kept in %s\n",
                 what.c_str(), double(st.dt), o_.out_dir.c_str());
  return 3;
}

int RunLoop::interrupt(int sig) {
  progress_.finish();
  write_checkpoint();
  const std::string why = fmt::format("interrupted by {} at step {}, t = {:.6g} s", StopSignals::name(sig),
                                      s_.state.step, s_.state.t);
  write_summary(why, "unknown");
  if (root_)
    std::fprintf(stderr, "drum_kokkos: %s; checkpoint written, continue with --restart %s\n", why.c_str(),
                 o_.out_dir.c_str());
  return 0;
}

int RunLoop::run() {
  StopSignals signals;
  if (s_.state.step == 0) begin_fresh();
  progress_.update(s_.state.t, s_.state.step, true);
  while (!at_end()) {
    StepStats st;
    try {
      st = stepper_.step();
    } catch (const std::exception& e) {  // a solver that gave up by throwing: same as a divergence
      return fail(st, std::string("the time step failed: ") + e.what());
    }
    stats_.add(st);
    const double t_diag = MPI_Wtime();
    fig_ = state_figures(s_);
    const std::string reason = instability(st, fig_, limits_);
    const double t_out = MPI_Wtime();
    stats_.phase_s[5] += t_out - t_diag;
    files_.steps_row(s_.state.step, s_.state.t, st);
    if (!reason.empty()) return fail(st, reason);
    after_step(st, at_end());
    stats_.phase_s[6] += MPI_Wtime() - t_out;
    // Every rank stops after the same step, whichever rank got the signal.
    const int sig = int(s_.dec->max(Real(StopSignals::received())));
    if (sig != 0 && !at_end()) return interrupt(sig);
    progress_.update(s_.state.t, s_.state.step);
  }
  progress_.update(s_.state.t, s_.state.step, true);
  progress_.finish();
  write_checkpoint();
  write_summary("completed", "unknown");
  if (root_ && !o_.quiet)
    std::fprintf(stderr, "drum_kokkos: %s done: %ld steps to t = %.6g s in %.1f s wall; outputs in %s\n",
                 scene_.name.c_str(), stats_.steps, s_.state.t, wall_time(), o_.out_dir.c_str());
  return 0;
}

}  // namespace

int run_loop(const RunOptions& o, DrumSetup& s, Stepper& stepper, const RunStart& start,
             const std::string& scene_text) {
  RunLoop loop(o, s, stepper, start, scene_text);
  return loop.run();
}

}  // namespace drum
