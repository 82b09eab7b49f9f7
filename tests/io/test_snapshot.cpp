// HDF5 snapshots and fields.xdmf: the datasets read back with serial HDF5
// equal the fields, and tools/check_xdmf.py accepts the index.
#include <catch2/catch.hpp>

#include <hdf5.h>

#include <cstdlib>
#include <functional>

#include "core/io/atomic_file.hpp"
#include "core/io/hdf5_snapshot.hpp"
#include "tests/io/io_test_util.hpp"

using namespace drum;
using namespace drum::io;

namespace {

using Fn = std::function<double(int, int, int)>;  // of global indices

void fill(ScalarField f, const Grid& g, const Fn& fn) {
  auto h = Kokkos::create_mirror_view(f);
  for (int k = 0; k < int(f.extent(2)); ++k)
    for (int j = 0; j < int(f.extent(1)); ++j)
      for (int i = 0; i < int(f.extent(0)); ++i) h(i, j, k) = fn(g.global_index(0, i), g.global_index(1, j), g.global_index(2, k));
  Kokkos::deep_copy(f, h);
}

const Fn kAlpha = [](int i, int j, int k) { return 0.001 * i + 0.1 * j + 10.0 * k + 1.0 / 3.0; };
const Fn kP = [](int i, int j, int k) { return -1.5 * i * j + k; };
const Fn kU[3] = {[](int i, int j, int k) { return 0.1 * i * i + j + 7 * k; },
                  [](int i, int j, int k) { return std::sin(0.3 * j) + i - k; },
                  [](int i, int j, int k) { return 1.0 / (1 + k) + 0.5 * i - 0.25 * j; }};

// Reads a whole dataset serially; empty when absent.
std::vector<double> read_all(const std::string& file, const std::string& name, std::vector<hsize_t>& shape) {
  hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  hid_t d = H5Dopen2(f, name.c_str(), H5P_DEFAULT);
  hid_t s = H5Dget_space(d);
  shape.assign(size_t(H5Sget_simple_extent_ndims(s)), 0);
  H5Sget_simple_extent_dims(s, shape.data(), nullptr);
  std::vector<double> v(size_t(H5Sget_simple_extent_npoints(s)));
  H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Sclose(s);
  H5Dclose(d);
  H5Fclose(f);
  return v;
}

void check_file(const std::string& file, const Grid& global) {
  const int nx = global.n_global[0], ny = global.n_global[1], nz = global.n_global[2];
  std::vector<hsize_t> shape;
  for (const auto& [name, fn] : std::vector<std::pair<std::string, Fn>>{{"alpha", kAlpha}, {"p", kP}}) {
    const auto v = read_all(file, name, shape);
    REQUIRE(shape == std::vector<hsize_t>{hsize_t(nz), hsize_t(ny), hsize_t(nx)});
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) REQUIRE(v[size_t(i + nx * (j + ny * k))] == fn(i, j, k));
  }
  const auto u = read_all(file, "u", shape);
  REQUIRE(shape == std::vector<hsize_t>{hsize_t(nz), hsize_t(ny), hsize_t(nx), 3});
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const size_t c = 3 * size_t(i + nx * (j + ny * k));
        REQUIRE(u[c + 0] == 0.5 * (kU[0](i, j, k) + kU[0](i + 1, j, k)));
        REQUIRE(u[c + 1] == 0.5 * (kU[1](i, j, k) + kU[1](i, j + 1, k)));
        REQUIRE(u[c + 2] == (global.dim == 3 ? 0.5 * (kU[2](i, j, k) + kU[2](i, j, k + 1)) : 0.0));
      }
}

}  // namespace

TEST_CASE("snapshots hold the global fields; fields.xdmf indexes them", "[io][mpi]") {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  for (const int dim : {2, 3}) {
    INFO("dim " << dim);
    test::TempDir dir;
    const Grid global = dim == 2 ? make_global_grid(2, {{12, 10, 1}}, 0.01, {{-0.06, -0.05, 0}}, 2)
                                 : make_global_grid(3, {{6, 5, 4}}, 0.02, {{-0.06, -0.05, 0}}, 2);
    Decomposition d(MPI_COMM_WORLD, global);
    const Grid& g = d.local_grid();
    ScalarField alpha = make_cell_field(g, "alpha"), p = make_cell_field(g, "p");
    FaceField u(g, "u");
    fill(alpha, g, kAlpha);
    fill(p, g, kP);
    for (int f = 0; f < dim; ++f) fill(u[f], g, kU[f]);
    {
      SnapshotWriter w(dir.path(), d);
      REQUIRE(w.write(0.0, {{"alpha", alpha}, {"p", p}}, &u) == dir / "fields/snap_00000.h5");
      w.write(0.25, {{"alpha", alpha}, {"p", p}}, &u);
      REQUIRE(w.next_index() == 2);
    }
    if (rank == 0) {
      check_file(dir / "fields/snap_00001.h5", global);
      REQUIRE(test::temp_files_in(dir / "fields") == 0);
      const std::string cmd = "/usr/bin/python3 " DRUM_TEST_DIR "/../tools/check_xdmf.py " + (dir / "fields.xdmf") + " 2";
      REQUIRE(std::system(cmd.c_str()) == 0);
    }
    // A restarted run re-lists the earlier snapshots and goes on numbering.
    {
      SnapshotWriter w(dir.path(), d, 2);
      REQUIRE(w.write(0.5, {{"alpha", alpha}}, nullptr) == dir / "fields/snap_00002.h5");
    }
    if (rank == 0) {
      const std::string cmd = "/usr/bin/python3 " DRUM_TEST_DIR "/../tools/check_xdmf.py " + (dir / "fields.xdmf") + " 3";
      REQUIRE(std::system(cmd.c_str()) == 0);
      const std::string x = read_file(dir / "fields.xdmf");
      REQUIRE(x.find("<Time Value=\"0.25\"/>") != std::string::npos);
      REQUIRE(x.find(dim == 2 ? "Dimensions=\"2 11 13\"" : "Dimensions=\"5 6 7\"") != std::string::npos);
    }
    // Writing into a folder that cannot be made is one IoError on all ranks.
    if (rank == 0) write_file_atomic(dir / "blocker", "x");
    MPI_Barrier(MPI_COMM_WORLD);
    REQUIRE_THROWS_AS(SnapshotWriter(dir / "blocker", d), IoError);
  }
}

TEST_CASE("the XDMF checker rejects a broken index", "[io][unit]") {
  test::TempDir dir(MPI_COMM_SELF);
  write_file_atomic(dir / "bad.xdmf",
                    "<Xdmf><Domain><Grid GridType=\"Collection\" CollectionType=\"Temporal\"><Grid Name=\"a\">"
                    "<Time Value=\"0\"/><Topology TopologyType=\"3DCoRectMesh\" Dimensions=\"2 3 4\"/>"
                    "<Attribute Name=\"alpha\"><DataItem Format=\"HDF\" Dimensions=\"1 2 3\">missing.h5:/alpha"
                    "</DataItem></Attribute></Grid></Grid></Domain></Xdmf>");
  const std::string cmd = "/usr/bin/python3 " DRUM_TEST_DIR "/../tools/check_xdmf.py " + (dir / "bad.xdmf") + " >/dev/null";
  REQUIRE(std::system(cmd.c_str()) != 0);
  write_file_atomic(dir / "torn.xdmf", "<Xdmf><Domain>");
  const std::string cmd2 = "/usr/bin/python3 " DRUM_TEST_DIR "/../tools/check_xdmf.py " + (dir / "torn.xdmf") + " >/dev/null";
  REQUIRE(std::system(cmd2.c_str()) != 0);
}
