// Launches of the implicit viscous solve on one block of one level (no MPI:
// the hierarchy in core/viscous/ exchanges halos between calls).
//
//   compute_edge_viscosity  eta_e = mean of the open cells (viscous_point.hpp)
//   compute_inv_diag        1 / diag(A), from A applied to unit vectors
//   residual                r = b - A x on the block's faces
//   smooth_colour           Gauss-Seidel on one family and one colour,
//                           colour = (gi + gj + gk) mod 2 in GLOBAL indices:
//                           faces of one family and colour never share a
//                           stencil, so any rank count updates the same
//                           faces in the same order (identical results)
//   restrict_residual       b_C = (1/2^dim) P^T r_f (full weighting, the
//                           transpose of prolong_add)
//   prolong_add             x_f += P x_C: along the face's own axis the
//                           coincident fine face copies and the middle one
//                           averages, along the other axes 3/4, 1/4 weights
//   coarsen_coefficients    rho_F = mean of the coincident fine faces, eta_C
//                           = mean of the open children (volume average)
//   assemble_stencil, and apply / residual / smooth_colour on a
//   ViscousStencil: the same operator with its rows assembled once per solve
//   (viscous_stencil.hpp, stencil_viscous.cpp); list_faces / smooth_list:
//   the stiff faces of one colour compacted, swept alone
#pragma once

#include "core/fields.hpp"
#include "kernels/viscous/viscous_point.hpp"
#include "kernels/viscous/viscous_stencil.hpp"

namespace drum::viscous {

// The face components of x as a by-value kernel accessor.
inline FaceAccess face_access(const FaceField& x) {
  FaceAccess a;
  for (int f = 0; f < 3; ++f) a.comp[f] = x.comp[f];
  return a;
}

// Fine/coarse pair: factor 2 along every axis < dim (the last coarse cell
// of an odd count half outside). side_taps: the prolongation extrapolates
// across the box sides (mirror, no-slip plane; transfer_viscous.cpp) instead
// of reading the coarse cells beyond them as 0; restrict_residual stays its
// transpose.
struct Transfer {
  Grid fine, coarse;
  int side_taps = 0;
};

void compute_edge_viscosity(const Grid& g, const ViscousCoef& c);
void compute_inv_diag(const Grid& g, const ViscousCoef& c);
void residual(const Grid& g, const ViscousCoef& c, const FaceField& x, const FaceField& b, const FaceField& r);
// y = A x (inactive faces: y = x).
void apply(const Grid& g, const ViscousCoef& c, const FaceField& x, const FaceField& y);
void smooth_colour(const Grid& g, const ViscousCoef& c, const FaceField& x, const FaceField& b, int f, int colour);
// The same on the faces with mask(face) != 0 only.
void smooth_colour_masked(const Grid& g, const ViscousCoef& c, const FaceField& x, const FaceField& b, int f,
                          int colour, const IntField& mask);
// mask = 1 on the active faces of family f whose diagonal differs from an
// active same-family neighbour's (along any axis) by more than a factor
// ratio; returns the local count. Needs inv_diag (compute_inv_diag).
// grow: also the first `grow` ghost layers (the corner blocks read them; needs
// ng >= grow + 1).
long mark_stiff(const Grid& g, const ViscousCoef& c, int f, Real ratio, const IntField& mask, int grow = 0);
// Adds to mask the active faces of family f closer than `layers` (units of
// h, along the grid axes: wall_axis_distance, `which` boundaries) to a wall
// whose row is viscous-dominated (diag > visc_ratio rho_f / dt); returns the
// count added. From global indices and exchanged coefficients: the same set
// on any rank count.
long mark_wall_band(const Grid& g, const ViscousCoef& c, int f, Real layers, int which, Real visc_ratio,
                    const IntField& mask, int grow = 0);

void restrict_residual(const Transfer& t, const ViscousCoef& fine, const FaceField& r, const ViscousCoef& coarse,
                       const FaceField& b);
void prolong_add(const Transfer& t, const FaceField& x_coarse, const ViscousCoef& fine, const FaceField& x_fine);
// eta_mean: 0 arithmetic, 1 harmonic, 2 maximum of the open children.
void coarsen_coefficients(const Transfer& t, const ViscousCoef& fine, const ViscousCoef& coarse, int eta_mean = 0);

// The same on the assembled rows (stencil_viscous.cpp, viscous_stencil.hpp):
// assemble_stencil fills st and c.inv_diag on the faces of g from c (its
// inv_dt included); the rest equal the matrix-free launches to round-off.
ViscousStencil allocate_stencil(const Grid& g);
void assemble_stencil(const Grid& g, const ViscousCoef& c, const ViscousStencil& st, int grow = 0);
void apply(const Grid& g, const ViscousStencil& st, const FaceField& x, const FaceField& y);
void residual(const Grid& g, const ViscousCoef& c, const ViscousStencil& st, const FaceField& x, const FaceField& b,
              const FaceField& r);
void smooth_colour(const Grid& g, const ViscousCoef& c, const ViscousStencil& st, const FaceField& x,
                   const FaceField& b, int f, int colour);
void smooth_colour_masked(const Grid& g, const ViscousCoef& c, const ViscousStencil& st, const FaceField& x,
                          const FaceField& b, int f, int colour, const IntField& mask);
// Stream compaction of the faces of family f, colour `colour` (global index
// parity) with mask != 0 into list (storage indices i, j, k packed 21 bits
// each, in index order; list is reallocated, same label, when shorter than
// the count); returns the count.
int list_faces(const Grid& g, int f, int colour, const IntField& mask, View1<long>& list);
// Edge blocks (block_viscous.cpp; 2D: the cell corners, e = 2 only): the
// edges parallel to axis e of colour (ga mod 3) + 3 (gb mod 3) [+ 9 (ge mod
// 2) in 3D] (a < b the other two axes; edge_colours(dim) colours) touching a
// stiff face with a face of this block (seam edges on both blocks, computed
// alike), packed i + (j << 10) + (k << 20) in storage indices; and one block
// Gauss-Seidel pass over them (the four faces a(q - e_b), a(q), b(q - e_a),
// b(q) solved together). Needs ng >= 2, rows and stiff marks on the first
// ghost layer (grow = 1 above).
int edge_colours(int dim);
int list_edges(const Grid& g, const IntField* stiff, int e, int colour, View1<int>& list);
// Colour -1 above lists the edges of all colours (one scan of the box); this
// takes one colour's out of such a list, in its order (the same list as
// list_edges of that colour).
int pick_edges(const Grid& g, int e, int colour, const View1<int>& all, int n_all, View1<int>& list);
// The blocks' 4 x 4 systems are fixed between set_dt calls: factor_edges
// eliminates them once (lu: 16 count entries, piv: count pivot codes, both
// reallocated when shorter) and the pass with lu, piv replays only the
// residual's row operations, the same bits as eliminating both on every
// pass (which the pass without them still does, for one-off callers).
void factor_edges(const Grid& g, const ViscousStencil& st, int e, const View1<int>& list, int count,
                  View1<Real>& lu, View1<int>& piv);
void smooth_edges(const Grid& g, const ViscousCoef& c, const ViscousStencil& st, const FaceField& x,
                  const FaceField& b, int e, const View1<int>& list, int count, const View1<Real>& lu,
                  const View1<int>& piv);
void smooth_edges(const Grid& g, const ViscousCoef& c, const ViscousStencil& st, const FaceField& x,
                  const FaceField& b, int e, const View1<int>& list, int count);
// One Gauss-Seidel update of the first `count` faces of list (one colour).
void smooth_list(const Grid& g, const ViscousCoef& c, const ViscousStencil& st, const FaceField& x,
                 const FaceField& b, int f, const View1<long>& list, int count);

// Vector kernels (the global dot of face fields is viscous::global_dot,
// core/viscous/global_dot.hpp: a reproducible sum over all ranks).
void set_zero(const Grid& g, const FaceField& x);
// y = a x + b y over all stored faces.
void axpby(const Grid& g, Real a, const FaceField& x, Real b, const FaceField& y);

}  // namespace drum::viscous
