// The cases of `drum_kokkos sweep --omega LIST --fill LIST` (INTERFACE.md):
// the product omega x fill, omega-major (case k = i_omega * n_fill + i_fill),
// each a run of the sweep's scene with drum.omega and drum.fill overridden
// after every other run option (--dim, --cells, --time, --revs, --set).
//
// A case's folder name comes from its values alone, "omega<W>_fill<F>" with
// the shortest round-trip spelling of each number (format_real), so it is
// stable across list orders and resumes, distinct for distinct values, and
// uses only [A-Za-z0-9._-] (a '+' of an exponent is dropped: 1e+20 -> 1e20).
#pragma once

#include <string>
#include <vector>

#include "core/cli/options.hpp"

namespace drum::sweep {

struct SweepCase {
  int index = 0;  // position in the sweep, 0-based
  Real omega = 0, fill = 0;
  std::string name;  // folder name under the sweep's --out
};

std::string case_folder_name(Real omega, Real fill);

// Every case of the two lists; InputError on an empty list or on two equal
// cases (a repeated value would send two cases to one folder).
std::vector<SweepCase> make_sweep_cases(const std::vector<Real>& omega, const std::vector<Real>& fill);

// The overrides of one case: the sweep's own, then drum.omega and drum.fill.
std::vector<SceneOverride> case_overrides(const RunOptions& sweep, const SweepCase& c);

// RunOptions of `run` for one case, its scene loaded and validated
// (InputError when the case's values are not a valid scene).
RunOptions case_run_options(const RunOptions& sweep, const SweepCase& c, const std::string& out_dir);

// The argument list of `drum_kokkos run` for one case (without the program
// name): run --scene S --set K=V ... --out DIR --quiet.
std::vector<std::string> case_run_args(const RunOptions& sweep, const SweepCase& c, const std::string& out_dir);

}  // namespace drum::sweep
