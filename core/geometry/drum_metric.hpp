// The cut-cell metric of the drum as pointwise functions of GLOBAL indices
// (Basilisk src/embed.h idea: volume fraction per cell, aperture per face),
// in units of h, the drum centre at the origin:
//
//   global face g along x lies at X = ox + g, cell g spans [X(g), X(g+1)];
//   kappa(i,j)  = |cell ∩ disc| / h^2        (closed, 0, when <= kappa_min)
//   a_x(i,j)    = |{X(i)} x [Y(j),Y(j+1)] ∩ disc| / h, 0 unless both cells open
//   a_z(i,j,k)  = kappa(i,j) below the end wall (k < nz), 0 at and above it.
//
// 3D: z = 0 is the symmetry plane (the lower box boundary); layers k < 0 are
// its mirror images, so ghosts there are copies of the column. Layers k >= nz
// lie beyond the end wall z_end = nz h: no cells exist there (kappa 0).
// Because every value is a function of the global index alone, any block
// (ghosts included) computes the same numbers on any number of ranks.
#pragma once

#include "core/geometry/circle_geometry.hpp"

namespace drum::geom {

struct DrumMetric {
  Real R = 1;         // radius in units of h
  Real ox = 0, oy = 0;  // X and Y of global face 0
  int dim = 2;
  int nz = 1;         // layers below the end wall (3D)
  Real kappa_min = Real(1e-12);

  KOKKOS_INLINE_FUNCTION Real X(int g) const { return ox + Real(g); }
  KOKKOS_INLINE_FUNCTION Real Y(int g) const { return oy + Real(g); }
  KOKKOS_INLINE_FUNCTION bool layer_exists(int gk) const { return dim == 2 || gk < nz; }

  // Open fraction of the cross-section of column (gi, gj).
  KOKKOS_INLINE_FUNCTION Real column_kappa(int gi, int gj) const {
    const Real a = kmath::clamp(rect_area(R, X(gi), X(gi + 1), Y(gj), Y(gj + 1)), Real(0), Real(1));
    return a > kappa_min ? a : Real(0);
  }
  KOKKOS_INLINE_FUNCTION bool column_open(int gi, int gj) const { return column_kappa(gi, gj) > Real(0); }
  KOKKOS_INLINE_FUNCTION Real kappa(int gi, int gj, int gk) const {
    return layer_exists(gk) ? column_kappa(gi, gj) : Real(0);
  }

  // Open length of the cross-section face of family f (0 x, 1 y) with global
  // index (gi, gj), before the closed-neighbour rule.
  KOKKOS_INLINE_FUNCTION Real raw_aperture(int f, int gi, int gj) const {
    return f == 0 ? segment_length(R, X(gi), Y(gj), Y(gj + 1)) : segment_length(R, Y(gj), X(gi), X(gi + 1));
  }
  // Aperture of face family f (0, 1, 2) with global index (gi, gj, gk).
  KOKKOS_INLINE_FUNCTION Real aperture(int f, int gi, int gj, int gk) const {
    if (f == 2) return (layer_exists(gk - 1) && layer_exists(gk)) ? column_kappa(gi, gj) : Real(0);
    if (!layer_exists(gk)) return Real(0);
    const int li = f == 0 ? gi - 1 : gi, lj = f == 1 ? gj - 1 : gj;
    if (!column_open(li, lj) || !column_open(gi, gj)) return Real(0);
    return raw_aperture(f, gi, gj);
  }

  // Wall area-normal of column (gi, gj) per unit depth, in units of h: the arc
  // inside the cell, plus the faces to closed neighbours (the discarded sliver
  // of a closed cell is wall too), so sum_f a_f n_f + wall = 0 per cell.
  KOKKOS_INLINE_FUNCTION Real2 wall_area(int gi, int gj) const {
    Real2 n{{0, 0}};
    if (!column_open(gi, gj)) return n;
    n = rect_wall_normal(R, X(gi), X(gi + 1), Y(gj), Y(gj + 1));
    if (!column_open(gi - 1, gj)) n[0] -= raw_aperture(0, gi, gj);
    if (!column_open(gi + 1, gj)) n[0] += raw_aperture(0, gi + 1, gj);
    if (!column_open(gi, gj - 1)) n[1] -= raw_aperture(1, gi, gj);
    if (!column_open(gi, gj + 1)) n[1] += raw_aperture(1, gi, gj + 1);
    return n;
  }

  // Centre of face family f with global index (gi, gj), in the cross-section.
  KOKKOS_INLINE_FUNCTION Real2 face_centre(int f, int gi, int gj) const {
    const Real hx = f == 0 ? Real(0) : Real(0.5), hy = f == 1 ? Real(0) : Real(0.5);
    return Real2{{X(gi) + hx, Y(gj) + hy}};
  }
  // Distance from the face centre to the wall along grid line direction d
  // (0 -x, 1 +x, 2 -y, 3 +y), capped at 1; 0 if the centre is not inside.
  KOKKOS_INLINE_FUNCTION Real wall_dist(int f, int gi, int gj, int gk, int d) const {
    if (!layer_exists(gk)) return Real(0);
    const Real2 p = face_centre(f, gi, gj);
    return wall_distance(R, p[0], p[1], d, Real(1));
  }
};

}  // namespace drum::geom
