// Helpers shared by the geometry tests: host copies of the geometry fields
// and a drum scene built in one call.
#pragma once

#include <vector>

#include "core/geometry/cut_cell_geometry.hpp"

namespace drum::test {

using HostField = Kokkos::View<Real***, Layout, HostSpace>;
using HostField4 = Kokkos::View<Real****, Layout, HostSpace>;

inline HostField to_host(ScalarField f) { return Kokkos::create_mirror_view_and_copy(HostSpace(), f); }
inline HostField4 to_host(View4<Real> f) { return Kokkos::create_mirror_view_and_copy(HostSpace(), f); }

struct HostGeometry {
  HostField kappa, ap[3], wall[2];
  HostField4 dist[3];
};

inline HostGeometry to_host(const CutCellGeometry& cg, int dim) {
  HostGeometry h;
  h.kappa = to_host(cg.kappa);
  for (int f = 0; f < dim; ++f) {
    h.ap[f] = to_host(cg.aperture[f]);
    h.dist[f] = to_host(cg.wall_dist[f]);
  }
  for (int a = 0; a < 2; ++a) h.wall[a] = to_host(cg.wall_area[a]);
  return h;
}

inline DrumGridSpec drum_spec(int dim, int cells, Real radius, Real length = 0, Real sx = 0, Real sy = 0) {
  DrumGridSpec s;
  s.dim = dim;
  s.cells = cells;
  s.radius = radius;
  s.length = length;
  s.shift_x = sx;
  s.shift_y = sy;
  return s;
}

}  // namespace drum::test
