// VoF through the cut cells of a 2D drum: a flat bed (and a species split at
// x = 0) carried by rigid rotation for 1000 steps at Courant 0.8, so the
// interface and the species boundary cross the cut cells and the merged
// small cells many times. Total volume conserved to 1e-12 and 1 and N ranks
// identical; alpha within 1e-12 of [0, 1] and the species volume conserved.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/geometry/cut_cell_geometry.hpp"
#include "core/vof/advect_vof.hpp"
#include "core/vof/vof_setup.hpp"
#include "tests/vof/vof_test_drum.hpp"

using namespace drum;
using namespace drum::vof;

namespace {

struct CutRun {
  Real m0, m1, s0, s1, lo = 1, hi = 0;
  long merged = 0;
  std::vector<Real> field;  // alpha in global (i, j) order, on rank 0's view of its block
};

CutRun run_cut(int cells, int steps, MPI_Comm comm, ScalarField* out, Decomposition** keep, bool open_poly = false,
               const VofOptions& opt = {}) {
  const test::TestDrum d = test::test_drum(cells);
  const DrumShape& shape = d.shape;
  auto* dec = new Decomposition(comm, d.global);
  const Grid& g = dec->local_grid();
  const CutCellGeometry geo = build_drum_geometry(g, shape);
  ScalarField alpha = make_cell_field(g, "alpha"), c = make_cell_field(g, "c");
  init_fraction(g, alpha, [](Real, Real y, Real) { return y + 0.02; });
  init_fraction(g, c, [](Real x, Real, Real) { return x; });
  FaceField u(g, "u");
  const Real omega = 2.0;
  drum_rotation_velocity(g, geo, shape, omega, u);
  dec->exchange(u);
  // open_poly: the drum default (open-polygon PLIC); else the rectangle PLIC.
  VofAdvector vof = open_poly ? VofAdvector(*dec, geo, opt) : VofAdvector(*dec, geo.kappa, geo.aperture);
  vof.fill_ghosts(alpha);
  vof.fill_ghosts(c);
  CutRun r;
  r.merged = vof.merged_cells();
  r.m0 = vof.granular_volume(alpha);
  r.s0 = vof.species_volume(alpha, c);
  const Real dt = 0.8 * g.h / (omega * shape.radius);
  for (int s = 0; s < steps; ++s) {
    vof.advect(alpha, c, u, dt);
    Real lo, hi;
    vof.bounds(alpha, lo, hi);
    r.lo = std::min(r.lo, lo);
    r.hi = std::max(r.hi, hi);
  }
  r.m1 = vof.granular_volume(alpha);
  r.s1 = vof.species_volume(alpha, c);
  *out = alpha;
  *keep = dec;
  return r;
}

}  // namespace

TEST_CASE("VoF conserves volume through cut cells over 1000 steps", "[vof][unit]") {
  ScalarField a;
  Decomposition* dec = nullptr;
  const CutRun r = run_cut(32, 1000, MPI_COMM_SELF, &a, &dec);
  INFO("merged cells " << r.merged << ", mass " << r.m0 << " -> " << r.m1);
  CHECK(r.merged > 0);
  CHECK(std::fabs(r.m1 - r.m0) < 1e-12 * r.m0);
  delete dec;
}

// Bounds and species need the merge group treated as one donor (group_room):
// limiting each cell against its own volume let groups overshoot by ~1e-2.
TEST_CASE("VoF through cut cells stays bounded and conserves species", "[vof][unit]") {
  ScalarField a;
  Decomposition* dec = nullptr;
  const CutRun r = run_cut(32, 1000, MPI_COMM_SELF, &a, &dec);
  INFO("species " << r.s0 << " -> " << r.s1 << ", alpha in [" << r.lo << ", " << r.hi << "]");
  WARN("cut cells: species drift " << std::fabs(r.s1 - r.s0) / r.m0 << ", mass drift " << std::fabs(r.m1 - r.m0) / r.m0
                                   << ", alpha in [" << r.lo << ", 1 + " << r.hi - 1 << "]");
  CHECK(std::fabs(r.s1 - r.s0) < 1e-12 * r.m0);
  CHECK(r.lo >= -1e-12);
  CHECK(r.hi <= 1 + 1e-12);
  delete dec;
}

// The same 1000 steps through the open-polygon PLIC (the stepper's default):
// mass, bounds and species as on the rectangle path.
TEST_CASE("Open-polygon VoF conserves mass and species and stays bounded over 1000 steps", "[vof][unit][open_cut]") {
  ScalarField a;
  Decomposition* dec = nullptr;
  const CutRun r = run_cut(32, 1000, MPI_COMM_SELF, &a, &dec, true);
  WARN("open polygon: mass drift " << std::fabs(r.m1 - r.m0) / r.m0 << ", species drift "
                                   << std::fabs(r.s1 - r.s0) / r.m0 << ", alpha in [" << r.lo << ", 1 + " << r.hi - 1
                                   << "]");
  CHECK(r.merged > 0);
  CHECK(std::fabs(r.m1 - r.m0) < 1e-12 * r.m0);
  CHECK(std::fabs(r.s1 - r.s0) < 1e-12 * r.m0);
  CHECK(r.lo >= -1e-12);
  CHECK(r.hi <= 1 + 1e-12);
  delete dec;
}

TEST_CASE("VoF through cut cells gives the same field on 1 and N ranks", "[vof][mpi]") {
  const bool open_poly = GENERATE(false, true);  // rectangle and open-polygon PLIC
  INFO("open polygon " << open_poly);
  ScalarField a_n, a_1;
  Decomposition *dn = nullptr, *d1 = nullptr;
  run_cut(32, 100, MPI_COMM_WORLD, &a_n, &dn, open_poly);
  run_cut(32, 100, MPI_COMM_SELF, &a_1, &d1, open_poly);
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
  CHECK(dn->max(diff) < 1e-14);
  delete dn;
  delete d1;
}

