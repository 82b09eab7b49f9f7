// Column scan: partial column heights, crossings and air extent per block
// (diagnostics_point.hpp: column-equivalent surface height).
#include "core/par_for.hpp"
#include "kernels/diagnostics/diagnostics_ops.hpp"

namespace drum::diag {

void scan_columns(const Grid& g, const ScalarField& alpha, const ScalarField& kappa, const ColumnData& col) {
  const View1<Real> excess = col.excess;
  const View1<int> n_top = col.n_top, n_base = col.n_base, air_lo = col.air_lo, air_hi = col.air_hi;
  const View1<int> j_top = col.j_top;
  par_for("diagnostics::column_init", range_1d(int(excess.extent(0))), KOKKOS_LAMBDA(const int c, const int, const int) {
    excess(c) = 0;
    n_top(c) = 0;
    n_base(c) = 0;
    air_lo(c) = kNoAirLo;
    air_hi(c) = kNoAirHi;
    j_top(c) = kNoAirHi;
  });
  const Range3 cells = g.cells();
  Range3 columns = cells;
  columns.lo[1] = 0;
  columns.hi[1] = 1;
  const int j0 = cells.lo[1], j1 = cells.hi[1];
  const int nxg = g.n_global[0];
  par_for("diagnostics::column_scan", columns, KOKKOS_LAMBDA(const int i, const int, const int k) {
    Real sum = 0;
    int top = 0, base = 0, lo = kNoAirLo, hi = kNoAirHi, jt = kNoAirHi;
    for (int j = j0; j < j1; ++j) {
      const Real kap = kappa(i, j, k), a = alpha(i, j, k);
      if (!(kap > 0)) continue;
      sum += kap * (a - Real(0.5));
      const int gj = g.global_index(1, j);
      if (a < kAirAlpha) {
        lo = kmath::min(lo, gj);
        hi = kmath::max(hi, gj);
      }
      if (kappa(i, j + 1, k) > 0) {  // pair (j, j + 1) counted by the owner of j
        const Real b = alpha(i, j + 1, k);
        if (a >= Real(0.5) && b < Real(0.5)) {
          ++top;
          jt = gj;
        }
        if (a < Real(0.5) && b >= Real(0.5)) ++base;
      }
    }
    const int c = g.global_index(0, i) + nxg * g.global_index(2, k);
    excess(c) = sum;
    n_top(c) = top;
    n_base(c) = base;
    air_lo(c) = lo;
    air_hi(c) = hi;
    j_top(c) = jt;
  });
}

void column_impurity(const Grid& g, const ScalarField& alpha, const ScalarField& kappa, const ColumnData& col) {
  const View1<int> j_top = col.j_top;
  const View1<Real> impurity = col.impurity;
  par_for("diagnostics::impurity_init", range_1d(int(impurity.extent(0))), KOKKOS_LAMBDA(const int c, const int, const int) { impurity(c) = 0; });
  const Range3 cells = g.cells();
  Range3 columns = cells;
  columns.lo[1] = 0;
  columns.hi[1] = 1;
  const int j0 = cells.lo[1], j1 = cells.hi[1];
  const int nxg = g.n_global[0];
  par_for("diagnostics::column_impurity", columns, KOKKOS_LAMBDA(const int i, const int, const int k) {
    const int c = g.global_index(0, i) + nxg * g.global_index(2, k);
    const int jt = j_top(c);
    Real sum = 0;
    for (int j = j0; j < j1; ++j) {
      const Real kap = kappa(i, j, k), a = alpha(i, j, k);
      const int gj = g.global_index(1, j);
      if (gj > jt + kPureBand) sum += kap * a;
      if (gj <= jt - kPureBand) sum += kap * (1 - a);
    }
    impurity(c) = sum;
  });
}

}  // namespace drum::diag
