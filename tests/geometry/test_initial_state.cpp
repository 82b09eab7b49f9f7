// Flat bed at rest: fill level, discrete fill and the species split.
#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>

#include "core/initial_state.hpp"
#include "tests/geometry/geometry_test_util.hpp"

using namespace drum;
using namespace drum::test;

TEST_CASE("fill level solves A(d) / (pi R^2) = f to machine precision", "[geometry][unit]") {
  // POISSON.md §3: the fill line of R = 0.5, f = 0.314 (found there by bisection).
  REQUIRE(fill_level(0.5, 0.314) == Approx(-0.148287493809811).epsilon(1e-14));
  for (double f : {1e-6, 0.05, 0.1881, 0.314, 0.5, 0.9, 1 - 1e-6}) {
    const double R = 0.0975, d = fill_level(R, f);
    REQUIRE(std::fabs(geom::disc_area_below(R, d) / (M_PI * R * R) - f) <= 4e-16);
  }
  // F(t) is evaluated to ~eps and dF/dt = 2/pi at t = 0: t is fixed to ~eps pi/2.
  REQUIRE(std::fabs(fill_level(1.0, 0.5)) <= 4e-16);
  REQUIRE(fill_level(2.0, 0.0) == -2.0);
  REQUIRE(fill_level(2.0, 1.0) == 2.0);
  REQUIRE_THROWS_AS(fill_level(1.0, 1.5), std::invalid_argument);
  REQUIRE_THROWS_AS(fill_level(1.0, -0.1), std::invalid_argument);
  REQUIRE_THROWS_AS(fill_level(0.0, 0.5), std::invalid_argument);
}

namespace {

struct BedSums {
  double fill = 0, left = 0;  // sum alpha kappa h^d, sum c alpha kappa h^d
  double alpha_min = 1, alpha_max = 0, c_min = 1, c_max = 0;
  int bad_closed = 0, nonzero_rest = 0;
};

BedSums bed_sums(const DrumGridSpec& spec, double fill) {
  DrumShape shape;
  Grid g = make_drum_grid(spec, &shape);
  Decomposition dec(MPI_COMM_SELF, g);
  CutCellGeometry cg = build_drum_geometry(dec, shape);
  State s = make_state(g, true);
  Kokkos::deep_copy(s.p, 5.0);  // must be reset
  init_flat_bed(dec, cg, shape, fill, s);
  auto alpha = to_host(s.alpha), c = to_host(s.c), kappa = to_host(cg.kappa), p = to_host(s.p);
  BedSums b;
  for (int k = 0; k < g.extent(2); ++k)
    for (int j = 0; j < g.extent(1); ++j)
      for (int i = 0; i < g.extent(0); ++i) {
        const double a = alpha(i, j, k), kap = kappa(i, j, k);
        b.nonzero_rest += p(i, j, k) != 0;
        if (kap == 0) {
          b.bad_closed += a != 0 || c(i, j, k) != 0;
          continue;
        }
        b.alpha_min = std::min(b.alpha_min, a);
        b.alpha_max = std::max(b.alpha_max, a);
        b.c_min = std::min(b.c_min, c(i, j, k));
        b.c_max = std::max(b.c_max, c(i, j, k));
        if (!g.cells().contains(i, j, k)) continue;
        b.fill += a * kap * g.cell_volume();
        b.left += c(i, j, k) * a * kap * g.cell_volume();
      }
  for (int f = 0; f < g.dim; ++f) {
    auto u = to_host(s.u[f]);
    for (size_t n = 0; n < u.size(); ++n) b.nonzero_rest += u.data()[n] != 0;
  }
  const double section = M_PI * spec.radius * spec.radius * (spec.dim == 3 ? shape.z_end : 1.0);
  b.fill /= section;
  b.left /= section;
  return b;
}

}  // namespace

TEST_CASE("flat bed: discrete fill equals f to 1e-10, species split at x = 0 exact", "[geometry][unit]") {
  for (int dim : {2, 3}) {
    for (int shifted = 0; shifted < 2; ++shifted) {
      for (double f : {0.05, 0.1881, 0.314, 0.5, 0.9}) {
        CAPTURE(dim, shifted, f);
        const int N = dim == 2 ? 64 : 33;
        const BedSums b = bed_sums(drum_spec(dim, N, 0.0975, 0.1, shifted ? 0.3 : 0, shifted ? 0.71 : 0), f);
        REQUIRE(std::fabs(b.fill - f) <= 1e-10);
        // The bed is symmetric about x = 0, so its x < 0 part is exactly f / 2
        // (on the shifted grid x = 0 is not a grid line: the split cuts cells).
        REQUIRE(std::fabs(b.left - 0.5 * f) <= 1e-10);
        REQUIRE(b.alpha_min >= 0.0);
        REQUIRE(b.alpha_max <= 1.0);
        REQUIRE(b.alpha_min == 0.0);  // both phases present
        REQUIRE(b.alpha_max == 1.0);
        REQUIRE(b.c_min == 0.0);
        REQUIRE(b.c_max == 1.0);
        REQUIRE(b.bad_closed == 0);
        REQUIRE(b.nonzero_rest == 0);
      }
    }
  }
}

TEST_CASE("flat bed: alpha is the exact area fraction in a cut cell", "[geometry][unit]") {
  // One cut cell checked against an independent area: the bed surface at
  // d = 0 (f = 1/2) cuts the lower-left wall cells only by the drum, so
  // alpha = 1 below the axis and 0 above on a centred even grid.
  DrumShape shape;
  Grid g = make_drum_grid(drum_spec(2, 16, 1.0), &shape);
  CutCellGeometry cg = build_drum_geometry(g, shape);
  State s = make_state(g, false);
  init_flat_bed(g, cg, shape, 0.5, s);
  auto alpha = to_host(s.alpha), kappa = to_host(cg.kappa);
  for (int j = g.ng[1]; j < g.ng[1] + 16; ++j)
    for (int i = g.ng[0]; i < g.ng[0] + 16; ++i) {
      if (kappa(i, j, 0) == 0) continue;
      const bool below = j < g.ng[1] + 8;
      // |d| is within round-off of 0, a grid line: alpha 1 or 0 up to 1e-15.
      REQUIRE(alpha(i, j, 0) == Approx(below ? 1.0 : 0.0).margin(1e-14));
    }
}
