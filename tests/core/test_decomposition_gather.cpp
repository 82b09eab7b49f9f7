// gather_global / scatter_global: a gathered field equals the function of
// the global position everywhere (cells and every face family, 2D and 3D);
// scatter then gather is the identity; scattered values land on every owned
// cell and face (shared block faces on both sides); bad input is rejected on
// all ranks alike. Then sub-communicators: decompositions of {0}, {1,2}, ...
// live side by side with one of MPI_COMM_WORLD, and an exchange-driven
// smoother gives bitwise the same field on every one of them.
#include <catch2/catch.hpp>

#include <algorithm>
#include <random>
#include <vector>

#include "core/gather.hpp"
#include "core/par_for.hpp"
#include "tests/core/test_decomposition_util.hpp"

using namespace drum;

namespace {

ScalarField make_field(const Grid& g, int centring) {
  return centring < 0 ? make_cell_field(g, "f") : make_face_field(g, centring, "f");
}

// Owned range of the block with the position values; ghosts keep the sentinel.
ScalarField position_field(const Grid& g, int centring) {
  ScalarField f = make_field(g, centring);
  auto f_h = Kokkos::create_mirror_view(f);
  Kokkos::deep_copy(f_h, test::kSentinel);
  const Range3 r = centring < 0 ? g.cells() : g.faces(centring);
  for (int k = r.lo[2]; k < r.hi[2]; ++k)
    for (int j = r.lo[1]; j < r.hi[1]; ++j)
      for (int i = r.lo[0]; i < r.hi[0]; ++i)
        f_h(i, j, k) = test::position_value(centring, g.global_index(0, i), g.global_index(1, j), g.global_index(2, k));
  Kokkos::deep_copy(f, f_h);
  return f;
}

Int3 global_extents(const Grid& g, int centring) {
  Int3 e = g.n_global;
  if (centring >= 0) e[centring] += 1;
  return e;
}

std::vector<Real> seeded_global(const Grid& g, int centring, unsigned seed) {
  const Int3 e = global_extents(g, centring);
  std::vector<Real> v(long(e[0]) * e[1] * e[2]);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<Real> u(-1.0, 1.0);
  for (Real& x : v) x = u(rng);
  return v;
}

}  // namespace

TEST_CASE("gather_global returns the global interior array on root", "[decomposition][gather][mpi]") {
  for (int dim : {2, 3}) {
    Decomposition d(MPI_COMM_WORLD, make_global_grid(dim, {{11, 9, 7}}, 0.1, {{0, 0, 0}}, 2), {{1, 0, 0}});
    const int root = d.size() - 1;  // not always rank 0
    for (int centring = -1; centring < dim; ++centring) {
      const ScalarField f = position_field(d.local_grid(), centring);
      const std::vector<Real> all = gather_global(d, f, centring, root);
      if (d.rank() != root) {
        CHECK(all.empty());
        continue;
      }
      const Int3 e = global_extents(d.global_grid(), centring);
      CHECK(long(all.size()) == long(e[0]) * e[1] * e[2]);
      CHECK(global_array_size(d.global_grid(), centring) == long(all.size()));
      long bad = 0;
      for (int k = 0; k < e[2]; ++k)
        for (int j = 0; j < e[1]; ++j)
          for (int i = 0; i < e[0]; ++i) bad += all[i + long(e[0]) * (j + long(e[1]) * k)] != test::position_value(centring, i, j, k);
      INFO("dim " << dim << " centring " << centring);
      CHECK(bad == 0);
    }
  }
}

TEST_CASE("scatter_global then gather_global is the identity", "[decomposition][gather][mpi]") {
  for (int dim : {2, 3}) {
    Decomposition d(MPI_COMM_WORLD, make_global_grid(dim, {{10, 7, 6}}, 0.1, {{0, 0, 0}}, 1));
    const Grid& g = d.local_grid();
    for (int centring = -1; centring < dim; ++centring) {
      const std::vector<Real> global = seeded_global(g, centring, 4242u + unsigned(centring + 1));
      ScalarField f = make_field(g, centring);
      Kokkos::deep_copy(f, test::kSentinel);
      scatter_global(d, d.rank() == 0 ? global : std::vector<Real>{}, f, centring, 0);
      // Every owned value (shared block faces included) came from the global array; ghosts untouched.
      auto f_h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), f);
      const Range3 own = centring < 0 ? g.cells() : g.faces(centring);
      const Int3 e = global_extents(g, centring);
      long bad = 0;
      for (int k = 0; k < int(f_h.extent(2)); ++k)
        for (int j = 0; j < int(f_h.extent(1)); ++j)
          for (int i = 0; i < int(f_h.extent(0)); ++i) {
            const long gpos = g.global_index(0, i) + long(e[0]) * (g.global_index(1, j) + long(e[1]) * g.global_index(2, k));
            bad += f_h(i, j, k) != (own.contains(i, j, k) ? global[gpos] : test::kSentinel);
          }
      REQUIRE(test::comm_sum(d.comm(), bad) == 0);
      const std::vector<Real> back = gather_global(d, f, centring, 0);
      if (d.rank() == 0) CHECK(back == global);
    }
  }
}

TEST_CASE("gather and scatter reject bad input on every rank", "[decomposition][gather][mpi]") {
  Decomposition d(MPI_COMM_WORLD, make_global_grid(2, {{8, 8, 1}}, 0.1, {{0, 0, 0}}, 2));
  ScalarField f = make_cell_field(d.local_grid(), "f");
  REQUIRE_THROWS_AS(gather_global(d, f, -1, d.size()), std::invalid_argument);
  REQUIRE_THROWS_AS(gather_global(d, f, 0), std::invalid_argument);  // cell field as x faces
  REQUIRE_THROWS_AS(gather_global(d, f, 2), std::invalid_argument);  // no z faces in 2D
  // Root's wrong size is reported on all ranks (nobody hangs in the collective).
  const std::vector<Real> short_array(10, 1.0);
  REQUIRE_THROWS_AS(scatter_global(d, short_array, f, -1, 0), std::invalid_argument);
}

namespace {

// n sweeps of a periodic 2D/3D neighbour average (ghosts refreshed by
// exchange each sweep). Every value depends on the whole field after a few
// sweeps, so a wrong halo anywhere changes the result.
void smooth(const Decomposition& d, ScalarField f, int sweeps) {
  const Grid g = d.local_grid();
  ScalarField tmp = make_cell_field(g, "tmp");
  const int dim = g.dim;
  for (int s = 0; s < sweeps; ++s) {
    d.exchange(f);
    par_for("test::smooth", g.cells(), KOKKOS_LAMBDA(const int i, const int j, const int k) {
      Real acc = f(i - 1, j, k) + f(i + 1, j, k) + f(i, j - 1, k) + f(i, j + 1, k);
      if (dim == 3) acc += f(i, j, k - 1) + f(i, j, k + 1);
      tmp(i, j, k) = 0.5 * f(i, j, k) + 0.5 * acc / (2 * dim);
    });
    Kokkos::deep_copy(f, tmp);
  }
}

}  // namespace

TEST_CASE("decompositions on sub-communicators live side by side and agree bitwise", "[decomposition][subcomm][mpi]") {
  int world_rank = 0, world_size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &world_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &world_size);
  // {0}, {1, 2}, {3, 4}, ...: on 4 ranks a 1-, a 2- and a 1-rank group.
  const int colour = world_rank == 0 ? 0 : 1 + (world_rank - 1) / 2;
  MPI_Comm sub = MPI_COMM_NULL;
  MPI_Comm_split(MPI_COMM_WORLD, colour, world_rank, &sub);
  for (int dim : {2, 3}) {
    const Grid global = make_global_grid(dim, {{12, 10, 6}}, 0.1, {{0, 0, 0}}, 1);
    const Int3 periodic{{1, 1, 1}};
    Decomposition dw(MPI_COMM_WORLD, global, periodic);
    Decomposition ds(sub, global, periodic);
    CHECK(ds.size() == (colour == 0 ? 1 : std::min(2, world_size - (2 * colour - 1))));
    // Same initial field on both, from the same seeded global array.
    const std::vector<Real> init = seeded_global(global, -1, 99u);
    ScalarField fw = make_cell_field(dw.local_grid(), "fw"), fs = make_cell_field(ds.local_grid(), "fs");
    scatter_global(dw, init, fw);
    scatter_global(ds, init, fs);
    // Interleave the two so messages of one could only be mistaken for the other's if they mixed.
    for (int round = 0; round < 3; ++round) {
      smooth(ds, fs, 2);
      smooth(dw, fw, 2);
    }
    std::vector<Real> rw = gather_global(dw, fw);
    const std::vector<Real> rs = gather_global(ds, fs);
    rw.resize(global.global_cells());
    MPI_Bcast(rw.data(), int(rw.size()), MPI_DOUBLE, 0, MPI_COMM_WORLD);
    long differ = 0;
    if (ds.rank() == 0) {
      CHECK(rs.size() == rw.size());
      for (std::size_t q = 0; q < rw.size() && q < rs.size(); ++q) differ += rs[q] != rw[q];
      CHECK(rs != init);  // the smoother really changed the field
    }
    INFO("dim " << dim << " group " << colour << " of size " << ds.size());
    CHECK(differ == 0);  // bitwise: each cell sees the same operands in the same order
    REQUIRE(test::comm_sum(MPI_COMM_WORLD, differ) == 0);
  }
  MPI_Comm_free(&sub);
}
