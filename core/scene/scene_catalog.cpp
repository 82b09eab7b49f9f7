// The built-in scenes: the *.toml files of drivers/scenes. A build knows
// that folder at compile time (DRUM_SCENE_DIR); a relocated or installed
// binary finds it next to itself, and $DRUM_SCENE_DIR overrides both.
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "core/scene/scene.hpp"

namespace drum {

namespace fs = std::filesystem;

namespace {

std::string executable_dir() {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return "";
  buf[n] = '\0';
  return fs::path(buf).parent_path().string();
}

}  // namespace

std::vector<std::string> scene_search_dirs(const char* compiled_dir) {
  std::vector<std::string> dirs;
  if (const char* env = std::getenv("DRUM_SCENE_DIR"); env && *env) dirs.emplace_back(env);
  const std::string exe = executable_dir();
  if (!exe.empty()) {
    dirs.push_back(exe + "/scenes");
    dirs.push_back(exe + "/../share/drum_kokkos/scenes");
  }
  if (compiled_dir && *compiled_dir) dirs.emplace_back(compiled_dir);
  return dirs;
}

std::vector<std::string> builtin_scene_names(const std::vector<std::string>& search_dirs) {
  for (const auto& d : search_dirs) {
    std::error_code ec;
    if (!fs::is_directory(d, ec)) continue;
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(d, ec))
      if (e.is_regular_file(ec) && e.path().extension() == ".toml") names.push_back(e.path().stem().string());
    if (names.empty()) continue;
    std::sort(names.begin(), names.end());
    return names;
  }
  return {};
}

std::vector<Scene> builtin_scenes(const std::vector<std::string>& search_dirs) {
  std::vector<Scene> scenes;
  for (const auto& n : builtin_scene_names(search_dirs)) scenes.push_back(load_scene(n, {}, search_dirs));
  return scenes;
}

}  // namespace drum
