// Decomposition: blocks tile the global grid (sizes differ by at most one,
// first blocks larger), neighbours and outer boundaries agree with the
// blocks, reductions give the known totals, bad input is rejected with
// std::invalid_argument. Run at 1, 2, 3 and 4 ranks. Checks made on one
// rank before a collective use CHECK, so a failure cannot hang the others.
#include <catch2/catch.hpp>

#include <stdexcept>
#include <vector>

#include "tests/core/test_decomposition_util.hpp"

using namespace drum;

namespace {

// Every rank's (offset, n) per axis, gathered on every rank.
std::vector<int> all_blocks(const Decomposition& d) {
  const Grid& g = d.local_grid();
  int mine[6] = {g.offset[0], g.offset[1], g.offset[2], g.n[0], g.n[1], g.n[2]};
  std::vector<int> all(6 * d.size());
  MPI_Allgather(mine, 6, MPI_INT, all.data(), 6, MPI_INT, d.comm());
  return all;
}

void check_tiling(const Decomposition& d) {
  const Grid& gl = d.global_grid();
  const std::vector<int> b = all_blocks(d);
  std::vector<int> cover(gl.global_cells(), 0);
  for (int r = 0; r < d.size(); ++r) {
    const int* o = &b[6 * r];
    const int* n = &b[6 * r + 3];
    const Grid br = d.block_grid(r);  // what rank r reports is what every rank computes
    for (int a = 0; a < 3; ++a) {
      CHECK(br.offset[a] == o[a]);
      CHECK(br.n[a] == n[a]);
      CHECK(n[a] >= gl.n_global[a] / d.dims()[a]);
      CHECK(n[a] <= (gl.n_global[a] + d.dims()[a] - 1) / d.dims()[a]);
    }
    for (int k = o[2]; k < o[2] + n[2]; ++k)
      for (int j = o[1]; j < o[1] + n[1]; ++j)
        for (int i = o[0]; i < o[0] + n[0]; ++i) ++cover[i + gl.n_global[0] * (j + long(gl.n_global[1]) * k)];
  }
  long wrong = 0;
  for (int c : cover) wrong += c != 1;
  CHECK(wrong == 0);  // every global cell in exactly one block
  long total = d.sum(long(d.local_grid().interior_cells()));
  CHECK(total == gl.global_cells());
}

void check_neighbours(const Decomposition& d) {
  const Grid& g = d.local_grid();
  for (int a = 0; a < 3; ++a) {
    CHECK(d.on_outer_boundary(a, 0) == (g.offset[a] == 0));
    CHECK(d.on_outer_boundary(a, 1) == (g.offset[a] + g.n[a] == g.n_global[a]));
    for (int s = 0; s < 2; ++s) {
      const int nb = d.neighbour(a, s);
      if (d.on_outer_boundary(a, s) && !d.periodic()[a]) {
        CHECK(nb == MPI_PROC_NULL);
        continue;
      }
      CHECK(nb != MPI_PROC_NULL);
      const Grid gn = d.block_grid(nb);
      for (int b = 0; b < 3; ++b)
        if (b != a) CHECK(gn.offset[b] == g.offset[b]);
      const int N = g.n_global[a];
      if (s == 1) CHECK(gn.offset[a] == (g.offset[a] + g.n[a]) % N);
      else CHECK((gn.offset[a] + gn.n[a]) % N == g.offset[a]);
    }
  }
}

}  // namespace

TEST_CASE("blocks tile the global grid and neighbours agree", "[decomposition][mpi]") {
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  for (int dim : {2, 3})
    for (Int3 periodic : {Int3{{0, 0, 0}}, Int3{{1, 0, 1}}, Int3{{1, 1, 1}}}) {
      const Grid global = make_global_grid(dim, {{11, 9, 7}}, 0.01, {{-0.05, -0.04, 0.0}}, 2);
      Decomposition d(MPI_COMM_WORLD, global, periodic);
      INFO("dim " << dim << " dims " << d.dims()[0] << "x" << d.dims()[1] << "x" << d.dims()[2]);
      REQUIRE(d.size() == size);
      REQUIRE(d.dims()[0] * d.dims()[1] * d.dims()[2] == size);
      if (dim == 2) REQUIRE(d.dims()[2] == 1);
      if (dim == 2) REQUIRE(d.periodic()[2] == 0);
      const Grid& g = d.local_grid();
      REQUIRE(g.h == global.h);
      REQUIRE(g.dim == dim);
      for (int a = 0; a < 3; ++a) {
        REQUIRE(g.origin[a] == global.origin[a]);
        REQUIRE(g.ng[a] == global.ng[a]);
        REQUIRE(g.n_global[a] == global.n_global[a]);
      }
      // Cell centres are global: the first owned cell sits at its global place.
      REQUIRE(g.cell_centre(0, g.ng[0]) == Approx(global.origin[0] + (g.offset[0] + 0.5) * global.h));
      check_tiling(d);
      check_neighbours(d);
    }
}

TEST_CASE("block sizes: first blocks take the remainder", "[decomposition][unit]") {
  REQUIRE(Decomposition::block_cells(11, 4, 0) == 3);
  REQUIRE(Decomposition::block_cells(11, 4, 2) == 3);
  REQUIRE(Decomposition::block_cells(11, 4, 3) == 2);
  REQUIRE(Decomposition::block_offset(11, 4, 3) == 9);
  REQUIRE(Decomposition::block_offset(11, 4, 1) == 3);
  for (int n : {1, 7, 64, 101})
    for (int p = 1; p <= n && p <= 9; ++p) {
      int sum = 0;
      for (int c = 0; c < p; ++c) {
        REQUIRE(Decomposition::block_offset(n, p, c) == sum);
        sum += Decomposition::block_cells(n, p, c);
      }
      REQUIRE(sum == n);
    }
}

TEST_CASE("explicit process grids are honoured", "[decomposition][mpi]") {
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const Grid global = make_global_grid(3, {{8, 9, 10}}, 0.1, {{0, 0, 0}}, 2);
  for (Int3 dims : {Int3{{size, 1, 1}}, Int3{{1, size, 1}}, Int3{{1, 1, size}}, Int3{{0, 1, 0}}}) {
    Decomposition d(MPI_COMM_WORLD, global, {{0, 0, 0}}, dims);
    for (int a = 0; a < 3; ++a)
      if (dims[a] > 0) REQUIRE(d.dims()[a] == dims[a]);
    REQUIRE(d.dims()[0] * d.dims()[1] * d.dims()[2] == size);
    check_tiling(d);
  }
}

TEST_CASE("bad decompositions are rejected with a clear error", "[decomposition][mpi]") {
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const Grid g3 = make_global_grid(3, {{8, 8, 8}}, 0.1, {{0, 0, 0}}, 2);
  // A process grid that does not multiply to the number of ranks.
  REQUIRE_THROWS_AS(Decomposition(MPI_COMM_WORLD, g3, {{0, 0, 0}}, {{size + 1, 1, 1}}), std::invalid_argument);
  REQUIRE_THROWS_AS(Decomposition(MPI_COMM_WORLD, g3, {{0, 0, 0}}, {{-1, 0, 0}}), std::invalid_argument);
  // A periodic axis thinner than the ghost layers cannot wrap onto itself.
  const Grid thin = make_global_grid(3, {{1, 8, 8}}, 0.1, {{0, 0, 0}}, 2);
  REQUIRE_THROWS_AS(Decomposition(MPI_COMM_WORLD, thin, {{1, 0, 0}}, {{1, 0, 0}}), std::invalid_argument);
  REQUIRE_NOTHROW(Decomposition(MPI_COMM_WORLD, thin, {{0, 0, 0}}, {{1, 0, 0}}));  // not exchanged: fine
  // Bad grids.
  Grid bad = g3;
  bad.dim = 4;
  REQUIRE_THROWS_AS(Decomposition(MPI_COMM_WORLD, bad), std::invalid_argument);
  bad = g3;
  bad.n_global[1] = 0;
  REQUIRE_THROWS_AS(Decomposition(MPI_COMM_WORLD, bad), std::invalid_argument);
  if (size > 1) {
    // Blocks thinner than the ghost layers: 2 ranks along an axis of 3 cells.
    const Grid small = make_global_grid(3, {{3, 8, 8}}, 0.1, {{0, 0, 0}}, 2);
    REQUIRE_THROWS_WITH(Decomposition(MPI_COMM_WORLD, small, {{0, 0, 0}}, {{size, 1, 1}}), Catch::Contains("ghost layers"));
    // A 2D grid is never split along z.
    const Grid g2 = make_global_grid(2, {{8, 8, 1}}, 0.1, {{0, 0, 0}}, 2);
    REQUIRE_THROWS_AS(Decomposition(MPI_COMM_WORLD, g2, {{0, 0, 0}}, {{1, 1, size}}), std::invalid_argument);
  }
}

TEST_CASE("global reductions equal the known totals", "[decomposition][mpi]") {
  Decomposition d(MPI_COMM_WORLD, make_global_grid(2, {{16, 16, 1}}, 0.1, {{0, 0, 0}}, 2));
  const int p = d.size(), r = d.rank();
  REQUIRE(d.sum(Real(r + 1)) == Real(p * (p + 1) / 2));
  REQUIRE(d.sum(long(r + 1) * 1000000000L) == long(p) * (p + 1) / 2 * 1000000000L);  // beyond int
  REQUIRE(d.max(Real(r) + 0.5) == Real(p - 1) + 0.5);
  REQUIRE(d.min(Real(r) - 0.25) == -0.25);
  REQUIRE(d.max(long(r)) == p - 1);
  REQUIRE(d.min(long(-r)) == -(p - 1));
  Real v[3] = {1.0, Real(r), -0.5 * r};
  d.sum(v, 3);
  REQUIRE(v[0] == Real(p));
  REQUIRE(v[1] == Real(p * (p - 1) / 2));
  REQUIRE(v[2] == -0.25 * p * (p - 1));
  long w[2] = {2, long(r) * r};
  d.sum(w, 2);
  REQUIRE(w[0] == 2L * p);
  REQUIRE(w[1] == long(p - 1) * p * (2 * p - 1) / 6);
}
