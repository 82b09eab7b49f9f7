// Line and scatter plots as PNG: converge.png (error against run time,
// log-log), angle.png (angle against time), regime_map.png (scatter).
//
// Axes with "nice" linear ticks (1, 2, 5 x 10^k) or decades on log axes,
// tick labels, axis labels (the y label turned), a title and a legend.
// Points that cannot be drawn (non-finite, or <= 0 on a log axis) are
// skipped and break the line there.
#pragma once

#include <string>
#include <vector>

#include "core/io/canvas.hpp"

namespace drum::io {

struct Series {
  std::string name;  // empty: not in the legend
  std::vector<double> x, y;
  Rgb colour = colours::blue;
  Marker marker = Marker::Circle;
  bool line = true;
};

struct LinePlot {
  std::string title, x_label, y_label;
  bool log_x = false, log_y = false;
  std::vector<Series> series;
  int width = 800, height = 600;
};

// Axis ticks for the range [lo, hi] (values in data units), with labels.
struct Ticks {
  double lo = 0, hi = 1;  // axis range after rounding out to ticks
  std::vector<double> at;
  std::vector<std::string> labels;
};
Ticks make_ticks(double lo, double hi, bool log);

Canvas draw_line_plot(const LinePlot& plot);
void write_line_plot_png(const std::string& path, const LinePlot& plot);

}  // namespace drum::io
