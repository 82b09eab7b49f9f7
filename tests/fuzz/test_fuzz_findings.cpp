// What the fuzz found, kept as plain regression tests (docs/robustness.md):
// each input once crashed, hung or slipped past a reader.
#include <catch2/catch.hpp>

#include "core/scene/scene.hpp"

using namespace drum;

namespace {

const char* const kBase = R"([drum]
radius = 0.072
omega = OMEGA
fill = 0.2
length = LENGTH
[material]
rho_p = 2460
d_p = 0.6e-3
mu_s = 0.40
mu_2 = 0.64
[grid]
dim = DIM
cells = CELLS
[time]
revs = REVS
)";

std::string scene_text(const std::string& omega, const std::string& revs, const std::string& dim = "2",
                       const std::string& cells = "32", const std::string& length = "0.0") {
  std::string s = kBase;
  const auto put = [&s](const std::string& key, const std::string& v) { s.replace(s.find(key), key.size(), v); };
  put("OMEGA", omega);
  put("REVS", revs);
  put("DIM", dim);
  put("CELLS", cells);
  put("LENGTH", length);
  return s;
}

std::string error_of(const std::string& text) {
  try {
    load_scene_text(text, "finding.toml", "finding");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

}  // namespace

TEST_CASE("fuzz findings: revs with a tiny omega or huge revs is refused, not an infinite time.end", "[fuzz][scene]") {
  // Seed 20261213, inputs 16153 (omega = 4.9e-324) and 20423 (revs = 1.8e308):
  // the loader accepted them and computed time.end = inf, which validate_scene rejects.
  CHECK_THAT(error_of(scene_text("4.9e-324", "6")), Catch::Contains("time.revs") && Catch::Contains("finite"));
  CHECK_THAT(error_of(scene_text("2.2250738585072014e-308", "6")), Catch::Contains("time.revs"));
  CHECK_THAT(error_of(scene_text("1.5", "1.7976931348623157e308")), Catch::Contains("time.revs"));
  CHECK_THAT(error_of(scene_text("1e4", "4.9e-324")), Catch::Contains("time.revs") && Catch::Contains("> 0"));
  const Scene ok = load_scene_text(scene_text("1e-300", "1e-10"), "finding.toml", "finding");
  CHECK(std::isfinite(ok.time.end));
  CHECK_NOTHROW(validate_scene(ok));
}

TEST_CASE("fuzz findings: a 3D grid too coarse or too long along z is refused", "[fuzz][scene]") {
  // W/2 = 0.025 m at h = 0.144/8 = 0.018 m: about one layer between the
  // symmetry plane and the end wall.
  CHECK_THAT(error_of(scene_text("1.5", "1", "3", "8", "0.05")),
             Catch::Contains("grid.cells = 8") && Catch::Contains("too coarse"));
  CHECK(error_of(scene_text("1.5", "1", "3", "16", "0.05")) == "(accepted)");
  // 100 m at 4096 cells across 0.144 m: 1.4e6 layers, beyond int-sized grids.
  CHECK_THAT(error_of(scene_text("1.5", "1", "3", "4096", "100")), Catch::Contains("cells along z"));
}
