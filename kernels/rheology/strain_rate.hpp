// |gd| = sqrt(2 D:D) at the interior cell centres of a 2D block from the face
// velocities u (ghost faces valid); strain_rate_point.hpp has the stencil.
#pragma once

#include "core/fields.hpp"

namespace drum::rheology {

void strain_rate(const Grid& g, const FaceField& u, const ScalarField& gd);

}  // namespace drum::rheology
