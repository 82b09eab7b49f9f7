// The scene schema derived from visit_scene_keys, and name suggestions for
// unknown keys (edit distance, so "drum.radus" suggests "drum.radius").
#include "core/scene/scene_keys.hpp"

#include <algorithm>

namespace drum {

const std::vector<KeyInfo>& scene_keys() {
  static const std::vector<KeyInfo> keys = [] {
    Scene s;
    s.species2 = Species{};  // list the [species2] keys too
    std::vector<KeyInfo> v;
    visit_scene_keys(s, [&v](const char* section, const char* key, auto& member, Need need,
                             const char* help) {
      using T = std::remove_reference_t<decltype(member)>;
      v.push_back(KeyInfo{section, key, key_type_of<T>(), need, help});
    });
    return v;
  }();
  return keys;
}

const KeyInfo* find_scene_key(const std::string& path) {
  for (const auto& k : scene_keys())
    if (k.path() == path) return &k;
  return nullptr;
}

namespace {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string nearest_scene_name(const std::string& unknown, bool sections) {
  std::string best;
  std::size_t best_d = std::string::npos;
  for (const auto& k : scene_keys()) {
    const std::string cand = sections ? k.section : k.path();
    if (cand.empty()) continue;
    const std::size_t d = edit_distance(unknown, cand);
    if (d < best_d) best_d = d, best = cand;
  }
  // Only a near miss is a useful suggestion: a third of the name at most.
  return best_d <= std::max<std::size_t>(2, unknown.size() / 3) ? best : std::string();
}

const char* key_type_name(KeyType t) {
  switch (t) {
    case KeyType::number: return "a number";
    case KeyType::integer: return "an integer";
    case KeyType::boolean: return "true or false";
    case KeyType::string: return "a string";
  }
  return "a value";
}

}  // namespace drum
