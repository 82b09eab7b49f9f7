// What makes a sweep resumable: two small JSON files, both written
// atomically (temporary file + rename, core/io/atomic_file.hpp).
//
// <out>/sweep.json: the arguments that define the cases (scene argument,
// every override in order, the two LISTs, and the first case's canonical
// scene text, which catches an edited scene file). A second command on the
// same --out must define the same cases, else it is bad input (status 2).
// --jobs and --group-size only say how to run them and may differ.
//
// <out>/<case>/sweep_case.json: written by the sweep LAST, after the run of
// the case returned: {"status": "finished" | "failed", "message", ...}. A
// case is done exactly when this record exists and reads back; a folder
// without it is a case that was in flight when the sweep was killed, and a
// resumed sweep clears and reruns it. summary.json alone is not the test:
// a run rewrites it while it runs.
#pragma once

#include <string>
#include <vector>

#include "core/cli/options.hpp"
#include "core/sweep/sweep_cases.hpp"

namespace drum::sweep {

enum class CaseState { pending, in_flight, finished, failed };
const char* state_name(CaseState s);

struct CaseRecord {
  CaseState state = CaseState::pending;
  std::string message;   // failed: why; finished: the run's own status line
  int exit_status = 0;   // of the run (0, 2, 3, or 128 + signal)
  double wall_time = 0;  // [s] as the sweep measured it
};

constexpr const char* kRecordFile = "sweep_case.json";
constexpr const char* kPlanFile = "sweep.json";

std::string case_dir(const std::string& out_dir, const SweepCase& c);

// The state of a case from its folder (pending: no folder; in_flight:
// folder without a readable record).
CaseRecord read_case_record(const std::string& out_dir, const SweepCase& c);
void write_case_record(const std::string& out_dir, const SweepCase& c, const CaseRecord& r);

// The text of sweep.json for these options.
std::string plan_text(const RunOptions& o);
// Checks <out>/sweep.json against o: "" when it is absent or equal, else a
// one-line description of the first difference.
std::string plan_mismatch(const RunOptions& o);
void write_plan(const RunOptions& o);

}  // namespace drum::sweep
