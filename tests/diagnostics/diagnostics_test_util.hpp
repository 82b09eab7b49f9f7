// Synthetic drum states with known figures: alpha from the exact area of
// each cell under a surface y = f(x), velocities from a formula at the face
// centres (ghosts included, so no halo exchange is needed to set them).
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "core/run/drum_setup.hpp"
#include "core/scene/scene.hpp"

namespace drum::test {

inline Scene diag_scene(int dim, int cells, Real omega = 1.45, Real fill = 0.314, Real length = 0.5) {
  std::vector<SceneOverride> o = {{"grid.dim", std::to_string(dim)},
                                  {"grid.cells", std::to_string(cells)},
                                  {"drum.omega", std::to_string(omega)},
                                  {"drum.fill", std::to_string(fill)},
                                  {"drum.length", std::to_string(length)},
                                  {"time.end", "1"}};
  return load_scene("santos", o, scene_search_dirs(DRUM_SCENE_DIR));
}

// Fraction of the square [x0,x1] x [y0,y1] below the line y = a + b x: the
// integrand clamp(a + b x - y0, 0, y1 - y0) is linear between its kinks.
inline Real square_below_line(Real a, Real b, Real x0, Real x1, Real y0, Real y1) {
  std::vector<Real> xs = {x0, x1};
  if (b != 0)
    for (Real y : {y0, y1}) {
      const Real x = (y - a) / b;
      if (x > x0 && x < x1) xs.push_back(x);
    }
  std::sort(xs.begin(), xs.end());
  Real area = 0;
  for (size_t k = 0; k + 1 < xs.size(); ++k) {
    const Real xm = 0.5 * (xs[k] + xs[k + 1]);
    area += (xs[k + 1] - xs[k]) * std::clamp(a + b * xm - y0, Real(0), y1 - y0);
  }
  return area / ((x1 - x0) * (y1 - y0));
}

// The same under a curve y = f(x), composite midpoint rule on n pieces.
inline Real square_below_curve(const std::function<Real(Real)>& f, Real x0, Real x1, Real y0, Real y1,
                               int n = 400) {
  Real area = 0;
  const Real dx = (x1 - x0) / n;
  for (int k = 0; k < n; ++k) area += dx * std::clamp(f(x0 + (k + 0.5) * dx) - y0, Real(0), y1 - y0);
  return area / ((x1 - x0) * (y1 - y0));
}

// alpha(i, j, k) = frac(x0, x1, y0, y1, z) (absolute cell bounds) in open
// cells, 0 in closed ones; the whole storage.
inline void set_alpha(DrumSetup& s, const std::function<Real(Real, Real, Real, Real, Real)>& frac) {
  const Grid g = s.local();
  auto a_h = Kokkos::create_mirror_view(s.state.alpha);
  auto k_h = Kokkos::create_mirror_view_and_copy(HostSpace(), s.geom.kappa);
  for (int k = 0; k < g.extent(2); ++k)
    for (int j = 0; j < g.extent(1); ++j)
      for (int i = 0; i < g.extent(0); ++i) {
        const Real x0 = g.face_coord(0, i), y0 = g.face_coord(1, j), z = g.dim == 3 ? g.cell_centre(2, k) : 0;
        a_h(i, j, k) = k_h(i, j, k) > 0 ? frac(x0, x0 + g.h, y0, y0 + g.h, z) : 0;
      }
  Kokkos::deep_copy(s.state.alpha, a_h);
}

// Face velocities from vel(x, y, z, comp) at every face centre.
inline void set_velocity(DrumSetup& s, const std::function<Real(Real, Real, Real, int)>& vel) {
  const Grid g = s.local();
  for (int f = 0; f < g.dim; ++f) {
    auto u_h = Kokkos::create_mirror_view(s.state.u[f]);
    for (int k = 0; k < int(u_h.extent(2)); ++k)
      for (int j = 0; j < int(u_h.extent(1)); ++j)
        for (int i = 0; i < int(u_h.extent(0)); ++i) {
          const Real x = f == 0 ? g.face_coord(0, i) : g.cell_centre(0, i);
          const Real y = f == 1 ? g.face_coord(1, j) : g.cell_centre(1, j);
          const Real z = g.dim < 3 ? 0 : (f == 2 ? g.face_coord(2, k) : g.cell_centre(2, k));
          u_h(i, j, k) = vel(x, y, z, f);
        }
    Kokkos::deep_copy(s.state.u[f], u_h);
  }
}

// A plane surface through (px, py) (relative to the axis) at angle theta:
// the fraction of each cell below it (exact for full cells).
inline std::function<Real(Real, Real, Real, Real, Real)> plane_bed(const DrumShape& sh, Real theta_deg, Real px,
                                                                   Real py) {
  const Real b = std::tan(theta_deg * M_PI / 180);
  const Real a = sh.cy + py - b * (sh.cx + px);
  return [a, b](Real x0, Real x1, Real y0, Real y1, Real) { return square_below_line(a, b, x0, x1, y0, y1); };
}

}  // namespace drum::test
