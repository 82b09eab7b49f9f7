// The diagnostics on a real (short) santos run: the bed starts flat, is
// carried up on the x > 0 side, so the angle becomes positive; the mass is
// the stepper's; every figure stays finite.
#include <catch2/catch.hpp>
#include <mpi.h>

#include <cmath>
#include <sstream>
#include <string>

#include "core/diagnostics/diagnostics_output.hpp"
#include "core/stepper/stepper.hpp"
#include "tests/diagnostics/diagnostics_test_util.hpp"

using namespace drum;

TEST_CASE("diagnostics: figures of a short santos run", "[diagnostics][verification]") {
  const Scene sc = test::diag_scene(2, 32, 4.08, 0.314);
  DrumSetup s = make_drum_setup(sc, MPI_COMM_WORLD);
  Stepper st(s, sc);
  const DrumDiagnostics diag(s, sc);
  const DrumFigures f0 = diag.compute(s.state, 0);
  CHECK(std::fabs(f0.angle_deg) < 1e-9);
  Real t = 0;
  DrumFigures f = f0;
  AngleTracker tr;
  std::string log;
  for (int n = 0; n < 60; ++n) {
    const StepStats ss = st.step();
    t += ss.dt;
    if (n % 10 == 9) {
      f = diag.compute(s.state, t);
      tr.add(t, f.angle_deg, f.kinetic_energy);
      std::ostringstream line;
      line << "t " << t << " angle " << f.angle_deg << " s_shape " << f.s_shape << " depth "
           << f.flowing_layer_depth << " airborne " << f.airborne_fraction << " cover " << f.wall_coverage
           << " KE " << f.kinetic_energy << "\n";
      log += line.str();
    }
  }
  INFO(log);
  CHECK(f.angle_deg > 1);
  CHECK(std::fabs(f.granular_mass - f0.granular_mass) < 1e-10 * f0.granular_mass);
  CHECK(std::isfinite(f.kinetic_energy));
  CHECK(f.kinetic_energy > 0);
}
