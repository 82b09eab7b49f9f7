// Split geometric VoF advection on box grids: exact translation of planes,
// conservation of total and species volume to round-off over 1000 steps in
// a divergence-free vortex (sub-cycled from CFL 0.8), bounds, a uniform c
// staying uniform, and identical fields on 1, 2 and 4 ranks.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/par_for.hpp"
#include "core/vof/advect_vof.hpp"
#include "core/vof/vof_setup.hpp"
#include "kernels/vof/plic_point.hpp"

using namespace drum;
using namespace drum::vof;

namespace {

constexpr Real kPi = 3.14159265358979323846;

// Band of grains where frac(l) < 1/2, l = (kx x + ky y + kz z) / L + off: exact
// cell fractions from the PLIC closed forms (l is linear in the cell).
void band_fraction(const Grid& g, const ScalarField& alpha, const Real k[3], Real L, Real off) {
  auto a_h = Kokkos::create_mirror_view(alpha);
  const Range3 r = g.cells();
  const Real m[3] = {k[0] * g.h / L, k[1] * g.h / L, g.dim == 3 ? k[2] * g.h / L : 0};
  for (int kk = r.lo[2]; kk < r.hi[2]; ++kk)
    for (int j = r.lo[1]; j < r.hi[1]; ++j)
      for (int i = r.lo[0]; i < r.hi[0]; ++i) {
        const Real l0 = (k[0] * g.face_coord(0, i) + k[1] * g.face_coord(1, j) +
                         (g.dim == 3 ? k[2] * g.face_coord(2, kk) : 0)) / L + off;
        Real v = 0;
        for (int n = int(std::floor(l0)) - 2; n <= int(std::floor(l0)) + 2; ++n) {
          auto vol = [&](Real t) { return g.dim == 3 ? cell_fraction<3>(m, t - l0) : cell_fraction<2>(m, t - l0); };
          v += vol(n + 0.5) - vol(Real(n));
        }
        a_h(i, j, kk) = v;
      }
  Kokkos::deep_copy(alpha, a_h);
}

void fill_uniform(const Grid& g, FaceField& u, const Real U[3]) {
  for (int f = 0; f < g.dim; ++f) Kokkos::deep_copy(u[f], U[f]);
}

Real max_diff(const Grid& g, const ScalarField& a, const ScalarField& b) {
  Real m = 0;
  par_reduce("test::max_diff", g.cells(), KOKKOS_LAMBDA(const int i, const int j, const int k, Real& acc) {
    const Real d = kmath::fabs(a(i, j, k) - b(i, j, k));
    if (d > acc) acc = d;
  }, Kokkos::Max<Real>(m));
  return m;
}

void translate_band(int dim, int n, const Real kv[3], const Real U[3], int steps, Real dt, MPI_Comm comm,
                    Normals2D normals = Normals2D::elvira) {
  const int ghosts = needs_height_ghosts(normals) ? 4 : 2;
  const Grid global = make_global_grid(dim, {{n, n, n}}, Real(1) / n, {{0, 0, 0}}, ghosts);
  Decomposition dec(comm, global, {{1, 1, 1}});
  const Grid& g = dec.local_grid();
  ScalarField alpha = make_cell_field(g, "alpha"), ref = make_cell_field(g, "ref");
  band_fraction(g, alpha, kv, 1, 0.1);
  FaceField u(g, "u");
  fill_uniform(g, u, U);
  VofOptions opt;
  opt.normals = normals;
  VofAdvector vof(dec, opt);
  vof.fill_ghosts(alpha);
  const Real m0 = vof.granular_volume(alpha);
  for (int s = 0; s < steps; ++s) vof.advect(alpha, ScalarField(), u, dt);
  const Real T = steps * dt;
  // The band moved by U T: l shifts by -(k . U T) / L.
  band_fraction(g, ref, kv, 1, 0.1 - (kv[0] * U[0] + kv[1] * U[1] + (dim == 3 ? kv[2] * U[2] : 0)) * T);
  const Real err = dec.max(max_diff(g, alpha, ref));
  INFO("dim " << dim << " scheme " << int(normals) << " normal (" << kv[0] << "," << kv[1] << "," << kv[2] << ") max error " << err);
  CHECK(err < 1e-11);  // exact reconstruction of planes: round-off only
  CHECK(std::fabs(vof.granular_volume(alpha) - m0) < 1e-13 * m0);
}

struct VortexRun {
  Real mass0, mass1, sp0, sp1, an0, an1, lo, hi, c_dev;
  int substeps;
};

// Rider-Kothe vortex psi = sin^2(pi x) sin^2(pi y) / pi in the unit box with
// walls, a circle of radius 0.15 at (0.5, 0.75), species split at x = 0.5.
VortexRun run_vortex(int n, int steps, MPI_Comm comm, bool uniform_c, ScalarField* out = nullptr,
                     Decomposition** keep = nullptr) {
  const Grid global = make_global_grid(2, {{n, n, 1}}, Real(1) / n, {{0, 0, 0}});
  auto* dec = new Decomposition(comm, global);
  const Grid& g = dec->local_grid();
  ScalarField alpha = make_cell_field(g, "alpha"), c = make_cell_field(g, "c");
  init_fraction(g, alpha, [](Real x, Real y, Real) { return std::hypot(x - 0.5, y - 0.75) - 0.15; });
  if (uniform_c) Kokkos::deep_copy(c, 0.3);
  else init_fraction(g, c, [](Real x, Real, Real) { return x - 0.5; });
  FaceField u(g, "u");
  stream_velocity(g, u, [](Real x, Real y) { return std::pow(std::sin(kPi * x) * std::sin(kPi * y), 2) / kPi; });
  VofAdvector vof(*dec);
  vof.fill_ghosts(alpha);
  vof.fill_ghosts(c);
  VortexRun r{};
  r.mass0 = vof.granular_volume(alpha);
  r.sp0 = vof.species_volume(alpha, c);
  r.an0 = r.mass0 - r.sp0;
  const Real dt = Real(0.8) / n;  // CFL 0.8 against max |u| = 1: sub-cycled
  r.lo = 1, r.hi = 0;
  for (int s = 0; s < steps; ++s) {
    const VofStats st = vof.advect(alpha, c, u, dt);
    r.substeps = st.substeps;
    Real lo, hi;
    vof.bounds(alpha, lo, hi);
    r.lo = std::min(r.lo, lo);
    r.hi = std::max(r.hi, hi);
  }
  r.mass1 = vof.granular_volume(alpha);
  r.sp1 = vof.species_volume(alpha, c);
  r.an1 = r.mass1 - r.sp1;
  Real dev = 0;
  par_reduce("test::c_dev", g.cells(), KOKKOS_LAMBDA(const int i, const int j, const int k, Real& acc) {
    if (alpha(i, j, k) > 1e-9) acc = kmath::max(acc, kmath::fabs(c(i, j, k) - Real(0.3)));
  }, Kokkos::Max<Real>(dev));
  r.c_dev = dec->max(dev);
  if (out) *out = alpha;
  if (keep) *keep = dec;
  else delete dec;
  return r;
}

}  // namespace

TEST_CASE("VoF translates planes exactly (2D ELVIRA, 3D mixed Youngs-centred + LVIRA)", "[vof][unit]") {
  const Real U2[3] = {0.37, -0.21, 0};
  const Real k1[3] = {-2, 1, 0}, k2[3] = {1, 2, 0}, k3[3] = {1, 1, 0};
  translate_band(2, 32, k1, U2, 40, 0.4 / 32 / 0.37, MPI_COMM_SELF);
  translate_band(2, 32, k2, U2, 40, 0.4 / 32 / 0.37, MPI_COMM_SELF);
  translate_band(2, 32, k3, U2, 40, 0.4 / 32 / 0.37, MPI_COMM_SELF);
  const Real U3[3] = {0.2, -0.3, 0.25};
  // Centred columns of 3 cells are complete when the plane varies by at most
  // ~2/3 cell across a column (normal_point.hpp): both planes here.
  const Real k4[3] = {0, -1, 2}, k5[3] = {1, 1, 3};
  translate_band(3, 24, k4, U3, 12, 0.45 / 24 / 0.3, MPI_COMM_SELF);
  translate_band(3, 24, k5, U3, 12, 0.45 / 24 / 0.3, MPI_COMM_SELF);
  // Steep diagonal planes (truncated 3-cell columns): the 3D LVIRA polish.
  const Real k6[3] = {1, -1, 2}, k7[3] = {2, 1, -2};
  translate_band(3, 24, k6, U3, 12, 0.45 / 24 / 0.3, MPI_COMM_SELF);
  translate_band(3, 24, k7, U3, 12, 0.45 / 24 / 0.3, MPI_COMM_SELF);
}

TEST_CASE("VoF conserves total and species volume over 1000 steps, stays bounded", "[vof][unit]") {
  const VortexRun r = run_vortex(32, 1000, MPI_COMM_SELF, false);
  CHECK(r.substeps == 2);  // CFL 0.8 > 1/2 per sweep
  INFO("mass " << r.mass0 << " -> " << r.mass1 << ", species " << r.sp0 << " -> " << r.sp1);
  CHECK(std::fabs(r.mass1 - r.mass0) < 1e-12 * r.mass0);
  CHECK(std::fabs(r.sp1 - r.sp0) < 1e-12 * r.mass0);
  CHECK(std::fabs(r.an1 - r.an0) < 1e-12 * r.mass0);
  CHECK(r.lo >= -1e-12);
  CHECK(r.hi <= 1 + 1e-12);
}

TEST_CASE("VoF keeps a uniform species concentration uniform", "[vof][unit]") {
  const VortexRun r = run_vortex(32, 200, MPI_COMM_SELF, true);
  INFO("max |c - 0.3| where alpha > 1e-9: " << r.c_dev);
  CHECK(r.c_dev < 1e-13);
}

TEST_CASE("VoF gives the same field on 1 and N ranks", "[vof][mpi]") {
  ScalarField a_n, a_1;
  Decomposition *dn = nullptr, *d1 = nullptr;
  run_vortex(32, 120, MPI_COMM_WORLD, false, &a_n, &dn);
  run_vortex(32, 120, MPI_COMM_SELF, false, &a_1, &d1);
  // Compare this rank's block with the same cells of the one-block run.
  const Grid& g = dn->local_grid();
  const Grid& g1 = d1->local_grid();
  auto h_n = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), a_n);
  auto h_1 = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), a_1);
  Real diff = 0;
  const Range3 r = g.cells();
  for (int j = r.lo[1]; j < r.hi[1]; ++j)
    for (int i = r.lo[0]; i < r.hi[0]; ++i) {
      const int i1 = g.global_index(0, i) + g1.ng[0], j1 = g.global_index(1, j) + g1.ng[1];
      diff = std::max(diff, std::fabs(h_n(i, j, 0) - h_1(i1, j1, 0)));
    }
  diff = dn->max(diff);
  CHECK(diff < 1e-14);
  delete dn;
  delete d1;
}

// myc_elvira (the Basilisk box cases' scheme) uses MYC where the interface is
// resolved: its centred 3-cell columns are exact for lines that vary by at
// most ~2/3 cell across a column (slopes 1/2 here, both orientations); thin
// features get ELVIRA, exact for every line the block resolves.
TEST_CASE("VoF myc_elvira translates shallow lines exactly", "[vof][unit]") {
  const Real U2[3] = {0.37, -0.21, 0};
  const Real k1[3] = {-2, 1, 0}, k2[3] = {1, 2, 0};
  translate_band(2, 32, k1, U2, 40, 0.4 / 32 / 0.37, MPI_COMM_SELF, Normals2D::myc_elvira);
  translate_band(2, 32, k2, U2, 40, 0.4 / 32 / 0.37, MPI_COMM_SELF, Normals2D::myc_elvira);
}
