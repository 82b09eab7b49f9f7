// section_*.png: a drum cross-section coloured by a cell field.
//
// The global field (host array on the root rank, x fastest, j = 0 at the
// bottom) is scaled by nearest neighbour so the longer side of the picture
// is ~640 px whatever the grid; closed cells (outside the drum) are light
// grey, non-finite values dark grey. The wall circle is drawn in black, a
// vertical colour bar with 5 labelled ticks and a title line go around it.
#pragma once

#include <string>
#include <vector>

#include "core/io/canvas.hpp"

namespace drum::io {

struct SectionPicture {
  std::vector<double> field;        // nx * ny values, index i + nx j
  int nx = 0, ny = 0;
  std::vector<unsigned char> open;  // 1 = open cell; empty = all open
  double vmin = 0, vmax = 1;        // colour range (values clamp)
  std::string colormap = "viridis";
  std::string title, label;         // title line; colour bar label
  double cx = 0, cy = 0, radius = 0;  // wall circle in cell units (cell i spans [i, i+1]); radius <= 0: none
};

// Where the cells went, so callers (and tests) can find a cell's pixels.
struct SectionLayout {
  int x0 = 0, y0 = 0;  // top-left pixel of the field area
  double scale = 1;    // pixels per cell
  int nx = 0, ny = 0;
  int bar_x0 = 0;      // left edge of the colour bar
  // Pixel containing the point (x, y) given in cell units.
  int px(double x) const;
  int py(double y) const;
};

Canvas draw_section(const SectionPicture& pic, SectionLayout* layout = nullptr);
// Validates pic (std::invalid_argument), draws and writes atomically.
SectionLayout write_section_png(const std::string& path, const SectionPicture& pic);

// "%.3g" with "-0" cleaned; used for tick labels.
std::string tick_label(double v);

}  // namespace drum::io
