// The canonical TOML of a Scene: every key of visit_scene_keys in its order,
// sections as tables, numbers in the shortest round-trip form. It is what a
// checkpoint stores to check that a restart matches its scene, and what
// summary.json and the tests compare.
#include <cmath>
#include <sstream>

#include "core/scene/scene.hpp"
#include "core/scene/scene_keys.hpp"
#include "core/scene/text_values.hpp"

namespace drum {

namespace {

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '\n') out += "\\n";
    else if (ch == '\t') out += "\\t";
    else if (ch == '\r') out += "\\r";
    else if (ch == '"' || ch == '\\') out += std::string("\\") + ch;
    else out += ch;
  }
  return out + "\"";
}

template <class T>
std::string toml_value(const T& v) {
  if constexpr (std::is_same_v<T, bool>) return v ? "true" : "false";
  else if constexpr (std::is_same_v<T, int>) return std::to_string(v);
  else if constexpr (std::is_same_v<T, std::string>) return quoted(v);
  else return format_real(v);
}

}  // namespace

std::string Scene::canonical_toml() const {
  std::ostringstream os;
  std::string current = "";
  const bool revs_given = time.revs > 0;
  visit_scene_keys(*this, [&](const char* section, const char* key, const auto& member, Need,
                              const char*) {
    const std::string sec = section, k = key;
    // Only the given one of end / revs: the other is derived (Scene::Time).
    if (sec == "time" && ((k == "end" && revs_given) || (k == "revs" && !revs_given))) return;
    if (sec != current) {
      os << "\n[" << sec << "]\n";
      current = sec;
    }
    os << k << " = " << toml_value(member) << "\n";
  });
  return os.str();
}

Real Scene::froude(Real g) const { return drum.omega * drum.omega * drum.radius / g; }

}  // namespace drum
