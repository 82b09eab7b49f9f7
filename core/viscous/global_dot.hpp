// sum over the faces of all ranks of a . b for face fields (the face of
// family f at cell (i, j, k) is its lower face, so every global face below
// the upper box side is counted once whatever the block split), as a
// repro::sums: the same bits on any rank count (core/repro_sum.hpp). The
// Krylov dots and norms of the viscous solver go through it, so no
// Gram-Schmidt coefficient or stopping test differs between 1 and N ranks.
#pragma once

#include "core/decomposition.hpp"

namespace drum::viscous {

Real global_dot(const Decomposition& d, const Grid& g, const FaceField& a, const FaceField& b);

}  // namespace drum::viscous
