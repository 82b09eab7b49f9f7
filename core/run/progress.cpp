#include "core/run/progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace drum {

namespace {
constexpr double kTwoPi = 6.283185307179586;
constexpr double kTtyRedraw_s = 0.2;
}  // namespace

std::string format_duration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const long n = std::lround(s);
  if (n >= 3600) return fmt::format("{}h{:02d}m", n / 3600, int(n % 3600 / 60));
  if (n >= 60) return fmt::format("{}m{:02d}s", n / 60, int(n % 60));
  return fmt::format("{}s", n);
}

Progress::Progress(bool enabled, double t_start, double t_end, double omega, double line_interval_s)
    : enabled_(enabled), tty_(enabled && isatty(STDERR_FILENO) == 1), t_start_(t_start), t_end_(t_end),
      omega_(omega), line_interval_s_(line_interval_s) {
  wall0_ = last_ = std::chrono::steady_clock::now();
}

std::string Progress::line(double t, long step, double wall_s, bool bar) const {
  const double span = t_end_ - t_start_;
  const double frac = span > 0 ? std::min(1.0, std::max(0.0, (t - t_start_) / span)) : 1.0;
  const long steps_done = step_start_ >= 0 ? step - step_start_ : 0;
  const double rate = wall_s > 0 ? steps_done / wall_s : 0.0;
  const double eta = frac > 0 ? wall_s * (1 - frac) / frac : NAN;
  std::string s = "drum_kokkos: ";
  if (bar) {
    const int width = 24, full = int(frac * width);
    s += "[" + std::string(full, '#') + std::string(width - full, '.') + "] ";
  }
  s += fmt::format("{:3.0f}%  t = {:.4g}/{:.4g} s", 100 * frac, t, t_end_);
  if (omega_ != 0) s += fmt::format("  {:.3g}/{:.3g} rev", std::fabs(omega_) * t / kTwoPi,
                                    std::fabs(omega_) * t_end_ / kTwoPi);
  s += fmt::format("  step {}  {:.3g} steps/s  ETA {}", step, rate, format_duration(eta));
  return s;
}

void Progress::update(double t, long step, bool force) {
  if (!enabled_) return;
  if (step_start_ < 0) step_start_ = step;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_).count();
  if (!force && since < (tty_ ? kTtyRedraw_s : line_interval_s_)) return;
  last_ = now;
  const double wall = std::chrono::duration<double>(now - wall0_).count();
  const std::string text = line(t, step, wall, tty_);
  if (tty_) std::fprintf(stderr, "\r%s\033[K", text.c_str());  // erase the rest of the old bar
  else std::fprintf(stderr, "%s\n", text.c_str());
  std::fflush(stderr);
  drawn_ = true;
}

void Progress::finish() {
  if (enabled_ && tty_ && drawn_) std::fputc('\n', stderr);
  drawn_ = false;
}

}  // namespace drum
