// Corner blocks (kernels/viscous/block_viscous.cpp): one block update zeroes
// the residual of the four faces at its corner (the 4 x 4 block is read from
// the right slots of the assembled rows), on a drum with cut faces and a
// seeded random eta over 8 decades; the list holds the corners of one colour
// touching a stiff face, every one of them, and nothing else.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "tests/viscous/viscous_test_util.hpp"

using namespace drum;
using namespace drum::viscous;
using namespace drum::viscous::test;

TEST_CASE("viscous: a corner block zeroes the residual of its four faces", "[viscous][unit]") {
  const int N = 16;
  const Real R = 0.5;
  const Grid g0 = make_global_grid(2, {{N, N, 1}}, 2 * R / N, {{-R, -R, 0}});
  Decomposition dec(MPI_COMM_SELF, g0, Int3{{0, 0, 0}});
  const Grid& g = dec.local_grid();
  REQUIRE(g.ng[0] >= 2);
  ViscousSolver s(dec, drum_domain(R, 0));
  FaceField rho(g, "rho"), x(g, "x"), b(g, "b"), r(g, "r");
  ScalarField eta("eta", g.extent(0), g.extent(1), g.extent(2));
  std::mt19937 gen(21u);
  std::uniform_real_distribution<Real> u(-1, 1), ex(-5, 3), rr(1, 1500);
  fill_faces(g, rho, [&](int, Real, Real, Real) { return rr(gen); });
  fill_cells(g, eta, [&](Real, Real, Real) { return std::pow(10.0, ex(gen)); });
  s.update(rho, eta);
  ViscousCoef c = s.coef(0);
  c.inv_dt = 250;
  fill_faces(g, x, [&](int, Real, Real, Real) { return u(gen); });
  fill_faces(g, b, [&](int, Real, Real, Real) { return 1e3 * u(gen); });
  const ViscousStencil st = allocate_stencil(g);
  assemble_stencil(g, c, st, 1);
  IntField stiff[3];
  for (int f = 0; f < 2; ++f) {
    stiff[f] = IntField("stiff", g.face_extent(f, 0), g.face_extent(f, 1), g.face_extent(f, 2));
    mark_stiff(g, c, f, 2, stiff[f], 1);
  }
  auto act0 = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), c.act[0]);
  auto act1 = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), c.act[1]);
  auto s0 = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), stiff[0]);
  auto s1 = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), stiff[1]);
  const int lo = g.ng[0];
  int tested = 0;
  for (int colour = 0; colour < 9; ++colour) {
    View1<int> list("list", 0);
    const int n = list_corners(g, stiff, colour, list);
    auto list_h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list);
    int expect = 0;
    for (int j = lo; j <= lo + N; ++j)
      for (int i = lo; i <= lo + N; ++i)
        if ((i - lo) % 3 + 3 * ((j - lo) % 3) == colour && (s0(i, j - 1, 0) || s0(i, j, 0) || s1(i - 1, j, 0) || s1(i, j, 0)))
          ++expect;
    CHECK(n == expect);
    for (int m = 0; m < n; ++m) {  // each corner alone: the block solve is exact on its four faces
      const int i = list_h(m) & 0xffff, j = list_h(m) >> 16;
      FaceField xc(g, "xc");
      for (int f = 0; f < 2; ++f) Kokkos::deep_copy(xc[f], x[f]);
      View1<int> one("one", 1);
      Kokkos::deep_copy(one, list_h(m));
      smooth_corners(g, c, st, xc, b, one, 1);
      residual(g, c, st, xc, b, r);
      auto r0 = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), r[0]);
      auto r1 = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), r[1]);
      const Real scale = 1e3;
      const Real res[4] = {r0(i, j - 1, 0), r0(i, j, 0), r1(i - 1, j, 0), r1(i, j, 0)};
      const bool on[4] = {act0(i, j - 1, 0) != 0, act0(i, j, 0) != 0, act1(i - 1, j, 0) != 0, act1(i, j, 0) != 0};
      for (int q = 0; q < 4; ++q)
        if (on[q]) CHECK(std::fabs(res[q]) <= 1e-9 * scale);
      ++tested;
    }
  }
  CHECK(tested > 20);
}
