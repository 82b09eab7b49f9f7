// Drum metric for the pressure solver (bench_metric.hpp).
#include "core/pressure/bench_metric.hpp"

#include <cmath>

#include "core/fields.hpp"
#include "core/par_for.hpp"

namespace drum::pressure {

poisson::PoissonMetric poisson_metric(const CutCellGeometry& geo) {
  poisson::PoissonMetric m;
  m.kappa = geo.kappa;
  for (int f = 0; f < 3; ++f) m.aperture[f] = geo.aperture[f];
  return m;
}

poisson::PoissonMetric make_poisson_metric(const Grid& g, const DiscMetric& d) {
  poisson::PoissonMetric m;
  m.kappa = make_cell_field(g, "pressure::kappa");
  const Grid gg = g;
  const ScalarField k = m.kappa;
  par_for("pressure::disc_kappa", g.all_cells(), KOKKOS_LAMBDA(int i, int j, int l) {
    k(i, j, l) = d.kappa(gg.global_index(0, i), gg.global_index(1, j), gg.global_index(2, l));
  });
  for (int f = 0; f < g.dim; ++f) {
    m.aperture[f] = make_face_field(g, f, "pressure::aperture");
    const ScalarField a = m.aperture[f];
    par_for("pressure::disc_aperture", g.all_faces(f), KOKKOS_LAMBDA(int i, int j, int l) {
      a(i, j, l) = d.aperture(f, gg.global_index(0, i), gg.global_index(1, j), gg.global_index(2, l));
    });
  }
  return m;
}

double disc_fill_line(double fill, double R) {
  const double target = fill * std::acos(-1.0) * R * R;
  double lo = -R, hi = R;
  for (int it = 0; it < 200; ++it) {
    const double m = 0.5 * (lo + hi);
    (geom::disc_area_below(R, m) < target ? lo : hi) = m;
  }
  return 0.5 * (lo + hi);
}

}  // namespace drum::pressure
