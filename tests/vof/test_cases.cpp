// The VoF verification cases against Basilisk's published errors (ISSUE 4
// accuracy bar: ours must be equal or lower at every N) and the Rider-Kothe
// vortex, with mass kept to 1e-12 and bounds within 1e-12 (run_vof_box_case
// throws otherwise). N = 32, 64 in the verification set; N = 128 (minutes on
// one core) in validation.
#include <catch2/catch.hpp>

#include "core/converge/converge.hpp"
#include "core/vof/vof_case.hpp"

namespace drum {
vof::VofBoxCase basilisk_rotate_spec();
vof::VofBoxCase basilisk_reversed_spec();
vof::VofBoxCase vortex_spec();
}  // namespace drum

using namespace drum;

namespace {
void check_case(const vof::VofBoxCase& spec, int n, double bar) {
  const vof::VofCaseResult r = vof::run_vof_box_case(spec, n, MPI_COMM_WORLD);
  INFO("n = " << n << ": L1 = " << r.row.error_l1 << " (bar " << bar << "), mass drift " << r.mass_drift
              << ", alpha in [" << r.alpha_min << ", " << r.alpha_max << "], " << r.steps << " steps, "
              << r.row.wall_s << " s");
  CHECK(r.row.error_l1 <= bar);
  CHECK(r.mass_drift < 1e-12);
  CHECK(r.alpha_min >= -1e-12);
  CHECK(r.alpha_max <= 1 + 1e-12);
  WARN("n = " << n << ": L1 = " << r.row.error_l1 << " (Basilisk/bar " << bar << "), drift " << r.mass_drift);
}
}  // namespace

TEST_CASE("basilisk-rotate beats Basilisk's L1 at N = 32, 64", "[vof][verification]") {
  check_case(basilisk_rotate_spec(), 32, 1.98e-3);
  check_case(basilisk_rotate_spec(), 64, 4.36e-4);
}
TEST_CASE("basilisk-rotate beats Basilisk's L1 at N = 128", "[vof][validation]") {
  check_case(basilisk_rotate_spec(), 128, 1.29e-4);
}
TEST_CASE("basilisk-reversed beats Basilisk's L1 at N = 32, 64", "[vof][verification]") {
  check_case(basilisk_reversed_spec(), 32, 5.73e-2);
  check_case(basilisk_reversed_spec(), 64, 9.88e-3);
}
TEST_CASE("basilisk-reversed beats Basilisk's L1 at N = 128", "[vof][validation]") {
  check_case(basilisk_reversed_spec(), 128, 1.22e-3);
}
