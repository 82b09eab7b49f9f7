// Manufactured-solution run of the pressure solver (poisson_mms.hpp).
#include "core/pressure/poisson_mms.hpp"

#include <algorithm>
#include <cmath>

#include "core/fields.hpp"
#include "core/decomposition.hpp"
#include "core/geometry/cut_cell_geometry.hpp"
#include "core/pressure/bench_metric.hpp"

namespace drum::pressure {

namespace {
constexpr double R = 0.5, L = 0.5;
const double pi = std::acos(-1.0);

struct Exact {  // value, gradient and Laplacian of p
  double p, gx, gy, gz, lap;
};

Exact exact(int dim, double x, double y, double z) {
  const double r2 = x * x + y * y, s = pi * r2 / (R * R), c = 2 * pi / (R * R);
  // P = cos(s) + x - x r^2 / (3 R^2)
  const double P = std::cos(s) + x * (1 - r2 / (3 * R * R));
  const double Px = -std::sin(s) * c * x + 1 - (3 * x * x + y * y) / (3 * R * R);
  const double Py = -std::sin(s) * c * y - 2 * x * y / (3 * R * R);
  const double lapP = -std::cos(s) * c * c * r2 - std::sin(s) * 2 * c - 8 * x / (3 * R * R);
  double Z = 1, Zp = 0, Zpp = 0;
  if (dim == 3) {
    Z = 1 + 0.5 * std::cos(pi * z / L);
    Zp = -0.5 * (pi / L) * std::sin(pi * z / L);
    Zpp = -0.5 * (pi / L) * (pi / L) * std::cos(pi * z / L);
  }
  return {P * Z, Px * Z, Py * Z, P * Zp, lapP * Z + P * Zpp};
}
}  // namespace

double mms_density(int dim, double x, double y, double z) {
  return 1.5 + 0.5 * std::sin(2 * x + y + (dim == 3 ? z : 0.0));
}

double mms_pressure(int dim, double x, double y, double z) { return exact(dim, x, y, z).p; }

double mms_source(int dim, double x, double y, double z) {
  const Exact e = exact(dim, x, y, z);
  const double rho = mms_density(dim, x, y, z), c = 0.5 * std::cos(2 * x + y + (dim == 3 ? z : 0.0));
  const double rx = 2 * c, ry = c, rz = dim == 3 ? c : 0.0;  // grad rho
  return e.lap / rho - (rx * e.gx + ry * e.gy + rz * e.gz) / (rho * rho);
}

MmsResult run_poisson_mms(int dim, int n, MPI_Comm comm, bool cut, const MgOptions& opt) {
  Kokkos::Timer timer;
  DrumGridSpec gs;
  gs.dim = dim;
  gs.cells = n;
  gs.radius = R;
  gs.length = 2 * L;  // the half drum z in [0, L]
  gs.ghosts = 1;
  DrumShape shape;
  const Grid global = make_drum_grid(gs, &shape);
  const double h = global.h;
  BoxBoundary bc;
  const Decomposition dec(comm, global);
  const Grid& g = dec.local_grid();
  const PoissonMetric m = cut ? poisson_metric(build_drum_geometry(dec, shape))
                              : make_poisson_metric(g, DiscMetric{make_drum_metric(global, shape), false});
  ScalarField rho = make_cell_field(g, "mms::rho"), rhs = make_cell_field(g, "mms::rhs"), p = make_cell_field(g, "mms::p");
  auto rho_h = Kokkos::create_mirror_view(rho);
  auto rhs_h = Kokkos::create_mirror_view(rhs);
  auto k_h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), m.kappa);
  for (int k = 0; k < g.extent(2); ++k)
    for (int j = 0; j < g.extent(1); ++j)
      for (int i = 0; i < g.extent(0); ++i) {
        const double x = g.cell_centre(0, i), y = g.cell_centre(1, j), z = dim == 3 ? g.cell_centre(2, k) : 0.0;
        rho_h(i, j, k) = mms_density(dim, x, y, z);
        rhs_h(i, j, k) = k_h(i, j, k) * mms_source(dim, x, y, z);
      }
  Kokkos::deep_copy(rho, rho_h);
  Kokkos::deep_copy(rhs, rhs_h);
  PoissonSolver solver(dec, m, bc, opt);
  solver.set_density(rho);
  const SolveStats st = solver.solve(rhs, p);
  auto p_h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p);
  // Error with the kappa-weighted mean removed (the gauge of a singular problem).
  const Range3 c = g.cells();
  double s[2] = {0, 0};
  for (int k = c.lo[2]; k < c.hi[2]; ++k)
    for (int j = c.lo[1]; j < c.hi[1]; ++j)
      for (int i = c.lo[0]; i < c.hi[0]; ++i) {
        const double x = g.cell_centre(0, i), y = g.cell_centre(1, j), z = dim == 3 ? g.cell_centre(2, k) : 0.0;
        s[0] += k_h(i, j, k) * (p_h(i, j, k) - mms_pressure(dim, x, y, z));
        s[1] += k_h(i, j, k);
      }
  dec.sum(s, 2);
  const double mean = s[0] / s[1], vol = std::pow(h, dim);
  double e[3] = {0, 0, 0}, emax[2] = {0, 0}, cells = 0;
  for (int k = c.lo[2]; k < c.hi[2]; ++k)
    for (int j = c.lo[1]; j < c.hi[1]; ++j)
      for (int i = c.lo[0]; i < c.hi[0]; ++i) {
        const double kap = k_h(i, j, k);
        if (!(kap > 0)) continue;
        const double x = g.cell_centre(0, i), y = g.cell_centre(1, j), z = dim == 3 ? g.cell_centre(2, k) : 0.0;
        const double err = std::fabs(p_h(i, j, k) - mms_pressure(dim, x, y, z) - mean);
        e[0] += kap * err * vol;
        e[1] += kap * err * err * vol;
        cells += 1;
        emax[0] = std::max(emax[0], err);
        if (kap < 1) emax[1] = std::max(emax[1], err);
      }
  double sums[3] = {e[0], e[1], cells};
  dec.sum(sums, 3);
  for (double& v : emax) v = dec.max(v);
  MmsResult r;
  r.n = n;
  r.open_cells = long(sums[2]);
  r.iterations = st.iterations;
  r.residual = st.final_residual;
  r.error_l1 = sums[0];
  r.error_l2 = std::sqrt(sums[1]);
  r.error_max = emax[0];
  r.error_max_cut = emax[1];
  r.wall_s = timer.seconds();
  return r;
}

}  // namespace drum::pressure
