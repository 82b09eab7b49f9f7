// Exact disc/rectangle geometry (disk_geometry.hpp).
#include "core/pressure/disk_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/fields.hpp"

namespace drum::pressure {

namespace {

// Antiderivative of sqrt(R^2 - x^2).
double chord_primitive(double x, double R) {
  x = std::clamp(x, -R, R);
  return 0.5 * (x * std::sqrt(R * R - x * x) + R * R * std::asin(x / R));
}

double clip(double v, double lo, double hi) { return std::min(hi, std::max(lo, v)); }

}  // namespace

double disc_rect_area(double x0, double x1, double y0, double y1, double R) {
  // Integrate top(x) - bottom(x) of the clipped chord; on every piece
  // between breakpoints each of the two is either a rectangle edge or the arc.
  std::vector<double> bp = {x0, x1};
  auto add = [&](double x) { if (x > x0 && x < x1) bp.push_back(x); };
  add(-R);
  add(R);
  for (double y : {y0, y1})
    if (std::fabs(y) < R) {
      const double xb = std::sqrt(R * R - y * y);
      add(xb);
      add(-xb);
    }
  std::sort(bp.begin(), bp.end());
  double area = 0;
  for (std::size_t q = 0; q + 1 < bp.size(); ++q) {
    const double a = bp[q], b = bp[q + 1], m = 0.5 * (a + b);
    if (!(b > a) || std::fabs(m) >= R) continue;
    const double s = std::sqrt(R * R - m * m), arc = chord_primitive(b, R) - chord_primitive(a, R);
    const double top = clip(s, y0, y1), bot = clip(-s, y0, y1);
    if (!(top > bot)) continue;
    const double up = (top == s) ? arc : top * (b - a);
    const double lo = (bot == -s) ? -arc : bot * (b - a);
    area += up - lo;
  }
  return area;
}

double disc_fill_fraction(double d, double R) {
  if (d <= -R) return 0;
  if (d >= R) return 1;
  const double pi = std::acos(-1.0);
  return (d * std::sqrt(R * R - d * d) + R * R * std::asin(d / R) + 0.5 * pi * R * R) / (pi * R * R);
}

double disc_fill_line(double fill, double R) {
  double lo = -R, hi = R;
  for (int it = 0; it < 200; ++it) {
    const double m = 0.5 * (lo + hi);
    (disc_fill_fraction(m, R) < fill ? lo : hi) = m;
  }
  return 0.5 * (lo + hi);
}

double disc_kappa(const Grid& g, const DiscSpec& d, int gi, int gj) {
  if (gi < 0 || gj < 0 || gi >= g.n_global[0] || gj >= g.n_global[1]) return 0;
  const double h = g.h, x0 = g.origin[0] + gi * h, y0 = g.origin[1] + gj * h;
  if (!d.cut) {
    const double xc = x0 + 0.5 * h, yc = y0 + 0.5 * h;
    return xc * xc + yc * yc < d.R * d.R ? 1.0 : 0.0;
  }
  const double k = disc_rect_area(x0, x0 + h, y0, y0 + h, d.R) / (h * h);
  return k > d.kappa_min ? k : 0.0;
}

double disc_aperture(const Grid& g, const DiscSpec& d, int f, int gi, int gj) {
  const int along = f == 0 ? gi : gj;
  if (along <= 0 || along >= g.n_global[f]) return 0;
  const int li = f == 0 ? gi - 1 : gi, lj = f == 1 ? gj - 1 : gj;
  if (!(disc_kappa(g, d, li, lj) > 0) || !(disc_kappa(g, d, gi, gj) > 0)) return 0;
  if (!d.cut) return 1;
  const double h = g.h, R = d.R;
  const double x = g.origin[f] + along * h;                           // the face's normal coordinate
  const double t0 = g.origin[1 - f] + (f == 0 ? gj : gi) * h;        // its tangential start
  const double s2 = R * R - x * x;
  if (s2 <= 0) return 0;
  const double s = std::sqrt(s2);
  const double len = std::min(t0 + h, s) - std::max(t0, -s);
  return len > 0 ? len / h : 0.0;
}

poisson::PoissonMetric make_disc_metric(const Grid& g, const DiscSpec& d) {
  poisson::PoissonMetric m;
  m.kappa = make_cell_field(g, "disc::kappa");
  auto k_h = Kokkos::create_mirror_view(m.kappa);
  // The cross-section is the same in every z layer: compute once per column.
  const int ex = g.extent(0), ey = g.extent(1);
  std::vector<double> col(long(ex) * ey);
  for (int j = 0; j < ey; ++j)
    for (int i = 0; i < ex; ++i) col[i + long(ex) * j] = disc_kappa(g, d, g.global_index(0, i), g.global_index(1, j));
  for (int k = 0; k < g.extent(2); ++k)
    for (int j = 0; j < ey; ++j)
      for (int i = 0; i < ex; ++i) k_h(i, j, k) = col[i + long(ex) * j];
  Kokkos::deep_copy(m.kappa, k_h);
  for (int f = 0; f < g.dim; ++f) {
    m.aperture[f] = make_face_field(g, f, "disc::aperture");
    auto a_h = Kokkos::create_mirror_view(m.aperture[f]);
    for (int k = 0; k < g.face_extent(f, 2); ++k)
      for (int j = 0; j < g.face_extent(f, 1); ++j)
        for (int i = 0; i < g.face_extent(f, 0); ++i) {
          const int gi = g.global_index(0, i), gj = g.global_index(1, j);
          if (f < 2) {
            a_h(i, j, k) = disc_aperture(g, d, f, gi, gj);
          } else {  // z face: open area of the column, zero flux at the box ends
            const int gk = g.global_index(2, k);
            const bool inside = i < ex && j < ey && gk > 0 && gk < g.n_global[2];
            a_h(i, j, k) = inside ? col[i + long(ex) * j] : 0.0;
          }
        }
    Kokkos::deep_copy(m.aperture[f], a_h);
  }
  return m;
}

}  // namespace drum::pressure
