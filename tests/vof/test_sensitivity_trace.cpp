// Where the open-polygon VoF amplifies round-off (docs/vof.md "Rank
// agreement"): the sweep sequence of VofAdvector::substep replayed at kernel
// level for an unperturbed and a perturbed velocity side by side, and per
// sweep the largest difference of the input alpha, of the planes and of the
// face fluxes, with the donor's quantities in both runs where the flux
// difference is largest (printed for the sweeps that amplify by > 100).
// By hand: drum_tests "[vof_trace]" (seconds).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/geometry/cut_cell_geometry.hpp"
#include "core/vof/advect_vof.hpp"
#include "core/vof/vof_setup.hpp"
#include "kernels/vof/merge_groups.hpp"
#include "tests/vof/vof_test_drum.hpp"

using namespace drum;
using namespace drum::vof;

namespace {

struct TraceRun {
  ScalarField alpha, next, cc, room;
  Plic plic;
  FaceField u, flux;
};

TraceRun make_run(const Grid& g, const CutCellGeometry& geo, const DrumShape& shape, double eps) {
  TraceRun r;
  r.alpha = make_cell_field(g, "alpha");
  r.next = make_cell_field(g, "next");
  r.cc = make_cell_field(g, "cc");
  r.room = make_cell_field(g, "room");
  r.plic = make_plic(g);
  r.u = FaceField(g, "u");
  r.flux = FaceField(g, "flux");
  init_fraction(g, r.alpha, [](Real x, Real y, Real) { return y + 0.3 * x + 0.02; });
  drum_rotation_velocity(g, geo, shape, 2.0, r.u);
  for (int a = 0; a < 2; ++a) {
    auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), r.u[a]);
    for (int j = 0; j < (int)h.extent(1); ++j)
      for (int i = 0; i < (int)h.extent(0); ++i) h(i, j, 0) *= 1 + eps * std::sin(7.1 * i + 3.3 * j + a);
    Kokkos::deep_copy(r.u[a], h);
  }
  return r;
}

// One sweep of VofAdvector::substep (one rank: the exchanges are no-ops).
void trace_sweep(const Grid& g, const VofAdvector& vof, TraceRun& r, int axis, Real dt) {
  const CutMetric& met = vof.cut_metric();
  vof.fill_ghosts(r.alpha);
  for (int pass = 0; pass < 2; ++pass) reconstruct_plic_cut(g, g.cells(), r.alpha, r.plic, Normals2D::elvira, met, pass);
  Kokkos::deep_copy(r.flux[axis], Real(0));
  SweepFields f;
  f.alpha = r.alpha;
  f.alpha_new = r.next;
  f.cc = r.cc;
  f.u = r.u[axis];
  f.flux = r.flux[axis];
  group_room(g, met, r.u[axis], axis, dt, r.room);
  f.room = r.room;
  advect_sweep(g, met, r.plic, f, axis, dt);
  merge_small_cells(g, met, r.next, ScalarField(), r.alpha, ScalarField());
}

using H = Kokkos::View<Real***, Layout, Kokkos::HostSpace>;
H host(const ScalarField& f) {  // a copy (a mirror view would alias the field on a host space)
  H h("trace_h", f.extent(0), f.extent(1), f.extent(2));
  Kokkos::deep_copy(h, f);
  return h;
}

struct MaxAt {
  double d = 0;
  int i = -1, j = -1;
  void add(double v, int ii, int jj) {
    if (v > d) { d = v; i = ii; j = jj; }
  }
};

void print_cell(const char* tag, const CutMetric& met, const H& al, const H& m0, const H& m1, const H& pa,
                const H& room, int i, int j) {
  auto own = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), met.owner);
  auto kap = host(met.kappa_c);
  std::printf("    %s (%d,%d) kappa %.6f owner %d alpha %.17g m (%.17g, %.17g) a %.17g room %.6g\n", tag, i, j,
              kap(i, j, 0), own(i, j, 0), al(i, j, 0), m0(i, j, 0), m1(i, j, 0), pa(i, j, 0), room(i, j, 0));
}

}  // namespace

TEST_CASE("trace of the open-polygon VoF's round-off amplification", "[vof][unit][vof_trace]") {
  const test::TestDrum d = test::test_drum(48);
  Decomposition dec(MPI_COMM_SELF, d.global);
  const Grid& g = dec.local_grid();
  const CutCellGeometry geo = build_drum_geometry(g, d.shape);
  const char* env = std::getenv("DRUM_TRACE_EPS");  // by hand: other perturbations
  const double eps = env ? std::atof(env) : 1e-13;
  TraceRun A = make_run(g, geo, d.shape, 0), B = make_run(g, geo, d.shape, eps);
  VofOptions opt;
  VofAdvector vof(dec, geo, opt);
  // the sub-steps of [vof_sensitivity]'s steps (Co 0.8 by the group CFL)
  ScalarField scratch = make_cell_field(g, "scratch");
  Kokkos::deep_copy(scratch, A.alpha);
  const int sub = vof.advect(scratch, ScalarField(), A.u, 0.8 * g.h / (2.0 * d.shape.radius)).substeps;
  const Real dt = 0.8 * g.h / (2.0 * d.shape.radius) / sub;
  std::printf("%d sub-steps per step\n", sub);
  const auto kap = host(geo.kappa);
  const Range3 c = g.cells();
  const int nsteps = 80 * sub;
  double worst = 0;  // largest flux difference over the input difference (floor 1e-14) of a sweep
  for (int step = 0; step < nsteps; ++step) {
    vof.fill_ghosts(A.alpha);
    vof.fill_ghosts(B.alpha);
    begin_step(g, A.alpha, ScalarField(), A.cc, ScalarField(), ScalarField());
    begin_step(g, B.alpha, ScalarField(), B.cc, ScalarField(), ScalarField());
    for (int n = 0; n < 2; ++n) {
      const int axis = step % 2 == 0 ? n : 1 - n;
      const H a0 = host(A.alpha), b0 = host(B.alpha);
      trace_sweep(g, vof, A, axis, dt);
      trace_sweep(g, vof, B, axis, dt);
      const H a1 = host(A.alpha), b1 = host(B.alpha);
      const H am0 = host(A.plic.m[0]), am1 = host(A.plic.m[1]), aa = host(A.plic.a), ar = host(A.room);
      const H bm0 = host(B.plic.m[0]), bm1 = host(B.plic.m[1]), ba = host(B.plic.a), br = host(B.room);
      const H fa = host(A.flux[axis]), fb = host(B.flux[axis]);
      MaxAt din, dout, dpl, dfl;
      int flips = 0;
      for (int j = c.lo[1]; j < c.hi[1]; ++j)
        for (int i = c.lo[0]; i < c.hi[0]; ++i) {
          if (!(kap(i, j, 0) > 0)) continue;
          din.add(std::fabs(a0(i, j, 0) - b0(i, j, 0)), i, j);
          dout.add(std::fabs(a1(i, j, 0) - b1(i, j, 0)), i, j);
          dpl.add(std::fabs(am0(i, j, 0) - bm0(i, j, 0)) + std::fabs(aa(i, j, 0) - ba(i, j, 0)), i, j);
          const bool pa_ = am0(i, j, 0) != 0 || am1(i, j, 0) != 0, pb = bm0(i, j, 0) != 0 || bm1(i, j, 0) != 0;
          flips += pa_ != pb;
          dfl.add(std::fabs(fa(i, j, 0) - fb(i, j, 0)), i, j);
          if (axis == 0 && i + 1 == c.hi[0]) dfl.add(std::fabs(fa(i + 1, j, 0) - fb(i + 1, j, 0)), i + 1, j);
          if (axis == 1 && j + 1 == c.hi[1]) dfl.add(std::fabs(fa(i, j + 1, 0) - fb(i, j + 1, 0)), i, j + 1);
        }
      const double amp = dfl.d / std::max(din.d, 0.1 * eps);
      worst = std::max(worst, amp);
      if (amp > 1e2) std::printf("step %3d axis %d: d alpha in %.3g (%d,%d) out %.3g (%d,%d) planes %.3g (%d,%d) flux %.3g (%d,%d) "
                  "ratio %.3g plane flips %d\n",
                  step, axis, din.d, din.i, din.j, dout.d, dout.i, dout.j, dpl.d, dpl.i, dpl.j, dfl.d, dfl.i, dfl.j,
                  dfl.d / std::max(din.d, 1e-30), flips);
      if (dfl.d > 1e3 * std::max(din.d, 1e-16)) {
        // the donor of the face with the largest flux difference
        const int i = dfl.i, j = dfl.j;
        const int di = axis == 0 && fa(i, j, 0) > 0 ? i - 1 : i, dj = axis == 1 && fa(i, j, 0) > 0 ? j - 1 : j;
        std::printf("    face (%d,%d) F %.17g / %.17g\n", i, j, fa(i, j, 0), fb(i, j, 0));
        print_cell("A donor", vof.cut_metric(), a0, am0, am1, aa, ar, di, dj);
        print_cell("B donor", vof.cut_metric(), b0, bm0, bm1, ba, br, di, dj);
        for (int q = 2; q >= -2; --q) {
          std::printf("    row %+d:", q);
          for (int p = -2; p <= 2; ++p)
            std::printf(" %.17g|%.3g(k%.3f)", a0(di + p, dj + q, 0), b0(di + p, dj + q, 0) - a0(di + p, dj + q, 0),
                        kap(di + p, dj + q, 0));
          std::printf("\n");
        }
      }
    }
  }
  // Before the tie margins of normal_point.hpp: 7.5e-5 / 1.5e-13 (an ELVIRA
  // sign flip at a thin air streak between full rows); after: ~4.
  WARN("largest flux difference / input difference of a sweep: " << worst);
  if (!env) CHECK(worst < 1e3);
}
