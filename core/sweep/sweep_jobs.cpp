// The process way of running a sweep (see sweep_runner.hpp): up to `jobs`
// children at once, each `drum_kokkos run` of one case.
//
// Children get this process's environment without the MPI launcher's
// variables (PMIX_*, OMPI_COMM_WORLD_*, OMPI_MCA_orte_*, ...: a child must
// start as its own singleton, not as a rank of our job), plus DRUM_SWEEP_PARENT=<our pid>,
// with which a child asks the kernel to send it SIGTERM if we die (see
// watch_sweep_parent), so a killed sweep leaves no orphan writing into a
// folder the resumed sweep is about to clear.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <map>

#include "core/io/atomic_file.hpp"
#include "core/sweep/sweep_runner.hpp"
#include "core/sweep/sweep_signals.hpp"
#include "core/sweep/sweep_table.hpp"

extern char** environ;

namespace drum::sweep {

namespace {

struct Child {
  int case_index;
  std::chrono::steady_clock::time_point start;
};

bool starts_with(const char* s, const char* prefix) { return std::strncmp(s, prefix, std::strlen(prefix)) == 0; }

// What mpirun (Open MPI 4: ORTE + PMIx) puts in a rank's environment; the
// user's own MCA settings (OMPI_MCA_btl=..., ess_singleton_isolated) stay.
bool launcher_variable(const char* kv) {
  for (const char* p : {"PMIX_", "PMI_", "OPAL_", "HYDRA_", "DRUM_SWEEP_PARENT="})
    if (starts_with(kv, p)) return true;
  if (!starts_with(kv, "OMPI_")) return false;
  if (!starts_with(kv, "OMPI_MCA_")) return true;  // OMPI_COMM_WORLD_RANK, OMPI_UNIVERSE_SIZE, ...
  const char* mca = kv + std::strlen("OMPI_MCA_");
  for (const char* p : {"orte_", "ess=", "ess_base_", "pmix", "initial_wdir=", "shmem_RUNTIME"})
    if (starts_with(mca, p)) return true;
  return false;
}

std::vector<std::string> child_environment() {
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e)
    if (!launcher_variable(*e)) env.emplace_back(*e);
  env.push_back("DRUM_SWEEP_PARENT=" + std::to_string(long(::getpid())));
  return env;
}

std::vector<char*> c_strings(std::vector<std::string>& v) {
  std::vector<char*> p;
  for (auto& s : v) p.push_back(s.data());
  p.push_back(nullptr);
  return p;
}

pid_t spawn_case(const SweepPlan& plan, const SweepCase& c) {
  const std::string dir = case_dir(plan.o.out_dir, c);
  clear_case_folder(dir);
  std::vector<std::string> args = case_run_args(plan.o, c, dir);
  args.insert(args.begin(), "drum_kokkos");
  std::vector<std::string> env = child_environment();
  auto argv = c_strings(args);
  auto envp = c_strings(env);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  const std::string log = dir + "/run.log";
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  pid_t pid = 0;
  const int err = posix_spawn(&pid, "/proc/self/exe", &fa, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&fa);
  if (err != 0) throw io::IoError("starting the case " + dir + ": " + std::strerror(err));
  return pid;
}

// The last non-empty line of the child's log: its error message, if any.
std::string last_log_line(const std::string& dir) {
  std::string text;
  try {
    text = io::read_file(dir + "/run.log");
  } catch (const io::IoError&) {
    return "";
  }
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r' || text.back() == ' ')) text.pop_back();
  const auto nl = text.find_last_of('\n');
  return nl == std::string::npos ? text : text.substr(nl + 1);
}

CaseRecord record_of_child(const std::string& dir, int wstatus, double wall) {
  if (WIFSIGNALED(wstatus))
    return record_of_run(dir, 128 + WTERMSIG(wstatus),
                         "killed by signal " + std::to_string(WTERMSIG(wstatus)) + " (" + strsignal(WTERMSIG(wstatus)) +
                             ")",
                         wall);
  const int code = WIFEXITED(wstatus) ? WEXITSTATUS(wstatus) : 1;
  return record_of_run(dir, code, code == 0 ? "" : last_log_line(dir), wall);
}

}  // namespace

int run_as_jobs(const SweepPlan& plan, const std::vector<int>& todo, int jobs) {
  SweepSignals signals;
  std::map<pid_t, Child> running;
  std::size_t next = 0;
  int done = 0;
  double wall_sum = 0;
  bool forwarded = false;
  while (true) {
    while (!SweepSignals::received() && int(running.size()) < jobs && next < todo.size()) {
      const int k = todo[next++];
      running[spawn_case(plan, plan.cases[std::size_t(k)])] = {k, std::chrono::steady_clock::now()};
    }
    if (running.empty()) break;
    if (SweepSignals::received() && !forwarded) {
      for (const auto& [pid, ch] : running) ::kill(pid, SIGTERM);
      forwarded = true;
    }
    // Polling, not a blocking wait: a signal that lands just before a
    // blocking waitpid would otherwise wait for the slowest child.
    int wstatus = 0;
    const pid_t pid = ::waitpid(-1, &wstatus, WNOHANG);
    if (pid == 0 || (pid < 0 && errno == EINTR)) {
      ::usleep(50000);
      continue;
    }
    if (pid < 0) break;
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const Child ch = it->second;
    running.erase(it);
    if (SweepSignals::received()) continue;  // stopped under a signal: not done, rerun on resume
    const SweepCase& c = plan.cases[std::size_t(ch.case_index)];
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - ch.start).count();
    const CaseRecord r = record_of_child(case_dir(plan.o.out_dir, c), wstatus, wall);
    if (r.state == CaseState::in_flight) continue;  // the child itself was interrupted
    record_case(plan, c, r, nullptr);
    ++done;
    wall_sum += wall;
    const auto rows = collect_rows(plan.o.out_dir, {c}, plan.radius);
    std::fprintf(stderr, "%s\n",
                 progress_line(done, int(todo.size()), c, r, rows.front().regime, wall_sum / done, jobs).c_str());
  }
  return SweepSignals::received() ? 128 + SweepSignals::received() : 0;
}

}  // namespace drum::sweep
