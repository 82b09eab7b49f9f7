// Scene loading: TOML text -> overrides applied on the table -> structure
// and type checks against the key list -> Scene -> validate_scene.
//
// Overrides go onto the TOML table before anything is checked, so a --set
// value meets exactly the checks a scene-file value meets; its text is
// parsed with the type its key expects, so `--set grid.cells=1.5` is an
// error naming grid.cells rather than a silently truncated 1.
#include <toml++/toml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/scene/scene.hpp"
#include "core/scene/scene_keys.hpp"
#include "core/scene/text_values.hpp"

namespace drum {

namespace {

std::string node_text(const toml::node& n) {
  std::ostringstream os;
  n.visit([&os](const auto& v) { os << v; });
  return os.str();
}

std::string unknown_key_message(const std::string& path) {
  const std::string near = nearest_scene_name(path, false);
  return "unknown key " + path + (near.empty() ? "" : " (did you mean " + near + "?)");
}

std::string unknown_section_message(const std::string& section) {
  const std::string near = nearest_scene_name(section, true);
  return "unknown section [" + section + "]" + (near.empty() ? "" : " (did you mean [" + near + "]?)");
}

bool is_section_name(const std::string& name) {
  return !name.empty() && nearest_scene_name(name, true) == name;
}

// The value of an override as a TOML node of the key's type.
void insert_override(toml::table& tbl, const KeyInfo& k, const std::string& text) {
  toml::table* target = &tbl;
  if (!k.section.empty()) {
    if (!tbl.contains(k.section)) tbl.insert(k.section, toml::table{});
    target = tbl[k.section].as_table();
    if (!target) throw InputError(k.section + ": must be a [" + k.section + "] table");
  }
  const std::string path = k.path();
  switch (k.type) {
    case KeyType::number: target->insert_or_assign(k.key, parse_real_text(text, path)); break;
    case KeyType::integer:
      target->insert_or_assign(k.key, static_cast<int64_t>(parse_integer_text(text, path)));
      break;
    case KeyType::boolean: target->insert_or_assign(k.key, parse_bool_text(text, path)); break;
    case KeyType::string: {
      std::string s = text;
      if (s.size() >= 2 && s.front() == '"' && s.back() == '"') s = s.substr(1, s.size() - 2);
      target->insert_or_assign(k.key, s);
      break;
    }
  }
}

void apply_overrides(toml::table& tbl, const std::vector<SceneOverride>& overrides) {
  bool set_end = false, set_revs = false;
  for (const auto& o : overrides) {
    set_end |= o.key == "time.end";
    set_revs |= o.key == "time.revs";
  }
  if (set_end && set_revs)
    throw InputError("time.end (--time) and time.revs (--revs): give one of them, not both");
  for (const auto& o : overrides) {
    const KeyInfo* k = find_scene_key(o.key);
    if (!k) {
      const auto dot = o.key.find('.');
      const std::string section = dot == std::string::npos ? "" : o.key.substr(0, dot);
      if (!section.empty() && !is_section_name(section))
        throw InputError("--set " + o.key + "=" + o.value + ": " + unknown_section_message(section));
      throw InputError("--set " + o.key + "=" + o.value + ": " + unknown_key_message(o.key));
    }
    insert_override(tbl, *k, o.value);
    // A command-line end replaces the file's revs and the other way round.
    if (auto* t = tbl["time"].as_table()) {
      if (o.key == "time.end") t->erase("revs");
      if (o.key == "time.revs") t->erase("end");
    }
  }
}

// Every section and key of the table must be in the key list.
void check_structure(const toml::table& tbl, const std::string& origin) {
  for (const auto& [name, node] : tbl) {
    const std::string sec{name.str()};
    if (find_scene_key(sec)) continue;  // top-level key (name, description)
    if (!is_section_name(sec)) {
      if (node.is_table()) throw InputError(origin + ": " + unknown_section_message(sec));
      throw InputError(origin + ": " + unknown_key_message(sec));
    }
    const toml::table* t = node.as_table();
    if (!t) throw InputError(origin + ": " + sec + " = " + node_text(node) + ": must be a [" + sec + "] table");
    for (const auto& [key, value] : *t) {
      (void)value;
      const std::string path = sec + "." + std::string(key.str());
      if (!find_scene_key(path)) throw InputError(origin + ": " + unknown_key_message(path));
    }
  }
}

template <class T>
void read_value(const toml::node& n, const std::string& path, const std::string& origin, T& out) {
  const std::string bad = origin + ": " + path + " = " + node_text(n) + ": must be ";
  if constexpr (std::is_same_v<T, int>) {
    if (!n.is_integer()) throw InputError(bad + "an integer");
    const int64_t v = n.as_integer()->get();
    if (v < -2147483647LL || v > 2147483647LL) throw InputError(bad + "an integer of 32 bits");
    out = static_cast<int>(v);
  } else if constexpr (std::is_same_v<T, bool>) {
    if (!n.is_boolean()) throw InputError(bad + "true or false");
    out = n.as_boolean()->get();
  } else if constexpr (std::is_same_v<T, std::string>) {
    if (!n.is_string()) throw InputError(bad + "a string");
    out = n.as_string()->get();
  } else {
    if (n.is_integer()) out = static_cast<Real>(n.as_integer()->get());
    else if (n.is_floating_point()) out = n.as_floating_point()->get();
    else throw InputError(bad + "a number");
  }
}

Scene scene_from_table(const toml::table& tbl, const std::string& origin) {
  Scene s;
  if (tbl.contains("species2")) s.species2 = Species{};
  visit_scene_keys(s, [&](const char* section, const char* key, auto& member, Need need,
                          const char* help) {
    const std::string sec = section, path = sec.empty() ? key : sec + "." + key;
    const toml::node* n = sec.empty() ? tbl.get(key) : tbl[sec][key].node();
    if (!n) {
      if (need == Need::optional) return;
      if (sec == "species2")
        throw InputError(origin + ": " + path + " missing (a [species2] section needs rho_p, d_p, mu_s, mu_2)");
      throw InputError(origin + ": " + path + " missing (" + help + ")");
    }
    read_value(*n, path, origin, member);
  });
  const bool has_end = tbl["time"]["end"].node() != nullptr;
  const bool has_revs = tbl["time"]["revs"].node() != nullptr;
  if (has_end == has_revs)
    throw InputError(origin + ": time.end and time.revs: give exactly one of them (" +
                     (has_end ? "both are set" : "neither is set") + ")");
  // revs == 0 is how the Scene says "end was given", so an explicit 0 is
  // caught here, where the file still tells the two apart.
  if (has_revs && s.time.revs == 0) throw InputError("time.revs = 0: must be > 0");
  if (!has_revs) s.time.revs = 0;
  return s;
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}


}  // namespace

SceneOverride parse_set_argument(const std::string& arg) {
  const auto eq = arg.find('=');
  if (eq == std::string::npos)
    throw InputError("--set " + arg + ": expected SECTION.KEY=VALUE (e.g. material.mu_s=0.4)");
  SceneOverride o{arg.substr(0, eq), arg.substr(eq + 1)};
  if (o.key.empty()) throw InputError("--set " + arg + ": the key before '=' is empty");
  return o;
}

Scene load_scene_text(const std::string& toml_text, const std::string& origin,
                      const std::string& default_name, const std::vector<SceneOverride>& overrides) {
  toml::table tbl;
  try {
    tbl = toml::parse(toml_text, origin);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw InputError(origin + ":" + std::to_string(b.line) + ":" + std::to_string(b.column) +
                     ": TOML syntax error: " + std::string(e.description()));
  }
  apply_overrides(tbl, overrides);
  check_structure(tbl, origin);
  Scene s = scene_from_table(tbl, origin);
  if (s.name.empty()) s.name = default_name;
  validate_scene(s);
  if (s.time.revs > 0) s.time.end = s.time.revs * 2 * M_PI / std::fabs(s.drum.omega);
  return s;
}

Scene load_scene(const std::string& name_or_file, const std::vector<SceneOverride>& overrides,
                 const std::vector<std::string>& search_dirs) {
  std::string path, stem;
  if (ends_with(name_or_file, ".toml") || name_or_file.find('/') != std::string::npos) {
    path = name_or_file;
    const auto slash = path.find_last_of('/');
    stem = path.substr(slash == std::string::npos ? 0 : slash + 1);
    if (ends_with(stem, ".toml")) stem.resize(stem.size() - 5);
  } else {
    for (const auto& d : search_dirs) {
      const std::string p = d + "/" + name_or_file + ".toml";
      if (std::ifstream(p).good()) {
        path = p;
        break;
      }
    }
    if (path.empty()) {
      std::string known;
      for (const auto& n : builtin_scene_names(search_dirs)) known += (known.empty() ? "" : ", ") + n;
      throw InputError("--scene " + name_or_file + ": unknown scene (built-in: " +
                       (known.empty() ? "none found" : known) + "; or give a FILE.toml)");
    }
    stem = name_or_file;
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError("--scene " + name_or_file + ": not a readable file: " + path);
  std::ifstream in(path);
  if (!in.good())
    throw InputError("--scene " + name_or_file + ": cannot read the file " + path);
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError("--scene " + name_or_file + ": cannot read the file " + path);
  return load_scene_text(text.str(), path, stem, overrides);
}

}  // namespace drum
