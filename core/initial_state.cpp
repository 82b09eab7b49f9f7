// Flat bed at rest (see initial_state.hpp).
#include "core/initial_state.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/par_for.hpp"

namespace drum {

Real fill_level(Real R, Real fill) {
  if (!(R > 0)) throw std::invalid_argument("fill_level: radius must be > 0");
  if (!(fill >= 0 && fill <= 1))
    throw std::invalid_argument("fill_level: fill = " + std::to_string(fill) + ", allowed: [0, 1]");
  if (fill == 0) return -R;  // the fraction is flat at the ends: no root to bisect for
  if (fill == 1) return R;
  // Fraction below t = d / R is monotone in t: bisect until the bracket
  // cannot shrink any more (adjacent doubles).
  Real lo = -1, hi = 1;
  for (int it = 0; it < 200; ++it) {
    const Real mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    if (geom::disc_area_below(1, mid) / M_PI < fill)
      lo = mid;
    else
      hi = mid;
  }
  const Real flo = std::fabs(geom::disc_area_below(1, lo) / M_PI - fill);
  const Real fhi = std::fabs(geom::disc_area_below(1, hi) / M_PI - fill);
  return R * (flo < fhi ? lo : hi);
}

namespace {

// Cell (gi, gj): granular fraction and species-1 fraction of its open area.
struct BedPoint {
  geom::DrumMetric m;
  Real d;       // bed surface, units of h, relative to the axis
  Real xsplit;  // the plane x = 0, units of h, relative to the axis

  KOKKOS_INLINE_FUNCTION void operator()(int gi, int gj, Real& alpha, Real& c) const {
    const Real x0 = m.X(gi), x1 = m.X(gi + 1), y0 = m.Y(gj), y1 = m.Y(gj + 1);
    const Real yb = kmath::min(y1, d), xl = kmath::min(x1, xsplit);
    const Real open = geom::rect_area(m.R, x0, x1, y0, y1);
    const Real bed = yb > y0 ? geom::rect_area(m.R, x0, x1, y0, yb) : Real(0);
    alpha = open > 0 ? kmath::clamp(bed / open, Real(0), Real(1)) : Real(0);
    if (bed > 0) {
      const Real left = (xl > x0 && yb > y0) ? geom::rect_area(m.R, x0, xl, y0, yb) : Real(0);
      c = kmath::clamp(left / bed, Real(0), Real(1));
    } else {
      const Real left = (xl > x0 && open > 0) ? geom::rect_area(m.R, x0, xl, y0, y1) : Real(0);
      c = open > 0 ? kmath::clamp(left / open, Real(0), Real(1)) : Real(0);
    }
  }
};

}  // namespace

void init_flat_bed(const Grid& g, const CutCellGeometry& geom, const DrumShape& shape, Real fill, State& s) {
  ScopedRegion region("initial_state::flat_bed");
  const BedPoint bed{geom.metric, fill_level(shape.radius, fill) / g.h, (0 - shape.cx) / g.h};
  const ScalarField kappa = geom.kappa, alpha = s.alpha, c = s.c;
  const bool bidisperse = s.bidisperse();
  par_for("initial_state::flat_bed", g.all_cells(), KOKKOS_LAMBDA(const int i, const int j, const int k) {
    Real a = 0, cc = 0;
    if (kappa(i, j, k) > 0) bed(g.global_index(0, i), g.global_index(1, j), a, cc);
    alpha(i, j, k) = a;
    if (bidisperse) c(i, j, k) = cc;
  });
  Kokkos::deep_copy(s.p, Real(0));
  for (int f = 0; f < g.dim; ++f) Kokkos::deep_copy(s.u[f], Real(0));
}

void init_flat_bed(const Decomposition& d, const CutCellGeometry& geom, const DrumShape& shape, Real fill,
                   State& s) {
  init_flat_bed(d.local_grid(), geom, shape, fill, s);
}

}  // namespace drum
