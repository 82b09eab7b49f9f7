// Ghost layers on a wall of the box: zero normal gradient (90 degree contact
// angle, DESIGN.md), as the mirror image of the interior layers about the
// wall along `axis` on side 0 (lower) or 1 (upper) (also the symmetry plane
// z = 0 of 3D drums), over the whole storage of the other axes so that
// edges and corners come out right when applied axis after axis.
#pragma once

#include "core/grid.hpp"

namespace drum::vof {

void fill_zero_gradient(const Grid& g, const ScalarField& f, int axis, int side);

}  // namespace drum::vof
