// Uniform Cartesian grid of one rank's block, with ghost layers.
//
// Cells are centred at x_i = origin + (offset + i - ng + 1/2) h (storage index
// i, ghost layers included); the face of family a with storage index i lies
// on the lower side of cell i along a. A 2D grid has n[2] = 1, ng[2] = 0 and
// no z faces. The struct is trivially copyable, so kernels capture it by value.
#pragma once

#include "core/range.hpp"

namespace drum {

struct Grid {
  int dim = 2;
  Int3 n{{1, 1, 1}};         // interior cells of this block per axis
  Int3 ng{{0, 0, 0}};        // ghost layers per axis
  Int3 offset{{0, 0, 0}};    // global index of this block's first interior cell
  Int3 n_global{{1, 1, 1}};  // interior cells of the whole grid
  Real h = 1;
  Real3 origin{{0, 0, 0}};   // lower corner of global cell (0, 0, 0)

  KOKKOS_INLINE_FUNCTION int extent(int a) const { return n[a] + 2 * ng[a]; }
  KOKKOS_INLINE_FUNCTION int face_extent(int f, int a) const { return extent(a) + (f == a ? 1 : 0); }

  // Interior cells of this block.
  KOKKOS_INLINE_FUNCTION Range3 cells() const {
    Range3 r;
    for (int a = 0; a < 3; ++a) { r.lo[a] = ng[a]; r.hi[a] = ng[a] + n[a]; }
    return r;
  }
  // Interior and ghost cells.
  KOKKOS_INLINE_FUNCTION Range3 all_cells() const {
    Range3 r;
    for (int a = 0; a < 3; ++a) { r.lo[a] = 0; r.hi[a] = extent(a); }
    return r;
  }
  // Faces of family f that bound this block's interior cells, block
  // boundary faces included (both neighbours of a shared face compute it).
  KOKKOS_INLINE_FUNCTION Range3 faces(int f) const {
    Range3 r = cells();
    r.hi[f] += 1;
    return r;
  }
  // All faces of family f in storage (ghost region included).
  KOKKOS_INLINE_FUNCTION Range3 all_faces(int f) const {
    Range3 r;
    for (int a = 0; a < 3; ++a) { r.lo[a] = 0; r.hi[a] = face_extent(f, a); }
    return r;
  }

  // Global index of storage index i along axis a.
  KOKKOS_INLINE_FUNCTION int global_index(int a, int i) const { return offset[a] + i - ng[a]; }
  // Cell-centre coordinate along axis a of storage index i.
  KOKKOS_INLINE_FUNCTION Real cell_centre(int a, int i) const {
    return origin[a] + (Real(global_index(a, i)) + Real(0.5)) * h;
  }
  // Coordinate of the lower face of storage cell i along axis a.
  KOKKOS_INLINE_FUNCTION Real face_coord(int a, int i) const {
    return origin[a] + Real(global_index(a, i)) * h;
  }
  KOKKOS_INLINE_FUNCTION Real cell_volume() const { return dim == 3 ? h * h * h : h * h; }
  long interior_cells() const { return long(n[0]) * n[1] * n[2]; }
  long global_cells() const { return long(n_global[0]) * n_global[1] * n_global[2]; }
};

// A single-block grid covering the whole global box (one rank, or the
// global description before decomposition).
inline Grid make_global_grid(int dim, Int3 n_global, Real h, Real3 origin, int ghosts = 2) {
  Grid g;
  g.dim = dim;
  g.n_global = n_global;
  if (dim == 2) g.n_global[2] = 1;
  g.n = g.n_global;
  g.h = h;
  g.origin = origin;
  if (dim == 2) g.origin[2] = 0;
  for (int a = 0; a < 3; ++a) g.ng[a] = (a < dim) ? ghosts : 0;
  g.offset = {{0, 0, 0}};
  return g;
}

}  // namespace drum
