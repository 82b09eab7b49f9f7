// Launches of the drum diagnostics (pointwise math in diagnostics_point.hpp,
// definitions in docs/diagnostics.md). Every launch runs on the default
// execution space over one rank's block; the caller (core/diagnostics)
// combines the blocks with MPI.
#pragma once

#include "core/fields.hpp"
#include "core/geometry/drum_metric.hpp"
#include "kernels/diagnostics/diagnostics_point.hpp"

namespace drum::diag {

// Column scan of this block: for every column (i, k) of its interior, the
// partial sum of kappa (alpha - 1/2), the alpha = 1/2 crossings between
// vertical neighbours (the upper one may be a ghost: alpha's ghosts must be
// current) and the lowest/highest open air cell. Entries of columns outside
// the block get the identities (0, 0, 0, kNoAirLo, kNoAirHi), so summing /
// min / max over the ranks gives the global columns. col views hold
// n_global[0] * n_global[2] entries.
void scan_columns(const Grid& g, const ScalarField& alpha, const ScalarField& kappa, const ColumnData& col);

// Second pass, after j_top is reduced over the ranks (max): this block's
// partial impurity of every column (0 elsewhere; sum over the ranks).
void column_impurity(const Grid& g, const ScalarField& alpha, const ScalarField& kappa, const ColumnData& col);

// Which columns of global layer gk enter a surface reduction, in units of h
// relative to the drum axis (m: the drum metric).
struct SurfaceQuery {
  int gk = 0;
  Real margin = 2;       // |H| + margin < half chord at the column's outer edge
  bool windowed = false;  // false: every accepted column is a fit point
  Real mx = 0, my = 0, tx = 1, ty = 0;  // chord midpoint and unit direction
  Real s_fit = 0;   // fit points: |s| <= s_fit (when windowed)
  Real s_dev = 0;   // deviation extremes: |s| <= s_dev
};
SurfaceStats surface_stats(const geom::DrumMetric& m, int nx_global, const ColumnData& col, const SurfaceQuery& q);

// Velocity components and alpha at the points of a sampling line: row m of
// out is (u, v, alpha, owned, valid). Owned = 1 on the rank whose interior
// holds the point's cell (exactly one rank), 0 elsewhere (the row is then 0),
// so an MPI sum over ranks gives every sample once. Needs the face ghosts of
// u to be current.
void sample_line(const Grid& g, const FaceField& u, const ScalarField* aperture, const ScalarField& alpha,
                 const SampleLine& line, const View2R& out);

// Material constants of the bulk sums.
struct BulkParams {
  Real rho_gp1 = 0;  // phi rho_p of species 1 (the only one if mono-disperse)
  Real rho_gp2 = 0;  // phi rho_p of species 2 (bi-disperse)
  Real rho_air = 0;
  bool bidisperse = false;
};
// Granular volume and mass, kinetic energy 1/2 rho |u|^2 (|u|^2 from the
// face averages of the squares), airborne volume (cells strictly between the
// lowest and highest open air cell of their column, col after the global
// reduction) and the wall length / wall length covered by alpha > 1/2.
BulkSums bulk_sums(const Grid& g, const ScalarField& alpha, const ScalarField& c, const FaceField& u,
                   const ScalarField& kappa, const ScalarField* wall_area, const ColumnData& col, const BulkParams& p);

}  // namespace drum::diag
