// From the raw text of the command line to validated RunOptions: the part
// of the command-line handling that knows scenes, LISTs, converge cases and
// output folders (options.cpp only knows CLI11).
#pragma once

#include <string>
#include <vector>

#include "core/cli/options.hpp"

namespace drum {

// The command line as CLI11 left it: text, not yet interpreted.
struct RawArgs {
  Command command = Command::run;
  std::string scene = "default";
  std::string omega, fill, dim, cells, time, revs, out, restart;
  std::vector<std::string> sets;
  bool quiet = false;
  std::string sweep_omega, sweep_fill, jobs;
  std::string group_size, sweep_case;
  bool sweep_merge = false, retry_failed = false, sweep_list = false;
  std::string conv_case, conv_cells, conv_out;
  bool conv_quiet = false;
  std::vector<std::string> given_top;  // top-level options that were given, by name
};

RunOptions finish_options(const RawArgs& r, const std::vector<std::string>& scene_dirs);

}  // namespace drum
