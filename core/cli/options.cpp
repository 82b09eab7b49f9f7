// CLI11 set-up of the drum_kokkos command line (see options.hpp).
//
// Every value is read as text and converted by the scene loader or the LIST
// parser, so a bad number meets the same one-line message wherever it comes
// from. `run` falls through to the top-level options (`drum_kokkos run
// --omega 1` = `drum_kokkos --omega 1`); `sweep` owns --omega/--fill LISTs
// and --jobs and falls through for the rest; `converge` and `scenes` take
// only their own options.
#include "core/cli/options.hpp"

#include <CLI/CLI.hpp>

#include <sstream>

#include "core/cli/options_finish.hpp"

namespace drum {

namespace {
// An empty --out would otherwise read as "not given" and run into out/<scene>.
CLI::Validator non_empty_dir() {
  return CLI::Validator([](std::string& v) { return v.empty() ? std::string("must name a folder, got an empty string") : std::string(); },
                        "DIR");
}
}  // namespace

namespace {

const char* const kSubcommands[] = {"run", "sweep", "converge", "scenes"};

// `drum_kokkos frobnicate`: name the word instead of CLI11's generic
// "argument was not expected".
void check_subcommand_word(const std::vector<std::string>& args) {
  if (args.empty() || args[0].empty() || args[0][0] == '-') return;
  for (const char* s : kSubcommands)
    if (args[0] == s) return;
  throw InputError(args[0] + ": unknown subcommand (run, sweep, converge, scenes; see --help)");
}

void add_run_options(CLI::App& app, RawArgs& r) {
  app.add_option("--scene", r.scene, "built-in scene NAME (see `drum_kokkos scenes`) or a FILE.toml")
      ->type_name("NAME|FILE");
  app.add_option("--omega", r.omega, "drum rotation rate, = drum.omega [rad/s]")->type_name("RAD_S");
  app.add_option("--fill", r.fill, "bed fraction of the section, = drum.fill")->type_name("F");
  app.add_option("--dim", r.dim, "2 (cross-section) or 3 (half drum), = grid.dim")->type_name("2|3");
  app.add_option("--cells", r.cells, "cells across the drum diameter, = grid.cells")->type_name("N");
  app.add_option("--time", r.time, "simulated time, = time.end [s]")->type_name("T");
  app.add_option("--revs", r.revs, "drum revolutions to simulate, = time.revs")->type_name("N");
  app.add_option("--out", r.out, "output folder (default: out/<scene>)")->type_name("DIR")->check(non_empty_dir());
  app.add_option("--set", r.sets, "override a scene key, e.g. --set material.mu_s=0.4")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
  app.add_flag("--quiet", r.quiet, "no progress bar");
  app.add_option("--restart", r.restart, "restart from the checkpoint.h5 in DIR")->type_name("DIR");
}

void add_subcommands(CLI::App& app, RawArgs& r) {
  app.require_subcommand(0, 1);
  app.add_subcommand("run", "run one scene (the default); takes the options above")->fallthrough();
  CLI::App* sweep = app.add_subcommand("sweep", "run every (omega, fill) case of two LISTs");
  sweep->fallthrough();
  sweep->add_option("--omega", r.sweep_omega, "LIST of drum.omega: 1.45,4.08 or 0.2:16:8[:log]")
      ->type_name("LIST")
      ->required();
  sweep->add_option("--fill", r.sweep_fill, "LIST of drum.fill")->type_name("LIST")->required();
  sweep->add_option("--jobs", r.jobs, "cases run at the same time as processes (1 rank only)")->type_name("N");
  sweep->add_option("--group-size", r.group_size, "ranks per case under mpirun (default: 2D 1, 3D all)")
      ->type_name("G");
  sweep->add_option("--case", r.sweep_case, "run only case K (0-based, omega-major) of the lists")->type_name("K");
  sweep->add_flag("--merge", r.sweep_merge, "only build sweep.csv and regime_map.png from the case folders");
  sweep->add_flag("--retry-failed", r.retry_failed, "rerun the cases recorded as failed");
  sweep->add_flag("--list", r.sweep_list, "print the cases (K folder omega fill), one a line; run nothing");
  CLI::App* conv = app.add_subcommand("converge", "run a verification case at a ladder of resolutions");
  conv->add_option("case", r.conv_case, "the case (poisson-mms, spin-up, ...)")->type_name("CASE")->required();
  conv->add_option("--cells", r.conv_cells, "the ladder of resolutions")->type_name("N1,N2,...");
  conv->add_option("--out", r.conv_out, "output folder")->type_name("DIR")->required()->check(non_empty_dir());
  conv->add_flag("--quiet", r.conv_quiet, "no progress output");
  app.add_subcommand("scenes", "list the built-in scenes, one line each");
}

// The top-level options given on the command line (for the subcommands
// that do not take them).
std::vector<std::string> given_top_options(const CLI::App& app) {
  std::vector<std::string> given;
  for (const CLI::Option* o : app.get_options())
    if (o->count() > 0 && o->get_name() != "--help") given.push_back(o->get_name());
  return given;
}

}  // namespace

ParsedCommandLine parse_command_line(const std::vector<std::string>& args,
                                     const std::vector<std::string>& scene_dirs) {
  check_subcommand_word(args);
  RawArgs r;
  CLI::App app{"drum_kokkos: continuum granular flow in rotating drums (Kokkos + MPI)", "drum_kokkos"};
  app.footer("Bad input exits with status 2 and one line on stderr; nothing is written.");
  add_run_options(app, r);
  add_subcommands(app, r);
  ParsedCommandLine result;
  try {
    std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 wants them reversed
    app.parse(reversed);
  } catch (const CLI::CallForHelp& e) {
    std::ostringstream out, err;
    app.exit(e, out, err);
    result.help = out.str();
    return result;
  } catch (const CLI::CallForAllHelp& e) {
    std::ostringstream out, err;
    app.exit(e, out, err);
    result.help = out.str();
    return result;
  } catch (const CLI::ParseError& e) {
    throw InputError(e.what());
  }
  r.given_top = given_top_options(app);
  if (app.got_subcommand("sweep")) {
    r.command = Command::sweep;
  } else if (app.got_subcommand("converge")) {
    r.command = Command::converge;
  } else if (app.got_subcommand("scenes")) {
    r.command = Command::scenes;
  }
  result.options = finish_options(r, scene_dirs);
  return result;
}

}  // namespace drum
