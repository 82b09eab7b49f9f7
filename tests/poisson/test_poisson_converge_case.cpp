// The poisson-mms converge case returns second-order rows (INTERFACE.md).
#include <catch2/catch.hpp>

#include <cmath>

#include "core/converge/converge.hpp"

TEST_CASE("converge case poisson-mms is registered and second order", "[poisson][unit]") {
  const drum::ConvergeCase* c = drum::find_converge_case("poisson-mms");
  REQUIRE(c != nullptr);
  const drum::ConvergeRow a = c->run(32, MPI_COMM_WORLD), b = c->run(64, MPI_COMM_WORLD);
  CHECK(a.n == 32);
  CHECK(b.cells > 3 * a.cells);
  CHECK(std::log2(a.error_l1 / b.error_l1) > 1.8);
  CHECK(std::log2(a.error_max / b.error_max) > 1.7);
  CHECK(b.wall_s > 0);
}
