#include "core/sweep/sweep_cases.hpp"

#include <set>

#include "core/scene/text_values.hpp"

namespace drum::sweep {

namespace {

std::string safe_number(Real x) {
  std::string s;
  for (char ch : format_real(x))
    if (ch != '+') s += ch;
  return s;
}

}  // namespace

std::string case_folder_name(Real omega, Real fill) {
  return "omega" + safe_number(omega) + "_fill" + safe_number(fill);
}

std::vector<SweepCase> make_sweep_cases(const std::vector<Real>& omega, const std::vector<Real>& fill) {
  if (omega.empty() || fill.empty()) throw InputError("sweep: --omega and --fill each need at least one value");
  std::vector<SweepCase> cases;
  std::set<std::string> names;
  for (Real w : omega)
    for (Real f : fill) {
      SweepCase c;
      c.index = static_cast<int>(cases.size());
      c.omega = w;
      c.fill = f;
      c.name = case_folder_name(w, f);
      if (!names.insert(c.name).second)
        throw InputError("sweep: the case omega " + format_real(w) + ", fill " + format_real(f) +
                         " appears twice (repeated value in --omega or --fill)");
      cases.push_back(c);
    }
  return cases;
}

std::vector<SceneOverride> case_overrides(const RunOptions& sweep, const SweepCase& c) {
  auto ov = sweep.overrides;
  ov.push_back({"drum.omega", format_real(c.omega)});
  ov.push_back({"drum.fill", format_real(c.fill)});
  return ov;
}

RunOptions case_run_options(const RunOptions& sweep, const SweepCase& c, const std::string& out_dir) {
  RunOptions o;
  o.command = Command::run;
  o.scene_arg = sweep.scene_arg;
  o.scene_dirs = sweep.scene_dirs;
  o.overrides = case_overrides(sweep, c);
  o.scene = load_scene(o.scene_arg, o.overrides, o.scene_dirs);
  o.out_dir = out_dir;
  o.quiet = true;  // the sweep prints one line per case instead
  return o;
}

std::vector<std::string> case_run_args(const RunOptions& sweep, const SweepCase& c, const std::string& out_dir) {
  std::vector<std::string> a = {"run", "--scene", sweep.scene_arg};
  for (const auto& ov : case_overrides(sweep, c)) {
    a.push_back("--set");
    a.push_back(ov.key + "=" + ov.value);
  }
  a.insert(a.end(), {"--out", out_dir, "--quiet"});
  return a;
}

}  // namespace drum::sweep
