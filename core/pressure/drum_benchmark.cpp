// POISSON.md benchmark problem and its independent residual check.
#include "core/pressure/drum_benchmark.hpp"

#include <cmath>

#include "core/geometry/cut_cell_geometry.hpp"

namespace drum::pressure {

Benchmark::Benchmark(const BenchmarkSpec& s) : spec(s) {
  DrumGridSpec gs;
  gs.dim = s.dim;
  gs.cells = s.n;
  gs.radius = R;
  gs.length = 2 * W;  // the half drum z in [0, W] is simulated
  gs.ghosts = 1;
  global = make_drum_grid(gs, &shape);
  const double h = global.h;
  const int nz = global.n_global[2];
  disc.dm = make_drum_metric(global, shape);
  disc.cut = s.cut;
  y_fill = disc_fill_line(s.fill, R);
  pin[0] = s.n / 2;
  for (int j = 0; j < s.n; ++j) {
    const double x = -R + (pin[0] + 0.5) * h, y = -R + (j + 0.5) * h;
    if (x * x + y * y < R * R) pin[1] = j;
  }
  pin[2] = nz / 2;
}

double Benchmark::rho(int gi, int gj) const {
  const double h = global.h, x = -R + (gi + 0.5) * h;
  double y = -R + (gj + 0.5) * h;
  if (spec.tilt_deg != 0) {
    const double t = spec.tilt_deg * std::acos(-1.0) / 180;
    y = -std::sin(t) * x + std::cos(t) * y;
  }
  return y < y_fill ? spec.rho_heavy : spec.rho_light;
}

poisson::PoissonMetric Benchmark::metric(const Decomposition& d) const {
  if (spec.cut) return poisson_metric(build_drum_geometry(d, shape));
  return make_poisson_metric(d.local_grid(), disc);
}

double Benchmark::source(int gi, int gj, int gk) const {
  const double pi = std::acos(-1.0), h = global.h;
  const double x = -R + (gi + 0.5) * h, y = -R + (gj + 0.5) * h;
  double f = std::cos(pi * x) * std::sin(2 * pi * y) + 0.5 * std::cos(3 * pi * y + 0.3) + 0.25 * x;
  if (spec.dim == 3) f *= 1 + 0.5 * std::cos(pi * (gk + 0.5) * h / W);
  return f;
}

void fill_benchmark_fields(const Benchmark& bm, const Grid& g, const poisson::PoissonMetric& m,
                           const ScalarField& rho, const ScalarField& rhs) {
  auto rho_h = Kokkos::create_mirror_view(rho);
  auto rhs_h = Kokkos::create_mirror_view(rhs);
  auto k_h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), m.kappa);
  for (int k = 0; k < g.extent(2); ++k)
    for (int j = 0; j < g.extent(1); ++j)
      for (int i = 0; i < g.extent(0); ++i) {
        const int gi = g.global_index(0, i), gj = g.global_index(1, j), gk = g.global_index(2, k);
        rho_h(i, j, k) = bm.rho(gi, gj);
        rhs_h(i, j, k) = k_h(i, j, k) > 0 ? k_h(i, j, k) * bm.source(gi, gj, gk) : 0.0;
      }
  Kokkos::deep_copy(rho, rho_h);
  Kokkos::deep_copy(rhs, rhs_h);
}

BenchmarkCheck reference_check(const Benchmark& bm, std::vector<double> p) {
  const Grid& g = bm.global;
  const int nx = g.n_global[0], ny = g.n_global[1], nz = g.n_global[2], dim = g.dim;
  const double h = g.h, inv_h2 = 1 / (h * h);
  std::vector<double> kap(long(nx) * ny);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) kap[i + long(nx) * j] = bm.disc.column_kappa(i, j);
  auto K = [&](int i, int j) { return (i < 0 || j < 0 || i >= nx || j >= ny) ? 0.0 : kap[i + long(nx) * j]; };
  auto rho_f = [&](double a, double b) { return bm.spec.harmonic ? 2 * a * b / (a + b) : 0.5 * (a + b); };
  // couplings of the faces W, E, S, N, B, T of cell (i, j, k), before pinning
  auto couplings = [&](int i, int j, int k, double c[6]) {
    for (int q = 0; q < 6; ++q) c[q] = 0;
    const int di[4] = {0, 1, 0, 0}, dj[4] = {0, 0, 0, 1};
    for (int q = 0; q < 4; ++q) {
      const int f = q / 2, fi = i + di[q], fj = j + dj[q];
      const double a = bm.disc.aperture(f, fi, fj, 0);
      if (a == 0) continue;
      const int li = f == 0 ? fi - 1 : fi, lj = f == 1 ? fj - 1 : fj;
      c[q] = a / rho_f(bm.rho(li, lj), bm.rho(fi, fj)) * inv_h2;
    }
    if (dim == 3) {
      const double a = K(i, j), r = bm.rho(i, j);
      if (k > 0) c[4] = a / rho_f(r, r) * inv_h2;
      if (k + 1 < nz) c[5] = a / rho_f(r, r) * inv_h2;
    }
  };
  const long pin = bm.pin[0] + long(nx) * (bm.pin[1] + long(ny) * bm.pin[2]);
  const double shift = p[pin];
  double S = 0, Ksum = 0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        if (K(i, j) > 0) { S += K(i, j) * bm.source(i, j, k); Ksum += K(i, j); }
  BenchmarkCheck out;
  double rr = 0, bb = 0, pl2 = 0;
  const long sx = 1, sy = nx, sz = long(nx) * ny;
  const long stride[6] = {-sx, sx, -sy, sy, -sz, sz};
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        if (!(K(i, j) > 0)) continue;
        const long c = i + sy * j + sz * k;
        ++out.open_cells;
        double cf[6];
        couplings(i, j, k, cf);
        double d = 0;
        for (double v : cf) d += v;
        const double pc = p[c] - shift;
        pl2 += K(i, j) * pc * pc;
        double Ap = d * pc;
        const double b = c == pin ? 0.0 : -(K(i, j) * bm.source(i, j, k) - K(i, j) * S / Ksum);
        if (c != pin)
          for (int q = 0; q < 6; ++q)
            if (cf[q] != 0 && c + stride[q] != pin) Ap -= cf[q] * (p[c + stride[q]] - shift);
        rr += (b - Ap) * (b - Ap);
        bb += b * b;
      }
  out.b_norm = std::sqrt(bb);
  out.relres = std::sqrt(rr) / out.b_norm;
  out.p_l2 = std::sqrt(pl2 * std::pow(h, dim));
  return out;
}

}  // namespace drum::pressure
