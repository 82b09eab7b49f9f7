// The Cartesian grid of a drum scene: the box that just encloses the disc of
// radius R, h = 2R / cells, lab frame with the drum axis on the z axis (x
// horizontal, y up; DESIGN.md "Geometry and frame").
//
//   x faces at  x = -R - shift_x h + i h,  i = 0 .. nx,  nx = cells (+1 if shifted)
//   (y likewise), z faces at z = k h, k = 0 .. nz (3D only).
//
// 3D scenes simulate the half drum z in [0, W/2]: z = 0 is the symmetry plane
// and the end wall must lie on a grid plane, so nz = q max(1, round(W/2/(q h)))
// and the simulated half-length is z_end = nz h (not exactly W/2 unless W/2 is
// a multiple of q h). q = DrumGridSpec::layer_multiple: 1 keeps z_end within
// h/2 of W/2; the scene drums use 2 (within h), so that the viscous
// multigrid, which halves every axis at once, coarsens a half drum at all
// (an odd nz, e.g. santos at 24 cells: 31, left it one level,
// docs/viscous.md; the pressure multigrid halves the even axes only). A shifted ("off-centre") grid moves the grid lines by
// shift h against the drum, to test that nothing depends on the alignment.
#pragma once

#include "core/grid.hpp"

namespace drum {

struct DrumShape {
  Real radius = 0;
  Real cx = 0, cy = 0;  // axis position in the lab frame
  Real z_end = 0;       // 3D end-wall plane (a grid plane, nz h); 0 in 2D
};

struct DrumGridSpec {
  int dim = 2;
  int cells = 64;  // across the diameter
  Real radius = 0;
  Real length = 0;  // full W; 3D simulates W/2
  Real shift_x = 0, shift_y = 0;  // off-centre grid, fraction of h in [0, 1)
  int ghosts = 2;
  int layer_multiple = 1;  // 3D: nz is a multiple of this (see above)
};

// Builds the global grid of the spec (throws std::invalid_argument naming the
// bad value) and, when shape is not null, the drum it encloses.
Grid make_drum_grid(const DrumGridSpec& spec, DrumShape* shape);

}  // namespace drum
