#include "core/sweep/sweep_signals.hpp"

namespace drum::sweep {

namespace {

volatile std::sig_atomic_t g_sweep_signal = 0;

void on_sweep_signal(int sig) {
  if (g_sweep_signal == 0) g_sweep_signal = sig;
}

}  // namespace

SweepSignals::SweepSignals() {
  g_sweep_signal = 0;
  struct sigaction sa {};
  sa.sa_handler = on_sweep_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;
  sigaction(SIGTERM, &sa, &old_term_);
  sigaction(SIGINT, &sa, &old_int_);
}

SweepSignals::~SweepSignals() {
  sigaction(SIGTERM, &old_term_, nullptr);
  sigaction(SIGINT, &old_int_, nullptr);
}

int SweepSignals::received() { return g_sweep_signal; }

}  // namespace drum::sweep
