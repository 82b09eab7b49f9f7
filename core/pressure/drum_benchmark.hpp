// The pressure-Poisson benchmark of POISSON.md, built independently of the
// library drivers' problem.h: drum R = 0.5 in [-R,R]^2 (x [0,W], W = 0.5, in
// 3D), N cells across, on the drum grid of core/geometry (make_drum_grid: the
// same box, h = 2R/N, nz = round(W/h)); cut cells from CutCellGeometry, sharp phases at the fill line y_f (fill 0.314, or a
// tilted line), arithmetic (or harmonic) face densities, source
// f = cos(pi x) sin(2 pi y) + 0.5 cos(3 pi y + 0.3) + 0.25 x (x (1 + 0.5 cos(pi z/W))).
// Our solver handles the null space by projection; the benchmark's pinned
// system (p = 0 in one top air cell) has the same solution shifted by a
// constant, which reference_check() applies before it recomputes the
// pinned residual with its own host stencil (POISSON.md §6, §8, §9).
#pragma once

#include <vector>

#include "core/decomposition.hpp"
#include "core/geometry/drum_grid.hpp"
#include "core/pressure/bench_metric.hpp"

namespace drum::pressure {

struct BenchmarkSpec {
  int dim = 2, n = 256;
  bool cut = false;
  double tilt_deg = 0;
  double rho_heavy = 1476, rho_light = 1.2;
  bool harmonic = false;
  double fill = 0.314;
};

struct Benchmark {
  BenchmarkSpec spec;
  Grid global;  // one ghost layer
  DrumShape shape;
  DiscMetric disc;  // cut or staircase, global indices
  double y_fill = 0;
  Int3 pin{{0, 0, 0}};
  double R = 0.5, W = 0.5;

  explicit Benchmark(const BenchmarkSpec& s);
  double rho(int gi, int gj) const;                // cell density
  double source(int gi, int gj, int gk) const;     // f at the cell centre
  // The metric on the block of d (cut: CutCellGeometry of d).
  poisson::PoissonMetric metric(const Decomposition& d) const;
};

// Cell fields on a block: density and rhs = kappa f (the solver removes the
// kappa-weighted mean itself).
void fill_benchmark_fields(const Benchmark& bm, const Grid& local, const poisson::PoissonMetric& m,
                           const ScalarField& rho, const ScalarField& rhs);

struct BenchmarkCheck {
  double relres = 0;  // ||b - A p|| / ||b|| of the pinned system, recomputed
  double p_l2 = 0;    // sqrt(sum kappa p^2 h^d), p shifted so that p_pin = 0
  double b_norm = 0;
  long open_cells = 0;
};
// p_global: the whole solution, index i + nx (j + ny k), interior only.
BenchmarkCheck reference_check(const Benchmark& bm, std::vector<double> p_global);

}  // namespace drum::pressure
