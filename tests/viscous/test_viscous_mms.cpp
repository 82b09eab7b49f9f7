// Second-order convergence of the implicit viscous solve against a
// manufactured solution in the disc with the rotating no-slip wall: the
// error is measured on every unknown face, the cut-cell ones included (the
// "numerical slip well below h/2" claim of DESIGN.md).
//
//   u = Omega x r + (R^2 - r^2) (0.5 + sin y, x cos x),  eta = 1 + 0.5 sin x cos y,
//   rho = 1, dt = 1: rhs = u - div(2 eta D(u)), the stress divergence taken
//   by nested fourth-order central differences of the analytic fields with
//   step 1e-3 (truncation ~1e-12, round-off ~1e-10: far below h^2).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

#include "tests/viscous/viscous_test_util.hpp"

using namespace drum;
using namespace drum::viscous;
using namespace drum::viscous::test;

namespace {

constexpr Real kR = 1, kOmega = 0.8;

Real u_exact(int f, const Real p[3]) {
  const Real x = p[0], y = p[1], g = kR * kR - x * x - y * y;
  if (f == 0) return -kOmega * y + g * (0.5 + std::sin(y));
  return kOmega * x + g * x * std::cos(x);
}

Real eta_exact(const Real p[3]) { return 1 + 0.5 * std::sin(p[0]) * std::cos(p[1]); }

template <class Fn>
Real d4(const Fn& fn, const Real p[3], int a) {
  const Real d = 1e-3;
  Real q[4][3];
  const Real s[4] = {-2, -1, 1, 2};
  for (int m = 0; m < 4; ++m)
    for (int b = 0; b < 3; ++b) q[m][b] = p[b] + (b == a ? s[m] * d : 0);
  return (fn(q[0]) - 8 * fn(q[1]) + 8 * fn(q[2]) - fn(q[3])) / (12 * d);
}

// div(2 eta D(u))_f at p in 2D.
Real force_exact(int f, const Real p[3]) {
  Real F = 0;
  for (int a = 0; a < 2; ++a) {
    auto tau = [&](const Real* q) {
      const Real dfa = d4([&](const Real* r) { return u_exact(f, r); }, q, a);
      const Real daf = d4([&](const Real* r) { return u_exact(a, r); }, q, f);
      return eta_exact(q) * (dfa + daf);
    };
    F += d4(tau, p, a);
  }
  return F;
}

Norms mms_error(int N) {
  auto dec = drum_decomposition(MPI_COMM_WORLD, 2, N, kR);
  const Grid& g = dec->local_grid();
  ViscousSolver s(*dec, drum_domain(kR, kOmega));
  FaceField rho(g, "rho"), u(g, "u"), rhs(g, "rhs");
  ScalarField eta("eta", g.extent(0), g.extent(1), g.extent(2));
  fill_faces(g, rho, [](int, Real, Real, Real) { return 1.0; });
  fill_cells(g, eta, [](Real x, Real y, Real z) { const Real p[3] = {x, y, z}; return eta_exact(p); });
  s.update(rho, eta);
  fill_faces(g, rhs, [](int f, Real x, Real y, Real z) {
    const Real p[3] = {x, y, z};
    if (x * x + y * y >= kR * kR) return 0.0;
    return u_exact(f, p) - force_exact(f, p);
  });
  fill_faces(g, u, [](int, Real, Real, Real) { return 0.0; });
  const SolveStats st = s.solve(u, rhs, 1.0, 1e-11, 60);
  REQUIRE(st.converged);
  const Norms e = face_error(*dec, s, u, [](int f, Real x, Real y, Real z) {
    const Real p[3] = {x, y, z};
    return u_exact(f, p);
  });
  if (dec->rank() == 0)
    std::printf("viscous mms N=%d: iterations=%d error_l1=%.4e error_max=%.4e (h=%.4e)\n", N, st.iterations, e.l1,
                e.max, g.h);
  return e;
}

}  // namespace

TEST_CASE("viscous: manufactured solution in the rotating disc converges at second order", "[viscous][unit]") {
  const Norms e32 = mms_error(32), e64 = mms_error(64), e128 = mms_error(128);
  const Real o1a = std::log2(e32.l1 / e64.l1), o1b = std::log2(e64.l1 / e128.l1);
  const Real oma = std::log2(e32.max / e64.max), omb = std::log2(e64.max / e128.max);
  std::printf("viscous mms orders: l1 %.2f %.2f, max %.2f %.2f\n", o1a, o1b, oma, omb);
  // Second order in L1; the max norm sits on the cut-cell faces, where the
  // closure's O(h) truncation still gives O(h^2) errors (allowing the usual
  // scatter of cut-cell configurations between resolutions).
  REQUIRE(o1b > 1.8);
  REQUIRE(omb > 1.6);
  // Slip at the wall far below the h/2 of a collocated code: the error on the
  // wall-adjacent faces (the max) is below 0.05 h |grad u| with |grad u| ~ 3.
  REQUIRE(e128.max < 0.05 * (2.0 / 128) * 3);
}
