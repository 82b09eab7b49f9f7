// converge zalesak (core/converge/case_zalesak.cpp): the slotted disk clipped
// by the drum wall, once round. run_zalesak throws on mass or species drift
// > 1e-12 or bounds violated by > 1e-12, so a run that returns kept them; the
// shape error must fall (order >= 1.2 from 32 to 64, >= 1.4 from 64 to 128:
// a slotted disk with corners, the slot under-resolved at 32) and agree on
// 1 and N ranks.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/converge/converge.hpp"
#include "core/vof/vof_case.hpp"

#include "core/vof/advect_vof.hpp"

namespace drum {
vof::VofCaseResult run_zalesak(int n, MPI_Comm comm);
vof::VofCaseResult run_zalesak(int n, MPI_Comm comm, const vof::VofOptions& opt);
}

using namespace drum;

namespace {
// Measured (docs/vof.md): L1 6.08e-2, 2.46e-2, 8.73e-3 at n = 32, 64, 128
// (orders 1.31, 1.49: the slot is 1.6, 3.2, 6.4 cells wide).
void check_pair(int n, double order_min, double l1_max) {
  const vof::VofCaseResult a = run_zalesak(n, MPI_COMM_WORLD), b = run_zalesak(2 * n, MPI_COMM_WORLD);
  const double order = std::log2(a.row.error_l1 / b.row.error_l1);
  WARN("zalesak L1 " << a.row.error_l1 << " (" << n << "), " << b.row.error_l1 << " (" << 2 * n << "), order " << order
                     << "; drift " << a.mass_drift << ", " << b.mass_drift << "; alpha in ["
                     << std::min(a.alpha_min, b.alpha_min) << ", 1 + " << std::max(a.alpha_max, b.alpha_max) - 1
                     << "]; " << a.row.wall_s << " s, " << b.row.wall_s << " s");
  CHECK(order >= order_min);
  CHECK(b.row.error_l1 < l1_max);
}
}  // namespace

TEST_CASE("converge zalesak: bounded, conservative, converging through cut cells", "[vof][verification]") {
  check_pair(32, 1.2, 0.03);
}
TEST_CASE("converge zalesak at n = 64, 128", "[vof][validation]") { check_pair(64, 1.4, 0.01); }

TEST_CASE("converge zalesak gives the same error on 1 and N ranks", "[vof][mpi]") {
  const vof::VofCaseResult a = run_zalesak(32, MPI_COMM_WORLD), b = run_zalesak(32, MPI_COMM_SELF);
  CHECK(std::fabs(a.row.error_l1 - b.row.error_l1) < 1e-14);
  CHECK(a.steps == b.steps);
}

TEST_CASE("converge zalesak rejects a ladder rung below 16 cells", "[vof][unit]") {
  CHECK_THROWS_WITH(run_zalesak(8, MPI_COMM_SELF), Catch::Contains("at least 16"));
}

// The before/after of the open-polygon PLIC (docs/vof.md), run by hand:
// drum_tests "[zalesak_ab]".
TEST_CASE("converge zalesak with and without the open-polygon PLIC", "[.][zalesak_ab]") {
  for (int n : {32, 64, 128})
    for (int v : {0, 1, 2}) {
      vof::VofOptions opt;
      opt.open_polygon = v > 0;
      opt.wall_fit = v == 2;
      const vof::VofCaseResult r = run_zalesak(n, MPI_COMM_WORLD, opt);
      const char* name = v == 0 ? " rectangle" : v == 1 ? " open polygon" : " open polygon, fitted normals";
      WARN("zalesak n " << n << name << ": L1 " << r.row.error_l1 << ", L2 "
                        << r.row.error_l2 << ", max " << r.row.error_max << ", drift " << r.mass_drift
                        << ", alpha in [" << r.alpha_min << ", 1 + " << r.alpha_max - 1 << "], " << r.row.wall_s << " s");
      CHECK(r.mass_drift < 1e-12);
    }
}
