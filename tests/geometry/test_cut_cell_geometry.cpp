// Cut-cell drum geometry on one rank: total open area/volume, the discrete
// closure identity per cell, mirror symmetries, wall distances against an
// independent host computation, ghosts, the drum grid and bad input.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <stdexcept>

#include "core/geometry/cut_cell_geometry.hpp"
#include "tests/geometry/geometry_test_util.hpp"

using namespace drum;
using namespace drum::test;

namespace {

struct Scene {
  Grid grid;
  DrumShape shape;
  CutCellGeometry cg;
};

Scene make_scene(const DrumGridSpec& spec) {
  Scene s;
  s.grid = make_drum_grid(spec, &s.shape);
  Decomposition d(MPI_COMM_SELF, s.grid);
  s.cg = build_drum_geometry(d, s.shape);
  build_wall_dist(d.local_grid(), s.cg);  // the tests below check the table too
  return s;
}

}  // namespace

TEST_CASE("drum grid: box just encloses the drum, end wall on a grid plane", "[geometry][unit]") {
  DrumShape shape;
  Grid g = make_drum_grid(drum_spec(2, 33, 0.0975), &shape);
  REQUIRE(g.n_global[0] == 33);
  REQUIRE(g.n_global[1] == 33);
  REQUIRE(g.h == Approx(0.195 / 33).epsilon(1e-15));
  REQUIRE(g.origin[0] == -0.0975);
  REQUIRE(shape.z_end == 0.0);
  Grid gs = make_drum_grid(drum_spec(2, 16, 1.0, 0, 0.3, 0.71), &shape);
  REQUIRE(gs.n_global[0] == 17);
  REQUIRE(gs.origin[1] == Approx(-1.0 - 0.71 * 0.125).epsilon(1e-15));
  // Upper box face lies beyond the drum.
  REQUIRE(gs.origin[0] + 17 * gs.h > 1.0);
  Grid g3 = make_drum_grid(drum_spec(3, 16, 1.0, 1.3), &shape);  // W/2/h = 5.2 -> 5 layers
  REQUIRE(g3.n_global[2] == 5);
  REQUIRE(shape.z_end == 5 * g3.h);
  REQUIRE(g3.origin[2] == 0.0);
  Grid g3t = make_drum_grid(drum_spec(3, 16, 1.0, 0.01), &shape);  // at least one layer
  REQUIRE(g3t.n_global[2] == 1);
  // Even layers (the scene drums): W/2/h = 5.2 -> 6, 4.6 -> 4, tiny -> 2.
  DrumGridSpec se = drum_spec(3, 16, 1.0, 1.3);
  se.layer_multiple = 2;
  REQUIRE(make_drum_grid(se, &shape).n_global[2] == 6);
  REQUIRE(shape.z_end == Approx(6 * 0.125).epsilon(1e-15));
  se.length = 1.15;
  REQUIRE(make_drum_grid(se, &shape).n_global[2] == 4);
  se.length = 0.01;
  REQUIRE(make_drum_grid(se, &shape).n_global[2] == 2);
}

TEST_CASE("drum grid and geometry reject bad input with a clear error", "[geometry][unit]") {
  REQUIRE_THROWS_AS(make_drum_grid(drum_spec(2, 1, 1.0), nullptr), std::invalid_argument);
  REQUIRE_THROWS_AS(make_drum_grid(drum_spec(4, 16, 1.0), nullptr), std::invalid_argument);
  REQUIRE_THROWS_AS(make_drum_grid(drum_spec(2, 16, -1.0), nullptr), std::invalid_argument);
  REQUIRE_THROWS_AS(make_drum_grid(drum_spec(2, 16, 1.0, 0, 1.0), nullptr), std::invalid_argument);
  REQUIRE_THROWS_AS(make_drum_grid(drum_spec(3, 16, 1.0, 0.0), nullptr), std::invalid_argument);
  REQUIRE_THROWS_WITH(make_drum_grid(drum_spec(2, 16, 1.0, 0, 0, -0.1), nullptr), Catch::Contains("shift_y"));
  DrumShape shape;
  Grid g3 = make_drum_grid(drum_spec(3, 16, 1.0, 1.0), &shape);
  shape.z_end *= 1.01;  // not the upper grid plane
  REQUIRE_THROWS_WITH(build_drum_geometry(g3, shape), Catch::Contains("end wall"));
}

TEST_CASE("open area is pi R^2 and open volume pi R^2 z_end", "[geometry][unit]") {
  const double R = 0.0975;
  for (int N : {16, 33, 64, 127, 256}) {
    for (int shifted = 0; shifted < 2; ++shifted) {
      Scene s = make_scene(drum_spec(2, N, R, 0, shifted ? 0.3 : 0, shifted ? 0.71 : 0));
      CAPTURE(N, shifted);
      // Each cut cell is exact to ~eps R h absolute; 4N of them sum far below 1e-12.
      REQUIRE(std::fabs(s.cg.open_volume - M_PI * R * R) <= 1e-12 * M_PI * R * R);
      auto kappa = to_host(s.cg.kappa);
      long open = 0, full = 0;
      const Range3 c = s.grid.cells();
      for (int j = c.lo[1]; j < c.hi[1]; ++j)
        for (int i = c.lo[0]; i < c.hi[0]; ++i) {
          const double k = kappa(i, j, 0);
          REQUIRE((k == 0.0 || (k > 1e-12 && k <= 1.0)));
          open += k > 0;
          full += k == 1.0;
        }
      REQUIRE(open == s.cg.open_cells);
      // Cells fully inside number more than the disc area minus a band of ~2 perimeters.
      REQUIRE(double(full) > M_PI * N * N / 4 - 2 * M_PI * N);
    }
  }
  for (int N : {16, 33}) {
    Scene s = make_scene(drum_spec(3, N, R, 0.5, 0.3, 0.71));
    const double zend = s.shape.z_end;
    REQUIRE(std::fabs(s.cg.open_volume - M_PI * R * R * zend) <= 1e-12 * M_PI * R * R * zend);
  }
}

namespace {

// Worst |sum_f a_f n_f + wall| over the open columns of layer k, in units of h.
double worst_closure(const Grid& g, const HostGeometry& h, int k) {
  double worst = 0;
  const Range3 c = g.cells();
  for (int j = c.lo[1]; j < c.hi[1]; ++j)
    for (int i = c.lo[0]; i < c.hi[0]; ++i) {
      const double cx = h.ap[0](i + 1, j, k) - h.ap[0](i, j, k) + h.wall[0](i, j, k);
      const double cy = h.ap[1](i, j + 1, k) - h.ap[1](i, j, k) + h.wall[1](i, j, k);
      worst = std::max(worst, std::max(std::fabs(cx), std::fabs(cy)));
    }
  return worst;
}

}  // namespace

TEST_CASE("discrete closure: sum of aperture normals plus the wall vanishes per cell", "[geometry][unit]") {
  for (int N : {16, 33, 64, 127, 256}) {
    for (int shifted = 0; shifted < 2; ++shifted) {
      Scene s = make_scene(drum_spec(2, N, 1.0, 0, shifted ? 0.3 : 0, shifted ? 0.71 : 0));
      CAPTURE(N, shifted);
      // Round-off of half chords at coordinates up to R/h = N/2: eps N/2 < 1e-13.
      REQUIRE(worst_closure(s.grid, to_host(s.cg, 2), 0) <= 1e-13);
    }
  }
  Scene s = make_scene(drum_spec(3, 33, 1.0, 0.8, 0.3, 0.71));
  HostGeometry h = to_host(s.cg, 3);
  const int k0 = s.grid.ng[2], nz = s.grid.n[2];
  for (int k = k0; k < k0 + nz; ++k) REQUIRE(worst_closure(s.grid, h, k) <= 1e-13);
  // z faces: the column's kappa from the symmetry plane up, 0 on the end wall.
  const Range3 c = s.grid.cells();
  for (int j = c.lo[1]; j < c.hi[1]; ++j)
    for (int i = c.lo[0]; i < c.hi[0]; ++i) {
      const double kap = h.kappa(i, j, k0);
      for (int k = k0; k < k0 + nz; ++k) {
        REQUIRE(h.ap[2](i, j, k) == kap);
        REQUIRE(h.kappa(i, j, k) == kap);
        REQUIRE(h.ap[0](i, j, k) == h.ap[0](i, j, k0));
      }
      REQUIRE(h.ap[2](i, j, k0 + nz) == 0.0);
      REQUIRE(h.kappa(i, j, k0 + nz) == 0.0);       // beyond the end wall: no cells
      REQUIRE(h.kappa(i, j, k0 - 1) == kap);        // mirror ghost of the symmetry plane
    }
}

TEST_CASE("centred grids are mirror symmetric in x and y", "[geometry][unit]") {
  for (int N : {16, 33, 64, 127}) {
    Scene s = make_scene(drum_spec(2, N, 0.0975));
    HostGeometry h = to_host(s.cg, 2);
    const int g = s.grid.ng[0];
    CAPTURE(N);
    int mismatches = 0;
    auto check = [&](double a, double b) { mismatches += std::fabs(a - b) > 1e-15; };
    for (int j = 0; j < N; ++j)
      for (int i = 0; i < N; ++i) {
        const int I = g + i, J = g + j, Mi = g + N - 1 - i, Mj = g + N - 1 - j;
        check(h.kappa(I, J, 0), h.kappa(Mi, J, 0));
        check(h.kappa(I, J, 0), h.kappa(I, Mj, 0));
        check(h.ap[0](I, J, 0), h.ap[0](g + N - i, J, 0));  // x face i <-> N - i
        check(h.ap[0](I, J, 0), h.ap[0](I, Mj, 0));
        check(h.ap[1](I, J, 0), h.ap[1](Mi, J, 0));
        check(h.ap[1](I, J, 0), h.ap[1](I, g + N - j, 0));
        check(h.wall[0](I, J, 0), -h.wall[0](Mi, J, 0));
        check(h.wall[1](I, J, 0), h.wall[1](Mi, J, 0));
        check(h.wall[1](I, J, 0), -h.wall[1](I, Mj, 0));
        for (int d = 0; d < 4; ++d) {
          check(h.dist[0](I, J, 0, d), h.dist[0](g + N - i, J, 0, d ^ (d < 2 ? 1 : 0)));
          check(h.dist[1](I, J, 0, d), h.dist[1](I, g + N - j, 0, d ^ (d < 2 ? 0 : 1)));
        }
      }
    REQUIRE(mismatches == 0);
  }
}

TEST_CASE("wall distances match an independent host computation", "[geometry][unit]") {
  const double R = 0.0975;
  for (int dim : {2, 3}) {
    Scene s = make_scene(drum_spec(dim, 64, R, 0.1, 0.3, 0.71));
    HostGeometry h = to_host(s.cg, dim);
    const Grid& g = s.grid;
    std::mt19937 rng(2024 + dim);
    int checked = 0, near_wall = 0;
    for (int f = 0; f < dim; ++f) {
      std::uniform_int_distribution<int> pi(g.ng[0], g.ng[0] + g.n[0]), pj(g.ng[1], g.ng[1] + g.n[1]);
      for (int n = 0; n < 4000; ++n) {
        const int i = pi(rng), j = pj(rng), k = g.ng[2];
        if (h.ap[f](i, j, k) <= 0) continue;
        // Face centre in lab coordinates from the Grid alone.
        const double x = f == 0 ? g.face_coord(0, i) : g.cell_centre(0, i);
        const double y = f == 1 ? g.face_coord(1, j) : g.cell_centre(1, j);
        const double r2 = x * x + y * y;
        for (int d = 0; d < 4; ++d) {
          double ref = 0;
          if (r2 < R * R) {
            // Exit along the line: solve |p + t e| = R for t >= 0 in lab units.
            const double along = d < 2 ? x : y, across = d < 2 ? y : x, sgn = (d % 2) ? 1 : -1;
            const double t = std::sqrt(R * R - across * across) - sgn * along;
            ref = std::min(1.0, t / g.h);
          }
          ++checked;
          near_wall += ref > 0 && ref < 1;
          // Lab-frame input round-off eps R, divided by h, amplified near tangents.
          REQUIRE(std::fabs(h.dist[f](i, j, k, d) - ref) <= 1e-10);
        }
      }
    }
    REQUIRE(checked > 1000);
    REQUIRE(near_wall > 50);
  }
}

TEST_CASE("ghost cells outside the box are closed and boundary faces shut", "[geometry][unit]") {
  Scene s = make_scene(drum_spec(2, 16, 1.0, 0, 0.3, 0.71));
  HostGeometry h = to_host(s.cg, 2);
  const Grid& g = s.grid;
  for (int j = 0; j < g.extent(1); ++j)
    for (int i = 0; i < g.extent(0); ++i) {
      const bool ghost = !g.cells().contains(i, j, 0);
      if (ghost) REQUIRE(h.kappa(i, j, 0) == 0.0);
      if (h.kappa(i, j, 0) == 0.0) {
        REQUIRE(h.ap[0](i, j, 0) == 0.0);
        REQUIRE(h.ap[0](i + 1, j, 0) == 0.0);
        REQUIRE(h.wall[0](i, j, 0) == 0.0);
      }
    }
}

TEST_CASE("a closed sliver cell turns its shared face into wall", "[geometry][unit]") {
  // shift_x = 1e-9: the drum pokes 1e-9 h into the last column, a sliver of
  // area ~ (4/3) sqrt(2 R/h) (1e-9)^1.5 h^2 ~ 2e-13 h^2 < kappa_min, while the
  // face it shares with its neighbour is open over 2 sqrt(2 (R/h) 1e-9) ~ 2.5e-4 h.
  Scene s = make_scene(drum_spec(2, 16, 1.0, 0, 1e-9, 0));
  HostGeometry h = to_host(s.cg, 2);
  const Grid& g = s.grid;
  const int I = g.ng[0] + 16, J = g.ng[1] + 8;  // last column, at the drum's height
  const geom::DrumMetric& m = s.cg.metric;
  REQUIRE(geom::rect_area(m.R, m.X(16), m.X(17), m.Y(8), m.Y(9)) > 0);
  REQUIRE(h.kappa(I, J, 0) == 0.0);
  REQUIRE(m.raw_aperture(0, 16, 8) > 1e-4);
  REQUIRE(h.ap[0](I, J, 0) == 0.0);
  // The open neighbour's wall now includes that face: closure still holds.
  REQUIRE(h.wall[0](I - 1, J, 0) > 1e-4);
  REQUIRE(worst_closure(g, h, 0) <= 1e-13);
  REQUIRE(std::fabs(s.cg.open_volume - M_PI) <= 1e-12 * M_PI);
}

TEST_CASE("open-cell counts agree with the POISSON.md cut-cell table", "[geometry][unit]") {
  // POISSON.md §9 (R = 0.5, N across, kappa > 1e-12 open): an independent
  // generator of the same exact geometry.
  REQUIRE(make_scene(drum_spec(2, 256, 0.5)).cg.open_cells == 51940);
  REQUIRE(make_scene(drum_spec(2, 512, 0.5)).cg.open_cells == 206880);
  REQUIRE(make_scene(drum_spec(3, 64, 0.5, 1.0)).cg.open_cells == 106624);
}
