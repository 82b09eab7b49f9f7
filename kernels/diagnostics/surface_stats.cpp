// Least-squares moments of the column surface points and their deviation
// extremes from a chord line (diagnostics_ops.hpp, SurfaceQuery).
#include "core/par_for.hpp"
#include "kernels/diagnostics/diagnostics_ops.hpp"

namespace drum::diag {

SurfaceStats surface_stats(const geom::DrumMetric& m, int nx_global, const ColumnData& col, const SurfaceQuery& q) {
  const View1<Real> excess = col.excess, impurity = col.impurity;
  const View1<int> n_top = col.n_top, n_base = col.n_base;
  SurfaceStats st;
  par_reduce(
      "diagnostics::surface_stats", range_1d(nx_global),
      KOKKOS_LAMBDA(const int gi, const int, const int, SurfaceStats& acc) {
        const int c = gi + nx_global * q.gk;
        if (n_top(c) != 1 || n_base(c) != 0 || impurity(c) > kImpurityMax) return;
        const Real xl = m.X(gi), xr = m.X(gi + 1);
        const Real edge = geom::half_chord(m.R, kmath::max(kmath::fabs(xl), kmath::fabs(xr)));
        const Real X = Real(0.5) * (xl + xr), H = excess(c);
        if (!(kmath::fabs(H) + q.margin < edge)) return;
        const Real s = (X - q.mx) * q.tx + (H - q.my) * q.ty;
        const Real d = -(X - q.mx) * q.ty + (H - q.my) * q.tx;  // along n_up = (-ty, tx)
        if (!q.windowed || kmath::fabs(s) <= q.s_fit) acc.add_point(X, H);
        if (q.windowed && kmath::fabs(s) <= q.s_dev) acc.add_deviation(s < 0 ? 0 : 1, d);
      },
      Kokkos::Sum<SurfaceStats>(st));
  return st;
}

}  // namespace drum::diag
