// The Poisson metric (kappa per cell, aperture per face) of the drum.
//
//   cut mode        the drum's CutCellGeometry (core/geometry): exact
//                   kappa = |cell ∩ disc| / h^2, a_f = open face length / h;
//   staircase mode  POISSON.md §2 "stair": kappa = 1 iff the cell centre is
//                   strictly inside, a_f = 1 iff both cells are open. Not our
//                   drum geometry, only the benchmark's reference system.
//
// Both are functions of global indices (geom::DrumMetric, units of h), so any
// block and the host reference check see the same numbers. z faces carry the
// column's kappa below the end wall; the box sides (z = 0 symmetry plane
// included) are closed by the solver's wall condition (zero flux).
#pragma once

#include "core/geometry/cut_cell_geometry.hpp"
#include "kernels/poisson/poisson_ops.hpp"

namespace drum::pressure {

struct DiscMetric {
  geom::DrumMetric dm;
  bool cut = true;

  KOKKOS_INLINE_FUNCTION bool stair_open(int gi, int gj) const {
    const Real x = dm.X(gi) + Real(0.5), y = dm.Y(gj) + Real(0.5);
    return x * x + y * y < dm.R * dm.R;
  }
  KOKKOS_INLINE_FUNCTION Real column_kappa(int gi, int gj) const {
    return cut ? dm.column_kappa(gi, gj) : (stair_open(gi, gj) ? Real(1) : Real(0));
  }
  KOKKOS_INLINE_FUNCTION Real kappa(int gi, int gj, int gk) const {
    return dm.layer_exists(gk) ? column_kappa(gi, gj) : Real(0);
  }
  KOKKOS_INLINE_FUNCTION Real aperture(int f, int gi, int gj, int gk) const {
    if (cut || f == 2) return cut ? dm.aperture(f, gi, gj, gk) : (dm.layer_exists(gk - 1) && dm.layer_exists(gk) ? column_kappa(gi, gj) : Real(0));
    if (!dm.layer_exists(gk)) return Real(0);
    const int li = f == 0 ? gi - 1 : gi, lj = f == 1 ? gj - 1 : gj;
    return stair_open(li, lj) && stair_open(gi, gj) ? Real(1) : Real(0);
  }
};

// The solver's view of a drum geometry (shares the Views).
poisson::PoissonMetric poisson_metric(const CutCellGeometry& geo);

// The metric of `d` on every storage cell and face of the block `g`.
poisson::PoissonMetric make_poisson_metric(const Grid& g, const DiscMetric& d);

// The height y below which a fraction `fill` of the disc of radius R lies.
double disc_fill_line(double fill, double R);

}  // namespace drum::pressure
