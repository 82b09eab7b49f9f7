// Pointwise pieces of the drum diagnostics (docs/diagnostics.md).
//
// Column-equivalent surface height. In a column of width h whose open part
// is bounded by the circle at both ends, the open region is symmetric about
// the axis height, so  ∫ y_bottom(x) dx = -(1/2) sum_j kappa_j h^2  exactly.
// If the column holds one bed below one free surface y_s(x) that stays clear
// of the wall inside the column, the granular area sum_j kappa_j alpha_j h^2
// equals ∫ (y_s - y_bottom) dx, hence
//
//     H = h sum_j kappa_j (alpha_j - 1/2)  =  mean of y_s over the column
//
// (relative to the axis): exact for a plane cut by exact volume fractions,
// second order (h^2 y_s''/24) for a curved surface. Crossings alpha = 1/2
// between vertical neighbours are counted to accept only single-valued
// columns (one grain-below/air-above crossing, no air-below/grain-above)
// whose cells more than kPureBand cells from that crossing are pure (alpha
// within kImpurityMax in total of 1 below it and of 0 above it): grains in
// the air above the surface or bubbles in the bed would shift H.
//
// Velocity at a point: bilinear interpolation of each MAC component between
// its four nearest faces in the cross-section layer (exact for linear
// fields); valid only where all four faces are open (aperture > 0).
#pragma once

#include "core/grid.hpp"
#include "core/kokkos_compat.hpp"

namespace drum::diag {

using View2R = Kokkos::View<Real**, Layout, MemSpace>;

// Per-column results, flattened column index c = gi + nx_global * gk.
struct ColumnData {
  View1<Real> excess;  // sum kappa (alpha - 1/2) over the column, units of cells
  View1<int> n_top;    // crossings with grains below, air above
  View1<int> n_base;   // crossings with air below, grains above
  View1<int> air_lo;   // lowest global j of an open pure-air cell (alpha < kAirAlpha)
  View1<int> air_hi;   // highest global j of an open pure-air cell
  View1<int> j_top;    // global j of the lower cell of the highest top crossing
  View1<Real> impurity;  // sum kappa |alpha - pure| beyond kPureBand cells of j_top
};

constexpr Real kAirAlpha = Real(0.01);    // a cell this empty separates grains from the bed
constexpr int kPureBand = 4;              // cells either side of the crossing that may be mixed
constexpr Real kImpurityMax = Real(0.05);  // cells of impurity a column may hold (H error <= 0.05 h)

constexpr int kNoAirLo = 1 << 30;
constexpr int kNoAirHi = -(1 << 30);

// A straight sampling line: point m is p0 + m dp (absolute coordinates) in
// global layer gk0 + m dk (dk = 1 walks along z at a fixed cross-section point).
struct SampleLine {
  Real x0 = 0, y0 = 0, dx = 0, dy = 0;
  int gk0 = 0, dk = 0;
  int count = 0;
};

// Sample outputs per point (columns of a View2R of extent (count, kSampleVars)).
enum SampleVar { kSampleU = 0, kSampleV = 1, kSampleAlpha = 2, kSampleOwned = 3, kSampleValid = 4, kSampleVars = 5 };

// Continuous index of a point along axis a for a field of centring f
// (f == a: faces, else cell centres), in global units.
KOKKOS_INLINE_FUNCTION Real continuous_index(const Grid& g, int a, int f, Real x) {
  const Real q = (x - g.origin[a]) / g.h;
  return f == a ? q : q - Real(0.5);
}

// Bilinear value of face component f at (x, y) in storage layer k; valid is
// set false when a stencil face is closed or outside storage.
KOKKOS_INLINE_FUNCTION Real sample_face(const Grid& g, const ScalarField& u, const ScalarField& ap, int f, Real x,
                                        Real y, int k, bool& valid) {
  const Real qx = continuous_index(g, 0, f, x), qy = continuous_index(g, 1, f, y);
  const int gx = int(kmath::floor(qx)), gy = int(kmath::floor(qy));
  const Real wx = qx - Real(gx), wy = qy - Real(gy);
  const int i = gx - g.offset[0] + g.ng[0], j = gy - g.offset[1] + g.ng[1];
  if (i < 0 || j < 0 || i + 1 >= int(u.extent(0)) || j + 1 >= int(u.extent(1))) {
    valid = false;
    return Real(0);
  }
  if (!(ap(i, j, k) > 0 && ap(i + 1, j, k) > 0 && ap(i, j + 1, k) > 0 && ap(i + 1, j + 1, k) > 0)) valid = false;
  return (1 - wx) * (1 - wy) * u(i, j, k) + wx * (1 - wy) * u(i + 1, j, k) + (1 - wx) * wy * u(i, j + 1, k) +
         wx * wy * u(i + 1, j + 1, k);
}

// Rigid rotation Omega x r about the axis (cx, cy): (-Omega (y - cy), Omega (x - cx)).
KOKKOS_INLINE_FUNCTION void rigid_velocity(Real omega, Real cx, Real cy, Real x, Real y, Real& ur, Real& vr) {
  ur = -omega * (y - cy);
  vr = omega * (x - cx);
}

// Surface-fit accumulator: sums for a least-squares line y = a + b x and the
// extremes of the deviation from a given line on either side of its middle.
// operator+= is the (associative, commutative) join: sums add, extremes
// take max/min, so Kokkos::Sum<SurfaceStats> performs the whole reduction.
struct SurfaceStats {
  Real n, sx, sy, sxx, sxy, syy;
  Real dmax[2], dmin[2];  // [0]: s < 0 side, [1]: s >= 0 side

  KOKKOS_INLINE_FUNCTION SurfaceStats() : n(0), sx(0), sy(0), sxx(0), sxy(0), syy(0) {
    for (int a = 0; a < 2; ++a) {
      dmax[a] = -Real(1e300);
      dmin[a] = Real(1e300);
    }
  }
  KOKKOS_INLINE_FUNCTION void add_point(Real x, Real y) {
    n += 1;
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
    syy += y * y;
  }
  KOKKOS_INLINE_FUNCTION void add_deviation(int side, Real d) {
    dmax[side] = kmath::max(dmax[side], d);
    dmin[side] = kmath::min(dmin[side], d);
  }
  KOKKOS_INLINE_FUNCTION SurfaceStats& operator+=(const SurfaceStats& o) {
    n += o.n; sx += o.sx; sy += o.sy; sxx += o.sxx; sxy += o.sxy; syy += o.syy;
    for (int a = 0; a < 2; ++a) {
      dmax[a] = kmath::max(dmax[a], o.dmax[a]);
      dmin[a] = kmath::min(dmin[a], o.dmin[a]);
    }
    return *this;
  }
  // Kokkos 3.4 joins through volatile references.
  KOKKOS_INLINE_FUNCTION void operator+=(const volatile SurfaceStats& o) volatile {
    n += o.n; sx += o.sx; sy += o.sy; sxx += o.sxx; sxy += o.sxy; syy += o.syy;
    for (int a = 0; a < 2; ++a) {
      dmax[a] = dmax[a] < o.dmax[a] ? o.dmax[a] : dmax[a];
      dmin[a] = o.dmin[a] < dmin[a] ? o.dmin[a] : dmin[a];
    }
  }
};

// Whole-field sums of one diagnostics pass (all additive).
struct BulkSums {
  Real granular_volume, granular_mass, kinetic_energy, airborne_volume, wall_length, wall_covered;

  KOKKOS_INLINE_FUNCTION BulkSums()
      : granular_volume(0), granular_mass(0), kinetic_energy(0), airborne_volume(0), wall_length(0), wall_covered(0) {}
  KOKKOS_INLINE_FUNCTION BulkSums& operator+=(const BulkSums& o) {
    granular_volume += o.granular_volume; granular_mass += o.granular_mass; kinetic_energy += o.kinetic_energy;
    airborne_volume += o.airborne_volume; wall_length += o.wall_length; wall_covered += o.wall_covered;
    return *this;
  }
  KOKKOS_INLINE_FUNCTION void operator+=(const volatile BulkSums& o) volatile {
    granular_volume += o.granular_volume; granular_mass += o.granular_mass; kinetic_energy += o.kinetic_energy;
    airborne_volume += o.airborne_volume; wall_length += o.wall_length; wall_covered += o.wall_covered;
  }
};

}  // namespace drum::diag

namespace Kokkos {
template <>
struct reduction_identity<drum::diag::SurfaceStats> {
  KOKKOS_FORCEINLINE_FUNCTION static drum::diag::SurfaceStats sum() { return drum::diag::SurfaceStats(); }
};
template <>
struct reduction_identity<drum::diag::BulkSums> {
  KOKKOS_FORCEINLINE_FUNCTION static drum::diag::BulkSums sum() { return drum::diag::BulkSums(); }
};
}  // namespace Kokkos
