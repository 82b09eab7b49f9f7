// Spin-up of a drum full of one Newtonian fluid (CASES.md "spin-up"): at
// t = 0 the fluid is at rest and the wall r = R starts rotating at Omega.
// The flow stays azimuthal, u = u_theta(r, t) e_theta, with
//
//   du_theta/dt = nu (u_rr + u_r / r - u / r^2),  u(R, t) = Omega R,  u(r, 0) = 0.
//
// u = Omega r + v with v(R) = 0 and v(r, 0) = -Omega r; v in the Bessel modes
// J1(l_n r / R), J1(l_n) = 0, with the norm int_0^R J1^2 r dr = R^2 J0(l_n)^2 / 2
// and int_0^R r^2 J1(l_n r/R) dr = -R^3 J0(l_n) / l_n (J2(l_n) = -J0(l_n)):
//
//   u_theta(r, t) = Omega r + 2 Omega R sum_n J1(l_n r/R) / (l_n J0(l_n)) exp(-l_n^2 nu t / R^2).
//
// (The centripetal term u_theta^2 / r is balanced by a radial pressure
// gradient, so the series holds at any Reynolds number while the flow stays
// axisymmetric.) Host-only (std::cyl_bessel_j): tabulate on the host, copy
// to the device. Reference: e.g. Greenspan, The Theory of Rotating Fluids, 1968.
#pragma once

#include <cmath>
#include <stdexcept>
#include <vector>

namespace drum::spin_up {

// The first m positive zeros of J1, by Newton from McMahon's asymptotic
// guess (J1' = J0 - J1 / x); converged to a few ulp.
inline std::vector<double> bessel_j1_zeros(int m) {
  const double pi = 3.14159265358979323846;
  std::vector<double> z;
  z.reserve(m);
  for (int n = 1; n <= m; ++n) {
    const double b = (n + 0.25) * pi;
    double x = b - 3.0 / (8.0 * b);  // McMahon: error < 1e-3 already at n = 1
    for (int it = 0; it < 50; ++it) {
      const double j1 = std::cyl_bessel_j(1.0, x);
      const double dj1 = std::cyl_bessel_j(0.0, x) - j1 / x;
      const double dx = j1 / dj1;
      x -= dx;
      if (std::fabs(dx) < 1e-15 * x) break;
    }
    z.push_back(x);
  }
  return z;
}

// The series with its zeros and coefficients 2 / (l_n J0(l_n)) precomputed.
class SpinUpSolution {
 public:
  SpinUpSolution(double radius, double omega, double nu, int terms = 200)
      : R_(radius), omega_(omega), nu_(nu), l_(bessel_j1_zeros(terms)) {
    if (!(radius > 0) || !(nu > 0) || terms < 1)
      throw std::invalid_argument("SpinUpSolution: need radius > 0, nu > 0 and terms >= 1");
    for (double l : l_) a_.push_back(2.0 / (l * std::cyl_bessel_j(0.0, l)));
  }

  // u_theta at radius r in [0, R] and time t >= 0. Terms whose decay factor
  // is below 1e-18 are dropped (they cannot change a double).
  double u_theta(double r, double t) const {
    const double s = r / R_;
    double v = 0;
    for (size_t n = 0; n < l_.size(); ++n) {
      const double decay = std::exp(-l_[n] * l_[n] * nu_ * t / (R_ * R_));
      if (t > 0 && decay < 1e-18) break;
      v += a_[n] * std::cyl_bessel_j(1.0, l_[n] * s) * decay;
    }
    return omega_ * r + omega_ * R_ * v;
  }
  // Cartesian components about the axis: (u_x, u_y) = u_theta (-y, x) / r.
  double u_x(double x, double y, double t) const { return comp(x, y, t, -y); }
  double u_y(double x, double y, double t) const { return comp(x, y, t, x); }

  double spin_up_time() const { return R_ * R_ / nu_; }  // R^2 / nu
  const std::vector<double>& zeros() const { return l_; }

 private:
  double R_, omega_, nu_;
  std::vector<double> l_, a_;

  double comp(double x, double y, double t, double along) const {
    const double r = std::hypot(x, y);
    return r > 0 ? u_theta(r, t) * along / r : 0.0;
  }
};

}  // namespace drum::spin_up
