#include "core/run/run_stats.hpp"

#include <cmath>
#include <cstdlib>

#include "core/io/atomic_file.hpp"

namespace drum {

void SolverTally::add(int iterations, double residual) {
  ++solves;
  iterations_sum += iterations;
  if (iterations > iterations_max) iterations_max = iterations;
  // NaN sticks: a run that ever produced a non-finite residual says so.
  if (!std::isfinite(residual) || !std::isfinite(residual_max)) residual_max = NAN;
  else if (residual > residual_max) residual_max = residual;
}

io::Json SolverTally::json() const {
  io::Json j = io::Json::object();
  j.set("iterations_mean", iterations_mean());
  j.set("iterations_max", iterations_max);
  j.set("residual_max", residual_max);
  j.set("solves", solves);
  return j;
}

void RunStats::add(const StepStats& st) {
  dt_min = steps == 0 ? st.dt : std::min(dt_min, double(st.dt));
  dt_max = steps == 0 ? st.dt : std::max(dt_max, double(st.dt));
  dt_sum += st.dt;
  ++steps;
  poisson.add(st.poisson_iterations, st.poisson_residual);
  viscous.add(st.viscous_iterations, st.viscous_residual);
  vof_substeps_sum += st.vof_substeps;
  if (st.vof_substeps > vof_substeps_max) vof_substeps_max = st.vof_substeps;
  phase_s[0] += st.seconds.vof;
  phase_s[1] += st.seconds.rheology;
  phase_s[2] += st.seconds.momentum;
  phase_s[3] += st.seconds.viscous;
  phase_s[4] += st.seconds.pressure;
}

const char* RunStats::phase_name(int i) {
  static const char* names[kPhases] = {"vof", "rheology", "momentum", "viscous", "pressure", "diagnostics", "output"};
  return names[i];
}

double metadata_number(const io::Metadata& m, const std::string& key, double fallback) {
  const std::string v = io::metadata_value(m, key);
  if (v.empty()) return fallback;
  if (v == "nan") return NAN;
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (end == v.c_str() || *end != '\0') throw io::IoError("checkpoint metadata " + key + " = '" + v + "' is not a number");
  return x;
}

namespace {
std::string num(double v) { return std::isfinite(v) ? io::format_roundtrip(v) : "nan"; }

void put_solver(io::Metadata& m, const std::string& p, const SolverTally& s) {
  m.emplace_back(p + ".solves", std::to_string(s.solves));
  m.emplace_back(p + ".iterations_sum", std::to_string(s.iterations_sum));
  m.emplace_back(p + ".iterations_max", std::to_string(s.iterations_max));
  m.emplace_back(p + ".residual_max", num(s.residual_max));
}

SolverTally get_solver(const io::Metadata& m, const std::string& p) {
  SolverTally s;
  s.solves = long(metadata_number(m, p + ".solves", 0));
  s.iterations_sum = long(metadata_number(m, p + ".iterations_sum", 0));
  s.iterations_max = int(metadata_number(m, p + ".iterations_max", 0));
  s.residual_max = metadata_number(m, p + ".residual_max", 0);
  return s;
}
}  // namespace

void RunStats::to_metadata(io::Metadata& m) const {
  m.emplace_back("run.steps", std::to_string(steps));
  put_solver(m, "run.poisson", poisson);
  put_solver(m, "run.viscous", viscous);
  m.emplace_back("run.dt_min", num(dt_min));
  m.emplace_back("run.dt_max", num(dt_max));
  m.emplace_back("run.dt_sum", num(dt_sum));
  m.emplace_back("run.vof_substeps_sum", std::to_string(vof_substeps_sum));
  m.emplace_back("run.vof_substeps_max", std::to_string(vof_substeps_max));
  m.emplace_back("run.wall_time", num(wall_time_before));
}

RunStats RunStats::from_metadata(const io::Metadata& m) {
  RunStats r;
  r.steps = long(metadata_number(m, "run.steps", 0));
  r.poisson = get_solver(m, "run.poisson");
  r.viscous = get_solver(m, "run.viscous");
  r.dt_min = metadata_number(m, "run.dt_min", 0);
  r.dt_max = metadata_number(m, "run.dt_max", 0);
  r.dt_sum = metadata_number(m, "run.dt_sum", 0);
  r.vof_substeps_sum = long(metadata_number(m, "run.vof_substeps_sum", 0));
  r.vof_substeps_max = int(metadata_number(m, "run.vof_substeps_max", 0));
  r.wall_time_before = metadata_number(m, "run.wall_time", 0);
  return r;
}

}  // namespace drum
