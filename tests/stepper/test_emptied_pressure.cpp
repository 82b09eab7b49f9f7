// The p^n of cells the VoF step emptied (kernels/momentum/emptied_pressure.cpp,
// solver.emptied_pressure): the kernel alone on hand-made alpha pairs (which
// cells it touches, and the value it leaves, per mode), and the stepper on the
// stability corner that blew up (ratio 1e4, Fr 3, fill 0.05: air at 435 m/s
// with the stale p^n kept; tests/stability/README.md).
#include <catch2/catch.hpp>
#include <mpi.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/scene/scene.hpp"
#include "core/stepper/stepper.hpp"
#include "kernels/momentum/emptied_point.hpp"

using namespace drum;

namespace {

// One 2D block of 4 x 2 cells; cell m = i + 4 j of the interior holds the
// case m of the table in the test.
struct Cells {
  Grid g = make_global_grid(2, {{4, 2, 1}}, 0.01, {{0, 0, 0}});
  ScalarField a0 = make_cell_field(g, "test::alpha_old"), a1 = make_cell_field(g, "test::alpha_new"),
              phi = make_cell_field(g, "test::phi"), p = make_cell_field(g, "test::p");
};

std::vector<Real> run_kernel(momentum::EmptiedMode mode, const Real old_a[8], const Real new_a[8], long& emptied,
                             Real phi_air, Real air_gauge = 0) {
  Cells c;
  auto a0 = Kokkos::create_mirror_view(c.a0), a1 = Kokkos::create_mirror_view(c.a1);
  auto ph = Kokkos::create_mirror_view(c.phi), p = Kokkos::create_mirror_view(c.p);
  const int ng = c.g.ng[0];
  for (int m = 0; m < 8; ++m) {
    const int i = ng + m % 4, j = ng + m / 4;
    a0(i, j, 0) = old_a[m];
    a1(i, j, 0) = new_a[m];
    ph(i, j, 0) = -9.81 * 0.01 * m;
    p(i, j, 0) = 100 + 10 * m;
  }
  Kokkos::deep_copy(c.a0, a0);
  Kokkos::deep_copy(c.a1, a1);
  Kokkos::deep_copy(c.phi, ph);
  Kokkos::deep_copy(c.p, p);
  momentum::EmptiedInputs in;
  in.alpha_old = c.a0;
  in.alpha_new = c.a1;
  in.phi = c.phi;
  in.mode = mode;
  in.rho_air = 1.2;
  in.phi_air = phi_air;
  in.air_gauge = air_gauge;
  emptied = momentum::relax_emptied_pressure(c.g, in, c.p);
  const auto out = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), c.p);
  std::vector<Real> v;
  for (int m = 0; m < 8; ++m) v.push_back(out(ng + m % 4, ng + m / 4, 0));
  return v;
}

Scene corner(const char* mode) {
  // F-HHHLLL of tests/stability at 24 cells: eta_max 1.5e5, rho_gp / rho_air
  // 1e4, Fr = Omega^2 R / g = 3, fill 0.05, d_p 0.1 mm, R 5 cm, impulsive start.
  const std::vector<SceneOverride> o = {{"grid.dim", "2"},           {"grid.cells", "24"},
                                        {"drum.radius", "0.05"},     {"drum.omega", "24.2611"},
                                        {"drum.fill", "0.05"},       {"material.eta_max", "150000"},
                                        {"material.d_p", "0.0001"},  {"air.rho", "0.1476"},
                                        {"time.end", "1"},           {"solver.emptied_pressure", mode}};
  return load_scene("santos", o, scene_search_dirs(DRUM_SCENE_DIR));
}

}  // namespace

TEST_CASE("emptied pressure: the kernel touches only cells that held grains and lost some", "[stepper][unit]") {
  // m: 0 bulk (1 -> 1), 1 emptied (0.3 -> 0), 2 partly emptied (0.8 -> 0.5),
  // 3 filling (0 -> 0.2), 4 air round-off (1e-17 -> 1e-18), 5 emptied to
  // round-off (0.01 -> 1e-19), 6 just above the air threshold (2e-6 ->
  // 1.5e-6), 7 bulk losing round-off (1 -> 1 - 2e-16).
  const Real old_a[8] = {1, 0.3, 0.8, 0, 1e-17, 0.01, 2e-6, 1};
  const Real new_a[8] = {1, 0, 0.5, 0.2, 1e-18, 1e-19, 1.5e-6, 1 - 2e-16};
  const Real phi_air = -0.02;
  long n = 0;
  std::vector<Real> p0;
  for (int m = 0; m < 8; ++m) p0.push_back(100 + 10 * m);
  const auto p_air = [&](int m) { return 1.2 * (-9.81 * 0.01 * m - phi_air); };

  const auto reset = run_kernel(momentum::EmptiedMode::reset, old_a, new_a, n, phi_air);
  CHECK(n == 2);
  for (int m : {0, 2, 3, 4, 6, 7}) CHECK(reset[m] == p0[m]);  // bit for bit
  CHECK(reset[1] == 0);
  CHECK(reset[5] == 0);

  const auto air = run_kernel(momentum::EmptiedMode::air, old_a, new_a, n, phi_air);
  CHECK(n == 2);
  for (int m : {0, 2, 3, 4, 6, 7}) CHECK(air[m] == p0[m]);
  CHECK(air[1] == Approx(p_air(1)).epsilon(1e-14));
  CHECK(air[5] == Approx(p_air(5)).epsilon(1e-14));

  const auto scale = run_kernel(momentum::EmptiedMode::scale, old_a, new_a, n, phi_air);
  CHECK(n == 2);
  for (int m : {0, 3, 4}) CHECK(scale[m] == p0[m]);
  CHECK(scale[1] == Approx(p_air(1)).epsilon(1e-14));
  CHECK(scale[2] == Approx(p_air(2) + (p0[2] - p_air(2)) * 0.625).epsilon(1e-14));
  CHECK(scale[6] == Approx(p_air(6) + (p0[6] - p_air(6)) * 0.75).epsilon(1e-14));
  CHECK(std::fabs(scale[7] - p0[7]) <= 1e-12 * p0[7]);  // round-off loss, round-off change
}

TEST_CASE("emptied pressure: blend is continuous in both alphas and exact at its limits", "[stepper][unit]") {
  // The cases of the threshold test above; p_air = rho_air Phi + C.
  const Real old_a[8] = {1, 0.3, 0.8, 0, 1e-17, 0.01, 2e-6, 1};
  const Real new_a[8] = {1, 0, 0.5, 0.2, 1e-18, 1e-19, 1.5e-6, 1 - 2e-16};
  const Real C = -3.5, a_w = 1e-6, a_e = 0.1;
  long n = 0;
  const auto p0 = [](int m) { return Real(100 + 10 * m); };
  const auto p_air = [&](int m) { return 1.2 * (-9.81 * 0.01 * m) + C; };
  const auto b = run_kernel(momentum::EmptiedMode::blend, old_a, new_a, n, 0, C);
  CHECK(n == 2);  // 1 and 5 crossed a_w (a statistic only)
  // alpha did not fall (0, 3) or ends above a_e (2, 7): p^n bit for bit.
  for (int m : {0, 2, 3, 7}) CHECK(b[m] == p0(m));
  CHECK(b[1] == Approx(p_air(1)).epsilon(1e-14));  // emptied completely
  CHECK(std::fabs(b[5] - p_air(5)) <= 1e-15 * p0(5));  // to 1e-19: the loss 1 - 1e-17
  // Air round-off (1e-17 -> 1e-18) moves by at most 1e-11 of its excess.
  CHECK(std::fabs(b[4] - p0(4)) <= 1e-11 * std::fabs(p0(4) - p_air(4)));
  // 2e-6 -> 1.5e-6: lost a quarter, g = 1 - 1.5e-5.
  const Real l6 = 0.25 * (1 - 1.5e-6 / a_e);
  CHECK(b[6] == Approx(p0(6) - l6 * (p0(6) - p_air(6))).epsilon(1e-13));

  // Continuity: every alpha perturbed by delta moves p by at most
  // (1/a_w + 1/a_e) delta |p^n - p_air| (the Lipschitz bound of the loss),
  // and by round-off where alpha is of order one; the former thresholds
  // (alpha^n or alpha^{n+1} at a_w = 1e-6) included.
  const Real o2[8] = {0.3, 0.3, 1e-6, 1e-6 + 1e-14, 2e-6, 0.9, 0.02, 0.5};
  const Real n2[8] = {0.05, 0.1, 1e-6 - 1e-14, 0, 1e-6, 0.0999999999999999, 0.01, 0.5};
  const Real delta = 1e-14;
  Real o3[8], n3[8];
  for (int m = 0; m < 8; ++m) {
    o3[m] = o2[m] + (m % 2 ? delta : -delta);
    n3[m] = n2[m] + delta;
  }
  const auto q2 = run_kernel(momentum::EmptiedMode::blend, o2, n2, n, 0, C);
  const auto q3 = run_kernel(momentum::EmptiedMode::blend, o3, n3, n, 0, C);
  for (int m = 0; m < 8; ++m) {
    INFO("case " << m << ": " << q2[m] << " vs " << q3[m]);
    const Real excess = std::fabs(p0(m) - p_air(m));
    CHECK(std::fabs(q3[m] - q2[m]) <= 2 * (1 / a_w + 1 / a_e) * delta * excess + 1e-13 * p0(m));
    if (o2[m] > 1e-3) CHECK(std::fabs(q3[m] - q2[m]) <= 1e-12 * p0(m));
  }
  CHECK(q2[7] == p0(7));  // unchanged alpha, bit for bit
}

TEST_CASE("emptied pressure: blend's air gauge is p^n's own, from continuous weights", "[stepper][unit]") {
  // Cells 0-3 air (alpha 0, 1e-17, 0, 5e-7: weight 1/2) with p = rho_air Phi
  // + C, cells 4-7 granular p; the gauge is C, whatever the bed holds, and
  // a constant added to p moves it by that constant.
  Cells c;
  auto a = Kokkos::create_mirror_view(c.a0), ph = Kokkos::create_mirror_view(c.phi);
  auto p = Kokkos::create_mirror_view(c.p);
  const int ng = c.g.ng[0];
  const Real alpha[8] = {0, 1e-17, 0, 5e-7, 1, 0.5, 1e-6, 0.99};
  const Real rho_air = 1.2, C = 7.25;
  for (int m = 0; m < 8; ++m) {
    const int i = ng + m % 4, j = ng + m / 4;
    a(i, j, 0) = alpha[m];
    ph(i, j, 0) = -9.81 * 0.01 * m;
    p(i, j, 0) = m < 4 ? rho_air * ph(i, j, 0) + C : 300 + 40 * m;
  }
  // The stepper sums these terms with repro::sums; the host sum of 8 cells
  // checks the weights and the gauge.
  for (const Real shift : {0.0, 123.0}) {
    Real sums[2] = {0, 0};
    for (int m = 0; m < 8; ++m) {
      Real t[2];
      const int i = ng + m % 4, j = ng + m / 4;
      momentum::air_gauge_terms(a(i, j, 0), 1, p(i, j, 0) + shift, ph(i, j, 0), rho_air, 1e-6, t);
      sums[0] += t[0];
      sums[1] += t[1];
    }
    CHECK(sums[0] == Approx(3.5 - 1e-11).epsilon(1e-14));
    CHECK(sums[1] / sums[0] == Approx(C + shift).epsilon(1e-14));
  }
}

TEST_CASE("emptied pressure: bad mode names are refused", "[stepper][unit]") {
  CHECK(emptied_mode("keep") == momentum::EmptiedMode::keep);
  CHECK(emptied_mode("air") == momentum::EmptiedMode::air);
  CHECK(emptied_mode("blend") == momentum::EmptiedMode::blend);
  CHECK_THROWS_WITH(emptied_mode("zero"), Catch::Contains("solver.emptied_pressure = 'zero'"));
  CHECK_THROWS_WITH(corner("zero"), Catch::Contains("must be keep, reset, air, scale or blend"));
}

static void check_corner(const char* mode) {
  const Scene sc = corner(mode);
  DrumSetup s = make_drum_setup(sc, MPI_COMM_WORLD);
  Stepper st(s, sc);
  const Real quarter = 0.5 * M_PI / sc.drum.omega;
  Real umax = 0;
  long emptied = 0, nonfinite = 0;
  int steps = 0;
  while (s.state.t < quarter && steps < 400) {
    const StepStats o = st.step();
    umax = std::max(umax, o.max_u);
    emptied += o.emptied;
    nonfinite += o.nonfinite;
    ++steps;
  }
  INFO(steps << " steps to t = " << s.state.t << " s, max |u| " << umax << " m/s, " << emptied << " emptied cells");
  CHECK(nonfinite == 0);
  CHECK(s.state.t >= quarter);
  CHECK(emptied > 0);  // the case exercises the kernel
  CHECK(umax < 60);
}

TEST_CASE("emptied pressure: the blown-up stability corner keeps its air below 60 m/s", "[stepper][verification]") {
  // With the stale p^n kept (solver.emptied_pressure = keep) this run stops
  // with status 3 at step 80: air at 428 m/s, above the run's limit
  // 100 (Omega R + sqrt(g R)) = 191 m/s. Reset, the worst air speed of the
  // quarter revolution was 24 m/s (13 x sqrt((Omega R)^2 + 4 g R) = 1.85
  // m/s); the bound 60 m/s leaves 2.5 x that and is 7 x below the old burst.
  // blend (no threshold) must do as well.
  for (const char* mode : {"reset", "blend"}) {
    INFO("solver.emptied_pressure = " << mode);
    check_corner(mode);
  }
}
