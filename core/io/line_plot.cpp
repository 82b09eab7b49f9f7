// Line plots (see line_plot.hpp).
#include "core/io/line_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "core/io/png_writer.hpp"
#include "core/io/section_png.hpp"

namespace drum::io {
namespace {

constexpr int kLeft = 100, kRight = 30, kTop = 50, kBottom = 70;

bool usable(double v, bool log) { return std::isfinite(v) && (!log || v > 0); }

std::string decade_label(int e) {
  if (e >= -2 && e <= 3) return tick_label(std::pow(10.0, e));
  return "1e" + std::to_string(e);
}

// Data range of one axis over all series (nan, nan when nothing usable).
void data_range(const LinePlot& p, bool x_axis, double& lo, double& hi) {
  const bool log = x_axis ? p.log_x : p.log_y;
  lo = std::numeric_limits<double>::infinity();
  hi = -lo;
  for (const auto& s : p.series)
    for (size_t n = 0; n < std::min(s.x.size(), s.y.size()); ++n) {
      if (!usable(s.x[n], p.log_x) || !usable(s.y[n], p.log_y)) continue;
      const double v = x_axis ? s.x[n] : s.y[n];
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  if (lo > hi) {
    lo = log ? 1 : 0;
    hi = log ? 10 : 1;
  }
}

struct Axes {
  Ticks x, y;
  bool log_x, log_y;
  int x0, y0, x1, y1;  // plot area [x0, x1) x [y0, y1)
  double map(double v, bool xaxis) const {
    const Ticks& t = xaxis ? x : y;
    const bool lg = xaxis ? log_x : log_y;
    const double f = lg ? (std::log10(v) - std::log10(t.lo)) / (std::log10(t.hi) - std::log10(t.lo))
                        : (v - t.lo) / (t.hi - t.lo);
    return xaxis ? x0 + f * (x1 - x0) : y1 - f * (y1 - y0);
  }
};

void draw_axes(Canvas& c, const Axes& a, const LinePlot& p) {
  c.rect_outline(a.x0, a.y0, a.x1 + 1, a.y1 + 1, colours::black);
  for (size_t n = 0; n < a.x.at.size(); ++n) {
    const int x = int(std::lround(a.map(a.x.at[n], true)));
    c.line(x + 0.5, a.y0, x + 0.5, a.y1, Rgb{225, 225, 225}, 1);
    c.fill_rect(x, a.y1 - 6, x + 1, a.y1, colours::black);
    c.text(x, a.y1 + 8, a.x.labels[n], colours::black, 2, Align::Centre);
  }
  for (size_t n = 0; n < a.y.at.size(); ++n) {
    const int y = int(std::lround(a.map(a.y.at[n], false)));
    c.line(a.x0, y + 0.5, a.x1, y + 0.5, Rgb{225, 225, 225}, 1);
    c.fill_rect(a.x0, y, a.x0 + 6, y + 1, colours::black);
    c.text(a.x0 - 8, y - 7, a.y.labels[n], colours::black, 2, Align::Right);
  }
  c.rect_outline(a.x0, a.y0, a.x1 + 1, a.y1 + 1, colours::black);  // over the grid lines
  c.text((a.x0 + a.x1) / 2, a.y1 + 36, p.x_label, colours::black, 2, Align::Centre);
  c.text_up(12, (a.y0 + a.y1) / 2, p.y_label, colours::black, 2);
  c.text((a.x0 + a.x1) / 2, 16, p.title, colours::black, 2, Align::Centre);
}

void draw_series(Canvas& c, const Axes& a, const Series& s) {
  bool have_prev = false;
  double px = 0, py = 0;
  for (size_t n = 0; n < std::min(s.x.size(), s.y.size()); ++n) {
    if (!usable(s.x[n], a.log_x) || !usable(s.y[n], a.log_y)) {
      have_prev = false;
      continue;
    }
    const double x = a.map(s.x[n], true), y = a.map(s.y[n], false);
    if (s.line && have_prev) c.line(px, py, x, y, s.colour, 2.0);
    have_prev = true;
    px = x;
    py = y;
  }
  for (size_t n = 0; n < std::min(s.x.size(), s.y.size()); ++n)
    if (usable(s.x[n], a.log_x) && usable(s.y[n], a.log_y))
      c.marker(a.map(s.x[n], true), a.map(s.y[n], false), s.marker, s.colour, 9);
}

void draw_legend(Canvas& c, const Axes& a, const std::vector<Series>& series) {
  int rows = 0, w = 0;
  for (const auto& s : series)
    if (!s.name.empty()) {
      ++rows;
      w = std::max(w, Canvas::text_width(s.name, 2));
    }
  if (rows == 0) return;
  const int bw = w + 60, bh = rows * 22 + 10, bx = a.x1 - bw - 10, by = a.y0 + 10;
  c.fill_rect(bx, by, bx + bw, by + bh, colours::white);
  c.rect_outline(bx, by, bx + bw, by + bh, colours::dark_grey);
  int row = 0;
  for (const auto& s : series) {
    if (s.name.empty()) continue;
    const double y = by + 16 + 22 * row++;
    if (s.line) c.line(bx + 8, y, bx + 40, y, s.colour, 2.0);
    c.marker(bx + 24, y, s.marker, s.colour, 9);
    c.text(bx + 50, int(y) - 7, s.name, colours::black, 2);
  }
}

}  // namespace

Ticks make_ticks(double lo, double hi, bool log) {
  Ticks t;
  if (log) {
    int e0 = int(std::floor(std::log10(lo) + 1e-9)), e1 = int(std::ceil(std::log10(hi) - 1e-9));
    if (e1 <= e0) e1 = e0 + 1;
    const int every = (e1 - e0 + 7) / 8;  // at most ~8 labelled decades
    t.lo = std::pow(10.0, e0);
    t.hi = std::pow(10.0, e1);
    for (int e = e0; e <= e1; e += every) {
      t.at.push_back(std::pow(10.0, e));
      t.labels.push_back(decade_label(e));
    }
    return t;
  }
  if (hi - lo <= 1e-12 * std::max(std::fabs(lo), std::fabs(hi))) {  // flat data
    const double d = lo == 0 ? 1 : 0.1 * std::fabs(lo);
    lo -= d;
    hi += d;
  }
  const double raw = (hi - lo) / 5, mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag, step = (f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10) * mag;
  const long k0 = long(std::floor(lo / step + 1e-9)), k1 = long(std::ceil(hi / step - 1e-9));
  t.lo = k0 * step;
  t.hi = k1 * step;
  for (long k = k0; k <= k1; ++k) {
    const double v = std::fabs(k * step) < 1e-9 * step ? 0.0 : k * step;
    t.at.push_back(v);
    t.labels.push_back(tick_label(v));
  }
  return t;
}

Canvas draw_line_plot(const LinePlot& p) {
  Canvas c(p.width, p.height);
  Axes a;
  a.log_x = p.log_x;
  a.log_y = p.log_y;
  double lo, hi;
  data_range(p, true, lo, hi);
  a.x = make_ticks(lo, hi, p.log_x);
  data_range(p, false, lo, hi);
  a.y = make_ticks(lo, hi, p.log_y);
  a.x0 = kLeft;
  a.y0 = kTop;
  a.x1 = p.width - kRight;
  a.y1 = p.height - kBottom;
  draw_axes(c, a, p);
  for (const auto& s : p.series) draw_series(c, a, s);
  draw_legend(c, a, p.series);
  return c;
}

void write_line_plot_png(const std::string& path, const LinePlot& plot) { write_png(path, draw_line_plot(plot)); }

}  // namespace drum::io
