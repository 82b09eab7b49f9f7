// Gather of a distributed field into one global array on a root rank, and
// the inverse scatter (I/O, pictures, checkpoints, 1/2/4-rank comparisons).
//
// Global arrays are the interior of the whole grid, x fastest:
//   cells:            index gi + Nx (gj + Ny gk), extents N = n_global
//   faces of family f: extents N with N[f] + 1 along f (both outer faces).
// Gather: each block contributes its faces [ng, ng + n) along f, plus the
// last face [ng + n] only if it is the upper outer block, so every global
// face comes from exactly one block. Scatter fills every owned face
// [ng, ng + n] of every block (shared block faces land on both sides).
#pragma once

#include <vector>

#include "core/decomposition.hpp"

namespace drum {

// Collective over d.comm(). Returns the global array on root, an empty
// vector on the other ranks.
std::vector<Real> gather_global(const Decomposition& d, ScalarField f, int centring = -1, int root = 0);

// Collective over d.comm(). `global` is read on root only (its size must be
// the global array's); every rank fills the interior of f. Ghosts are left
// untouched (exchange afterwards if they are needed).
void scatter_global(const Decomposition& d, const std::vector<Real>& global, ScalarField f, int centring = -1, int root = 0);

// Number of values of the global array of this centring.
long global_array_size(const Grid& global, int centring);

}  // namespace drum
