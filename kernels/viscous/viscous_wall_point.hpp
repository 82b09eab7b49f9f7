// Wall distances of the viscous stencil, pointwise, evaluated where a row
// needs one instead of stored per face (2 dim doubles per face on every
// level were ~200 B per 3D cell).
//
//   theta(f, p, d), d = 2a (towards -a) or 2a + 1 (towards +a): the distance
//   from the centre of face p (family f) to the boundary along axis a in
//   units of h; 1 = the regular neighbour, 1/2 = a no-slip box side on the
//   grid plane, hi - x_p for the upper no-slip side at hi (a coarse level of
//   an odd count: the plane cuts the level's last cell, so hi = n_fine / 2^l
//   need not be a grid plane; hi = n_global on the finest level, where this
//   is the 1/2 and 1 of the grid-plane side exactly),
//   -1 = a free-slip/symmetry side (mirror), and for the drum
//   disc of radius R about (cx, cy) min(s -+ (x_f - cx), h) / h with
//   s = sqrt(R^2 - (y_f - cy)^2) (the same along y), floored at 1e-8 (an
//   unknown face lies strictly inside) - the convention of
//   CutCellGeometry::wall_dist.
// Meaningful on the unknown faces (act = 1), the only ones a stencil asks.
// From global indices, so ghosts and coarse levels need no exchange.
#pragma once

#include "core/grid.hpp"
#include "core/kokkos_compat.hpp"

namespace drum::viscous {

// The boundary of one level's block (plain data: kernels capture it).
struct WallSpec {
  Grid g;  // the level's local block (coordinates, global indices)
  int drum = 0;
  Real R = 0, cx = 0, cy = 0;
  int side[3][2] = {{0, 0}, {0, 0}, {0, 0}};  // viscous::Side per axis and side
  // Upper boundary plane per axis in global index units of this level (the
  // finest n_global halved per coarsening; exact in binary, no round-off).
  Real hi[3] = {0, 0, 0};
};

// sqrt(R^2 - t^2) without cancellation near the wall; 0 outside.
KOKKOS_INLINE_FUNCTION Real wall_half_chord(Real R, Real t) {
  const Real a = kmath::fabs(t);
  return a < R ? kmath::sqrt((R - a) * (R + a)) : Real(0);
}

// Axis a ends in box sides (the 3D half drum's z, every axis of a box; not
// x, y of a drum, where the disc is the wall).
KOKKOS_INLINE_FUNCTION bool has_box_sides(const WallSpec& s, int a) {
  return a < s.g.dim && !(s.drum && a < 2) && s.side[a][0] != 0;
}

// The centre of a face of family f along axis a in index units: the face
// plane gi itself along f, the cell centre gi + 1/2 across.
KOKKOS_INLINE_FUNCTION Real index_centre(int a, int f, int gi) { return a == f ? Real(gi) : Real(gi) + Real(0.5); }

// True where grid plane idx along axis a (a face or edge index) lies on or
// beyond a box side (not x, y of a drum: the disc is the wall there). The
// faces of family a on such a plane hold u'_a = 0 all along it (a mirror's
// normal component, a no-slip wall's deviation), so the cross difference
// d_f u_a of a shear stress there is exactly 0, not one for the next edge inward.
KOKKOS_INLINE_FUNCTION bool on_box_side(const WallSpec& s, int a, int idx) {
  if (!has_box_sides(s, a)) return false;
  const int gi = s.g.global_index(a, idx);
  return gi <= 0 || Real(gi) >= s.hi[a];
}

// Centre of face (i, j, k) of family f along axis a.
KOKKOS_INLINE_FUNCTION Real wall_face_coord(const Grid& g, int f, int a, int i) {
  return a == f ? g.face_coord(a, i) : g.cell_centre(a, i);
}

// theta(f, (i, j, k), d) as above.
KOKKOS_INLINE_FUNCTION Real wall_theta(const WallSpec& s, int f, int i, int j, int k, int d) {
  const Grid& g = s.g;
  const int a = d / 2, b = d % 2;
  const int idx[3] = {i, j, k};
  Real th = 1;
  if (a < g.dim) {
    const int gi = g.global_index(a, idx[a]);
    const int sd = s.side[a][b];
    const Real x = index_centre(a, f, gi);
    if (sd == 2 && a != f && (b == 0 ? gi == 0 : gi == g.n_global[a] - 1)) th = Real(-1);
    if (sd == 1) th = kmath::min(th, b == 0 ? x : s.hi[a] - x);  // a == f, b == 0: x >= 1 on an unknown
  }
  if (!s.drum || a > 1) return th;
  const Real dx = wall_face_coord(g, f, 0, i) - s.cx, dy = wall_face_coord(g, f, 1, j) - s.cy;
  const Real t = a == 0 ? dy : dx, p = a == 0 ? dx : dy;
  const Real half = wall_half_chord(s.R, t);
  const Real v = b == 0 ? (p + half) / g.h : (half - p) / g.h;
  const Real guard = 1e-8;  // round-off guard: an unknown face is strictly inside
  return kmath::min(th, kmath::max(kmath::min(v, Real(1)), guard));
}

// Distance from the centre of face (i, j, k) of family f to the nearest
// boundary along the grid axes, in units of h and not capped (the band of
// ViscousOptions::wall_layers): which & 1 the drum disc (x, y), which & 2 the
// box sides (either end, any kind). Large where neither applies.
KOKKOS_INLINE_FUNCTION Real wall_axis_distance(const WallSpec& s, int f, int i, int j, int k, int which) {
  const Grid& g = s.g;
  const int idx[3] = {i, j, k};
  Real d = Real(1e30);
  for (int a = 0; a < g.dim; ++a) {
    if ((which & 2) && has_box_sides(s, a)) {
      const Real x = index_centre(a, f, g.global_index(a, idx[a]));
      d = kmath::min(d, kmath::min(x, s.hi[a] - x));
    }
    if ((which & 1) && s.drum && a < 2) {
      const Real dx = wall_face_coord(g, f, 0, i) - s.cx, dy = wall_face_coord(g, f, 1, j) - s.cy;
      const Real t = a == 0 ? dy : dx, p = a == 0 ? dx : dy;
      d = kmath::min(d, (wall_half_chord(s.R, t) - kmath::fabs(p)) / g.h);
    }
  }
  return d;
}

}  // namespace drum::viscous
