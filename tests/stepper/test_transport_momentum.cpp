// The consistent momentum transport (kernels/momentum/transport_momentum.cpp)
// alone on a grain flux that passes through an air cell within one step: in
// through its left face, out through its bottom face (the VoF's x sweep
// brings the grains, its y sweep takes them on), so the staggered volumes
// around that cell, of air mass, see a throughput many times their mass with
// no net change. The explicit upwind update then amplifies w (the stability
// corner of test_emptied_pressure.cpp reached 185 m/s from it); the kernel
// must keep every new w within the range of the old ones, and a uniform w
// uniform.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "core/kokkos_compat.hpp"
#include "kernels/momentum/momentum_ops.hpp"

using namespace drum;

namespace {

struct Range {
  Real lo = 1e300, hi = -1e300;
};

// One transport sub-step of w (w0 + its face pattern) with the grains' mass
// flux G through cell A = (2, 2) of a 6 x 6 air block; returns the range of
// the new interior w over both families and fills `in` with the old range.
Range transport(Real G, Real w0, Real wamp, Range& in) {
  const Grid g = make_global_grid(2, {{6, 6, 1}}, 0.01, {{0, 0, 0}});
  const int ng = g.ng[0], ai = ng + 2, aj = ng + 2;
  const Real m_air = 0.1476 * 1;  // kappa rho of an air cell (kg / h^d)
  momentum::TransportInputs t;
  t.M = FaceField(g, "test::M");
  t.w = FaceField(g, "test::w");
  t.mass_old = make_cell_field(g, "test::mass_old");
  t.mass_new = make_cell_field(g, "test::mass_new");
  Kokkos::deep_copy(t.mass_old, m_air);
  Kokkos::deep_copy(t.mass_new, m_air);
  const FaceField wn(g, "test::w_new");
  in = Range();
  for (int f = 0; f < 2; ++f) {
    auto M = Kokkos::create_mirror_view(t.M[f]);
    auto w = Kokkos::create_mirror_view(t.w[f]);
    Kokkos::deep_copy(M, Real(0));
    for (int j = 0; j < int(w.extent(1)); ++j)
      for (int i = 0; i < int(w.extent(0)); ++i) {
        // a smooth, sign-changing pattern: the upwind values differ
        w(i, j, 0) = w0 + wamp * std::sin(0.9 * i + 1.7 * j + 2.1 * f);
        in.lo = std::min(in.lo, w(i, j, 0));
        in.hi = std::max(in.hi, w(i, j, 0));
      }
    // The path (every cell on it gives what it gets): along row aj from
    // the left edge of the storage into A (+x), then out through A's bottom
    // face and down column ai to the lower edge (-y).
    if (f == 0) for (int i = 0; i <= ai; ++i) M(i, aj, 0) = G;
    else for (int j = 0; j <= aj; ++j) M(ai, j, 0) = -G;
    Kokkos::deep_copy(t.M[f], M);
    Kokkos::deep_copy(t.w[f], w);
  }
  momentum::transport_step(g, t, 0, 1, wn);
  Range out;
  for (int f = 0; f < 2; ++f) {
    auto w = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), wn[f]);
    const Range3 r = g.faces(f);
    for (int j = r.lo[1]; j < r.hi[1]; ++j)
      for (int i = r.lo[0]; i < r.hi[0]; ++i) {
        out.lo = std::min(out.lo, w(i, j, 0));
        out.hi = std::max(out.hi, w(i, j, 0));
      }
  }
  return out;
}

}  // namespace

TEST_CASE("momentum transport: grains passing through an air cell keep w bounded", "[stepper][unit]") {
  // G in units of the air cell's mass: 0.3 (the explicit update is convex
  // already), 6 and 40 (the corner's 12.5 kg / h^d through 0.15).
  for (const Real ratio : {0.3, 6.0, 40.0}) {
    const Real G = ratio * 0.1476;
    Range in;
    const Range out = transport(G, 0.2, 1.0, in);
    INFO("throughput " << ratio << " x the cell mass: w in [" << in.lo << ", " << in.hi << "] -> [" << out.lo << ", "
                       << out.hi << "]");
    CHECK(out.lo >= in.lo - 1e-14);
    CHECK(out.hi <= in.hi + 1e-14);
    // a uniform w stays uniform on both branches
    Range u;
    const Range uo = transport(G, 0.7, 0.0, u);
    CHECK(std::fabs(uo.lo - 0.7) <= 1e-15);
    CHECK(std::fabs(uo.hi - 0.7) <= 1e-15);
  }
}
