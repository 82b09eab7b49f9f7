// The geometry and the flat bed are functions of global indices: 1, 2 and 4
// ranks (sub-communicators of one mpirun -np 4, several process grids) give
// bitwise identical fields, and a halo exchange changes no ghost value.
#include <catch2/catch.hpp>

#include <map>
#include <string>
#include <vector>

#include "core/gather.hpp"
#include "core/initial_state.hpp"
#include "core/par_for.hpp"
#include "tests/geometry/geometry_test_util.hpp"

using namespace drum;
using namespace drum::test;

namespace {

using Fields = std::map<std::string, std::vector<Real>>;

ScalarField dist_component(const Grid& g, View4<Real> dist, int f, int d) {
  ScalarField out = make_face_field(g, f, "test::dist");
  par_for("test::dist_component", g.all_faces(f), KOKKOS_LAMBDA(const int i, const int j, const int k) {
    out(i, j, k) = dist(i, j, k, d);
  });
  return out;
}

// Ghost values before and after an exchange differ nowhere (counted on this rank).
long exchange_changes(const Decomposition& d, ScalarField f, int centring) {
  ScalarField copy("test::copy", f.extent(0), f.extent(1), f.extent(2));
  Kokkos::deep_copy(copy, f);
  d.exchange(copy, centring);
  auto a = to_host(f), b = to_host(copy);
  long n = 0;
  for (size_t q = 0; q < a.size(); ++q) n += a.data()[q] != b.data()[q];
  return n;
}

// Everything the geometry and the bed produce, gathered on the sub-communicator's root.
Fields run_on(MPI_Comm comm, const DrumGridSpec& spec, Int3 dims, long& ghost_changes, long& open, Real& vol) {
  DrumShape shape;
  const Grid global = make_drum_grid(spec, &shape);
  Decomposition d(comm, global, {{0, 0, 0}}, dims);
  CutCellGeometry cg = build_drum_geometry(d, shape);
  build_wall_dist(d.local_grid(), cg);
  State s = make_state(d.local_grid(), true);
  init_flat_bed(d, cg, shape, 0.314, s);
  Fields out;
  const char* fam[3] = {"x", "y", "z"};
  out["kappa"] = gather_global(d, cg.kappa);
  out["alpha"] = gather_global(d, s.alpha);
  out["c"] = gather_global(d, s.c);
  for (int a = 0; a < 2; ++a) out[std::string("wall_") + fam[a]] = gather_global(d, cg.wall_area[a]);
  for (int f = 0; f < spec.dim; ++f) {
    out[std::string("aperture_") + fam[f]] = gather_global(d, cg.aperture[f], f);
    for (int q = 0; q < 4; ++q)
      out[std::string("dist_") + fam[f] + std::to_string(q)] =
          gather_global(d, dist_component(d.local_grid(), cg.wall_dist[f], f, q), f);
  }
  ghost_changes = exchange_changes(d, cg.kappa, -1) + exchange_changes(d, s.alpha, -1);
  for (int f = 0; f < spec.dim; ++f) ghost_changes += exchange_changes(d, cg.aperture[f], f);
  ghost_changes = d.sum(ghost_changes);
  open = cg.open_cells;
  vol = cg.open_volume;
  return out;
}

}  // namespace

TEST_CASE("geometry and flat bed are identical on 1, 2 and 4 ranks", "[geometry][mpi]") {
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  struct Layout {
    int ranks;
    Int3 dims;
  };
  for (int dim : {2, 3}) {
    const DrumGridSpec spec = dim == 2 ? drum_spec(2, 33, 0.0975, 0, 0.3, 0.71) : drum_spec(3, 17, 0.0975, 0.2, 0.3, 0.71);
    std::vector<Layout> layouts = {{1, {{0, 0, 0}}}, {2, {{0, 0, 0}}}, {4, {{0, 0, 0}}}, {4, {{1, 4, 1}}}};
    if (dim == 3) layouts.push_back({4, {{1, 1, 4}}});
    Fields ref;
    long ref_open = 0;
    Real ref_vol = 0;
    for (const Layout& l : layouts) {
      if (l.ranks > size) continue;
      MPI_Comm sub;
      MPI_Comm_split(MPI_COMM_WORLD, rank < l.ranks ? 0 : MPI_UNDEFINED, rank, &sub);
      if (sub == MPI_COMM_NULL) continue;
      long ghosts = 0, open = 0;
      Real vol = 0;
      const Fields got = run_on(sub, spec, l.dims, ghosts, open, vol);
      MPI_Comm_free(&sub);
      CAPTURE(dim, l.ranks, l.dims[0], l.dims[1], l.dims[2]);
      CHECK(ghosts == 0);
      if (rank != 0) continue;
      if (ref.empty()) {
        ref = got;
        ref_open = open;
        ref_vol = vol;
        REQUIRE(ref.at("kappa").size() == size_t(global_array_size(make_drum_grid(spec, nullptr), -1)));
        continue;
      }
      CHECK(open == ref_open);
      // Only the summation order differs (per rank, then across ranks): a
      // few thousand terms give a few ulp, far below the n eps bound (~1e-12).
      CHECK(std::fabs(vol - ref_vol) <= 1e-14 * ref_vol);
      for (const auto& kv : ref) {
        CAPTURE(kv.first);
        const std::vector<Real>& g = got.at(kv.first);
        REQUIRE(g.size() == kv.second.size());
        long differ = 0;
        for (size_t q = 0; q < g.size(); ++q) differ += g[q] != kv.second[q];
        CHECK(differ == 0);
      }
    }
  }
}
