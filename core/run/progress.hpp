// Progress of a run on stderr (INTERFACE.md): simulated time, revolutions,
// steps per second and the estimated time left. On a terminal (isatty) a
// bar redrawn in place with '\r' at most 5 times a second; otherwise (a log
// file, a batch job) one plain line every `line_interval_s` wall seconds.
// Disabled with --quiet and on every rank but 0: the caller decides.
#pragma once

#include <chrono>
#include <string>

namespace drum {

class Progress {
 public:
  // t_start: simulated time the run (or restart) begins at; omega [rad/s]
  // gives the revolutions (none shown when 0).
  Progress(bool enabled, double t_start, double t_end, double omega, double line_interval_s = 5.0);

  // After a step: redraws when it is time to (force: now).
  void update(double t, long step, bool force = false);
  // Ends the bar's line (terminal) so later messages start on a fresh line.
  void finish();

  // The text of one update (without '\r' or newline); exposed for tests.
  std::string line(double t, long step, double wall_s, bool bar) const;

 private:
  bool enabled_, tty_;
  double t_start_, t_end_, omega_, line_interval_s_;
  long step_start_ = -1;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point wall0_, last_;
};

// "1h02m", "3m05s", "12s"; "?" for negative or non-finite.
std::string format_duration(double seconds);

}  // namespace drum
