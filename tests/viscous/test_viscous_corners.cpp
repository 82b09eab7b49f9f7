// Edge blocks (kernels/viscous/block_viscous.cpp; 2D: the corner blocks):
// one block update zeroes the residual of the four faces of its edge (the
// 4 x 4 block is read from the right slots of the assembled rows), on a drum
// (3D: the half drum, symmetry plane and end wall) with cut faces and a
// seeded random eta over 8 decades, for every edge orientation; the list
// holds the edges of one colour touching a stiff face, every one of them,
// and nothing else; a whole colour in one launch equals its blocks one after
// the other (no block of a colour reads a face another one writes); 1, 2 and
// 4 ranks give the same 3D solve with the edge blocks on.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include "tests/viscous/viscous_test_util.hpp"

using namespace drum;
using namespace drum::viscous;
using namespace drum::viscous::test;

namespace {

struct BlockSetup {
  ViscousCoef c;
  ViscousStencil st;
  FaceField x, b, r;
  IntField stiff[3];
};

// Random rho, eta (8 decades), x and b on the drum block g; rows and stiff
// marks on the first ghost layer, as the solver sets them.
BlockSetup random_setup(const Grid& g, ViscousSolver& s, unsigned seed) {
  BlockSetup S;
  FaceField rho(g, "rho");
  S.x = FaceField(g, "x");
  S.b = FaceField(g, "b");
  S.r = FaceField(g, "r");
  ScalarField eta("eta", g.extent(0), g.extent(1), g.extent(2));
  std::mt19937 gen(seed);
  std::uniform_real_distribution<Real> u(-1, 1), ex(-5, 3), rr(1, 1500);
  fill_faces(g, rho, [&](int, Real, Real, Real) { return rr(gen); });
  fill_cells(g, eta, [&](Real, Real, Real) { return std::pow(10.0, ex(gen)); });
  s.update(rho, eta);
  S.c = s.coef(0);
  S.c.inv_dt = 250;
  fill_faces(g, S.x, [&](int, Real, Real, Real) { return u(gen); });
  fill_faces(g, S.b, [&](int, Real, Real, Real) { return 1e3 * u(gen); });
  S.st = allocate_stencil(g);
  assemble_stencil(g, S.c, S.st, 1);
  for (int f = 0; f < g.dim; ++f) {
    S.stiff[f] = IntField("stiff", g.face_extent(f, 0), g.face_extent(f, 1), g.face_extent(f, 2));
    mark_stiff(g, S.c, f, 2, S.stiff[f], 1);
  }
  return S;
}

FaceField copy_faces(const Grid& g, const FaceField& x) {
  FaceField y(g, "copy");
  for (int f = 0; f < g.dim; ++f) Kokkos::deep_copy(y[f], x[f]);
  return y;
}

// Edges of orientation e: every listed one alone zeroes its four residuals
// (every `stride`-th tested), the lists match a host count, and colour
// `batch` in one launch equals its blocks one by one. Returns the edges tested.
int check_orientation(const Grid& g, BlockSetup& S, int e, int stride, int batch) {
  const int a = e == 0 ? 1 : 0, b = e == 2 ? 1 : 2;
  int da[3] = {0, 0, 0}, db[3] = {0, 0, 0};
  da[a] = 1;
  db[b] = 1;
  auto act_a = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), S.c.act[a]);
  auto act_b = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), S.c.act[b]);
  auto st_a = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), S.stiff[a]);
  auto st_b = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), S.stiff[b]);
  const Range3 cr = g.cells();
  int tested = 0, seen = 0;
  for (int colour = 0; colour < edge_colours(g.dim); ++colour) {
    View1<int> list("list", 0);
    const int n = list_edges(g, S.stiff, e, colour, list);
    auto list_h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list);
    int expect = 0;
    for (int k = cr.lo[2]; k < cr.hi[2] + (e != 2 && g.dim == 3); ++k)
      for (int j = cr.lo[1]; j < cr.hi[1] + (e != 1); ++j)
        for (int i = cr.lo[0]; i < cr.hi[0] + (e != 0); ++i) {
          const int q[3] = {i - cr.lo[0], j - cr.lo[1], k - cr.lo[2]};
          const int col = q[a] % 3 + 3 * (q[b] % 3) + (g.dim == 3 ? 9 * (q[e] % 2) : 0);
          if (col == colour && (st_a(i - db[0], j - db[1], k - db[2]) || st_a(i, j, k) ||
                                st_b(i - da[0], j - da[1], k - da[2]) || st_b(i, j, k)))
            ++expect;
        }
    CHECK(n == expect);
    FaceField seq = copy_faces(g, S.x);
    for (int m = 0; m < n; ++m) {
      View1<int> one("one", 1);
      Kokkos::deep_copy(one, list_h(m));
      if (colour == batch) smooth_edges(g, S.c, S.st, seq, S.b, e, one, 1);
      if (seen++ % stride != 0) continue;
      const int sh = g.dim == 3 ? 10 : 15, mask = (1 << sh) - 1;  // block_viscous.cpp's packing
      const int i = list_h(m) & mask, j = (list_h(m) >> sh) & mask, k = list_h(m) >> (2 * sh);
      FaceField xc = copy_faces(g, S.x);
      smooth_edges(g, S.c, S.st, xc, S.b, e, one, 1);
      residual(g, S.c, S.st, xc, S.b, S.r);
      auto ra = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), S.r[a]);
      auto rb = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), S.r[b]);
      const int p0[3] = {i - db[0], j - db[1], k - db[2]}, p2[3] = {i - da[0], j - da[1], k - da[2]};
      const Real scale = 1e3;
      if (act_a(p0[0], p0[1], p0[2])) CHECK(std::fabs(ra(p0[0], p0[1], p0[2])) <= 1e-9 * scale);
      if (act_a(i, j, k)) CHECK(std::fabs(ra(i, j, k)) <= 1e-9 * scale);
      if (act_b(p2[0], p2[1], p2[2])) CHECK(std::fabs(rb(p2[0], p2[1], p2[2])) <= 1e-9 * scale);
      if (act_b(i, j, k)) CHECK(std::fabs(rb(i, j, k)) <= 1e-9 * scale);
      ++tested;
    }
    if (colour != batch) continue;
    REQUIRE(n > 1);
    FaceField all = copy_faces(g, S.x);
    smooth_edges(g, S.c, S.st, all, S.b, e, list, n);
    CHECK(max_face_diff(g, all, seq).first == 0);
  }
  return tested;
}

}  // namespace

TEST_CASE("viscous: a corner block zeroes the residual of its four faces", "[viscous][unit]") {
  const int N = 16;
  const Real R = 0.5;
  const Grid g0 = make_global_grid(2, {{N, N, 1}}, 2 * R / N, {{-R, -R, 0}});
  Decomposition dec(MPI_COMM_SELF, g0, Int3{{0, 0, 0}});
  const Grid& g = dec.local_grid();
  REQUIRE(g.ng[0] >= 2);
  ViscousSolver s(dec, drum_domain(R, 0));
  BlockSetup S = random_setup(g, s, 21u);
  CHECK(check_orientation(g, S, 2, 1, 4) > 20);
}

TEST_CASE("viscous: 2D corner lists hold blocks wider than 1023 cells", "[viscous][unit]") {
  // A 2D block of 1500 x 4 cells (a 2D drum at N = 1500 on one rank would
  // have this width): one stiff x face at cell 1400 gives its two corners.
  const Grid g0 = make_global_grid(2, {{1500, 4, 1}}, 1.0 / 1500, {{0, 0, 0}});
  Decomposition dec(MPI_COMM_SELF, g0, Int3{{0, 0, 0}});
  const Grid& g = dec.local_grid();
  IntField stiff[3];
  for (int f = 0; f < 2; ++f) stiff[f] = IntField("stiff", g.face_extent(f, 0), g.face_extent(f, 1), g.face_extent(f, 2));
  const int fi = g.cells().lo[0] + 1400, fj = g.cells().lo[1] + 1;
  Kokkos::deep_copy(Kokkos::subview(stiff[0], fi, fj, 0), 1);
  std::vector<std::pair<int, int>> got;
  for (int colour = 0; colour < edge_colours(2); ++colour) {
    View1<int> list("list", 0);
    const int n = list_edges(g, stiff, 2, colour, list);
    auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list);
    for (int m = 0; m < n; ++m) got.emplace_back(h(m) & 0x7fff, h(m) >> 15);
  }
  std::sort(got.begin(), got.end());
  // x face (fi, fj) is member 0 of corner (fi, fj + 1) and member 1 of corner (fi, fj).
  REQUIRE(got.size() == 2);
  CHECK(got[0] == std::make_pair(fi, fj));
  CHECK(got[1] == std::make_pair(fi, fj + 1));
}

TEST_CASE("viscous: an edge block zeroes the residual of its four faces (3D, each orientation)", "[viscous][unit]") {
  const int N = 12;
  const Real R = 0.5;
  auto dec = drum_decomposition(MPI_COMM_SELF, 3, N, R, 6);
  const Grid& g = dec->local_grid();
  REQUIRE(g.ng[2] >= 2);
  ViscousSolver s(*dec, drum_domain(R, 0));
  BlockSetup S = random_setup(g, s, 33u);
  for (int e = 0; e < 3; ++e) {
    INFO("orientation " << e);
    CHECK(check_orientation(g, S, e, 7, 13) > 20);
  }
}

namespace {

// One implicit step of the flat santos bed (3D half drum, N cells across,
// N / 2 in z) on dec; u returns the solution.
SolveStats edge_bed_step(const Decomposition& dec, int corner_sweeps, FaceField& u, int odd = 1) {
  BedProblem p;
  const Grid& g = dec.local_grid();
  ViscousOptions opt;
  opt.corner_sweeps = corner_sweeps;
  opt.odd_coarsening = odd;
  ViscousSolver s(dec, drum_domain(p.R, p.omega), opt);
  FaceField rho_f(g, "rho_f"), rhs(g, "rhs");
  ScalarField eta("eta", g.extent(0), g.extent(1), g.extent(2));
  bed_coefficients(g, p, rho_f, eta);
  s.update(rho_f, eta);
  bed_step_fields(g, p, u, rhs);
  return s.solve(u, rhs, p.dt, 1e-8, 40);
}

// max |a - b| over the owned faces of the parallel field a against the
// single-block b, and max |b| (global).
struct Int2 {
  int nz, odd;
};


}  // namespace

TEST_CASE("viscous: 3D solve with edge blocks: any rank count gives the same iterates",
          "[viscous][mpi][viscous-edges]") {
  const int N = 24;
  const Real R = BedProblem{}.R;
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  // nz = 12: two levels; nz = 11 (odd): 11 -> 6 at the end wall, split 6 / 5
  // across z (the odd block ends the axis); nz = 13 without odd coarsening:
  // one level, the blocks inside the coarse sweeps (with it, the split 7 / 6
  // would stop the hierarchy on the z-split rank counts only).
  for (const Int2 c : {Int2{12, 1}, Int2{11, 1}, Int2{13, 0}}) {
    const int nz = c.nz, odd = c.odd;
    auto ser = drum_decomposition(MPI_COMM_SELF, 3, N, R, nz);
    FaceField us(ser->local_grid(), "u_ser"), u0(ser->local_grid(), "u_off");
    const SolveStats ss = edge_bed_step(*ser, 1, us, odd);
    const SolveStats s0 = edge_bed_step(*ser, 0, u0, odd);
    REQUIRE(ss.converged);
    // The default split, and one with a seam across z (the edges along x and
    // y meet it; the symmetry plane and the end wall lie on different blocks).
    for (const Int3 dims : {Int3{{0, 0, 0}}, Int3{{size / 2 > 1 ? 2 : 1, 1, size > 1 ? 2 : 1}}}) {
      auto par = drum_decomposition(MPI_COMM_WORLD, 3, N, R, nz, dims);
      FaceField up(par->local_grid(), "u_par");
      const SolveStats sp = edge_bed_step(*par, 1, up, odd);
      REQUIRE(sp.iterations == ss.iterations);
      const auto d = rank_difference(*par, up, ser->local_grid(), us);
      const auto d0 = rank_difference(*par, up, ser->local_grid(), u0);  // the blocks are on: other iterates than without
      if (par->rank() == 0)
        std::printf("viscous edge blocks 3D N=%d nz=%d ranks=%d dims %d %d %d: %d cycles (%d without), max |u_par - "
                    "u_ser| = %.3e, against no blocks %.3e (max |u| %.3e)\n",
                    N, nz, par->size(), par->dims()[0], par->dims()[1], par->dims()[2], sp.iterations,
                    s0.iterations, d.first, d0.first, d.second);
      CHECK(d.first <= 1e-12 * d.second);
      CHECK(d0.first > 1e3 * d.first);
    }
  }
}
