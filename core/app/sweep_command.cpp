// `drum_kokkos sweep`: the cases of --omega LIST x --fill LIST, each a run
// folder under --out, plus sweep.csv and regime_map.png (INTERFACE.md).
//
//   sweep ... --out DIR              run the unfinished cases, then the table
//   sweep ... --case K --out DIR     run only case K (one Slurm array task)
//   sweep ... --merge --out DIR      only build sweep.csv and regime_map.png
//   sweep ... --list --out DIR       print "K folder omega fill" per case
//
// World rank 0 checks DIR/sweep.json against these arguments (another
// sweep's folder is bad input, status 2, before anything is written) and
// decides which cases are left; the others wait for its verdict, so every
// rank throws the same InputError or runs the same queue. Exit status: 0
// when every case finished, 3 when any failed (or, for --merge, is not
// done yet), 2 for bad input, 128 + N when signal N stopped a --jobs sweep.
#include <cstdio>
#include <filesystem>

#include "core/app/run_app.hpp"
#include "core/io/atomic_file.hpp"
#include "core/scene/text_values.hpp"
#include "core/sweep/sweep_runner.hpp"
#include "core/sweep/sweep_table.hpp"

namespace drum {

namespace {

using namespace drum::sweep;

// Rank 0's verdict to every rank: "" or the InputError text.
void share_error(std::string& error, MPI_Comm comm) {
  int n = static_cast<int>(error.size());
  MPI_Bcast(&n, 1, MPI_INT, 0, comm);
  error.resize(static_cast<std::size_t>(n));
  MPI_Bcast(error.data(), n, MPI_CHAR, 0, comm);
}

void share_ints(std::vector<int>& v, MPI_Comm comm) {
  int n = static_cast<int>(v.size());
  MPI_Bcast(&n, 1, MPI_INT, 0, comm);
  v.resize(static_cast<std::size_t>(n));
  MPI_Bcast(v.data(), n, MPI_INT, 0, comm);
}

// Rank 0: checks and writes sweep.json, returns the cases left to run.
std::vector<int> prepare(const SweepPlan& plan) {
  const RunOptions& o = plan.o;
  const std::string diff = plan_mismatch(o);
  if (!diff.empty())
    throw InputError("--out " + o.out_dir + ": holds a sweep with other arguments (" + diff +
                     "); rerun the first command or use another folder");
  if (o.sweep_merge) {
    if (!std::filesystem::exists(o.out_dir + "/" + kPlanFile))
      throw InputError("--merge --out " + o.out_dir + ": no sweep.json there (not a sweep folder)");
    return {};
  }
  try {
    io::ensure_directory(o.out_dir);
    if (!std::filesystem::exists(o.out_dir + "/" + kPlanFile)) write_plan(o);
  } catch (const io::IoError& e) {
    // Array tasks may race to write the same sweep.json: equal is fine.
    if (!plan_mismatch(o).empty() || !std::filesystem::exists(o.out_dir + "/" + kPlanFile))
      throw InputError(std::string("--out: ") + e.what());
  }
  std::vector<int> pending;
  for (const SweepCase& c : plan.cases) {
    if (o.sweep_case >= 0 && c.index != o.sweep_case) continue;
    const CaseState s = read_case_record(o.out_dir, c).state;
    if (s == CaseState::finished) continue;
    if (s == CaseState::failed && !o.retry_failed) continue;
    pending.push_back(c.index);
  }
  return pending;
}

int group_size_of(const RunOptions& o, int world) {
  const int g = o.group_size > 0 ? o.group_size : (o.scene.grid.dim == 2 ? 1 : world);
  if (g > world)
    throw InputError("--group-size " + std::to_string(g) + ": more than the " + std::to_string(world) +
                     " ranks of this run");
  if (o.jobs > 1 && world > 1)
    throw InputError("--jobs " + std::to_string(o.jobs) + ": runs cases as processes of one rank; under mpirun " +
                     std::to_string(world) + " ranks are split by --group-size instead");
  return o.sweep_case >= 0 ? world : g;  // one array task: all its ranks on the case
}

// The closing table, map and one line; the exit status (rank 0's view).
int finish(const SweepPlan& plan, int skipped) {
  const auto rows = collect_rows(plan.o.out_dir, plan.cases, plan.radius);
  int finished = 0, failed = 0;
  for (const auto& r : rows) {
    finished += r.record.state == CaseState::finished;
    failed += r.record.state == CaseState::failed;
  }
  const int open = static_cast<int>(rows.size()) - finished - failed;
  if (plan.write_table) write_sweep_outputs(plan);
  std::fprintf(stderr, "sweep: %d cases: %d finished, %d failed, %d not done (%d skipped as done before)%s\n",
               int(rows.size()), finished, failed, open, skipped,
               plan.write_table ? ("; wrote " + plan.o.out_dir + "/sweep.csv and regime_map.png").c_str() : "");
  if (plan.o.sweep_case >= 0) {
    const CaseState s = rows[std::size_t(plan.o.sweep_case)].record.state;
    return s == CaseState::finished ? 0 : 3;
  }
  return failed > 0 || open > 0 ? 3 : 0;
}

}  // namespace

int sweep_command(const RunOptions& o, MPI_Comm comm) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  SweepPlan plan;
  plan.o = o;
  plan.cases = make_sweep_cases(o.sweep_omega, o.sweep_fill);
  plan.radius = o.scene.drum.radius;
  plan.write_table = o.sweep_case < 0;
  if (o.sweep_list) {  // for job-array scripts: no check, nothing written
    if (rank == 0)
      for (const SweepCase& c : plan.cases)
        std::printf("%d %s %s %s\n", c.index, c.name.c_str(), format_real(c.omega).c_str(), format_real(c.fill).c_str());
    return 0;
  }
  const int group_size = group_size_of(o, size);
  std::string error;
  std::vector<int> pending;
  if (rank == 0) {
    try {
      pending = prepare(plan);
    } catch (const InputError& e) {
      error = e.what();
    }
  }
  share_error(error, comm);
  if (!error.empty()) throw InputError(error);
  share_ints(pending, comm);
  const int in_scope = o.sweep_case >= 0 ? 1 : static_cast<int>(plan.cases.size());
  const int skipped = o.sweep_merge ? 0 : in_scope - static_cast<int>(pending.size());
  if (rank == 0 && !o.sweep_merge)
    std::fprintf(stderr, "sweep: %d cases, %d done before, %d to run%s\n", in_scope, skipped, int(pending.size()),
                 o.jobs > 1 ? (" as " + std::to_string(o.jobs) + " processes at a time").c_str()
                            : (" on " + std::to_string((size + group_size - 1) / group_size) + " group(s) of " +
                               std::to_string(group_size) + " rank(s)").c_str());
  int status = 0;
  if (!pending.empty()) {
    if (o.jobs > 1) status = run_as_jobs(plan, pending, o.jobs);
    else status = run_in_groups(plan, pending, group_size, comm);
  }
  if (rank == 0) {
    const int s = finish(plan, skipped);
    if (status == 0) status = s;
  }
  MPI_Bcast(&status, 1, MPI_INT, 0, comm);
  return status;
}

}  // namespace drum
