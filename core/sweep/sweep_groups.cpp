// The MPI way of running a sweep (see sweep_runner.hpp): groups of ranks on
// sub-communicators, a shared queue counter on world rank 0.
//
// The window on rank 0 holds three counters: the next queue position, the
// number of cases done and their summed wall time in milliseconds. Leaders
// (group rank 0) update them with MPI_Fetch_and_op under a shared lock; the
// table rewrite holds the exclusive lock, so two groups never write
// sweep.csv at the same time. Passive target: OpenMPI's shared-memory and
// RDMA one-sided components need no progress from rank 0 while it computes
// its own case (on other networks the queue may wait for rank 0's next MPI
// call; the Slurm job array of drivers/sweep_slurm.sh does not depend on it).
#include <cstdio>

#include "core/app/run_app.hpp"
#include "core/run/run_signals.hpp"
#include "core/sweep/sweep_signals.hpp"
#include "core/sweep/sweep_runner.hpp"
#include "core/sweep/sweep_table.hpp"

namespace drum::sweep {

namespace {

enum Counter { kNext = 0, kDone = 1, kWallMs = 2, kCounters = 3 };

class QueueWindow : public TableLock {
 public:
  explicit QueueWindow(MPI_Comm world) {
    int rank = 0;
    MPI_Comm_rank(world, &rank);
    const MPI_Aint bytes = rank == 0 ? MPI_Aint(kCounters * sizeof(long)) : 0;
    MPI_Win_allocate(bytes, sizeof(long), MPI_INFO_NULL, world, &base_, &win_);
    if (rank == 0) {
      MPI_Win_lock(MPI_LOCK_EXCLUSIVE, 0, 0, win_);
      for (int n = 0; n < kCounters; ++n) base_[n] = 0;
      MPI_Win_unlock(0, win_);
    }
    MPI_Barrier(world);
  }
  ~QueueWindow() override { MPI_Win_free(&win_); }
  QueueWindow(const QueueWindow&) = delete;
  QueueWindow& operator=(const QueueWindow&) = delete;

  // Adds `add` to counter n and returns its previous value.
  long fetch_add(Counter n, long add) {
    long old = 0;
    MPI_Win_lock(MPI_LOCK_SHARED, 0, 0, win_);
    MPI_Fetch_and_op(&add, &old, MPI_LONG, 0, MPI_Aint(n), MPI_SUM, win_);
    MPI_Win_unlock(0, win_);
    return old;
  }
  void lock() override { MPI_Win_lock(MPI_LOCK_EXCLUSIVE, 0, 0, win_); }
  void unlock() override { MPI_Win_unlock(0, win_); }

 private:
  long* base_ = nullptr;
  MPI_Win win_ = MPI_WIN_NULL;
};

// Runs one case on the group; every rank returns the same record.
CaseRecord run_case(const SweepPlan& plan, const SweepCase& c, MPI_Comm group) {
  int grank = 0;
  MPI_Comm_rank(group, &grank);
  const std::string dir = case_dir(plan.o.out_dir, c);
  if (grank == 0) clear_case_folder(dir);
  MPI_Barrier(group);
  const double t0 = MPI_Wtime();
  int status = 0;
  std::string message;
  try {
    status = run_command(case_run_options(plan.o, c, dir), group);
  } catch (const InputError& e) {
    status = 2;
    message = std::string("bad input: ") + e.what();
  } catch (const std::exception& e) {
    status = 3;
    message = e.what();
  }
  int worst = status;
  MPI_Allreduce(&status, &worst, 1, MPI_INT, MPI_MAX, group);
  const double wall = MPI_Wtime() - t0;
  return record_of_run(dir, worst, message, wall);
}

// A signal seen by any rank of the group (the sweep's handler between
// cases, the run's during one) stops the whole group.
int group_stop_signal(MPI_Comm group) {
  const int mine = SweepSignals::received() ? SweepSignals::received() : StopSignals::received();
  int any = mine;
  MPI_Allreduce(&mine, &any, 1, MPI_INT, MPI_MAX, group);
  return any;
}

}  // namespace

int run_in_groups(const SweepPlan& plan, const std::vector<int>& todo, int group_size, MPI_Comm world) {
  int rank = 0, size = 1;
  MPI_Comm_rank(world, &rank);
  MPI_Comm_size(world, &size);
  const int slots = (size + group_size - 1) / group_size;
  MPI_Comm group;
  MPI_Comm_split(world, rank / group_size, rank, &group);
  int grank = 0;
  MPI_Comm_rank(group, &grank);
  int stop = 0;
  {
    SweepSignals signals;
    QueueWindow queue(world);
    const long total = static_cast<long>(todo.size());
    while ((stop = group_stop_signal(group)) == 0) {
      long k = grank == 0 ? queue.fetch_add(kNext, 1) : 0;
      MPI_Bcast(&k, 1, MPI_LONG, 0, group);
      if (k >= total) break;
      const SweepCase& c = plan.cases[static_cast<std::size_t>(todo[static_cast<std::size_t>(k)])];
      const CaseRecord r = run_case(plan, c, group);
      if (grank != 0 || r.state == CaseState::in_flight) continue;  // interrupted: rerun on resume
      record_case(plan, c, r, &queue);
      const long done = queue.fetch_add(kDone, 1) + 1;
      const long ms = queue.fetch_add(kWallMs, long(r.wall_time * 1000)) + long(r.wall_time * 1000);
      const auto rows = collect_rows(plan.o.out_dir, {c}, plan.radius);
      std::fprintf(stderr, "%s\n",
                   progress_line(int(done), int(total), c, r, rows.front().regime, 1e-3 * double(ms) / double(done),
                                 slots)
                       .c_str());
    }
  }  // the window is freed collectively: every group has finished its last case
  MPI_Comm_free(&group);
  int worst = stop;
  MPI_Allreduce(&stop, &worst, 1, MPI_INT, MPI_MAX, world);
  return worst ? 128 + worst : 0;
}

}  // namespace drum::sweep
