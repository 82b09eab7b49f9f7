// The Fourier–Bessel spin-up series (core/converge/spin_up_exact.hpp): the
// zeros of J1, the initial condition (rest), the wall condition, the late
// rigid rotation, and the PDE itself checked by finite differences.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/converge/spin_up_exact.hpp"

using drum::spin_up::SpinUpSolution;

TEST_CASE("spin-up exact: zeros of J1", "[spin-up][unit]") {
  const auto z = drum::spin_up::bessel_j1_zeros(100);
  REQUIRE(z.size() == 100);
  // Tabulated values (Abramowitz & Stegun table 9.5) to 1e-12.
  CHECK(z[0] == Approx(3.8317059702075123).epsilon(1e-14));
  CHECK(z[1] == Approx(7.0155866698156187).epsilon(1e-14));
  CHECK(z[2] == Approx(10.173468135062722).epsilon(1e-14));
  for (size_t n = 0; n < z.size(); ++n) {
    // A root to a few ulp of x: |J1| <= few ulp(x) |J1'(x)|, |J1'| <= 1.
    CHECK(std::fabs(std::cyl_bessel_j(1.0, z[n])) < 1e-15 * z[n]);
    if (n > 0) {  // consecutive zeros about pi apart: none skipped, none repeated
      CHECK(z[n] - z[n - 1] > 3.0);
      CHECK(z[n] - z[n - 1] < 3.3);
    }
  }
}

TEST_CASE("spin-up exact: rest at t = 0+, wall speed, rigid rotation late", "[spin-up][unit]") {
  const double R = 0.1, omega = 2.0, nu = 0.01;
  const SpinUpSolution s(R, omega, nu, 2000);
  const double T = s.spin_up_time();
  // At t = 1e-4 R^2/nu the boundary layer is sqrt(nu t) = 0.01 R thick: the
  // fluid at r <= 0.8 R is still at rest (true value < 1e-40); the series
  // with its 2000 terms (last decay exp(-l^2 1e-4) ~ 1e-17) must show it.
  for (double r : {0.0, 0.1 * R, 0.5 * R, 0.8 * R}) CHECK(std::fabs(s.u_theta(r, 1e-4 * T)) < 1e-12 * omega * R);
  // Wall value at every time: every mode vanishes at r = R.
  for (double t : {1e-4 * T, 0.01 * T, 0.1 * T, 1.0 * T}) CHECK(s.u_theta(R, t) == Approx(omega * R).epsilon(1e-13));
  // At t = 0.1 R^2/nu (the converge time) the profile is far from both.
  const double mid = s.u_theta(0.5 * R, 0.1 * T) / (omega * 0.5 * R);
  CHECK(mid > 0.2);
  CHECK(mid < 0.8);
  // Late: the slowest mode exp(-l1^2 t nu/R^2) = 4e-7 at t = R^2/nu, so u = Omega r to that.
  for (double r : {0.25 * R, 0.5 * R, 0.9 * R})
    CHECK(std::fabs(s.u_theta(r, T) - omega * r) < 1e-6 * omega * R);
  // Monotone spin-up at every radius.
  for (double r : {0.3 * R, 0.7 * R}) CHECK(s.u_theta(r, 0.05 * T) < s.u_theta(r, 0.1 * T));
}

TEST_CASE("spin-up exact: satisfies the azimuthal diffusion equation", "[spin-up][unit]") {
  const double R = 1.0, omega = 1.0, nu = 1.0;
  const SpinUpSolution s(R, omega, nu, 200);
  const double t = 0.05, dr = 1e-3, dt = 1e-5;
  // Central differences: truncation O(dr^2, dt^2) ~ 1e-6 of the terms (~1).
  for (double r : {0.2, 0.5, 0.8}) {
    const double u = s.u_theta(r, t);
    const double ut = (s.u_theta(r, t + dt) - s.u_theta(r, t - dt)) / (2 * dt);
    const double ur = (s.u_theta(r + dr, t) - s.u_theta(r - dr, t)) / (2 * dr);
    const double urr = (s.u_theta(r + dr, t) - 2 * u + s.u_theta(r - dr, t)) / (dr * dr);
    const double rhs = nu * (urr + ur / r - u / (r * r));
    INFO("r " << r << " u_t " << ut << " nu L u " << rhs);
    CHECK(std::fabs(ut - rhs) < 1e-4 * std::fabs(ut));
    CHECK(std::fabs(ut) > 0.1);  // the check is not vacuous
  }
  // Cartesian components: (u_x, u_y) = u_theta (-y, x)/r.
  const double x = 0.3, y = -0.4, r = 0.5;
  CHECK(s.u_x(x, y, t) == Approx(-s.u_theta(r, t) * y / r).epsilon(1e-14));
  CHECK(s.u_y(x, y, t) == Approx(s.u_theta(r, t) * x / r).epsilon(1e-14));
}
