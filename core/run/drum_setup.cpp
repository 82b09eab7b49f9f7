#include "core/run/drum_setup.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "core/initial_state.hpp"
#include "core/par_for.hpp"

namespace drum {

DrumSetup make_drum_setup(const Scene& scene, MPI_Comm comm) {
  DrumSetup s;
  DrumGridSpec spec;
  spec.dim = scene.grid.dim;
  spec.cells = scene.grid.cells;
  spec.radius = scene.drum.radius;
  spec.length = scene.drum.length;
  try {
    s.global = make_drum_grid(spec, &s.shape);
    s.dec = std::make_unique<Decomposition>(comm, s.global);
  } catch (const std::invalid_argument& e) {
    throw InputError(fmt::format("grid.cells = {}: {}", scene.grid.cells, e.what()));
  }
  s.geom = build_drum_geometry(*s.dec, s.shape);
  s.state = make_state(s.dec->local_grid(), scene.bidisperse());
  init_flat_bed(*s.dec, s.geom, s.shape, scene.drum.fill, s.state);
  return s;
}

StateFigures state_figures(const DrumSetup& s) {
  const Grid g = s.local();
  const ScalarField kappa = s.geom.kappa, alpha = s.state.alpha;
  const Real vol = g.cell_volume();
  StateFigures f;
  f.granular_volume = s.dec->sum(par_sum(
      "diagnostics::granular_volume", g.cells(),
      KOKKOS_LAMBDA(int i, int j, int k) { return kappa(i, j, k) * alpha(i, j, k) * vol; }));
  Real lo = 0, hi = 0;
  par_reduce(
      "diagnostics::alpha_min", g.cells(),
      KOKKOS_LAMBDA(int i, int j, int k, Real& m) {
        if (kappa(i, j, k) > 0 && alpha(i, j, k) < m) m = alpha(i, j, k);
      },
      Kokkos::Min<Real>(lo));
  par_reduce(
      "diagnostics::alpha_max", g.cells(),
      KOKKOS_LAMBDA(int i, int j, int k, Real& m) {
        if (kappa(i, j, k) > 0 && alpha(i, j, k) > m) m = alpha(i, j, k);
      },
      Kokkos::Max<Real>(hi));
  f.alpha_min = s.dec->min(lo);
  f.alpha_max = s.dec->max(hi);
  const Real R = s.shape.radius;
  const Real section = M_PI * R * R * (g.dim == 3 ? s.shape.z_end : Real(1));
  f.fill = f.granular_volume / section;
  return f;
}

}  // namespace drum
