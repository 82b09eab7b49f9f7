// The drum figures do not depend on the decomposition: the same synthetic
// state on this communicator's blocks and on one block (MPI_COMM_SELF)
// gives the same figures to round-off (partial column sums are added in a
// different order: 1e-12 relative).
#include <catch2/catch.hpp>
#include <mpi.h>

#include <cmath>

#include "core/diagnostics/drum_diagnostics.hpp"
#include "core/initial_state.hpp"
#include "tests/diagnostics/diagnostics_test_util.hpp"

using namespace drum;
using namespace drum::test;

namespace {

DrumFigures figures_on(MPI_Comm comm, int dim) {
  const Scene sc = diag_scene(dim, dim == 3 ? 32 : 64, 1.45, 0.314, 0.0975);
  DrumSetup s = make_drum_setup(sc, comm);
  const Real R = s.shape.radius, d = fill_level(R, 0.314), th = 28 * M_PI / 180;
  const Real cx = s.shape.cx, cy = s.shape.cy, W = sc.drum.omega;
  const auto bed = plane_bed(s.shape, 28, -d * std::sin(th), d * std::cos(th));
  // A gently curved bed plus a blob: every figure is non-trivial.
  set_alpha(s, [&](Real x0, Real x1, Real y0, Real y1, Real z) {
    const Real blob = std::hypot(0.5 * (x0 + x1) - cx - 0.1 * R, 0.5 * (y0 + y1) - cy - 0.5 * R) < 0.1 * R;
    return std::max(bed(x0, x1, y0, y1, z) * (1 - 0.02 * std::sin(40 * z)), blob);
  });
  set_velocity(s, [=](Real x, Real y, Real z, int c) {
    const Real zeta = -(-(x - cx) * std::sin(th) + (y - cy) * std::cos(th) - d);
    const Real U = 0.4 * std::exp(-std::max(zeta, 0.0) / 0.01) * (1 + z);
    return c == 0 ? -W * (y - cy) - U * std::cos(th) : (c == 1 ? W * (x - cx) - U * std::sin(th) : 0.0);
  });
  return DrumDiagnostics(s, sc).compute(s.state, 0);
}

void check_same(const DrumFigures& a, const DrumFigures& b) {
  auto same = [](Real x, Real y) { return (std::isnan(x) && std::isnan(y)) || std::fabs(x - y) <= 1e-12 * (1 + std::fabs(y)); };
  CHECK(same(a.angle_deg, b.angle_deg));
  CHECK(same(a.s_shape, b.s_shape));
  CHECK(same(a.flowing_layer_depth, b.flowing_layer_depth));
  CHECK(same(a.flowing_layer_depth_rel, b.flowing_layer_depth_rel));
  CHECK(same(a.surface_velocity_max, b.surface_velocity_max));
  CHECK(same(a.airborne_fraction, b.airborne_fraction));
  CHECK(same(a.wall_coverage, b.wall_coverage));
  CHECK(same(a.kinetic_energy, b.kinetic_energy));
  CHECK(same(a.granular_mass, b.granular_mass));
  CHECK(same(a.angle_endwall_deg, b.angle_endwall_deg));
  CHECK(same(a.endwall_velocity_ratio, b.endwall_velocity_ratio));
  REQUIRE(a.depth_profile.size() == b.depth_profile.size());
  for (size_t k = 0; k < a.depth_profile.size(); ++k) CHECK(same(a.depth_profile[k].u_total, b.depth_profile[k].u_total));
}

}  // namespace

TEST_CASE("diagnostics: the same figures on 1 and N ranks", "[diagnostics][mpi]") {
  for (int dim : {2, 3}) {
    INFO("dim " << dim);
    const DrumFigures all = figures_on(MPI_COMM_WORLD, dim);
    const DrumFigures one = figures_on(MPI_COMM_SELF, dim);
    CHECK(all.surface.valid);
    CHECK(all.airborne_fraction > 0);
    CHECK(all.flowing_layer_depth > 0);
    check_same(all, one);
  }
}
