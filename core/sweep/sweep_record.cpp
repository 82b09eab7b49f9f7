#include "core/sweep/sweep_record.hpp"

#include <filesystem>

#include "core/io/atomic_file.hpp"
#include "core/io/json_writer.hpp"
#include "core/scene/text_values.hpp"
#include "core/sweep/flat_json.hpp"

namespace drum::sweep {

namespace {

std::string joined(const std::vector<Real>& v) {
  std::string s;
  for (Real x : v) s += (s.empty() ? "" : ",") + format_real(x);
  return s;
}

io::Json plan_json(const RunOptions& o) {
  io::Json j = io::Json::object();
  j.set("drum_kokkos_sweep", 1);
  j.set("scene", o.scene_arg);
  io::Json ov = io::Json::object();
  for (std::size_t n = 0; n < o.overrides.size(); ++n)
    ov.set(std::to_string(n), o.overrides[n].key + "=" + o.overrides[n].value);
  j.set("overrides", ov);
  j.set("omega", joined(o.sweep_omega));
  j.set("fill", joined(o.sweep_fill));
  j.set("first_case_scene", o.scene.canonical_toml());
  return j;
}

}  // namespace

const char* state_name(CaseState s) {
  switch (s) {
    case CaseState::pending: return "pending";
    case CaseState::in_flight: return "unfinished";
    case CaseState::finished: return "finished";
    case CaseState::failed: return "failed";
  }
  return "?";
}

std::string case_dir(const std::string& out_dir, const SweepCase& c) { return out_dir + "/" + c.name; }

CaseRecord read_case_record(const std::string& out_dir, const SweepCase& c) {
  CaseRecord r;
  std::error_code ec;
  const std::string dir = case_dir(out_dir, c);
  if (!std::filesystem::is_directory(dir, ec)) return r;
  r.state = CaseState::in_flight;
  const std::string path = dir + "/" + kRecordFile;
  if (!std::filesystem::is_regular_file(path, ec)) return r;
  try {
    const FlatJson j = parse_flat_json(io::read_file(path));
    const auto status = j.text("status");
    if (status == std::string("finished")) r.state = CaseState::finished;
    else if (status == std::string("failed")) r.state = CaseState::failed;
    else return r;
    r.message = j.text("message").value_or("");
    r.exit_status = static_cast<int>(j.number("exit_status").value_or(0));
    r.wall_time = j.number("wall_time").value_or(0);
  } catch (const std::exception&) {
    r = CaseRecord{CaseState::in_flight, "", 0, 0};  // unreadable: not done
  }
  return r;
}

void write_case_record(const std::string& out_dir, const SweepCase& c, const CaseRecord& r) {
  io::Json j = io::Json::object();
  j.set("status", state_name(r.state));
  j.set("message", r.message);
  j.set("exit_status", r.exit_status);
  j.set("wall_time", r.wall_time);
  j.set("case", c.index);
  j.set("omega", c.omega);
  j.set("fill", c.fill);
  io::write_json(case_dir(out_dir, c) + "/" + kRecordFile, j);
}

std::string plan_text(const RunOptions& o) { return plan_json(o).dump(); }

std::string plan_mismatch(const RunOptions& o) {
  const std::string path = o.out_dir + "/" + kPlanFile;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return "";
  FlatJson old;
  try {
    old = parse_flat_json(io::read_file(path));
  } catch (const std::exception& e) {
    return path + " is not a sweep record (" + e.what() + ")";
  }
  const FlatJson now = parse_flat_json(plan_text(o));
  for (const auto& [key, v] : now.items) {
    const auto was = old.text(key);
    const std::string is = v.kind == FlatValue::Kind::String ? v.text : format_real(v.number);
    const std::string before = was ? *was : (old.number(key) ? format_real(*old.number(key)) : "(none)");
    if (before != is) {
      if (key == "first_case_scene") return "the scene's values differ from those of the first sweep";
      return key + " was " + before + ", now " + is;
    }
  }
  for (const auto& [key, v] : old.items)
    if (!now.find(key)) return key + " was " + (v.kind == FlatValue::Kind::String ? v.text : "given") + ", now absent";
  return "";
}

void write_plan(const RunOptions& o) { io::write_file_atomic(o.out_dir + "/" + kPlanFile, plan_text(o) + "\n"); }

}  // namespace drum::sweep
