// Exact cut-cell metric of a disc of radius R centred at the origin on a
// Cartesian grid (POISSON.md §2): kappa = |cell ∩ disc| / h^2 in closed form,
// x-face aperture = |[y0, y1] ∩ [-s, s]| / h with s = sqrt(R^2 - x^2) (y-faces
// likewise, z-faces = kappa of the column); staircase variant: kappa = 1 iff
// the centre is strictly inside. A face is open only if both cells are.
// Host code: setup only; the result is copied to device Views.
#pragma once

#include "kernels/poisson/poisson_ops.hpp"

namespace drum::pressure {

// |[x0,x1] x [y0,y1] ∩ disc(R)|, exact.
double disc_rect_area(double x0, double x1, double y0, double y1, double R);
// Fraction of the disc area below y = d.
double disc_fill_fraction(double d, double R);
// The height d below which a fraction `fill` of the disc lies (bisection).
double disc_fill_line(double fill, double R);

struct DiscSpec {
  double R = 0.5;
  bool cut = true;          // exact cut cells (else staircase)
  double kappa_min = 1e-12;  // cut cells with kappa <= kappa_min are closed
};

// Volume fraction of global column (gi, gj) of grid g (0 outside the box).
double disc_kappa(const Grid& g, const DiscSpec& d, int gi, int gj);
// Aperture of the face of family f (0 x, 1 y) with global index (gi, gj):
// the face lies on the lower side of cell (gi, gj).
double disc_aperture(const Grid& g, const DiscSpec& d, int f, int gi, int gj);

// The metric on every storage cell and face of the block (ghosts included).
poisson::PoissonMetric make_disc_metric(const Grid& g, const DiscSpec& d);

}  // namespace drum::pressure
