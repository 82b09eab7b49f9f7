// PLIC in the open part of the cut cells (open_polygon_point.hpp,
// cut_plic_point.hpp): polygon areas against the exact kappa, the plane
// constant of the polygon and of the prism inverted to round-off, and a
// straight line through a 2D drum reconstructed exactly in every cell near
// the wall (the segment ends on the true line) for a family of rotated and
// translated lines held still (u = 0: after a step the merge groups share
// their alpha, as in every run), on 1 and N ranks.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "core/geometry/cut_cell_geometry.hpp"
#include "core/vof/advect_vof.hpp"
#include "kernels/vof/cut_plic_point.hpp"
#include "tests/vof/vof_test_drum.hpp"

using namespace drum;
using namespace drum::vof;

namespace {

// alpha = exact fraction of the open region of each cell below the line
// n . x <= d (x in units of h about the drum centre).
void set_line(const Grid& g, const CutMetric& met, const ScalarField& alpha, const Real n[3], Real d) {
  auto a_h = Kokkos::create_mirror_view(alpha);
  auto k_h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), met.kappa_c);
  CutMetric mh = met;
  mh.kappa_c = ScalarField();
  const Range3 r = g.cells();
  for (int j = r.lo[1]; j < r.hi[1]; ++j)
    for (int i = r.lo[0]; i < r.hi[0]; ++i) {
      const Real kap = k_h(i, j, 0);
      Poly P;
      bool cut = false;
      if (kap > 0 && kap < 1 - kCutEps) {
        open_polygon(mh.wall, i + mh.goff[0], j + mh.goff[1], P);
        cut = P.n >= 3 && poly_area(P) >= Real(0.5) * kap;
      }
      const Real dl = d - n[0] * mh.wall.X(i + mh.goff[0]) - n[1] * mh.wall.Y(j + mh.goff[1]);
      a_h(i, j, 0) = !(kap > 0) ? Real(0) : (cut ? area_below(P, n[0], n[1], dl) / poly_area(P) : cell_fraction<2>(n, dl));
    }
  Kokkos::deep_copy(alpha, a_h);
}

// Largest distance (units of h) from the true line of the ends of the
// reconstructed segments in every mixed open cell within two cells of the
// wall; count = how many cells were checked.
Real line_error(const Grid& g, const CutMetric& met, const ScalarField& alpha, const Plic& plic, const Real n[3],
                Real d, long& count) {
  auto a_h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), alpha);
  auto k_h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), met.kappa_c);
  auto m0 = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), plic.m[0]);
  auto m1 = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), plic.m[1]);
  auto pa = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), plic.a);
  const Range3 r = g.cells();
  Real err = 0;
  count = 0;
  for (int j = r.lo[1]; j < r.hi[1]; ++j)
    for (int i = r.lo[0]; i < r.hi[0]; ++i) {
      const Real c = a_h(i, j, 0);
      if (!(k_h(i, j, 0) > 0) || !(c > 1e-9 && c < 1 - 1e-9)) continue;
      bool near = false;
      for (int q = -2; q <= 2; ++q)
        for (int p = -2; p <= 2; ++p) near = near || k_h(i + p, j + q, 0) < 1 - kCutEps;
      if (!near) continue;
      const int gi = i + met.goff[0], gj = j + met.goff[1];
      Poly P;
      const Real kap = k_h(i, j, 0);
      bool cut = false;
      if (kap < 1 - kCutEps) {
        open_polygon(met.wall, gi, gj, P);
        cut = P.n >= 3 && poly_area(P) >= Real(0.5) * kap;
      }
      if (!cut) unit_square(P);
      const Real mx = m0(i, j, 0), my = m1(i, j, 0), a = pa(i, j, 0);
      const Real mn = std::hypot(mx, my);
      Poly Q;
      poly_clip(P, mx, my, a, Q);
      const Real dl = d - n[0] * met.wall.X(gi) - n[1] * met.wall.Y(gj);
      Real ce = 0;
      for (int v = 0; v < Q.n; ++v) {
        if (std::fabs(mx * Q.x[v] + my * Q.y[v] - a) > 1e-9 * mn) continue;  // not on the segment
        ce = std::max(ce, std::fabs(n[0] * Q.x[v] + n[1] * Q.y[v] - dl));
      }
      err = std::max(err, ce);
      ++count;
    }
  return err;
}

void reconstruct_cut(const Decomposition& dec, const VofAdvector& vof, const ScalarField& alpha, const Plic& plic) {
  const Grid& g = dec.local_grid();
  vof.fill_ghosts(alpha);
  for (int pass = 0; pass < 2; ++pass) {
    reconstruct_plic_cut(g, g.cells(), alpha, plic, Normals2D::elvira, vof.cut_metric(), pass);
    for (int c = 0; c < 2; ++c) dec.exchange(plic.m[c]);
    dec.exchange(plic.a);
  }
}

}  // namespace

TEST_CASE("open polygons of the cut cells: area against kappa, plane constants inverted", "[vof][unit]") {
  const test::TestDrum d = test::test_drum(32);
  const CutCellGeometry geo = build_drum_geometry(d.global, d.shape);
  const geom::DrumMetric& dm = geo.metric;
  std::mt19937 rng(7);
  std::uniform_real_distribution<Real> U(-1, 1), C(0.001, 0.999);
  Real worst_gap = 0, worst_inv2 = 0, worst_inv3 = 0, worst_slab = 0;
  long cut = 0;
  for (int gj = -1; gj <= d.global.n[1]; ++gj)
    for (int gi = -1; gi <= d.global.n[0]; ++gi) {
      const Real kap = dm.column_kappa(gi, gj);
      if (!(kap > 0) || kap >= 1 - kCutEps) continue;
      Poly P;
      open_polygon(dm, gi, gj, P);
      const Real A = poly_area(P);
      if (A < 0.5 * kap) continue;
      ++cut;
      // The chord cuts off a circular segment: A <= kappa, by at most
      // (chord length)^3 / (12 R) <= 2^1.5 / (12 R).
      worst_gap = std::max(worst_gap, (A - kap) / (2.83 / (12 * dm.R)));
      CHECK(A <= kap + 1e-14);
      for (int t = 0; t < 20; ++t) {
        const Real m[3] = {U(rng), U(rng), t % 5 == 0 ? Real(0) : U(rng)}, c = C(rng);
        const Real a2 = poly_alpha<2>(P, m, c, A);
        worst_inv2 = std::max(worst_inv2, std::fabs(area_below(P, m[0], m[1], a2) / A - c));
        const Real a3 = poly_alpha<3>(P, m, c, A);
        worst_inv3 = std::max(worst_inv3, std::fabs(poly_volume<3>(P, m, a3) / A - c));
        // donor slabs from both sides along each axis add up to the cell
        for (int ax = 0; ax < 3; ++ax) {
          Real g1, o1, g2, o2;
          poly_slab<3>(P, m, a3, ax, 0.3, true, g1, o1);
          poly_slab<3>(P, m, a3, ax, 0.7, false, g2, o2);
          worst_slab = std::max(worst_slab, std::fabs(g1 + g2 - c * A) + std::fabs(o1 + o2 - A));
        }
      }
    }
  INFO("cut cells " << cut << ", inverse 2D " << worst_inv2 << ", prism " << worst_inv3 << ", slabs " << worst_slab);
  CHECK(cut > 50);
  CHECK(worst_gap > -1);
  CHECK(worst_inv2 < 1e-13);
  CHECK(worst_inv3 < 1e-13);
  CHECK(worst_slab < 1e-13);
}

namespace {

// Lines through the drum at 13 angles and 5 offsets (a line rotated and
// translated across the cut cells): the worst segment-end distance.
Real line_family(MPI_Comm comm, int hold_steps, long& checked) {
  const test::TestDrum d = test::test_drum(32);
  Decomposition dec(comm, d.global);
  const Grid& g = dec.local_grid();
  const CutCellGeometry geo = build_drum_geometry(dec, d.shape);
  VofOptions opt;
  opt.wall_fit = true;  // the fitted normals are the ones exact for lines
  VofAdvector vof(dec, geo, opt);
  const CutMetric& met = vof.cut_metric();
  ScalarField alpha = make_cell_field(g, "alpha");
  FaceField u(g, "u");  // zero: held still
  Plic plic = make_plic(g);
  Real worst = 0;
  checked = 0;
  for (int t = 0; t < 13; ++t) {
    const Real th = 0.1 + t * 0.4712;  // through every octant
    const Real n[3] = {std::cos(th), std::sin(th), 0};
    for (int o = 0; o < 5; ++o) {
      const Real dd = (o - 2) * 0.37 * met.wall.R;  // also close to the wall
      set_line(g, met, alpha, n, dd);
      for (int s = 0; s < hold_steps; ++s) vof.advect(alpha, ScalarField(), u, Real(1e-3));
      reconstruct_cut(dec, vof, alpha, plic);
      long c = 0;
      worst = std::max(worst, line_error(g, met, alpha, plic, n, dd, c));
      checked += c;
    }
  }
  checked = dec.sum(checked);
  return dec.max(worst);
}

}  // namespace

TEST_CASE("a straight line crossing the cut cells is reconstructed exactly", "[vof][unit]") {
  long checked = 0;
  const Real e = line_family(MPI_COMM_SELF, 1, checked);
  WARN("open-polygon PLIC: " << checked << " mixed cells near the wall, segment ends within " << e << " h of the line");
  CHECK(checked > 200);
  CHECK(e < 1e-12);
}

TEST_CASE("a straight line held still in a drum stays exact in the merge groups", "[vof][unit]") {
  long checked = 0;
  const Real e = line_family(MPI_COMM_SELF, 3, checked);
  WARN("held still 3 steps (u = 0): segment ends within " << e << " h over " << checked << " cells");
  CHECK(e < 1e-12);
}

TEST_CASE("open-polygon reconstruction of a line is exact on N ranks", "[vof][mpi]") {
  long checked = 0;
  const Real e = line_family(MPI_COMM_WORLD, 1, checked);
  CHECK(e < 1e-12);
}
