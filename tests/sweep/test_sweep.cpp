// The pieces of `drum_kokkos sweep` that need no run: LISTs to cases,
// folder names, the CLI's sweep options, the JSON reader, the resumability
// records (what counts as done), the outcome of a run, sweep.csv and the
// regime map. The end-to-end behaviour (MPI groups, --jobs, kill and resume)
// is checked through the executable by check_sweep.py.
#include <catch2/catch.hpp>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/cli/options.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/json_writer.hpp"
#include "core/sweep/flat_json.hpp"
#include "core/sweep/regime_map.hpp"
#include "core/sweep/sweep_runner.hpp"
#include "core/sweep/sweep_table.hpp"

namespace fs = std::filesystem;
using namespace drum::sweep;

namespace {

fs::path fresh_dir(const std::string& tag) {
  const fs::path d = fs::temp_directory_path() / ("drum_sweep_" + tag + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

drum::RunOptions sweep_options(const std::vector<std::string>& extra, const std::string& out) {
  std::vector<std::string> args = {"sweep", "--cells", "32", "--time", "0.05"};
  args.insert(args.end(), extra.begin(), extra.end());
  args.insert(args.end(), {"--out", out});
  return drum::parse_command_line(args, {DRUM_SCENE_DIR}).options;
}

void write_text(const fs::path& p, const std::string& s) { std::ofstream(p) << s; }

// A summary.json as a run writes it (the fields the sweep reads).
void fake_summary(const fs::path& dir, const std::string& regime, const std::string& status, double angle) {
  drum::io::Json j = drum::io::Json::object();
  j.set("scene", "default").set("omega", 1.45).set("fill", 0.314).set("froude", 0.0209);
  j.set("cells", std::vector<long>{32, 32, 1}).set("steps", 7).set("regime", regime).set("status", status);
  j.set("angle_deg", angle);
  drum::io::Json poisson = drum::io::Json::object();
  poisson.set("iterations_max", 9);
  j.set("poisson", poisson);
  drum::io::write_json((dir / "summary.json").string(), j);
}

}  // namespace

TEST_CASE("sweep: LISTs to cases, omega-major, with stable safe folder names", "[sweep][unit]") {
  const auto cases = make_sweep_cases({1.45, 4.08, 16.4}, {0.2, 0.314});
  REQUIRE(cases.size() == 6);
  CHECK(cases[0].name == "omega1.45_fill0.2");
  CHECK(cases[1].name == "omega1.45_fill0.314");
  CHECK(cases[2].omega == 4.08);
  CHECK(cases[5].name == "omega16.4_fill0.314");
  for (std::size_t k = 0; k < cases.size(); ++k) CHECK(cases[k].index == int(k));
  // The name depends on the values only, not on their place in the lists.
  CHECK(make_sweep_cases({16.4, 1.45}, {0.314})[0].name == cases[5].name);
  CHECK(case_folder_name(-1.5, 0.3) == "omega-1.5_fill0.3");
  CHECK(case_folder_name(1e20, 1e-8) == "omega1e20_fill1e-08");
  // Distinct values give distinct names (round-trip spelling, not %g).
  CHECK(case_folder_name(0.1, 0.3) != case_folder_name(0.1 + 1e-16, 0.3));
  for (const auto& c : make_sweep_cases({0.2, 1e-5, 3.25e+7}, {0.05, 0.9}))
    for (char ch : c.name) CHECK((std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '_' || ch == '-'));
  CHECK_THROWS_AS(make_sweep_cases({1.45, 1.45}, {0.3}), drum::InputError);
  CHECK_THROWS_AS(make_sweep_cases({}, {0.3}), drum::InputError);
}

TEST_CASE("sweep: every run option reaches each case, omega and fill last", "[sweep][unit]") {
  const fs::path d = fresh_dir("opts");
  const auto o = sweep_options({"--omega", "1.45,4.08", "--fill", "0.2:0.4:3", "--set", "material.mu_s=0.35"},
                               (d / "sw").string());
  const auto cases = make_sweep_cases(o.sweep_omega, o.sweep_fill);
  REQUIRE(cases.size() == 6);
  const auto run = case_run_options(o, cases[4], "/tmp/x");
  CHECK(run.command == drum::Command::run);
  CHECK(run.scene.drum.omega == 4.08);
  CHECK(run.scene.drum.fill == Approx(0.3).epsilon(1e-15));
  CHECK(run.scene.grid.cells == 32);
  CHECK(run.scene.material.mu_s == 0.35);
  CHECK(run.quiet);
  const auto args = case_run_args(o, cases[4], "/tmp/x");
  CHECK(args.front() == "run");
  CHECK(std::find(args.begin(), args.end(), "material.mu_s=0.35") != args.end());
  CHECK(*(args.end() - 6) == "drum.omega=4.08");  // then --set drum.fill, --out DIR, --quiet
  CHECK(*(args.end() - 4) == "drum.fill=0.3");  // the LIST rounds 0.2:0.4:3 to 0.3
  CHECK(args.back() == "--quiet");
  // The child's command line parses to the same scene as the in-process case.
  const auto child = drum::parse_command_line(args, {DRUM_SCENE_DIR}).options;
  CHECK(child.scene.canonical_toml() == run.scene.canonical_toml());
  CHECK(!fs::exists(d / "sw"));  // validation writes nothing
  fs::remove_all(d);
}

TEST_CASE("sweep: CLI options of the modes and their bad input", "[sweep][unit]") {
  const fs::path d = fresh_dir("cli");
  const std::string out = (d / "sw").string();
  auto error = [&](const std::vector<std::string>& extra) -> std::string {
    try {
      sweep_options(extra, out);
    } catch (const drum::InputError& e) {
      return e.what();
    }
    return "(no error)";
  };
  const auto o = sweep_options({"--omega", "1,2", "--fill", "0.3", "--group-size", "2", "--case", "1"}, out);
  CHECK(o.group_size == 2);
  CHECK(o.sweep_case == 1);
  CHECK(sweep_options({"--omega", "1", "--fill", "0.3", "--merge", "--retry-failed"}, out).sweep_merge);
  CHECK_THAT(error({"--omega", "1,2", "--fill", "0.3", "--case", "2"}), Catch::Contains("--case 2"));
  CHECK_THAT(error({"--omega", "1", "--fill", "0.3", "--group-size", "0"}), Catch::Contains("--group-size"));
  CHECK_THAT(error({"--omega", "1", "--fill", "0.3", "--case", "0", "--merge"}), Catch::Contains("--merge"));
  CHECK_THAT(error({"--omega", "1", "--fill", "0.3", "--jobs", "2", "--merge"}), Catch::Contains("--jobs"));
  CHECK_THAT(error({"--omega", "1", "--fill", "0.3,1.5"}), Catch::Contains("drum.fill"));
  fs::remove_all(d);
}

TEST_CASE("sweep: the JSON reader flattens objects, skips arrays and rejects cut text", "[sweep][unit]") {
  const auto j = parse_flat_json(
      R"({"a": 1.5, "s": "x\"y\\z\u00e9", "cells": [1, [2, 3], {"q": 4}], "t": true, "f": false,)"
      R"( "n": null, "poisson": {"iterations_max": 12, "deep": {"r": -2e-9}}, "e": {}})");
  CHECK(j.number("a") == 1.5);
  CHECK(j.text("s") == std::string("x\"y\\z\xc3\xa9"));
  CHECK(j.number("poisson.iterations_max") == 12);
  CHECK(j.number("poisson.deep.r") == -2e-9);
  CHECK_FALSE(j.find("cells"));
  CHECK_FALSE(j.find("q"));
  CHECK(j.find("t")->boolean);
  CHECK_FALSE(j.find("f")->boolean);
  CHECK(j.find("n")->kind == FlatValue::Kind::Null);
  CHECK(j.items.front().first == "a");  // file order
  CHECK_THROWS(parse_flat_json(R"({"a": 1, "b": )"));
  CHECK_THROWS(parse_flat_json(R"({"a": "unterminated)"));
  CHECK_THROWS(parse_flat_json("[1, 2]"));
  CHECK_THROWS(parse_flat_json(R"({"a": 1} x)"));
}

TEST_CASE("sweep: a case is done exactly when its record reads back", "[sweep][unit]") {
  const fs::path d = fresh_dir("rec");
  const SweepCase c = make_sweep_cases({1.45}, {0.314})[0];
  CHECK(read_case_record(d.string(), c).state == CaseState::pending);
  fs::create_directories(d / c.name);
  fake_summary(d / c.name, "rolling", "completed", 33);
  CHECK(read_case_record(d.string(), c).state == CaseState::in_flight);  // a summary alone is not done
  write_text(d / c.name / kRecordFile, R"({"status": "finished", "mess)");  // torn: impossible by rename, still safe
  CHECK(read_case_record(d.string(), c).state == CaseState::in_flight);
  CaseRecord r;
  r.state = CaseState::failed;
  r.message = "unstable at step 3, \"quoted\"";
  r.exit_status = 3;
  r.wall_time = 1.25;
  write_case_record(d.string(), c, r);
  const CaseRecord back = read_case_record(d.string(), c);
  CHECK(back.state == CaseState::failed);
  CHECK(back.message == r.message);
  CHECK(back.exit_status == 3);
  CHECK(back.wall_time == 1.25);
  clear_case_folder((d / c.name).string());
  CHECK(fs::is_empty(d / c.name));
  fs::remove_all(d);
}

TEST_CASE("sweep: how a run's outcome is recorded", "[sweep][unit]") {
  const fs::path d = fresh_dir("outcome");
  const std::string dir = d.string();
  CHECK(record_of_run(dir, 0, "", 1).state == CaseState::failed);  // status 0 without a summary
  fake_summary(d, "rolling", "completed", 33);
  const CaseRecord ok = record_of_run(dir, 0, "", 2.5);
  CHECK(ok.state == CaseState::finished);
  CHECK(ok.message == "completed");
  CHECK(ok.wall_time == 2.5);
  fake_summary(d, "unknown", "failed: unstable at step 4", 33);
  const CaseRecord bad = record_of_run(dir, 3, "", 1);
  CHECK(bad.state == CaseState::failed);
  CHECK(bad.message == "failed: unstable at step 4");  // the run's own line
  CHECK(record_of_run(dir, 3, "the child's last line", 1).message == "the child's last line");
  CHECK(record_of_run(dir, 2, "bad input: x", 1).state == CaseState::failed);
  fake_summary(d, "unknown", "interrupted by SIGTERM at step 9, t = 0.1 s", 33);
  CHECK(record_of_run(dir, 0, "", 1).state == CaseState::in_flight);  // checkpointed, not done: rerun
  fs::remove_all(d);
}

TEST_CASE("sweep: sweep.json must match for a resume", "[sweep][unit]") {
  const fs::path d = fresh_dir("plan");
  const std::string out = (d / "sw").string();
  const auto o = sweep_options({"--omega", "1.45,4.08", "--fill", "0.314"}, out);
  CHECK(plan_mismatch(o).empty());  // no folder yet
  fs::create_directories(out);
  write_plan(o);
  CHECK(plan_mismatch(o).empty());
  // How the cases run may change; what they are may not.
  CHECK(plan_mismatch(sweep_options({"--omega", "1.45,4.08", "--fill", "0.314", "--jobs", "3"}, out)).empty());
  CHECK_THAT(plan_mismatch(sweep_options({"--omega", "1.45,4.09", "--fill", "0.314"}, out)),
             Catch::Contains("omega was 1.45,4.08, now 1.45,4.09"));
  CHECK_THAT(plan_mismatch(sweep_options({"--omega", "1.45,4.08", "--fill", "0.314", "--set", "material.mu_s=0.3"}, out)),
             Catch::Contains("overrides"));
  write_text(fs::path(out) / kPlanFile, "not json");
  CHECK_THAT(plan_mismatch(o), Catch::Contains("not a sweep record"));
  fs::remove_all(d);
}

TEST_CASE("sweep: sweep.csv has a row per case and the summaries' numeric figures", "[sweep][unit]") {
  const fs::path d = fresh_dir("table");
  const std::string out = d.string();
  const auto cases = make_sweep_cases({1.45, 4.08}, {0.314});
  fs::create_directories(d / cases[0].name);
  fake_summary(d / cases[0].name, "rolling", "completed, with a comma", 33.5);
  CaseRecord r;
  r.state = CaseState::finished;
  r.message = "completed, with a comma";
  write_case_record(out, cases[0], r);
  const auto rows = collect_rows(out, cases, 0.0975);
  REQUIRE(rows.size() == 2);
  CHECK(rows[1].record.state == CaseState::pending);
  CHECK(rows[1].froude == Approx(4.08 * 4.08 * 0.0975 / 9.81).epsilon(1e-14));
  const Table t = make_table(rows);
  const std::vector<std::string> want = {"case", "folder", "omega", "fill", "froude", "status", "regime", "message",
                                         "steps", "angle_deg", "poisson.iterations_max"};
  CHECK(t.header == want);  // no scene/backend strings, no cells array, summary order
  CHECK(t.rows[0][5] == "finished");
  CHECK(t.rows[0][6] == "rolling");
  CHECK(t.rows[0][9] == "33.5");
  CHECK(t.rows[0][4] == "0.0209");  // the run's own Froude number when it has one
  CHECK(t.rows[1][5] == "pending");
  CHECK(t.rows[1][9].empty());
  write_sweep_csv(out + "/sweep.csv", rows);
  const std::string text = drum::io::read_file(out + "/sweep.csv");
  CHECK(std::count(text.begin(), text.end(), '\n') == 3);
  CHECK(text.find("\"completed, with a comma\"") != std::string::npos);
  fs::remove_all(d);
}

TEST_CASE("sweep: the regime map draws each case in its regime's colour", "[sweep][unit]") {
  const auto cases = make_sweep_cases({1.45, 4.08}, {0.314});
  std::vector<CaseRow> rows(2);
  for (int k = 0; k < 2; ++k) {
    rows[k].c = cases[k];
    rows[k].froude = cases[k].omega * cases[k].omega * 0.0975 / 9.81;
    rows[k].record.state = CaseState::finished;
    rows[k].regime = "cataracting";
  }
  auto count = [](const drum::io::Canvas& c, drum::io::Rgb col) {
    long n = 0;
    for (int y = 0; y < c.height(); ++y)
      for (int x = 0; x < c.width(); ++x) n += c.get(x, y) == col;
    return n;
  };
  // Near-black pixels of the plot area (left of the legend, whose text is black too).
  auto dark_in_plot = [](const drum::io::Canvas& c) {
    long n = 0;
    for (int y = 0; y < c.height(); ++y)
      for (int x = 0; x < 820; ++x) {
        const auto p = c.get(x, y);
        n += p.r < 80 && p.g < 80 && p.b < 80;
      }
    return n;
  };
  const drum::io::Rgb red = mellmann_ranges()[3].colour;
  const auto with = draw_regime_map(rows, "two cataracting cases");
  rows[1].record.state = CaseState::failed;
  const auto one = draw_regime_map(rows, "two cataracting cases");
  rows[0].record.state = CaseState::pending;
  const auto none = draw_regime_map(rows, "two cataracting cases");
  CHECK(with.width() == 1120);
  CHECK(count(none, red) > 0);  // the Mellmann bar and the legend
  CHECK(count(one, red) > count(none, red));
  CHECK(count(with, red) > count(one, red));
  CHECK(dark_in_plot(one) > dark_in_plot(with));  // the failed case's black cross
}
