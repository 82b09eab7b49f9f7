// How far a 1e-13 relative perturbation of the face velocities moves alpha
// through the cut cells (48-cell drum, rigid rotation, inclined bed): the
// stepper's velocities differ by the solvers' summation order (~1e-12)
// between rank counts, so this bounds how far 1 and N ranks can drift apart
// (run_outputs asks 1e-9 after 0.3 s). Session 7 measured 5.2e-8 on the
// open polygon path against 1.6e-13 on the rectangle: an ELVIRA sign flip
// decided by the round-off of "full" cells (tests/vof/test_sensitivity_trace.cpp,
// docs/vof.md "Small cut cells", rank agreement). A few seconds.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/geometry/cut_cell_geometry.hpp"
#include "core/vof/advect_vof.hpp"
#include "core/vof/vof_setup.hpp"
#include "tests/vof/vof_test_drum.hpp"

using namespace drum;
using namespace drum::vof;

namespace {
std::vector<double> run_noise(int mode, double eps, int steps) {
  const test::TestDrum d = test::test_drum(48);
  const DrumShape& shape = d.shape;
  Decomposition dec(MPI_COMM_SELF, d.global);
  const Grid& g = dec.local_grid();
  const CutCellGeometry geo = build_drum_geometry(g, shape);
  ScalarField alpha = make_cell_field(g, "alpha");
  init_fraction(g, alpha, [](Real x, Real y, Real) { return y + 0.3 * x + 0.02; });
  FaceField u(g, "u");
  drum_rotation_velocity(g, geo, shape, 2.0, u);
  for (int a = 0; a < 2; ++a) {
    auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), u[a]);
    for (int j = 0; j < (int)h.extent(1); ++j)
      for (int i = 0; i < (int)h.extent(0); ++i) h(i, j, 0) *= 1 + eps * std::sin(7.1 * i + 3.3 * j + a);
    Kokkos::deep_copy(u[a], h);
  }
  dec.exchange(u);
  VofOptions opt;
  opt.wall_fit = mode == 2;
  VofAdvector vof = mode == 0 ? VofAdvector(dec, geo.kappa, geo.aperture) : VofAdvector(dec, geo, opt);
  vof.fill_ghosts(alpha);
  const Real dt = 0.8 * g.h / (2.0 * shape.radius);
  for (int s = 0; s < steps; ++s) vof.advect(alpha, ScalarField(), u, dt);
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), alpha);
  return std::vector<double>(h.data(), h.data() + h.size());
}

double max_diff(int mode, int steps) {
  const auto a = run_noise(mode, 0, steps), b = run_noise(mode, 1e-13, steps);
  double d = 0;
  for (size_t n = 0; n < a.size(); ++n) d = std::max(d, std::fabs(a[n] - b[n]));
  return d;
}
}  // namespace

// Measured: rectangle 1.6e-13, open polygon 1.6e-13 (5.2e-8 before the tie
// margins of normal_point.hpp) after 80 steps.
TEST_CASE("cut-cell VoF sensitivity to a 1e-13 velocity perturbation", "[vof][unit][vof_sensitivity]") {
  for (int mode = 0; mode < 2; ++mode) {
    const double d = max_diff(mode, 80);
    WARN((mode == 0 ? "rectangle" : "open polygon") << ", 80 steps: max |d alpha| " << d);
    CHECK(d < 1e-11);
  }
}

// The fitted normals (VofOptions::wall_fit, not the default): Gauss-Newton's
// stopping tests and the direction scan switch (9.6e-3 after 80 steps).
TEST_CASE("cut-cell VoF sensitivity, fitted normals", "[.][vof_sensitivity_fit]") {
  for (int steps : {20, 80}) WARN("open polygon, fitted normals, " << steps << " steps: max |d alpha| " << max_diff(2, steps));
}
