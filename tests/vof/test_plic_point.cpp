// PLIC geometry: the closed-form volume <-> plane-constant relations against
// brute-force quadrature, their inverse to round-off, degenerate normals,
// and the normals' exactness on planes. Run on the default execution space.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "core/par_for.hpp"
#include "kernels/vof/lvira3_point.hpp"
#include "kernels/vof/normal_point.hpp"

using namespace drum;
using namespace drum::vof;

namespace {

// Midpoint-rule volume of {m.xi <= a} in [0,1]^D with n^D points; the error
// is O(1/n) per face-crossing layer, so n = 400 (2D) / 120 (3D) gives ~1e-3.
Real brute_fraction(int D, const Real m[3], Real a, int n) {
  long in = 0, tot = 0;
  const int nz = D == 3 ? n : 1;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const Real x = (i + 0.5) / n, y = (j + 0.5) / n, z = (k + 0.5) / n;
        in += (m[0] * x + m[1] * y + (D == 3 ? m[2] * z : 0) <= a);
        ++tot;
      }
  return Real(in) / tot;
}

}  // namespace

TEST_CASE("PLIC volumes match quadrature in 2D and 3D", "[vof][unit]") {
  std::mt19937 rng(42);
  std::uniform_real_distribution<Real> U(-1, 1);
  for (int D = 2; D <= 3; ++D)
    for (int t = 0; t < 40; ++t) {
      Real m[3] = {U(rng), U(rng), D == 3 ? U(rng) : 0};
      const Real a = U(rng) * 0.8;
      const Real v = D == 2 ? cell_fraction<2>(m, a) : cell_fraction<3>(m, a);
      const Real vb = brute_fraction(D, m, a, D == 2 ? 400 : 120);
      // quadrature error bound: (sum |m| / min-resolved) / n, generous x3.
      REQUIRE(std::fabs(v - vb) < (D == 2 ? 8e-3 : 3e-2));
    }
}

TEST_CASE("PLIC plane constant inverts the volume to round-off", "[vof][unit]") {
  // Random normals including exactly zero components (planes parallel to a
  // face or an edge) and near-degenerate ones, evaluated on the device.
  const int n = 20000;
  View1<Real> err("err", 2);
  Kokkos::parallel_for("test::plic_inverse", Kokkos::RangePolicy<ExecSpace>(0, 1), KOKKOS_LAMBDA(const int) {
    unsigned s = 12345u;
    auto rnd = [&s]() {
      s = s * 1664525u + 1013904223u;
      return Real(s >> 8) / Real(1u << 24);
    };
    Real e2 = 0, e3 = 0;
    for (int t = 0; t < n; ++t) {
      Real m[3] = {2 * rnd() - 1, 2 * rnd() - 1, 2 * rnd() - 1};
      const int kind = t % 5;
      if (kind == 1) m[0] = 0;
      if (kind == 2) { m[0] = 0; m[1] = 0; }
      if (kind == 3) m[1] = Real(1e-9) * m[1];
      const Real c = (t % 7 == 0) ? Real(1e-10) * rnd() : rnd();
      if (kind != 2) {
        const Real a2 = cell_alpha<2>(m, c);
        e2 = kmath::max(e2, kmath::fabs(cell_fraction<2>(m, a2) - c));
      }
      const Real a3 = cell_alpha<3>(m, c);
      e3 = kmath::max(e3, kmath::fabs(cell_fraction<3>(m, a3) - c));
    }
    err(0) = e2;
    err(1) = e3;
  });
  auto e_h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), err);
  CHECK(e_h(0) < 1e-14);
  CHECK(e_h(1) < 1e-13);
}

TEST_CASE("PLIC closed forms: known values and symmetry", "[vof][unit]") {
  const Real m45[3] = {1, 1, 0};
  CHECK(cell_fraction<2>(m45, 1.0) == Approx(0.5).margin(1e-15));
  CHECK(cell_fraction<2>(m45, 0.5) == Approx(0.125).margin(1e-15));
  const Real mc[3] = {1, 1, 1};
  CHECK(cell_fraction<3>(mc, 1.0) == Approx(1.0 / 6).margin(1e-15));  // corner tetrahedron
  CHECK(cell_fraction<3>(mc, 1.5) == Approx(0.5).margin(1e-15));
  const Real mz[3] = {0, 0, 2};
  CHECK(cell_fraction<3>(mz, 0.6) == Approx(0.3).margin(1e-15));
  const Real mneg[3] = {-0.3, 0.7, -0.2};
  for (Real c : {0.01, 0.2, 0.5, 0.77, 0.999}) {
    const Real a = cell_alpha<3>(mneg, c);
    const Real mflip[3] = {0.3, -0.7, 0.2};
    CHECK(cell_fraction<3>(mflip, -a) == Approx(1 - c).margin(1e-14));  // complement
  }
  // Slabs of a half cell: together they hold the whole cell's volume.
  const Real m[3] = {0.3, -0.5, 0.2};
  const Real a = cell_alpha<3>(m, 0.4);
  for (int ax = 0; ax < 3; ++ax)
    CHECK(0.5 * (slab_fraction<3>(m, a, ax, 0.5, true) + slab_fraction<3>(m, a, ax, 0.5, false)) ==
          Approx(0.4).margin(1e-14));
}

TEST_CASE("Interface normals are exact for planes", "[vof][unit]") {
  // 2D ELVIRA: every line the 3x3 block resolves, at many slopes and offsets.
  for (Real th = 0.05; th < 6.28; th += 0.37) {
    const Real n[3] = {std::cos(th), std::sin(th), 0};
    for (Real off : {-0.2, 0.0, 0.13, 0.31}) {
      Real st[27] = {};
      for (int q = -1; q <= 1; ++q)
        for (int p = -1; p <= 1; ++p) st[st_index(p, q, 0)] = cell_fraction<2>(n, off + 0.5 * (n[0] + n[1]) - n[0] * p - n[1] * q);
      const Real c = st[st_index(0, 0, 0)];
      if (c < 1e-6 || c > 1 - 1e-6) continue;
      Real m[3];
      interface_normal<2>(st, m);
      const Real s = std::fabs(n[0]) + std::fabs(n[1]);
      CHECK(m[0] == Approx(n[0] / s).margin(1e-12));
      CHECK(m[1] == Approx(n[1] / s).margin(1e-12));
    }
  }
  // 3D mixed Youngs-centred: planes with a clearly dominant axis (complete columns).
  const Real planes[4][3] = {{0.3, 0.2, 1.0}, {-0.25, 1.0, 0.4}, {1.0, -0.35, -0.3}, {0.1, 0.0, -1.0}};
  for (const auto& n : planes)
    for (Real off : {-0.15, 0.0, 0.2}) {
      Real st[27];
      for (int r = -1; r <= 1; ++r)
        for (int q = -1; q <= 1; ++q)
          for (int p = -1; p <= 1; ++p)
            st[st_index(p, q, r)] = cell_fraction<3>(n, off + 0.5 * (n[0] + n[1] + n[2]) - n[0] * p - n[1] * q - n[2] * r);
      Real m[3];
      interface_normal<3>(st, m);
      const Real s = std::fabs(n[0]) + std::fabs(n[1]) + std::fabs(n[2]);
      for (int a = 0; a < 3; ++a) CHECK(m[a] == Approx(n[a] / s).margin(1e-12));
    }
}

// 3D LVIRA polish (lvira3_point.hpp) from the MYC start: planes of random
// orientation, also the steep diagonal ones whose 3-cell columns are
// truncated (MYC alone: ~1e-5 there), through the centre cell of the block.
TEST_CASE("3D LVIRA polish makes planes of every orientation exact", "[vof][unit]") {
  std::mt19937 gen(4);
  std::normal_distribution<Real> nd(0, 1);
  std::uniform_real_distribution<Real> ud(-0.25, 0.25);
  Real worst = 0, worst_myc = 0;
  int tried = 0;
  for (int t = 0; t < 400; ++t) {
    Real n[3] = {nd(gen), nd(gen), nd(gen)};
    const Real s = std::fabs(n[0]) + std::fabs(n[1]) + std::fabs(n[2]);
    for (int a = 0; a < 3; ++a) n[a] /= s;
    const Real off = ud(gen);  // plane through the centre cell, within a quarter cell of its centre
    Real st[27];
    for (int r = -1; r <= 1; ++r)
      for (int q = -1; q <= 1; ++q)
        for (int p = -1; p <= 1; ++p)
          st[st_index(p, q, r)] = cell_fraction<3>(n, off + 0.5 * (n[0] + n[1] + n[2]) - n[0] * p - n[1] * q - n[2] * r);
    if (st[13] < 1e-6 || st[13] > 1 - 1e-6) continue;
    ++tried;
    Real m[3];
    interface_normal<3>(st, m);
    for (int a = 0; a < 3; ++a) worst_myc = std::max(worst_myc, std::fabs(m[a] - n[a]));
    if (!columns_complete(st, m)) lvira3_polish(st, m);  // as box_plane
    const Real sm = std::fabs(m[0]) + std::fabs(m[1]) + std::fabs(m[2]);
    for (int a = 0; a < 3; ++a) worst = std::max(worst, std::fabs(m[a] / sm - n[a]));
  }
  WARN("3D planes, " << tried << " random orientations: normal error MYC " << worst_myc << ", LVIRA polish " << worst);
  CHECK(tried > 300);
  CHECK(worst_myc > 1e-8);  // the start is not exact everywhere: the polish is what makes it so
  CHECK(worst < 1e-12);
}
