// Validation of a parsed command line, per subcommand. The output folder is
// checked last, after the scene and every other value, and is never created
// here: bad input leaves nothing behind (INTERFACE.md).
#include "core/cli/options_finish.hpp"

#include <algorithm>
#include <filesystem>

#include "core/cli/list_parser.hpp"
#include "core/cli/out_dir.hpp"
#include "core/converge/converge.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/checkpoint.hpp"
#include "core/scene/text_values.hpp"

namespace drum {

namespace {

constexpr int kMaxJobs = 4096;

std::vector<SceneOverride> collect_overrides(const RawArgs& r) {
  std::vector<SceneOverride> o;
  const std::pair<const std::string*, const char*> aliases[] = {
      {&r.omega, "drum.omega"}, {&r.fill, "drum.fill"}, {&r.dim, "grid.dim"},
      {&r.cells, "grid.cells"}, {&r.time, "time.end"},  {&r.revs, "time.revs"}};
  for (const auto& [text, key] : aliases)
    if (!text->empty()) o.push_back({key, *text});
  for (const auto& s : r.sets) o.push_back(parse_set_argument(s));
  return o;
}

bool given(const RawArgs& r, const std::string& option) {
  return std::find(r.given_top.begin(), r.given_top.end(), option) != r.given_top.end();
}

void reject_top_options(const RawArgs& r, const std::string& command) {
  if (!r.given_top.empty())
    throw InputError(r.given_top.front() + ": not an option of `drum_kokkos " + command + "`");
}

void check_restart(const std::string& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) throw InputError("--restart " + dir + ": no such folder");
  if (!std::filesystem::is_regular_file(std::filesystem::path(dir) / "checkpoint.h5", ec))
    throw InputError("--restart " + dir + ": no checkpoint.h5 in that folder");
}

// The scene a checkpoint's run was started with ("" for checkpoints written
// before it was recorded): every rank reads the small metadata itself.
std::string recorded_scene(const std::string& dir) {
  try {
    return io::metadata_value(io::read_checkpoint_metadata(dir + "/checkpoint.h5", MPI_COMM_SELF), "run.scene");
  } catch (const io::IoError& e) {
    throw InputError(std::string("--restart ") + dir + ": " + e.what());
  }
}

// --restart DIR without --scene continues the checkpoint's own scene, with
// the command line's options on top (--time extends it; physics that differ
// from the checkpoint's are refused later, in run_command).
RunOptions finish_run(const RawArgs& r, RunOptions o) {
  o.restart_dir = r.restart;
  if (!o.restart_dir.empty()) check_restart(o.restart_dir);
  const std::string recorded = o.restart_dir.empty() || given(r, "--scene") ? "" : recorded_scene(o.restart_dir);
  if (recorded.empty())
    o.scene = load_scene(o.scene_arg, o.overrides, o.scene_dirs);
  else
    o.scene = load_scene_text(recorded, "--restart " + o.restart_dir + " (its scene)", "restart", o.overrides);
  o.out_dir = r.out.empty() ? (o.restart_dir.empty() ? "out/" + o.scene.name : o.restart_dir) : r.out;
  o.quiet = r.quiet;
  check_output_dir(o.out_dir);
  return o;
}

// --group-size, --case, --merge, --list and --retry-failed (the rank count is
// checked by the sweep itself: the parser does not know the communicator).
void finish_sweep_modes(const RawArgs& r, RunOptions& o) {
  if (!r.group_size.empty()) {
    const long long g = parse_integer_text(r.group_size, "--group-size");
    if (g < 1 || g > 65536) throw InputError("--group-size " + r.group_size + ": must be in [1, 65536]");
    o.group_size = static_cast<int>(g);
  }
  const long long n_cases = static_cast<long long>(o.sweep_omega.size() * o.sweep_fill.size());
  if (!r.sweep_case.empty()) {
    const long long k = parse_integer_text(r.sweep_case, "--case");
    if (k < 0 || k >= n_cases)
      throw InputError("--case " + r.sweep_case + ": must be in [0, " + std::to_string(n_cases - 1) +
                       "] (the cases of the LISTs, omega-major)");
    o.sweep_case = static_cast<int>(k);
  }
  o.sweep_merge = r.sweep_merge;
  o.retry_failed = r.retry_failed;
  o.sweep_list = r.sweep_list;
  if (int(o.sweep_merge) + int(o.sweep_case >= 0) + int(o.sweep_list) > 1)
    throw InputError("--case, --merge, --list: give at most one of --case K, --merge and --list");
  if (o.jobs > 1 && (o.sweep_merge || o.sweep_case >= 0 || o.sweep_list))
    throw InputError("--jobs " + r.jobs + ": not used with --case, --merge or --list");
}

RunOptions finish_sweep(const RawArgs& r, RunOptions o) {
  for (const char* scalar : {"--omega", "--fill"})
    if (given(r, scalar))
      throw InputError(std::string(scalar) + " before `sweep`: give the sweep's LISTs after the word sweep");
  if (!r.restart.empty()) throw InputError("--restart: not an option of `drum_kokkos sweep`");
  o.sweep_omega = parse_real_list(r.sweep_omega, "--omega");
  o.sweep_fill = parse_real_list(r.sweep_fill, "--fill");
  if (!r.jobs.empty()) {
    const long long j = parse_integer_text(r.jobs, "--jobs");
    if (j < 1 || j > kMaxJobs) throw InputError("--jobs " + r.jobs + ": must be in [1, 4096]");
    o.jobs = static_cast<int>(j);
  }
  finish_sweep_modes(r, o);
  // Every case must be a valid scene before the first one runs.
  for (Real w : o.sweep_omega) {
    for (Real f : o.sweep_fill) {
      auto ov = o.overrides;
      ov.push_back({"drum.omega", format_real(w)});
      ov.push_back({"drum.fill", format_real(f)});
      Scene s = load_scene(o.scene_arg, ov, o.scene_dirs);
      if (w == o.sweep_omega.front() && f == o.sweep_fill.front()) o.scene = s;
    }
  }
  if (r.out.empty()) throw InputError("--out is required by `drum_kokkos sweep`");
  o.out_dir = r.out;
  o.quiet = r.quiet;
  check_output_dir(o.out_dir);
  return o;
}

RunOptions finish_converge(const RawArgs& r, RunOptions o) {
  reject_top_options(r, "converge");
  const auto known = known_converge_cases();
  if (std::find(known.begin(), known.end(), r.conv_case) == known.end()) {
    std::string list;
    for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
    throw InputError("converge " + r.conv_case + ": unknown case (" + list + ")");
  }
  o.converge_case = r.conv_case;
  if (!r.conv_cells.empty()) o.converge_cells = parse_int_list(r.conv_cells, "--cells", 4, 65536);
  o.out_dir = r.conv_out;
  o.quiet = r.conv_quiet;
  check_output_dir(o.out_dir);
  return o;
}

}  // namespace

std::vector<std::string> known_converge_cases() {
  // INTERFACE.md fixes these names; the registry may add more.
  std::vector<std::string> names = {"poisson-mms", "spin-up", "solid-body", "rest", "zalesak",
                                    "vortex", "incline", "column", "basilisk-rotate", "basilisk-reversed"};
  for (const auto& c : converge_cases())
    if (std::find(names.begin(), names.end(), c.name) == names.end()) names.push_back(c.name);
  return names;
}

RunOptions finish_options(const RawArgs& r, const std::vector<std::string>& scene_dirs) {
  RunOptions o;
  o.command = r.command;
  o.scene_arg = r.scene;
  o.scene_dirs = scene_dirs;
  switch (r.command) {
    case Command::scenes: reject_top_options(r, "scenes"); return o;
    case Command::converge: return finish_converge(r, o);
    case Command::sweep: o.overrides = collect_overrides(r); return finish_sweep(r, o);
    case Command::run: break;
  }
  o.overrides = collect_overrides(r);
  return finish_run(r, o);
}

}  // namespace drum
