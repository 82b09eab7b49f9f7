// Grid of a drum scene (see drum_grid.hpp).
#include "core/geometry/drum_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace drum {

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("drum grid: " + what);
}

void validate(const DrumGridSpec& s) {
  require(s.dim == 2 || s.dim == 3, "dim = " + std::to_string(s.dim) + ", allowed: 2 or 3");
  require(s.cells >= 2, "cells = " + std::to_string(s.cells) + ", allowed: >= 2");
  require(std::isfinite(s.radius) && s.radius > 0, "radius = " + std::to_string(s.radius) + ", allowed: > 0");
  require(s.shift_x >= 0 && s.shift_x < 1, "shift_x = " + std::to_string(s.shift_x) + ", allowed: [0, 1)");
  require(s.shift_y >= 0 && s.shift_y < 1, "shift_y = " + std::to_string(s.shift_y) + ", allowed: [0, 1)");
  require(s.ghosts >= 1, "ghosts = " + std::to_string(s.ghosts) + ", allowed: >= 1");
  require(s.layer_multiple >= 1, "layer_multiple = " + std::to_string(s.layer_multiple) + ", allowed: >= 1");
  if (s.dim == 3)
    require(std::isfinite(s.length) && s.length > 0,
            "length = " + std::to_string(s.length) + ", allowed: > 0 in 3D");
}

}  // namespace

Grid make_drum_grid(const DrumGridSpec& spec, DrumShape* shape) {
  validate(spec);
  const Real R = spec.radius;
  const Real h = 2 * R / spec.cells;
  Int3 n{{spec.cells + (spec.shift_x > 0 ? 1 : 0), spec.cells + (spec.shift_y > 0 ? 1 : 0), 1}};
  if (spec.dim == 3) {
    const int q = spec.layer_multiple;
    n[2] = q * std::max(1, int(std::lround(0.5 * spec.length / (q * h))));
  }
  const Real3 origin{{-R - spec.shift_x * h, -R - spec.shift_y * h, 0}};
  Grid g = make_global_grid(spec.dim, n, h, origin, spec.ghosts);
  if (shape) {
    shape->radius = R;
    shape->cx = 0;
    shape->cy = 0;
    shape->z_end = spec.dim == 3 ? n[2] * h : 0;
  }
  return g;
}

}  // namespace drum
