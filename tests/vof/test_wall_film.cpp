// A phase a wall merge group holds and its neighbours do not must leave it
// (docs/vof.md "Small cut cells"): on the default scene the open-polygon
// path with fitted normals froze a grain film of alpha 2.66e-4 in a wall
// group above the bed (the plane laid it along the wall chord, in a wedge
// no outflow slab reaches) and left air in the bed's wall cells. Here a
// 32-cell drum turns rigidly (0.8 cells per step at the wall): a film planted
// in a wall group of an empty drum, and an air pocket in one of a full drum;
// after 40 steps (about 32 cells along the wall) each group must hold less
// than 1e-3 of what was planted, with mass exact and alpha bounded, on the
// default path and with fitted normals (which, without the unresolved-group
// rule of cut_plic_point.hpp, keep all of the film). The pocket leaves on
// every path under rigid rotation; the default scene's air came from the
// contact line at the foot (docs/vof.md).
#include <catch2/catch.hpp>

#include <cmath>

#include "core/geometry/cut_cell_geometry.hpp"
#include "core/vof/advect_vof.hpp"
#include "core/vof/vof_setup.hpp"
#include "tests/vof/vof_test_drum.hpp"

using namespace drum;
using namespace drum::vof;

namespace {

struct FilmRun {
  Real planted = 0, left = 0, drift = 0, lo = 1, hi = 0;
};

// Alpha of the merge group mastered at (i, j) set to v (host mirrors).
template <class A, class O>
void plant(A& a_h, const O& own_h, int i, int j, Real v) {
  a_h(i, j, 0) = v;
  for (int q = -1; q <= 1; ++q)
    for (int p = -1; p <= 1; ++p)
      if (own_h(i + p, j + q, 0) == (1 - p) + 3 * (1 - q) + 9) a_h(i + p, j + q, 0) = v;
}

// full = false: film alpha v in an empty drum; true: air pocket 1 - v in a full one.
FilmRun run_film(const VofOptions& opt, int steps, bool full, Real v) {
  const test::TestDrum d = test::test_drum(32);
  const DrumShape& shape = d.shape;
  Decomposition dec(MPI_COMM_SELF, d.global);
  const Grid& g = dec.local_grid();
  const CutCellGeometry geo = build_drum_geometry(g, shape);
  ScalarField alpha = make_cell_field(g, "alpha");
  Kokkos::deep_copy(alpha, full ? Real(1) : Real(0));
  VofAdvector vof(dec, geo, opt);
  // The first master with slaves (kSelf + 100) in the lower half, where the
  // default scene's bed holds its pockets and the foot its film.
  auto own_h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), vof.cut_metric().owner);
  auto a_h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), alpha);
  int pi = -1, pj = -1;
  const Range3 r = g.cells();
  for (int j = r.lo[1]; j < r.hi[1] && pi < 0; ++j)
    for (int i = r.lo[0]; i < r.hi[0] && pi < 0; ++i)
      if (own_h(i, j, 0) == kSelf + 100 && g.cell_centre(1, j) - shape.cy < -0.5 * shape.radius) { pi = i; pj = j; }
  REQUIRE(pi >= 0);
  FilmRun out;
  out.planted = v;
  plant(a_h, own_h, pi, pj, full ? 1 - v : v);
  Kokkos::deep_copy(alpha, a_h);
  vof.fill_ghosts(alpha);
  FaceField u(g, "u");
  const Real omega = 2.0;
  drum_rotation_velocity(g, geo, shape, omega, u);
  dec.exchange(u);
  const Real m0 = vof.granular_volume(alpha);
  const Real dt = 0.8 * g.h / (omega * shape.radius);
  for (int s = 0; s < steps; ++s) {
    vof.advect(alpha, ScalarField(), u, dt);
    Real lo, hi;
    vof.bounds(alpha, lo, hi);
    out.lo = std::min(out.lo, lo);
    out.hi = std::max(out.hi, hi);
  }
  out.drift = std::fabs(vof.granular_volume(alpha) - m0) / m0;
  Kokkos::deep_copy(a_h, alpha);
  out.left = full ? 1 - a_h(pi, pj, 0) : a_h(pi, pj, 0);
  return out;
}

}  // namespace

TEST_CASE("a film or an air pocket planted in a wall group leaves it", "[vof][unit][wall_film]") {
  const bool full = GENERATE(false, true);
  const Real v = full ? Real(0.12) : Real(2.66e-4);
  const FilmRun d = run_film(VofOptions{}, 40, full, v);
  VofOptions fit;
  fit.wall_fit = true;
  const FilmRun f = run_film(fit, 40, full, v);
  WARN((full ? "air pocket " : "film ") << v << " after 40 steps: " << d.left << " left (fitted normals " << f.left
                                        << "); mass drift " << d.drift << ", alpha in [" << d.lo << ", "
                                        << d.hi << "]");
  CHECK(d.left < 1e-3 * v);
  CHECK(f.left < 1e-3 * v);  // without unresolved_group the fitted plane keeps the film: all 2.66e-4 stay
  CHECK(d.drift < 1e-12);
  CHECK(d.lo >= -1e-12);
  CHECK(d.hi <= 1 + 1e-12);
}
