// SIGTERM / SIGINT during a run (INTERFACE.md: "Ctrl-C / SIGTERM: writes a
// checkpoint and exits cleanly"). The handler only stores the signal number
// in a volatile sig_atomic_t (the one thing a handler may safely do) and is
// installed with SA_RESETHAND, so a second Ctrl-C kills the process at once
// when a checkpoint takes too long. The loop polls stop_signal() after each
// step and agrees on it across ranks (run_loop.cpp), so every rank stops
// after the same step.
#pragma once

#include <csignal>

namespace drum {

// Installs the handlers for SIGTERM and SIGINT for its lifetime and restores
// the previous ones on destruction. Not nestable.
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  // 0 while no signal has arrived, else the (first) signal number.
  static int received();
  static const char* name(int sig);  // "SIGTERM", "SIGINT"

 private:
  struct sigaction old_term_ {}, old_int_ {};
};

}  // namespace drum
