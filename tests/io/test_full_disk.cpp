// A full disk during output (issue 10, item 2): every writer of core/io,
// made to fail mid-write by a file-size limit (RLIMIT_FSIZE with SIGXFSZ
// ignored: write(2) fails with EFBIG like ENOSPC would), throws one IoError
// line naming the file, leaves no temporary file behind and keeps the
// previous complete version under the final name. JSON and CSV are covered
// in test_json_csv.cpp; here PNG, the HDF5 snapshot (+ fields.xdmf) and the
// checkpoint, the three binary writers.
#include <catch2/catch.hpp>

#include <filesystem>
#include <random>
#include <string>

#include "core/io/atomic_file.hpp"
#include "core/io/checkpoint.hpp"
#include "core/io/hdf5_snapshot.hpp"
#include "core/io/png_writer.hpp"
#include "tests/io/io_test_util.hpp"

using namespace drum;
using namespace drum::io;

namespace {

// The new version of these files is larger than this; the old one was
// written before the limit.
constexpr rlim_t kLimit = 1500;

void require_disk_full_error(const std::string& msg, const std::string& path) {
  INFO(msg);
  REQUIRE(msg.find(path) != std::string::npos);
  REQUIRE(msg.find('\n') == std::string::npos);
  REQUIRE(msg.find("too large") != std::string::npos);  // strerror(EFBIG), the cause
}

void fill_field(ScalarField f, double v) { Kokkos::deep_copy(f, v); }

Grid small_grid() { return make_global_grid(2, {{24, 20, 1}}, 0.01, {{-0.12, -0.1, 0}}, 2); }

}  // namespace

TEST_CASE("full disk: a PNG that does not fit keeps the previous picture", "[io][unit]") {
  test::TempDir dir(MPI_COMM_SELF);
  const std::string path = dir / "section_00000.png";
  Canvas small(8, 8, colours::white);
  write_png(path, small);
  const std::string before = read_file(path);
  Canvas big(300, 200, colours::white);
  std::mt19937 rng(7);  // noise: incompressible, so the PNG is ~180 kB
  for (int x = 0; x < 300; ++x)
    for (int y = 0; y < 200; ++y) big.set(x, y, Rgb{std::uint8_t(rng()), std::uint8_t(rng()), std::uint8_t(rng())});
  {
    test::FileSizeLimit limit(kLimit);
    try {
      write_png(path, big);
      FAIL("no IoError");
    } catch (const IoError& e) {
      require_disk_full_error(e.what(), path);
    }
  }
  REQUIRE(read_file(path) == before);
  REQUIRE(read_png(path).width() == 8);
  REQUIRE(test::temp_files_in(dir.path()) == 0);
}

TEST_CASE("full disk: an HDF5 snapshot that does not fit keeps the series", "[io][unit]") {
  test::TempDir dir(MPI_COMM_SELF);
  Decomposition self(MPI_COMM_SELF, small_grid());
  ScalarField alpha = make_cell_field(self.local_grid(), "test::alpha");
  fill_field(alpha, 0.5);
  SnapshotWriter w(dir.path(), self);
  const std::string first = w.write(0.0, {{"alpha", alpha}});
  const std::string xdmf = read_file(w.xdmf_path());
  const std::string snap0 = read_file(first);
  {
    test::FileSizeLimit limit(kLimit);
    try {
      w.write(0.5, {{"alpha", alpha}});
      FAIL("no IoError");
    } catch (const IoError& e) {
      require_disk_full_error(e.what(), SnapshotWriter::snapshot_name(1));
    }
  }
  REQUIRE(read_file(first) == snap0);
  REQUIRE(read_file(w.xdmf_path()) == xdmf);  // still lists snapshot 0 only
  REQUIRE(!std::filesystem::exists(dir / ("fields/" + SnapshotWriter::snapshot_name(1))));
  REQUIRE(test::temp_files_in(dir / "fields") == 0);
  REQUIRE(test::temp_files_in(dir.path()) == 0);
  // The disk has room again: the series continues.
  w.write(1.0, {{"alpha", alpha}});
  REQUIRE(read_file(w.xdmf_path()) != xdmf);
}

TEST_CASE("full disk: a checkpoint that does not fit keeps the previous one readable", "[io][unit]") {
  test::TempDir dir(MPI_COMM_SELF);
  Decomposition self(MPI_COMM_SELF, small_grid());
  const Grid& g = self.local_grid();
  const std::string scene = "[drum]\nradius = 0.1\n";
  State s = make_state(g, false);
  fill_field(s.alpha, 0.25);
  s.t = 1.0;
  s.step = 10;
  const std::string path = dir / "checkpoint.h5";
  write_checkpoint(path, self, s, scene);
  const std::string before = read_file(path);
  State later = make_state(g, false);
  fill_field(later.alpha, 0.75);
  later.t = 2.0;
  later.step = 20;
  {
    test::FileSizeLimit limit(kLimit);
    try {
      write_checkpoint(path, self, later, scene);
      FAIL("no IoError");
    } catch (const IoError& e) {
      require_disk_full_error(e.what(), path);
    }
  }
  REQUIRE(read_file(path) == before);
  REQUIRE(test::temp_files_in(dir.path()) == 0);
  State r = make_state(g, false);
  const CheckpointInfo info = read_checkpoint(path, self, r, scene);
  REQUIRE(info.step == 10);
  auto a = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), r.alpha);
  REQUIRE(a(3, 3, 0) == 0.25);
}
