// Host-side tracker (angle statistics, slumping oscillation, steady state),
// the regime classifier and the output writers.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <unistd.h>

#include "core/diagnostics/diagnostics_output.hpp"
#include "core/io/csv_writer.hpp"

using namespace drum;

namespace {

// Slumping sawtooth: rises from 32 to 36 deg over 0.9 s, avalanches back in
// 0.1 s, period 1 s, sampled every 0.01 s with seeded uniform noise +-0.05.
AngleTracker sawtooth(Real t_end, Real noise, TrackerOptions o = {}) {
  AngleTracker tr(o);
  std::mt19937 gen(12345);
  std::uniform_real_distribution<Real> u(-noise, noise);
  for (int n = 1; n * 0.01 <= t_end + 1e-12; ++n) {
    const Real t = n * 0.01, ph = t - std::floor(t);
    const Real a = ph < 0.9 ? 32 + 4 * ph / 0.9 : 36 - 4 * (ph - 0.9) / 0.1;
    tr.add(t, a + u(gen), 1.0 + 0.01 * u(gen));
  }
  return tr;
}

}  // namespace

// The sampled peaks lie within one sample (0.01 s, 0.044 deg on the ramp)
// of 36 and 32 plus the noise, the period within a sample of 1 s.
TEST_CASE("diagnostics: the oscillation tracker on a sawtooth angle", "[diagnostics][unit]") {
  const AngleTracker tr = sawtooth(10, 0.05);
  const Oscillation o = tr.oscillation();
  REQUIRE(o.detected);
  CHECK(o.maxima >= 3);
  CHECK(o.minima >= 3);
  CHECK(std::fabs(o.theta_start_deg - 36) < 0.1);
  CHECK(std::fabs(o.theta_stop_deg - 32) < 0.1);
  CHECK(std::fabs(o.period - 1) < 0.011);
  const AngleStats st = tr.stats();
  // Mean of a sawtooth 32..36 is 34; its std is 4 / sqrt(12) = 1.155.
  CHECK(std::fabs(st.mean_deg - 34) < 0.05);
  CHECK(std::fabs(st.std_deg - 4 / std::sqrt(12.0)) < 0.03);
  // Noise below the swing threshold is never an oscillation.
  AngleTracker flat;
  std::mt19937 gen(7);
  std::uniform_real_distribution<Real> u(-0.3, 0.3);
  for (int n = 1; n <= 1000; ++n) flat.add(n * 0.01, 30 + u(gen), 1);
  CHECK_FALSE(flat.oscillation().detected);
  CHECK_THROWS_AS(flat.add(5.0, 30, 1), std::invalid_argument);
}

TEST_CASE("diagnostics: steady-state detection", "[diagnostics][unit]") {
  TrackerOptions o;
  o.steady_window = 1.0;
  AngleTracker tr(o);
  bool steady_at_2 = true, steady_at_20 = false;
  for (int n = 1; n <= 2000; ++n) {
    const Real t = n * 0.01;
    tr.add(t, 30 * (1 - std::exp(-t / 2)), 5 * (1 - std::exp(-t / 2)));
    if (n == 200) steady_at_2 = tr.steady();
    if (n == 2000) steady_at_20 = tr.steady();
  }
  CHECK_FALSE(steady_at_2);  // still climbing: the window means differ by degrees
  CHECK(steady_at_20);       // e^-10: converged
  // An oscillation with a period well inside the window is statistically steady.
  o.steady_window = 3.0;
  CHECK(sawtooth(10, 0.05, o).steady());
  CHECK_FALSE(AngleTracker().steady());
}

TEST_CASE("diagnostics: the regime classifier on synthetic figure sets", "[diagnostics][unit]") {
  Oscillation slump;
  slump.detected = true;
  slump.maxima = slump.minima = 4;
  slump.theta_start_deg = 36;
  slump.theta_stop_deg = 32;
  slump.period = 1;
  struct Case {
    const char* expect;
    RegimeInputs in;
  };
  const Case cases[] = {
      {"slumping", {3e-4, 0.45, 0.0, 0.004, slump}},
      {"rolling", {2e-3, 0.45, 0.0, 0.006, {}}},
      {"cascading", {3e-2, 0.47, 0.001, 0.045, {}}},
      {"cataracting", {0.4, 0.6, 0.05, 0.08, {}}},
      {"centrifuging", {2.7, 1.0, 0.0, std::nan(""), {}}},
      {"rolling", {2e-3, 0.45, 0.0, std::nan(""), {}}},  // no surface found: not cascading
  };
  for (const Case& c : cases) {
    const RegimeVerdict v = classify_regime(c.in);
    INFO(c.expect << ": " << v.evidence.dump(0));
    CHECK(v.regime == c.expect);
    REQUIRE(v.evidence.find("froude") != nullptr);
    REQUIRE(v.evidence.find(c.expect) != nullptr);
  }
  // Thresholds are honoured exactly at their values.
  RegimeInputs edge{0.05, 0.2, 0.0, 0.02, {}};
  CHECK(classify_regime(edge).regime == "cascading");
  edge.s_shape = std::nextafter(0.02, 0.0);
  CHECK(classify_regime(edge).regime == "rolling");
  // Mellmann's overlapping ranges.
  CHECK(mellmann_regimes(5e-4) == std::vector<std::string>{"slumping", "rolling"});
  CHECK(mellmann_regimes(0.021) == std::vector<std::string>{"cascading"});
  CHECK(mellmann_regimes(2.7) == std::vector<std::string>{"centrifuging"});
}

TEST_CASE("diagnostics: summary keys, time-series columns and profiles.csv", "[diagnostics][unit]") {
  DrumFigures f;
  f.angle_deg = 31;
  f.s_shape = 0.01;
  f.flowing_layer_depth = 0.012;
  f.surface_velocity_max = 0.2;
  f.angle_endwall_deg = 33;
  f.endwall_velocity_ratio = 1.1;
  ProfilePoint p;
  p.valid = true;
  p.coord = 0.001;
  p.u_total = 0.1;
  f.depth_profile = {p, p};
  f.surface_profile = {p};
  p.valid = false;
  f.surface_profile.push_back(p);  // invalid samples are not written
  const AngleTracker tr = sawtooth(10, 0.05);
  const RegimeVerdict v = classify_run(f, tr, 3e-4);
  CHECK(v.regime == "slumping");
  io::Json s = io::Json::object();
  add_figures(s, f, tr, v, 3);
  for (const char* key : {"regime", "regime_evidence", "angle_deg", "angle_std_deg", "s_shape", "flowing_layer_depth",
                          "surface_velocity_max", "theta_start_deg", "theta_stop_deg", "period",
                          "endwall_velocity_ratio", "angle_endwall_deg", "airborne_fraction", "wall_coverage"})
    CHECK(s.find(key) != nullptr);
  CHECK(s.find("theta_start_deg")->kind() == io::Json::Kind::Number);
  for (int dim : {2, 3}) CHECK(timeseries_columns(dim).size() == timeseries_values(f, dim).size());
  CHECK(timeseries_columns(2)[0] == "angle_deg");
  const std::string path = std::string("/tmp/drum_diag_profiles_") + std::to_string(::getpid()) + ".csv";
  write_profiles_csv(path, f);
  std::FILE* fp = std::fopen(path.c_str(), "r");
  REQUIRE(fp != nullptr);
  char line[256];
  int lines = 0;
  std::string head;
  while (std::fgets(line, sizeof line, fp)) {
    if (lines == 0) head = line;
    ++lines;
  }
  std::fclose(fp);
  std::remove(path.c_str());
  CHECK(head == "profile,coord,x,y,z,u_total,u_minus_rigid,alpha\n");
  CHECK(lines == 4);  // header + 2 depth + 1 surface
}
