// The drum the cut-cell VoF tests run in: R = 0.1, its centre shifted off
// the grid lines by (0.37, 0.21) h so that the wall cuts cells at no
// special offsets (3D: a half length of 0.025).
#pragma once

#include "core/geometry/drum_grid.hpp"

namespace drum::vof::test {

struct TestDrum {
  Grid global;
  DrumShape shape;
};

inline TestDrum test_drum(int cells, int dim = 2) {
  DrumGridSpec spec;
  spec.dim = dim;
  spec.cells = cells;
  spec.radius = 0.1;
  spec.length = dim == 3 ? 0.05 : 0;
  spec.shift_x = 0.37;
  spec.shift_y = 0.21;
  TestDrum d;
  d.global = make_drum_grid(spec, &d.shape);
  return d;
}

}  // namespace drum::vof::test
