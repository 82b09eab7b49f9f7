// Boundaries of the implicit viscous solve, per multigrid level: which faces
// are unknowns, and the distance from each to the nearest wall along the
// grid lines (viscous_point.hpp reads them).
//
//   drum      disc of radius R about (cx, cy): face centres strictly inside
//             are unknowns, wall distance along x from x_f: s - |x_f - cx|
//             with s = sqrt(R^2 - (y_f - cy)^2) (the same in y), in units of
//             h, capped at 1 (the convention of CutCellGeometry::wall_dist);
//             the wall moves with u = Omega x r about the axis
//   box side  per axis and side: periodic, no-slip (a plane wall on the grid
//             plane: normal faces on it are fixed, tangential neighbours see
//             it at theta = 1/2), free-slip/symmetry (normal faces fixed,
//             tangential components mirror, theta < 0)
// 3D half drum: z = 0 is free-slip (the symmetry plane), z = z_end no-slip
// (the rotating end wall); all no-slip walls share the one rigid motion.
// Computed analytically from global indices on every level (the coarse
// levels need the same geometry), so ghost layers are right on any rank
// count without an exchange.
#pragma once

#include <string>

#include "core/decomposition.hpp"
#include "kernels/viscous/viscous_point.hpp"

namespace drum::viscous {

enum class Side { periodic = 0, no_slip = 1, free_slip = 2 };

struct ViscousDomain {
  bool drum = false;
  Real radius = 0, cx = 0, cy = 0;
  Side side[3][2] = {{Side::no_slip, Side::no_slip}, {Side::no_slip, Side::no_slip}, {Side::free_slip, Side::no_slip}};
  Real omega = 0;  // rotation rate of the no-slip walls about +z through (cx, cy)
};

// A drum cross-section (2D) or half drum (3D: symmetry at z = 0, end wall on
// the upper grid plane).
ViscousDomain drum_domain(Real radius, Real omega, Real cx = 0, Real cy = 0);

// Throws std::invalid_argument naming the problem when the domain does not
// fit the decomposition (periodic flags, odd periodic extents, radius).
void check_domain(const ViscousDomain& dom, const Decomposition& dec);

// Allocates act and open_c of c on block g and fills them; sets c.walls
// (the wall distances, evaluated where a stencil needs one: viscous_wall_point.hpp).
void build_walls(const Grid& g, const ViscousDomain& dom, ViscousCoef& c);
// The same with the upper box planes at hi (global index units of g; the
// overload above: hi = n_global). A coarse level of an odd count has ceil(n /
// 2) cells, so its upper no-slip plane hi = n_fine / 2 cuts its last cell.
void build_walls(const Grid& g, const ViscousDomain& dom, ViscousCoef& c, const Real3& hi);

// The rigid wall motion Omega x r on the faces of g (all stored faces).
void rigid_motion(const Grid& g, const ViscousDomain& dom, const FaceField& u);

}  // namespace drum::viscous
