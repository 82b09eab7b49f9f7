// Scenes: the built-in files load and carry the CASES.md parameters; --set
// overrides apply with their key's type; canonical_toml round-trips; every
// kind of bad value is an InputError naming the key.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/scene/scene.hpp"
#include "core/scene/scene_keys.hpp"

using drum::InputError;
using drum::Scene;
using drum::SceneOverride;

namespace {

const std::vector<std::string>& dirs() {
  static const std::vector<std::string> d{DRUM_SCENE_DIR};
  return d;
}

Scene load(const std::string& name, const std::vector<SceneOverride>& o = {}) {
  return drum::load_scene(name, o, dirs());
}

// The message of the InputError that loading with these overrides throws.
std::string error_of(const std::string& scene, const std::vector<SceneOverride>& o) {
  try {
    load(scene, o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

const char* const kCaseScenes[] = {"santos", "santos-low", "balmforth", "ding", "pohlman-long",
                                   "pohlman-short", "mix-colour", "mix-density", "mix-density-3d"};

}  // namespace

TEST_CASE("every scene of CASES.md is built in and validates", "[scene][unit]") {
  const auto names = drum::builtin_scene_names(dirs());
  for (const char* n : kCaseScenes) {
    INFO(n);
    CHECK(std::find(names.begin(), names.end(), n) != names.end());
  }
  CHECK(std::find(names.begin(), names.end(), "default") != names.end());
  const auto scenes = drum::builtin_scenes(dirs());
  REQUIRE(scenes.size() == names.size());
  for (const auto& s : scenes) {
    INFO(s.name);
    CHECK_NOTHROW(drum::validate_scene(s));
    CHECK(!s.description.empty());
    CHECK(s.time.end > 0);
  }
}

TEST_CASE("built-in scenes carry the table's parameters in SI units", "[scene][unit]") {
  const Scene santos = load("santos");
  CHECK(santos.drum.radius == 0.0975);  // D = 19.5 cm
  CHECK(santos.drum.length == 0.5);
  CHECK(santos.drum.omega == 1.45);
  CHECK(santos.drum.fill == 0.314);
  CHECK(santos.material.d_p == 1.09e-3);
  CHECK(santos.material.rho_p == 2460);
  CHECK(santos.material.mu_s == 0.39);
  CHECK(santos.material.mu_2 == 0.55);
  CHECK(santos.material.i0 == 0.279);
  CHECK(santos.material.phi == 0.6);
  CHECK(santos.material.eta_max == 1550);
  CHECK(santos.air.rho == 1.2);
  CHECK(santos.grid.dim == 3);
  CHECK_FALSE(santos.bidisperse());
  CHECK(santos.froude() == Approx(1.45 * 1.45 * 0.0975 / 9.81).epsilon(1e-15));

  const Scene b = load("balmforth");
  CHECK(b.material.d_p == 10e-3);
  CHECK(b.drum.radius == 0.1435);

  const Scene mix = load("mix-density");
  REQUIRE(mix.bidisperse());
  CHECK(mix.species2->rho_p == 1230);
  CHECK(mix.material.rho_p == 2460);
  CHECK(mix.grid.dim == 2);
  CHECK(mix.time.revs == 6);
  // end follows from revs: 6 revolutions at 1.5 rad/s.
  CHECK(mix.time.end == Approx(6 * 2 * M_PI / 1.5).epsilon(1e-15));
  const Scene mix3 = load("mix-density-3d");
  CHECK(mix3.grid.dim == 3);
  CHECK(mix3.time.revs == 3);
  CHECK(mix3.drum.length == 0.144);
  CHECK(mix3.half_length() == 0.072);

  const Scene d = load("default");
  CHECK(d.grid.dim == 2);
  CHECK(d.drum.omega == 1.45);
  CHECK(d.drum.fill == 0.314);
  CHECK(d.grid.cells == 64);
}

TEST_CASE("--set overrides apply with the key's type", "[scene][unit]") {
  const Scene s = load("santos", {{"material.mu_s", "0.4"}, {"grid.cells", "96"}, {"output.pictures", "false"},
                                  {"init.motion", "solid-body"}, {"drum.omega", "-2.5"}});
  CHECK(s.material.mu_s == 0.4);
  CHECK(s.grid.cells == 96);
  CHECK_FALSE(s.output.pictures);
  CHECK(s.init.motion == "solid-body");
  CHECK(s.drum.omega == -2.5);  // clockwise is allowed
  CHECK(s.time.end == Approx(4 * 2 * M_PI / 2.5).epsilon(1e-15));

  // Later overrides win; a command-line end replaces the file's revs.
  CHECK(load("santos", {{"drum.fill", "0.2"}, {"drum.fill", "0.3"}}).drum.fill == 0.3);
  const Scene t = load("santos", {{"time.end", "2.5"}});
  CHECK(t.time.end == 2.5);
  CHECK(t.time.revs == 0);
  CHECK(load("ding", {{"time.revs", "2"}}).time.revs == 2);

  CHECK_THAT(error_of("santos", {{"grid.cells", "1.5"}}), Catch::Contains("grid.cells") && Catch::Contains("integer"));
  CHECK_THAT(error_of("santos", {{"drum.fill", "abc"}}), Catch::Contains("drum.fill") && Catch::Contains("number"));
  CHECK_THAT(error_of("santos", {{"output.pictures", "yes"}}), Catch::Contains("output.pictures"));
  CHECK_THAT(error_of("santos", {{"drum.omega", "nan"}}), Catch::Contains("drum.omega"));
  CHECK_THAT(error_of("santos", {{"drum.radius", "inf"}}), Catch::Contains("drum.radius"));
  CHECK_THAT(error_of("santos", {{"init.motion", "spin"}}), Catch::Contains("init.motion"));
  CHECK_THAT(error_of("santos", {{"drum.radus", "1"}}), Catch::Contains("did you mean drum.radius"));
  CHECK_THAT(error_of("santos", {{"drums.radius", "1"}}), Catch::Contains("unknown section [drums]"));
  CHECK_THAT(error_of("santos", {{"time.end", "1"}, {"time.revs", "1"}}), Catch::Contains("not both"));
  // One species-2 key is not a species.
  CHECK_THAT(error_of("santos", {{"species2.rho_p", "1230"}}), Catch::Contains("species2.d_p missing"));
  const Scene bi = load("santos", {{"species2.rho_p", "1230"}, {"species2.d_p", "2e-3"},
                                   {"species2.mu_s", "0.3"}, {"species2.mu_2", "0.5"}});
  REQUIRE(bi.bidisperse());
  CHECK(bi.species2->d_p == 2e-3);
}

TEST_CASE("every bad value is an InputError naming its key", "[scene][unit]") {
  struct Bad {
    const char* key;
    const char* value;
    const char* says;
  };
  const Bad bad[] = {
      {"drum.radius", "0", "(0, 10]"},          {"drum.radius", "-0.1", "(0, 10]"},
      {"drum.radius", "11", "(0, 10]"},         {"drum.fill", "0", "(0, 1)"},
      {"drum.fill", "1", "(0, 1)"},             {"drum.fill", "-0.1", "(0, 1)"},
      {"drum.length", "0", "> 0 in 3D"},        {"material.d_p", "0", "> 0"},
      {"material.d_p", "-1e-3", "> 0"},         {"material.d_p", "0.02", "drum.radius/10"},
      {"material.mu_2", "0.39", "exceed"},      {"material.mu_2", "0.2", "exceed"},
      {"material.mu_s", "0", "> 0"},            {"material.rho_p", "1.0", "air.rho"},
      {"material.i0", "0", "> 0"},              {"material.phi", "1.5", "(0, 1]"},
      {"material.eta_max", "0", "exceed air.eta"}, {"air.rho", "-1", "> 0"},
      {"grid.dim", "4", "2 or 3"},              {"grid.cells", "2", ">= 8"},
      {"time.co", "0", "(0, 1]"},               {"time.co", "1.5", "(0, 1]"},
      {"time.co_alpha", "-0.1", "[0, 1]"},      {"time.co_alpha", "1.5", "[0, 1]"},
      {"time.dt_max", "0", "> 0"},              {"time.revs", "-1", "> 0"},
      {"time.revs", "0", "> 0"},                {"solver.poisson_tol", "-1e-8", "(0, 1)"},
      {"solver.viscous_tol", "1", "(0, 1)"},    {"solver.picard", "-1", "[0, 100]"},
      {"solver.picard", "101", "[0, 100]"},      {"solver.viscous_sweeps", "0", "[1, 100]"},
      {"solver.viscous_block_sweeps", "-1", "[0, 100]"}, {"solver.viscous_restart", "0", "[1, 1000]"},
      {"solver.viscous_max_cycles", "0", "[1, 100000]"}, {"solver.poisson_max_iterations", "-5", "[1, 100000]"},
      {"solver.viscous_stiff_sweeps", "-1", "[0, 1000]"},
      {"solver.viscous_wall_layers", "-0.5", "[0, 100]"}, {"solver.viscous_wall_layers", "101", "[0, 100]"},
      {"solver.viscous_wall_band", "-1", "[0, 3]"}, {"solver.viscous_wall_band", "4", "[0, 3]"},
      {"solver.viscous_coarse_direct_max", "-1", "[0, 100000]"},
      {"solver.emptied_blend_alpha", "0", "(0, 1]"}, {"solver.emptied_blend_alpha", "1.5", "(0, 1]"},
      {"output.snapshot_interval", "0", "> 0"}, {"name", "a b", "letters"},
      {"description", "two\nlines", "one line"},
  };
  for (const auto& b : bad) {
    INFO(b.key << " = " << b.value);
    const std::string msg = error_of("santos", {{b.key, b.value}});
    CHECK_THAT(msg, Catch::Contains(b.key) && Catch::Contains(b.says));
    CHECK(msg.find('\n') == std::string::npos);
  }
  // A drum at rest cannot count revolutions.
  CHECK_THAT(error_of("santos", {{"drum.omega", "0"}}), Catch::Contains("time.revs") && Catch::Contains("omega"));
  CHECK_NOTHROW(load("santos", {{"drum.omega", "0"}, {"time.end", "1"}}));
}

TEST_CASE("scene files: syntax errors, unknown keys and wrong types are named", "[scene][unit]") {
  auto err = [](const std::string& text) {
    try {
      drum::load_scene_text(text, "x.toml", "x");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  const std::string good =
      "[drum]\nradius = 0.1\nomega = 1\nfill = 0.3\n[material]\nrho_p = 2500\nd_p = 1e-3\n"
      "mu_s = 0.4\nmu_2 = 0.6\n[grid]\ncells = 32\n[time]\nend = 1\n";
  CHECK_NOTHROW(drum::load_scene_text(good, "x.toml", "x"));
  CHECK(drum::load_scene_text(good, "x.toml", "x").name == "x");
  CHECK_THAT(err(good + "[drum\n"), Catch::Contains("x.toml:14") && Catch::Contains("TOML syntax error"));
  CHECK_THAT(err(good + "[wind]\nspeed = 1\n"), Catch::Contains("unknown section [wind]"));
  CHECK_THAT(err(good + "[solver]\npicards = 1\n"), Catch::Contains("unknown key solver.picards (did you mean solver.picard?)"));
  CHECK_THAT(err("colour = 1\n" + good), Catch::Contains("unknown key colour"));
  CHECK_THAT(err(good + "[output]\npictures = 1\n"), Catch::Contains("output.pictures = 1: must be true or false"));
  CHECK_THAT(err(good + "[solver]\npicard = 1.0\n"), Catch::Contains("solver.picard = 1.0: must be an integer"));
  CHECK_THAT(err(good + "[air]\nrho = \"heavy\"\n"), Catch::Contains("air.rho") && Catch::Contains("number"));
  CHECK_THAT(err(good + "[air]\nrho = nan\n"), Catch::Contains("air.rho = nan: must be a finite number"));
  CHECK_THAT(err(good + "[air]\nrho = -inf\n"), Catch::Contains("air.rho = -inf"));
  CHECK_THAT(err("revs = 2\n" + good), Catch::Contains("unknown key revs"));  // top level, not in [time]
  CHECK_THAT(err(good + "revs = 2\n"), Catch::Contains("exactly one"));       // [time] has end and revs
  CHECK_THAT(err("[drum]\nomega = 1\nfill = 0.3\n"), Catch::Contains("drum.radius missing"));
  CHECK_THAT(err("drum = 3\n"), Catch::Contains("drum = 3: must be a [drum] table"));
  CHECK_THAT(drum::load_scene_text(good, "x.toml", "x", {{"drum.fill", "0.5"}}).drum.fill, Catch::WithinULP(0.5, 0));
}

TEST_CASE("canonical_toml round-trips every scene exactly", "[scene][unit]") {
  std::vector<Scene> scenes = drum::builtin_scenes(dirs());
  scenes.push_back(load("santos", {{"drum.omega", "0.1"}, {"time.end", "3.3"}, {"material.mu_2", "0.7000000000000001"},
                                   {"output.pictures", "false"}, {"description", "say \"hi\"\tand\\ go"}}));
  for (const auto& s : scenes) {
    INFO(s.name);
    const std::string text = s.canonical_toml();
    const Scene r = drum::load_scene_text(text, "canonical", "other");
    CHECK(r.canonical_toml() == text);
    CHECK(r.name == s.name);
    CHECK(r.description == s.description);
    CHECK(r.time.end == s.time.end);
    CHECK(r.time.revs == s.time.revs);
    CHECK(r.material.mu_2 == s.material.mu_2);
    CHECK(r.bidisperse() == s.bidisperse());
    // Every key of the schema is in the dump (species2 only when present).
    for (const auto& k : drum::scene_keys()) {
      if (k.section == "species2" && !s.bidisperse()) continue;
      if (k.path() == "time.end" || k.path() == "time.revs") continue;
      INFO(k.path());
      CHECK(("\n" + text).find("\n" + k.key + " = ") != std::string::npos);
    }
  }
  // The dump distinguishes scenes that differ in one bit of one value.
  CHECK(load("santos", {{"material.mu_2", "0.55"}}).canonical_toml() !=
        load("santos", {{"material.mu_2", "0.5500000000000001"}}).canonical_toml());
}

TEST_CASE("DRUM_SCENE_DIR overrides where built-in scenes are found", "[scene][unit]") {
  namespace fs = std::filesystem;
  const fs::path d = fs::temp_directory_path() / ("drum_scene_dir_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  const std::string base = load("default").canonical_toml();
  std::ofstream(d / "custom.toml") << "name = \"custom\"\n" << base.substr(base.find('\n') + 1);
  ::setenv("DRUM_SCENE_DIR", d.c_str(), 1);
  const auto search = drum::scene_search_dirs(DRUM_SCENE_DIR);
  ::unsetenv("DRUM_SCENE_DIR");
  REQUIRE(search.front() == d.string());
  CHECK(search.back() == DRUM_SCENE_DIR);  // the build's folder stays the last resort
  CHECK(drum::builtin_scene_names(search) == std::vector<std::string>{"custom"});
  CHECK(drum::load_scene("custom", {}, search).grid.cells == 64);
  CHECK(drum::load_scene("santos", {}, search).name == "santos");  // found further down the path
  // A broken file among the built-in scenes is reported by name.
  std::ofstream(d / "broken.toml") << "[drum]\nradius = 0.1\n";
  CHECK_THROWS_WITH(drum::builtin_scenes(search), Catch::Contains("broken.toml") && Catch::Contains("missing"));
  fs::remove_all(d);
}
