// Halo exchange: after filling the owned cells/faces with a function of the
// GLOBAL position and exchanging, every ghost holds the value of the global
// position it represents (wrapped across periodic axes, corners included),
// and ghosts outside a non-periodic outer boundary are untouched. Run at
// 1, 2, 3 (uneven split) and 4 ranks: 2D and 3D, every centring, every
// periodicity pattern, several ghost depths and process grids.
#include <catch2/catch.hpp>

#include <string>

#include "tests/core/test_decomposition_util.hpp"

using namespace drum;
using drum::test::kSentinel;

namespace {

ScalarField make_field(const Grid& g, int centring) {
  return centring < 0 ? make_cell_field(g, "f") : make_face_field(g, centring, "f");
}

Range3 owned(const Grid& g, int centring) { return centring < 0 ? g.cells() : g.faces(centring); }

// Sentinel everywhere, position values on the owned range.
void fill_owned(const Grid& g, int centring, const ScalarField& f) {
  auto f_h = Kokkos::create_mirror_view(f);
  Kokkos::deep_copy(f_h, kSentinel);
  const Range3 r = owned(g, centring);
  for (int k = r.lo[2]; k < r.hi[2]; ++k)
    for (int j = r.lo[1]; j < r.hi[1]; ++j)
      for (int i = r.lo[0]; i < r.hi[0]; ++i)
        f_h(i, j, k) = test::position_value(centring, g.global_index(0, i), g.global_index(1, j), g.global_index(2, k));
  Kokkos::deep_copy(f, f_h);
}

// Number of storage entries (ghosts and owned) that differ from what they
// represent; the first one is described in `first`.
long count_wrong(const Grid& g, Int3 periodic, int centring, const ScalarField& f, std::string& first) {
  auto f_h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), f);
  long bad = 0;
  for (int k = 0; k < int(f_h.extent(2)); ++k)
    for (int j = 0; j < int(f_h.extent(1)); ++j)
      for (int i = 0; i < int(f_h.extent(0)); ++i) {
        const int idx[3] = {i, j, k};
        long gp[3];
        const Real want = test::global_position(g, periodic, centring, idx, gp) ? test::position_value(centring, gp[0], gp[1], gp[2]) : kSentinel;
        if (f_h(i, j, k) != want) {
          if (bad++ == 0)
            first = "storage (" + std::to_string(i) + "," + std::to_string(j) + "," + std::to_string(k) + ") holds " +
                    std::to_string(f_h(i, j, k)) + ", expected " + std::to_string(want);
        }
      }
  return bad;
}

struct Case {
  int dim, ng;
  Int3 periodic, dims;
};

// Runs one configuration for every centring; returns the failures of all ranks.
long run_case(const Case& c, std::string& what) {
  const Int3 n = c.dim == 3 ? Int3{{11, 9, 8}} : Int3{{13, 10, 1}};
  const Grid global = make_global_grid(c.dim, n, 0.1, {{0, 0, 0}}, c.ng);
  Decomposition d(MPI_COMM_WORLD, global, c.periodic, c.dims);
  const Grid& g = d.local_grid();
  long bad = 0;
  for (int centring = -1; centring < c.dim; ++centring) {
    ScalarField f = make_field(g, centring);
    fill_owned(g, centring, f);
    d.exchange(f, centring);
    std::string first;
    const long b = count_wrong(g, d.periodic(), centring, f, first);
    d.exchange(f, centring);  // a second exchange changes nothing
    const long b2 = count_wrong(g, d.periodic(), centring, f, first);
    if (b + b2 > 0 && what.empty())
      what = "rank " + std::to_string(d.rank()) + " centring " + std::to_string(centring) + ": " + first;
    bad += b + b2;
  }
  return test::comm_sum(MPI_COMM_WORLD, bad);
}

// Whether Decomposition must accept the explicit process grid.
bool dims_fit(const Case& c, int size) {
  const Int3 n = c.dim == 3 ? Int3{{11, 9, 8}} : Int3{{13, 10, 1}};
  if (c.dims[0] * c.dims[1] * c.dims[2] != size) return false;
  if (c.dim == 2 && c.dims[2] != 1) return false;
  for (int a = 0; a < c.dim; ++a)
    if ((c.dims[a] > 1 || c.periodic[a]) && n[a] / c.dims[a] < c.ng) return false;
  return true;
}

}  // namespace

TEST_CASE("halo exchange fills every ghost with the value of its global position", "[decomposition][halo][mpi]") {
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const Int3 auto_dims{{0, 0, 0}};
  long configs = 0;
  for (int dim : {2, 3})
    for (int ng : {1, 2, 3})
      for (int pattern = 0; pattern < (1 << dim); ++pattern) {
        const Int3 periodic{{pattern & 1, (pattern >> 1) & 1, (pattern >> 2) & 1}};
        for (Int3 dims : {auto_dims, Int3{{size, 1, 1}}, Int3{{1, size, 1}}, Int3{{1, 1, size}}}) {
          const Case c{dim, ng, periodic, dims};
          const bool explicit_dims = dims[0] > 0;
          if (explicit_dims && !dims_fit(c, size)) {
            INFO("dim " << dim << " ng " << ng << " dims " << dims[0] << "x" << dims[1] << "x" << dims[2]);
            REQUIRE_THROWS_AS(Decomposition(MPI_COMM_WORLD, make_global_grid(dim, {{11, 9, 8}}, 0.1, {{0, 0, 0}}, ng), periodic, dims),
                              std::invalid_argument);
            continue;
          }
          std::string what;
          const long bad = run_case(c, what);
          INFO("dim " << dim << " ng " << ng << " periodic " << periodic[0] << periodic[1] << periodic[2] << " dims " << dims[0] << "x"
                      << dims[1] << "x" << dims[2] << ": " << what);
          REQUIRE(bad == 0);
          ++configs;
        }
      }
  REQUIRE(configs >= 24);  // the matrix really ran
}

TEST_CASE("halo exchange of a FaceField exchanges every component", "[decomposition][halo][mpi]") {
  for (int dim : {2, 3}) {
    const Int3 periodic{{1, 0, 1}};
    Decomposition d(MPI_COMM_WORLD, make_global_grid(dim, {{12, 10, 8}}, 0.1, {{0, 0, 0}}, 2), periodic);
    const Grid& g = d.local_grid();
    FaceField u(g, "u");
    for (int f = 0; f < dim; ++f) fill_owned(g, f, u[f]);
    d.exchange(u);
    long bad = 0;
    std::string first;
    for (int f = 0; f < dim; ++f) bad += count_wrong(g, d.periodic(), f, u[f], first);
    INFO("dim " << dim << ": " << first);
    REQUIRE(test::comm_sum(MPI_COMM_WORLD, bad) == 0);
  }
}

TEST_CASE("halo exchange rejects fields that do not match the block", "[decomposition][halo][mpi]") {
  Decomposition d(MPI_COMM_WORLD, make_global_grid(2, {{12, 10, 1}}, 0.1, {{0, 0, 0}}, 2), {{1, 1, 0}});
  const Grid& g = d.local_grid();
  ScalarField cell = make_cell_field(g, "c");
  REQUIRE_THROWS_AS(d.exchange(cell, 0), std::invalid_argument);   // a cell field is not an x-face field
  REQUIRE_THROWS_AS(d.exchange(cell, 2), std::invalid_argument);   // no z faces in 2D
  REQUIRE_THROWS_AS(d.exchange(cell, -2), std::invalid_argument);
  ScalarField wrong("w", g.extent(0) + 2, g.extent(1), 1);
  REQUIRE_THROWS_AS(d.exchange(wrong, -1), std::invalid_argument);
  REQUIRE_NOTHROW(d.exchange(cell, -1));
}

namespace {

// The block grid of the same block coarsened by 2 (a multigrid level):
// same neighbours, half the cells, offsets and global size.
Grid coarsened(const Grid& g) {
  Grid c = g;
  for (int a = 0; a < g.dim; ++a) {
    c.n[a] = g.n[a] / 2;
    c.offset[a] = g.offset[a] / 2;
    c.n_global[a] = g.n_global[a] / 2;
  }
  c.h = 2 * g.h;
  return c;
}

}  // namespace

TEST_CASE("halo exchange on a coarsened block grid of the same decomposition", "[decomposition][halo][mpi]") {
  for (int dim : {2, 3}) {
    // 24 x 16 x 8 splits into blocks divisible by 4 on 1, 2, 3 and 4 ranks.
    Decomposition d(MPI_COMM_WORLD, make_global_grid(dim, {{24, 16, 8}}, 0.1, {{0, 0, 0}}, 1), {{1, 0, 1}});
    Grid g = d.local_grid();
    for (int a = 0; a < dim; ++a) REQUIRE(d.local_grid().n[a] % 4 == 0);  // the test's own premise
    for (int level = 0; level < 2; ++level) {
      g = coarsened(g);
      long bad = 0;
      std::string first;
      for (int centring = -1; centring < dim; ++centring) {
        ScalarField f = make_field(g, centring);
        fill_owned(g, centring, f);
        d.exchange(f, g, centring);
        bad += count_wrong(g, d.periodic(), centring, f, first);
      }
      INFO("dim " << dim << " level " << level + 1 << ": " << first);
      REQUIRE(test::comm_sum(MPI_COMM_WORLD, bad) == 0);
    }
    // A level thinner than its ghosts cannot be exchanged.
    Grid thin = d.local_grid();
    thin.ng[0] = thin.n[0] + 1;
    ScalarField f = make_cell_field(thin, "thin");
    REQUIRE_THROWS_AS(d.exchange(f, thin, -1), std::invalid_argument);
  }
}
