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
  spec.layer_multiple = 2;  // an even nz: the multigrid hierarchies coarsen along z (drum_grid.hpp)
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

DrumSetup make_box_setup(const BoxSpec& spec, MPI_Comm comm) {
  if (spec.dim != 2 && spec.dim != 3) throw InputError(fmt::format("box dim = {}: allowed 2 or 3", spec.dim));
  if (!(spec.h > 0)) throw InputError(fmt::format("box h = {}: must be > 0", spec.h));
  Int3 periodic{{0, 0, 0}};
  for (int a = 0; a < spec.dim; ++a) {
    if (spec.cells[a] < 4) throw InputError(fmt::format("box cells[{}] = {}: need at least 4", a, spec.cells[a]));
    const bool p0 = spec.side[a][0] == viscous::Side::periodic, p1 = spec.side[a][1] == viscous::Side::periodic;
    if (p0 != p1) throw InputError(fmt::format("box axis {}: periodic on one side only (both or neither)", a));
    if (p0 && spec.cells[a] % 2 != 0)
      throw InputError(fmt::format("box cells[{}] = {}: a periodic axis needs an even count", a, spec.cells[a]));
    periodic[a] = p0 ? 1 : 0;
  }
  DrumSetup s;
  s.box = true;
  s.box_spec = spec;
  s.global = make_global_grid(spec.dim, spec.cells, spec.h, spec.origin, 2);
  try {
    s.dec = std::make_unique<Decomposition>(comm, s.global, periodic);
  } catch (const std::invalid_argument& e) {
    throw InputError(fmt::format("box cells {}x{}: {}", spec.cells[0], spec.cells[1], e.what()));
  }
  s.geom.open_cells = s.global.global_cells();
  s.geom.open_volume = Real(s.global.global_cells()) * s.global.cell_volume();
  s.state = make_state(s.dec->local_grid(), false);
  return s;
}

namespace {

// Min and max of alpha over the open interior cells (all cells of a box).
void alpha_bounds(const Grid& g, const ScalarField& kappa, const ScalarField& alpha, Real& lo, Real& hi) {
  const bool cut = kappa.size() > 0;
  par_reduce(
      "diagnostics::alpha_min", g.cells(),
      KOKKOS_LAMBDA(int i, int j, int k, Real& m) {
        if ((!cut || kappa(i, j, k) > 0) && alpha(i, j, k) < m) m = alpha(i, j, k);
      },
      Kokkos::Min<Real>(lo));
  par_reduce(
      "diagnostics::alpha_max", g.cells(),
      KOKKOS_LAMBDA(int i, int j, int k, Real& m) {
        if ((!cut || kappa(i, j, k) > 0) && alpha(i, j, k) > m) m = alpha(i, j, k);
      },
      Kokkos::Max<Real>(hi));
}

}  // namespace

StateFigures state_figures(const DrumSetup& s) {
  const Grid g = s.local();
  const ScalarField kappa = s.geom.kappa, alpha = s.state.alpha;
  const Real vol = g.cell_volume();
  const bool cut = kappa.size() > 0;
  StateFigures f;
  f.granular_volume = s.dec->sum(par_sum(
      "diagnostics::granular_volume", g.cells(),
      KOKKOS_LAMBDA(int i, int j, int k) { return (cut ? kappa(i, j, k) : Real(1)) * alpha(i, j, k) * vol; }));
  Real lo = 0, hi = 0;
  alpha_bounds(g, kappa, alpha, lo, hi);
  f.alpha_min = s.dec->min(lo);
  f.alpha_max = s.dec->max(hi);
  const Real R = s.shape.radius;
  const Real section = s.box ? s.geom.open_volume : M_PI * R * R * (g.dim == 3 ? s.shape.z_end : Real(1));
  f.fill = f.granular_volume / section;
  return f;
}

}  // namespace drum
