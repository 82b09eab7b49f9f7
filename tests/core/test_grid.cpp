// Grid index ranges and the par_for wrapper on the default execution space.
#include <catch2/catch.hpp>

#include "core/fields.hpp"
#include "core/par_for.hpp"

using namespace drum;

TEST_CASE("grid ranges are half-open and face families are +1 on their axis", "[grid][unit]") {
  Grid g = make_global_grid(3, {{8, 6, 4}}, 0.5, {{-2.0, -1.5, 0.0}}, 2);
  REQUIRE(g.extent(0) == 12);
  REQUIRE(g.extent(2) == 8);
  REQUIRE(g.cells().size() == 8 * 6 * 4);
  REQUIRE(g.faces(0).size() == 9 * 6 * 4);
  REQUIRE(g.faces(2).size() == 8 * 6 * 5);
  REQUIRE(g.cell_centre(0, g.ng[0]) == Approx(-1.75));
  REQUIRE(g.face_coord(1, g.ng[1]) == Approx(-1.5));
  Grid g2 = make_global_grid(2, {{8, 6, 7}}, 0.5, {{0, 0, 3}}, 2);
  REQUIRE(g2.n[2] == 1);
  REQUIRE(g2.ng[2] == 0);
  REQUIRE(g2.extent(2) == 1);
  FaceField u(g2, "u");
  REQUIRE(u[0].extent(0) == 13);
  REQUIRE(u[1].extent(1) == 11);
  REQUIRE(u[2].size() == 0);
}

TEST_CASE("par_for and par_sum cover exactly their range in 2D and 3D", "[grid][unit]") {
  for (int dim : {2, 3}) {
    Grid g = make_global_grid(dim, {{7, 5, 3}}, 1.0, {{0, 0, 0}}, 2);
    ScalarField f = make_cell_field(g, "f");
    par_for("test::fill", g.cells(), KOKKOS_LAMBDA(int i, int j, int k) { f(i, j, k) = 1.0; });
    const Real inner = par_sum("test::sum", g.cells(), KOKKOS_LAMBDA(int i, int j, int k) { return f(i, j, k); });
    const Real all = par_sum("test::sum", g.all_cells(), KOKKOS_LAMBDA(int i, int j, int k) { return f(i, j, k); });
    REQUIRE(inner == Approx(double(g.interior_cells())));
    REQUIRE(all == inner);  // ghosts untouched
    auto f_h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), f);
    REQUIRE(f_h(g.ng[0], g.ng[1], g.ng[2]) == 1.0);
    REQUIRE(f_h(0, 0, 0) == 0.0);
  }
}
