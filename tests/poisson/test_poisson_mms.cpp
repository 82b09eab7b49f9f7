// Manufactured solution on the disc (2D) and on the half drum (3D): second
// order in the max and L1 norms, cut cells included (poisson_mms.hpp).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

#include "core/pressure/poisson_mms.hpp"

using namespace drum;
using namespace drum::pressure;

namespace {
double order(double e_coarse, double e_fine) { return std::log2(e_coarse / e_fine); }
}  // namespace

TEST_CASE("poisson MMS on the cut-cell disc converges at second order", "[poisson][verification]") {
  for (bool cut : {true}) {
    MmsResult prev;
    for (int n : {32, 64, 128, 256}) {
      const MmsResult r = run_poisson_mms(2, n, MPI_COMM_WORLD, cut);
      std::printf("2D n=%d it=%d res=%.2e l1=%.3e max=%.3e maxcut=%.3e\n", n, r.iterations, r.residual, r.error_l1, r.error_max, r.error_max_cut);
      REQUIRE(r.residual <= 1e-8);
      if (prev.n > 0) {
        // 2 minus a margin for the O(h^2 log h) pollution of the cut-cell layer.
        CHECK(order(prev.error_l1, r.error_l1) > 1.8);
        CHECK(order(prev.error_max, r.error_max) > 1.7);
      }
      prev = r;
    }
  }
}

TEST_CASE("poisson MMS on the 3D half drum converges at second order", "[poisson][verification]") {
  MmsResult prev;
  for (int n : {16, 32, 64}) {
    const MmsResult r = run_poisson_mms(3, n, MPI_COMM_WORLD, true);
    std::printf("3D n=%d it=%d res=%.2e l1=%.3e max=%.3e maxcut=%.3e\n", n, r.iterations, r.residual, r.error_l1, r.error_max, r.error_max_cut);
    REQUIRE(r.residual <= 1e-8);
    if (prev.n > 0) {
      CHECK(order(prev.error_l1, r.error_l1) > 1.8);
      CHECK(order(prev.error_max, r.error_max) > 1.7);
    }
    prev = r;
  }
}
