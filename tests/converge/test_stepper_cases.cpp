// The time-step verification cases (core/converge/stepper_cases.hpp) at
// their coarse rungs: spin-up converges to the Fourier–Bessel series at the
// observed order, solid-body rotation and rest are kept to round-off, and
// 1 and 2 ranks give the same errors. The full ladders are validation
// entries (tests.cmake).
#include <catch2/catch.hpp>
#include <mpi.h>

#include <cmath>

#include "core/converge/converge.hpp"
#include "core/converge/stepper_cases.hpp"

using namespace drum;
using drum::converge::StepperCaseResult;

namespace {

double order(const ConvergeRow& coarse, const ConvergeRow& fine, double ConvergeRow::*e) {
  return std::log(coarse.*e / fine.*e) / std::log(double(fine.n) / double(coarse.n));
}

constexpr double kOmegaR_spin = 0.1 * 0.0975;   // wall speed of the spin-up case [m/s]
constexpr double kOmegaR_rigid = 1.45 * 0.0975;  // wall speed of the solid-body case [m/s]

}  // namespace

TEST_CASE("converge spin-up: registered, dt ~ h^2, second order at 16 -> 32", "[spin-up][verification]") {
  REQUIRE(find_converge_case("spin-up") != nullptr);
  const StepperCaseResult a = converge::run_spin_up(16, MPI_COMM_WORLD);
  const StepperCaseResult b = converge::run_spin_up(32, MPI_COMM_WORLD);
  // t_end = 0.1 R^2/nu reached exactly; dt = t_end/steps <= h^2/(16 nu) and
  // steps = ceil(...): 4x the steps per halving of h.
  const double t_end = 0.1 * 1e-3 / 0.1;  // 0.1 R^2/nu with nu = Omega R^2 / Re, Re = 1e-3
  CHECK(a.t == Approx(t_end).epsilon(1e-12));
  CHECK(b.t == Approx(t_end).epsilon(1e-12));
  CHECK(b.steps >= 4 * a.steps - 4);
  CHECK(b.steps <= 4 * a.steps + 4);
  const double o1 = order(a.row, b.row, &ConvergeRow::error_l1), o2 = order(a.row, b.row, &ConvergeRow::error_l2);
  const double om = order(a.row, b.row, &ConvergeRow::error_max);
  INFO("n 16: L1 " << a.row.error_l1 << " L2 " << a.row.error_l2 << " max " << a.row.error_max << " (" << a.steps
                   << " steps); n 32: L1 " << b.row.error_l1 << " L2 " << b.row.error_l2 << " max "
                   << b.row.error_max << " (" << b.steps << " steps); orders L1 " << o1 << " L2 " << o2 << " max "
                   << om << "; most viscous iterations " << b.viscous_max << ", poisson " << b.poisson_max);
  CHECK(std::isfinite(b.row.error_l1));
  CHECK(b.row.error_l1 < a.row.error_l1);
  CHECK(b.row.error_l2 < a.row.error_l2);
  CHECK(b.core_l1 < a.core_l1);
  // Second order in space (issue 5). Measured with dt = h^2/(16 nu) against
  // open-part face means: L1 3.52e-5 -> 9.06e-6 (order 1.96), L2 order 1.40,
  // max 1.05e-4 -> 6.73e-5 (order 0.64: the cut-cell wall faces, order 1.15
  // from 32 to 64). Bounds: the observed orders less ~0.15, sizes +20 %.
  CHECK(o1 > 1.8);
  CHECK(o2 > 1.2);
  CHECK(b.row.error_l1 < 1.1e-5);
  CHECK(b.row.error_max < 8e-5);
  CHECK(b.row.error_max < kOmegaR_spin);  // sanity: below the wall speed
}

TEST_CASE("converge solid-body: one fluid in rigid rotation stays rigid (round-off)", "[solid-body][verification]") {
  REQUIRE(find_converge_case("solid-body") != nullptr);
  const StepperCaseResult r = converge::run_solid_body(32, MPI_COMM_WORLD, false);
  INFO("solid-body n 32, one fluid: max |u - Omega x r| = " << r.row.error_max << " m/s over " << r.steps
       << " steps (t = " << r.t << " s; Omega R = " << kOmegaR_rigid << " m/s), mean " << r.row.error_l1
       << " m/s at the end. Round-off would be < 1e-10: if this fails, the time step does not keep a rigid "
          "rotation exact (docs/stepper.md, solid-body).");
  CHECK(r.steps == 50);
  CHECK(r.row.error_max < 1e-10);
}

TEST_CASE("converge solid-body: half bed of matched density stays rigid (round-off)", "[solid-body][verification]") {
  REQUIRE(find_converge_case("solid-body-bed") != nullptr);
  const StepperCaseResult r = converge::run_solid_body(32, MPI_COMM_WORLD, true);
  INFO("solid-body-bed n 32: max |u - Omega x r| = " << r.row.error_max << " m/s over " << r.steps
       << " steps (Omega R = " << kOmegaR_rigid << " m/s), granular volume drift " << r.mass_drift
       << ". Round-off would be < 1e-10: if this fails, the time step does not keep a rigid rotation exact.");
  CHECK(r.mass_drift < 1e-12);
  CHECK(r.row.error_max < 1e-10);
}

TEST_CASE("converge rest: half-filled drum at Omega = 0 stays at rest for 1000 steps", "[rest][verification]") {
  REQUIRE(find_converge_case("rest") != nullptr);
  const StepperCaseResult r = converge::run_rest(32, MPI_COMM_WORLD);  // throws on NaN or a volume drift > 1e-12
  INFO("rest n 32: max |u| " << r.row.error_max << " m/s over " << r.steps << " steps (t = " << r.t
       << " s), mean |u| " << r.row.error_l1 << ", volume drift " << r.mass_drift << ", most poisson iterations "
       << r.poisson_max);
  CHECK(r.steps == 1000);
  CHECK(r.t == Approx(10.0).epsilon(1e-12));  // dt = dt_max = 0.01 s at rest
  CHECK(r.row.error_max < 1e-10);
}

// The same rung on this communicator and on MPI_COMM_SELF (run by every
// rank): the decomposition must not change the errors beyond round-off.
TEST_CASE("converge spin-up and rest: the same errors on 1 and N ranks", "[spin-up][mpi]") {
  const StepperCaseResult w = converge::run_spin_up(16, MPI_COMM_WORLD);
  const StepperCaseResult s = converge::run_spin_up(16, MPI_COMM_SELF);
  INFO("spin-up n 16 L1: world " << w.row.error_l1 << " self " << s.row.error_l1 << "; max: world "
                                 << w.row.error_max << " self " << s.row.error_max);
  CHECK(w.steps == s.steps);
  CHECK(std::fabs(w.row.error_l1 - s.row.error_l1) <= 1e-8 * s.row.error_l1);
  CHECK(std::fabs(w.row.error_max - s.row.error_max) <= 1e-8 * s.row.error_max);
  const StepperCaseResult rw = converge::run_rest(16, MPI_COMM_WORLD, 100);
  INFO("rest n 16, 100 steps, max |u|: world " << rw.row.error_max);
  CHECK(rw.row.error_max < 1e-10);
}

// The default ladder; observed L1 orders 1.96 and 2.01.
TEST_CASE("converge spin-up ladder 16, 32, 64: observed order", "[spin-up][validation]") {
  const ConvergeCase* c = find_converge_case("spin-up");
  REQUIRE(c != nullptr);
  std::vector<ConvergeRow> rows;
  for (int n : c->default_cells) rows.push_back(c->run(n, MPI_COMM_WORLD));
  REQUIRE(rows.size() >= 3);
  for (size_t k = 1; k < rows.size(); ++k) {
    const double o1 = order(rows[k - 1], rows[k], &ConvergeRow::error_l1);
    INFO("n " << rows[k].n << " L1 " << rows[k].error_l1 << " order " << o1 << " max " << rows[k].error_max);
    CHECK(o1 > 1.8);
  }
  CHECK(rows.back().error_max < rows.front().error_max);
}

TEST_CASE("converge solid-body and rest ladders at 64 and 128", "[solid-body][validation]") {
  for (int n : {64, 128}) {
    const StepperCaseResult r = converge::run_solid_body(n, MPI_COMM_WORLD, false);
    INFO("solid-body n " << n << ": max |u - Omega x r| " << r.row.error_max << " m/s");
    CHECK(r.row.error_max < 1e-10);
  }
  const StepperCaseResult r = converge::run_rest(64, MPI_COMM_WORLD);
  INFO("rest n 64: max |u| " << r.row.error_max << " m/s");
  CHECK(r.row.error_max < 1e-10);
}

// Exploration (hidden): where the spin-up error sits (near the wall or in
// the core) and how much of it is the time step (dt halved).
TEST_CASE("converge spin-up explore", "[.spin-up-explore]") {
  for (int n : {16, 32, 64}) {
    for (double f : {0.25, 0.0625}) {
      const StepperCaseResult r = converge::run_spin_up(n, MPI_COMM_WORLD, f);
      std::printf("n %3d dt_factor %.4f steps %5ld  L1 %.4e L2 %.4e max %.4e  core(r<R-3h) L1 %.4e max %.4e\n", n, f,
                  r.steps, r.row.error_l1, r.row.error_l2, r.row.error_max, r.core_l1, r.core_max);
    }
  }
}
