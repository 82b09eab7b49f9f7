// Initial state of a drum scene: a flat bed at rest filling the fraction f of
// the cross-section (CASES.md). The surface is the line y = d (relative to
// the axis) with A(d) / (pi R^2) = f, A(d) = d sqrt(R^2-d^2) + R^2 asin(d/R)
// + pi R^2 / 2 the disc area below it. In cut cells
//
//   alpha = |cell ∩ disc ∩ {y < d}| / |cell ∩ disc|      (exact areas)
//
// so sum alpha kappa h^2 = f pi R^2 to round-off. Bi-disperse scenes split
// the species by the plane x = 0 (species 1 at x < 0): c is the fraction of
// the cell's granular area with x < 0 (of its open area where it holds no
// grains, so that c is defined everywhere it is open). u = 0, p = 0: the
// stepper sets the hydrostatic pressure.
#pragma once

#include "core/geometry/cut_cell_geometry.hpp"
#include "core/state.hpp"

namespace drum {

// d / R solves the fill equation by bisection down to adjacent doubles;
// returns d (relative to the centre). fill must lie in [0, 1].
Real fill_level(Real R, Real fill);

// Sets alpha, c (if allocated), u and p on the whole block, ghosts included.
void init_flat_bed(const Grid& local, const CutCellGeometry& geom, const DrumShape& shape, Real fill, State& s);
void init_flat_bed(const Decomposition& d, const CutCellGeometry& geom, const DrumShape& shape, Real fill,
                   State& s);

}  // namespace drum
