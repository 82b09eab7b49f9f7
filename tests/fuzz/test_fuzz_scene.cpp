// Mutation fuzz of the scene loader (issue 10, item 3): every built-in
// scene TOML, mutated by the seeded Mutator, sometimes with random --set
// overrides, goes through load_scene_text in-process. Allowed outcomes:
// an InputError with a one-line message, or a Scene that validate_scene
// accepts again and whose canonical TOML reloads to the same text (the
// checkpoint's scene check relies on that). Anything else -- another
// exception, a crash, a hang (Watchdog), a sanitizer report in the ASan
// build -- is a failure; the input is saved to a file named in the output.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>

#include "core/scene/scene.hpp"
#include "core/scene/scene_keys.hpp"
#include "core/io/atomic_file.hpp"
#include "tests/fuzz/fuzz_mutator.hpp"

using namespace drum;

namespace {

struct SceneInput {
  std::string text;
  std::vector<SceneOverride> overrides;
  // The input as one file: the overrides as comment lines, then the text
  // (replay: drum_kokkos --scene FILE --set ... with those lines).
  std::string record() const {
    std::string r;
    for (const auto& o : overrides) r += "#--set " + o.key + "=" + o.value + "\n";
    return r + text;
  }
};

// "" when the outcome is allowed, else what went wrong; *accepted tells
// whether the loader returned a Scene.
std::string check_scene_input(const SceneInput& in, bool* accepted) {
  Scene s;
  *accepted = false;
  try {
    s = load_scene_text(in.text, "fuzz.toml", "fuzz", in.overrides);
  } catch (const InputError& e) {
    const std::string msg = e.what();
    if (msg.empty() || msg.find('\n') != std::string::npos) return "InputError is not one line: " + msg;
    return "";
  } catch (const std::exception& e) {
    return std::string("an exception other than InputError: ") + e.what();
  } catch (...) {
    return "a non-standard exception";
  }
  *accepted = true;
  try {
    validate_scene(s);
  } catch (const InputError& e) {
    return std::string("the loader accepted a scene that validate_scene rejects: ") + e.what();
  }
  try {
    const std::string canon = s.canonical_toml();
    const Scene back = load_scene_text(canon, "canonical", s.name);
    if (back.canonical_toml() != canon) return "canonical_toml does not reload to the same text";
  } catch (const std::exception& e) {
    return std::string("the canonical TOML of an accepted scene does not reload: ") + e.what();
  }
  return "";
}

std::vector<std::string> key_paths() {
  std::vector<std::string> keys;
  for (const auto& k : scene_keys()) keys.push_back(k.path());
  return keys;
}

SceneInput make_input(fuzz::Mutator& m, const std::vector<std::string>& scenes, const std::vector<std::string>& keys,
                      long iteration) {
  SceneInput in;
  in.text = m.mutate_text(scenes[size_t(iteration) % scenes.size()], scenes, keys);
  if (m.below(4) == 0) {  // the --set path: typed text parsing on top of the file
    const int n = 1 + int(m.below(3));
    for (int a = 0; a < n; ++a) {
      std::string key = keys[size_t(m.below(keys.size()))];
      if (m.below(8) == 0) key += "x";  // an unknown key now and then
      in.overrides.push_back({key, m.random_value()});
    }
  }
  return in;
}

}  // namespace

TEST_CASE("the scene loader survives a mutation fuzz of every built-in scene", "[fuzz][scene]") {
  const fuzz::FuzzConfig cfg = fuzz::fuzz_config(3000);
  std::vector<std::string> scenes;
  for (const auto& name : builtin_scene_names({DRUM_SCENE_DIR}))
    scenes.push_back(io::read_file(std::string(DRUM_SCENE_DIR) + "/" + name + ".toml"));
  REQUIRE(scenes.size() >= 10);
  const std::vector<std::string> keys = key_paths();
  std::printf("fuzz scene: seed %llu, %ld inputs over %zu scenes (DRUM_FUZZ_SEED, DRUM_FUZZ_ITERATIONS)\n",
              static_cast<unsigned long long>(cfg.seed), cfg.iterations, scenes.size());
  fuzz::Mutator m(cfg.seed);
  const std::string last = cfg.out_dir + "/fuzz-scene-last.toml";
  fuzz::Watchdog watchdog(20, last);
  long accepted = 0, rejected = 0, failures = 0;
  for (long it = 0; it < cfg.iterations; ++it) {
    const SceneInput in = make_input(m, scenes, keys, it);
    fuzz::save_input(last, in.record());  // survives a crash of the next line
    watchdog.kick();
    bool ok = false;
    const std::string problem = check_scene_input(in, &ok);
    accepted += ok ? 1 : 0;
    if (problem.empty()) {
      rejected += ok ? 0 : 1;
      continue;
    }
    const std::string file = cfg.out_dir + "/fuzz-scene-fail-" + std::to_string(cfg.seed) + "-" + std::to_string(it) + ".toml";
    fuzz::save_input(file, in.record());
    ++failures;
    FAIL_CHECK("input " << it << " (seed " << cfg.seed << "): " << problem << "; input saved in " << file);
  }
  std::remove(last.c_str());
  std::printf("fuzz scene: %ld inputs, %ld accepted, %ld rejected with one line, %ld failures\n", cfg.iterations,
              accepted, rejected, failures);
  REQUIRE(failures == 0);
  // A fuzz that never gets past the parser tests nothing: both outcomes must occur.
  CHECK(accepted > cfg.iterations / 50);
  CHECK(accepted < cfg.iterations);
}
