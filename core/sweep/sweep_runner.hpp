// Running the cases of a sweep (INTERFACE.md "drum_kokkos sweep").
//
// Two ways to run them, both from a dynamic queue (the next free slot takes
// the next case, so a slow case does not hold up a fixed share of others):
// - run_in_groups: under mpirun the ranks are split into groups of
//   group_size (MPI_Comm_split); each group runs its cases in this process,
//   on its sub-communicator. The queue is a counter on world rank 0 taken
//   with MPI_Fetch_and_op (passive target: no rank serves it).
// - run_as_jobs: one rank; up to `jobs` cases run at once as child processes
//   (posix_spawn of this executable with `run ... --out CASE --quiet`, its
//   stdout/stderr in CASE/run.log). SIGTERM/SIGINT are passed on to the
//   children, which are not recorded as done and rerun on resume.
// After each case its record is written (sweep_record.hpp), then sweep.csv
// and regime_map.png are rewritten and one progress line goes to stderr.
#pragma once

#include <mpi.h>

#include <string>
#include <vector>

#include "core/sweep/sweep_record.hpp"

namespace drum::sweep {

struct SweepPlan {
  RunOptions o;
  std::vector<SweepCase> cases;
  double radius = 0;       // of the sweep's drum, for Froude numbers
  bool write_table = true; // false for --case K (the merge step builds it)
};

// How one case ended, as the sweep records it: finished (status 0 and a
// readable summary.json), failed (with why), or in_flight when the run was
// interrupted by a signal (summary.json status "interrupted ..."), which is
// not recorded, so the case reruns on resume.
CaseRecord record_of_run(const std::string& case_folder, int exit_status, const std::string& message,
                         double wall_time);

// Serialises rewrites of sweep.csv and regime_map.png by several writers.
struct TableLock {
  virtual ~TableLock() = default;
  virtual void lock() = 0;
  virtual void unlock() = 0;
};

// Writes the case's record, then (plan.write_table) sweep.csv and
// regime_map.png from every case folder.
void record_case(const SweepPlan& plan, const SweepCase& c, const CaseRecord& r, TableLock* lock);
void write_sweep_outputs(const SweepPlan& plan);

// One progress line: "sweep: case 3/8 omega 1.45 fill 0.314: finished
// (rolling) in 12.3 s; ETA 40 s (2 slots)". done counts this invocation's
// cases, mean_s is their mean wall time.
std::string progress_line(int done, int total, const SweepCase& c, const CaseRecord& r, const std::string& regime,
                          double mean_s, int slots);

// Clears a case folder before a (re)run.
void clear_case_folder(const std::string& dir);

// Both return 0, or 128 + the signal that stopped the sweep (no new case
// starts after SIGTERM / SIGINT; cases in flight are not recorded).
int run_in_groups(const SweepPlan& plan, const std::vector<int>& todo, int group_size, MPI_Comm world);
int run_as_jobs(const SweepPlan& plan, const std::vector<int>& todo, int jobs);

}  // namespace drum::sweep
