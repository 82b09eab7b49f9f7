// Records, tables and progress lines of a sweep (see sweep_runner.hpp).
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/io/atomic_file.hpp"
#include "core/scene/text_values.hpp"
#include "core/sweep/flat_json.hpp"
#include "core/sweep/regime_map.hpp"
#include "core/sweep/sweep_runner.hpp"
#include "core/sweep/sweep_table.hpp"

namespace drum::sweep {

namespace {

std::string duration_text(double s) {
  char buf[32];
  if (!std::isfinite(s) || s < 0) return "?";
  if (s < 120) std::snprintf(buf, sizeof buf, "%.1f s", s);
  else if (s < 7200) std::snprintf(buf, sizeof buf, "%.1f min", s / 60);
  else std::snprintf(buf, sizeof buf, "%.1f h", s / 3600);
  return buf;
}

}  // namespace

CaseRecord record_of_run(const std::string& case_folder, int exit_status, const std::string& message,
                         double wall_time) {
  CaseRecord r;
  r.exit_status = exit_status;
  r.wall_time = wall_time;
  std::optional<FlatJson> summary;
  try {
    summary = parse_flat_json(io::read_file(case_folder + "/summary.json"));
  } catch (const std::exception&) {
    summary.reset();
  }
  const std::string run_status = summary ? summary->text("status").value_or("") : "";
  if (run_status.rfind("interrupted", 0) == 0) {  // checkpointed by SIGTERM: not done
    r.state = CaseState::in_flight;
    r.message = run_status;
    return r;
  }
  if (exit_status == 0 && summary) {
    r.state = CaseState::finished;
    r.message = run_status;
    return r;
  }
  r.state = CaseState::failed;
  if (exit_status == 0) r.message = "the run returned 0 but left no readable summary.json";
  else if (!message.empty()) r.message = message;
  else if (!run_status.empty()) r.message = run_status;
  else r.message = "the run stopped with status " + std::to_string(exit_status);
  return r;
}

void write_sweep_outputs(const SweepPlan& plan) {
  const auto rows = collect_rows(plan.o.out_dir, plan.cases, plan.radius);
  write_sweep_csv(plan.o.out_dir + "/sweep.csv", rows);
  const Scene& sc = plan.o.scene;
  const std::string title = sc.name + " " + std::to_string(sc.grid.dim) + "D, " + std::to_string(sc.grid.cells) +
                            " cells: " + std::to_string(plan.cases.size()) + " cases";
  write_regime_map(plan.o.out_dir + "/regime_map.png", rows, title);
}

void record_case(const SweepPlan& plan, const SweepCase& c, const CaseRecord& r, TableLock* lock) {
  write_case_record(plan.o.out_dir, c, r);
  if (!plan.write_table) return;
  if (lock) lock->lock();
  try {
    write_sweep_outputs(plan);
  } catch (...) {
    if (lock) lock->unlock();
    throw;
  }
  if (lock) lock->unlock();
}

std::string progress_line(int done, int total, const SweepCase& c, const CaseRecord& r, const std::string& regime,
                          double mean_s, int slots) {
  const int left = total - done;
  const double eta = mean_s * std::ceil(double(left) / double(std::max(slots, 1)));
  std::string line = "sweep: case " + std::to_string(done) + "/" + std::to_string(total) + " omega " +
                     format_real(c.omega) + " fill " + format_real(c.fill) + ": " + state_name(r.state);
  if (r.state == CaseState::finished && !regime.empty()) line += " (" + regime + ")";
  if (r.state == CaseState::failed) line += " (" + r.message + ")";
  line += " in " + duration_text(r.wall_time);
  line += left > 0 ? "; ETA " + duration_text(eta) + " (" + std::to_string(slots) + " slots)" : "; all done";
  return line;
}

void clear_case_folder(const std::string& dir) {
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
  if (ec) throw io::IoError("clearing the unfinished case " + dir + ": " + ec.message());
  io::ensure_directory(dir);
}

}  // namespace drum::sweep
