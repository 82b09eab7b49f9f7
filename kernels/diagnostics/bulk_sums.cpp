// Whole-field sums: granular volume/mass, kinetic energy, airborne volume
// and wall coverage (diagnostics_ops.hpp, bulk_sums).
#include "core/par_for.hpp"
#include "kernels/diagnostics/diagnostics_ops.hpp"

namespace drum::diag {

BulkSums bulk_sums(const Grid& g, const ScalarField& alpha, const ScalarField& c, const FaceField& u,
                   const ScalarField& kappa, const ScalarField* wall_area, const ColumnData& col, const BulkParams& p) {
  const ScalarField u0 = u[0], u1 = u[1], u2 = u[2], wx = wall_area[0], wy = wall_area[1];
  const View1<int> air_lo = col.air_lo, air_hi = col.air_hi;
  const int dim = g.dim, nxg = g.n_global[0];
  const Real vol = g.cell_volume(), h = g.h;
  BulkSums s;
  par_reduce(
      "diagnostics::bulk_sums", g.cells(),
      KOKKOS_LAMBDA(const int i, const int j, const int k, BulkSums& acc) {
        const Real kap = kappa(i, j, k);
        if (!(kap > 0)) return;
        const Real a = alpha(i, j, k), dv = kap * vol;
        const Real rho_gp = p.bidisperse ? c(i, j, k) * p.rho_gp1 + (1 - c(i, j, k)) * p.rho_gp2 : p.rho_gp1;
        Real q2 = Real(0.5) * (u0(i, j, k) * u0(i, j, k) + u0(i + 1, j, k) * u0(i + 1, j, k) +
                               u1(i, j, k) * u1(i, j, k) + u1(i, j + 1, k) * u1(i, j + 1, k));
        if (dim == 3) q2 += Real(0.5) * (u2(i, j, k) * u2(i, j, k) + u2(i, j, k + 1) * u2(i, j, k + 1));
        acc.granular_volume += a * dv;
        acc.granular_mass += a * rho_gp * dv;
        acc.kinetic_energy += Real(0.5) * (a * rho_gp + (1 - a) * p.rho_air) * q2 * dv;
        const int cc = g.global_index(0, i) + nxg * g.global_index(2, k), gj = g.global_index(1, j);
        if (air_lo(cc) < gj && gj < air_hi(cc)) acc.airborne_volume += a * dv;
        const Real w = kmath::hypot(wx(i, j, k), wy(i, j, k)) * h * (dim == 3 ? h : Real(1));
        acc.wall_length += w;
        if (a > Real(0.5)) acc.wall_covered += w;
      },
      Kokkos::Sum<BulkSums>(s));
  return s;
}

}  // namespace drum::diag
