// SIGTERM / SIGINT while a sweep runs. The handler stores the signal number
// (the one thing a handler may safely do); the sweep polls it between
// cases and then starts no new case: a --jobs sweep passes the signal on to
// its children, an in-process case gets it through the run's own handler
// (core/run/run_signals.hpp, installed only while a case runs), which
// checkpoints and returns with summary.json status "interrupted ...". Such a
// case is not recorded as done, so a resumed sweep reruns it.
#pragma once

#include <csignal>

namespace drum::sweep {

class SweepSignals {
 public:
  SweepSignals();   // installs the handlers (not nestable)
  ~SweepSignals();  // restores the previous ones
  SweepSignals(const SweepSignals&) = delete;
  SweepSignals& operator=(const SweepSignals&) = delete;
  static int received();  // 0, or the first signal's number

 private:
  struct sigaction old_term_ {}, old_int_ {};
};

}  // namespace drum::sweep
