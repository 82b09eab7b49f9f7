// The command line: LIST parsing, option precedence, per-subcommand
// validation and the output-folder check (which must create nothing).
#include <catch2/catch.hpp>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/cli/list_parser.hpp"
#include "core/cli/options.hpp"
#include "core/cli/out_dir.hpp"

using drum::InputError;

namespace fs = std::filesystem;

namespace {

drum::ParsedCommandLine parse(const std::vector<std::string>& args) {
  return drum::parse_command_line(args, {DRUM_SCENE_DIR});
}

std::string parse_error(const std::vector<std::string>& args) {
  try {
    parse(args);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// A fresh, empty folder for one test (unique per process: fixed names
// would collide between concurrent ctest runs).
fs::path fresh_dir(const std::string& tag) {
  const fs::path d = fs::temp_directory_path() / ("drum_cli_" + tag + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

}  // namespace

TEST_CASE("LIST: comma lists and linear and geometric ranges", "[cli][unit]") {
  using drum::parse_real_list;
  CHECK(parse_real_list("1.45,4.08", "--omega") == std::vector<double>{1.45, 4.08});
  CHECK(parse_real_list("0.3", "--fill") == std::vector<double>{0.3});
  const auto lin = parse_real_list("0.2:16:8", "--omega");
  REQUIRE(lin.size() == 8);
  CHECK(lin.front() == 0.2);
  CHECK(lin.back() == 16.0);  // the end point is exact, not accumulated
  for (std::size_t i = 1; i < lin.size(); ++i) CHECK(lin[i] - lin[i - 1] == Approx((16 - 0.2) / 7).epsilon(1e-13));
  const auto geo = parse_real_list("0.2:16:8:log", "--omega");
  REQUIRE(geo.size() == 8);
  CHECK(geo.front() == 0.2);
  CHECK(geo.back() == 16.0);
  const double ratio = std::pow(16 / 0.2, 1.0 / 7);
  for (std::size_t i = 1; i < geo.size(); ++i) CHECK(geo[i] / geo[i - 1] == Approx(ratio).epsilon(1e-13));
  const auto down = parse_real_list("1:-1:3", "--omega");  // descending and negative (clockwise) is fine
  CHECK(down == std::vector<double>{1, 0, -1});

  const char* const bad[] = {"",        "1,,2",     ",1",     "1,",      "0:16:8:log", "-1:16:4:log", "1:2",
                             "1:2:1",   "1:2:3.5",  "1:2:x",  "1:2:3:lin", "a,b",      "1:2:3:log:x", "1,2:3:4",
                             "nan,1",   "1:inf:3",  "1:2:100000"};
  for (const char* b : bad) {
    INFO("LIST '" << b << "'");
    try {
      parse_real_list(b, "--omega");
      FAIL("accepted");
    } catch (const InputError& e) {
      CHECK_THAT(e.what(), Catch::StartsWith("--omega"));
    }
  }
  CHECK(drum::parse_int_list("16,32,64", "--cells", 4, 4096) == std::vector<int>{16, 32, 64});
  CHECK_THROWS_WITH(drum::parse_int_list("16,3", "--cells", 4, 4096), Catch::Contains("3 is outside [4, 4096]"));
  CHECK_THROWS_WITH(drum::parse_int_list("16,32.5", "--cells", 4, 4096), Catch::Contains("integer"));
  CHECK_THROWS_AS(drum::parse_int_list("16,,32", "--cells", 4, 4096), InputError);
}

TEST_CASE("run options: aliases, precedence and the default output folder", "[cli][unit]") {
  const fs::path d = fresh_dir("run");
  const auto p = parse({"--omega", "2", "--fill", "0.4", "--set", "drum.fill=0.45", "--set", "material.mu_s=0.3",
                        "--cells", "48", "--revs", "2", "--quiet", "--out", (d / "o").string()});
  REQUIRE_FALSE(p.help);
  const auto& o = p.options;
  CHECK(o.command == drum::Command::run);
  CHECK(o.scene.name == "default");
  CHECK(o.scene.drum.omega == 2);
  CHECK(o.scene.drum.fill == 0.45);  // --set applies after the short option
  CHECK(o.scene.material.mu_s == 0.3);
  CHECK(o.scene.grid.cells == 48);
  CHECK(o.scene.time.revs == 2);
  CHECK(o.quiet);
  CHECK(o.out_dir == (d / "o").string());
  CHECK_FALSE(fs::exists(d / "o"));  // validation creates nothing
  CHECK(parse({"run", "--scene", "santos", "--dim", "2"}).options.scene.grid.dim == 2);
  CHECK(parse({"--scene", "mix-colour"}).options.out_dir == "out/mix-colour");
  CHECK(parse({"--omega=-1.5"}).options.scene.drum.omega == -1.5);
  CHECK(parse({"--omega", "-1.5"}).options.scene.drum.omega == -1.5);
  CHECK(parse({"--help"}).help->find("--scene") != std::string::npos);
  CHECK(parse({"sweep", "--help"}).help->find("--jobs") != std::string::npos);
  fs::remove_all(d);
}

TEST_CASE("sweep, converge and scenes validate their own options", "[cli][unit]") {
  const fs::path d = fresh_dir("sub");
  const std::string out = (d / "sw").string();
  const auto s = parse({"sweep", "--omega", "1.45,4.08", "--fill", "0.2:0.4:3", "--jobs", "2", "--cells", "32",
                        "--out", out});
  CHECK(s.options.command == drum::Command::sweep);
  CHECK(s.options.sweep_omega == std::vector<double>{1.45, 4.08});
  CHECK(s.options.sweep_fill.size() == 3);
  CHECK(s.options.jobs == 2);
  CHECK(s.options.scene.grid.cells == 32);  // run options apply to every case
  CHECK(s.options.scene.drum.omega == 1.45);
  // Every case is validated before anything runs: fill 1.0 is out of range.
  CHECK_THAT(parse_error({"sweep", "--omega", "1", "--fill", "0.5:1:3", "--out", out}), Catch::Contains("drum.fill = 1"));
  CHECK_THAT(parse_error({"sweep", "--omega", "1", "--fill", "0.5", "--jobs", "0", "--out", out}), Catch::Contains("--jobs"));
  CHECK_THAT(parse_error({"sweep", "--omega", "1", "--fill", "0.5"}), Catch::Contains("--out"));
  CHECK_THAT(parse_error({"sweep", "--fill", "0.5", "--out", out}), Catch::Contains("--omega"));

  const auto c = parse({"converge", "zalesak", "--cells", "32,64,128", "--out", out});
  CHECK(c.options.command == drum::Command::converge);
  CHECK(c.options.converge_case == "zalesak");
  CHECK(c.options.converge_cells == std::vector<int>{32, 64, 128});
  CHECK_THAT(parse_error({"converge", "zalesk", "--out", out}), Catch::Contains("converge zalesk: unknown case"));
  CHECK_THAT(parse_error({"converge", "rest", "--cells", "32,x", "--out", out}), Catch::Contains("--cells"));
  CHECK_THAT(parse_error({"converge", "rest", "--omega", "1", "--out", out}), Catch::Contains("--omega"));
  CHECK_THAT(parse_error({"--fill", "0.3", "scenes"}), Catch::Contains("--fill: not an option"));
  CHECK(parse({"scenes"}).options.command == drum::Command::scenes);
  CHECK_THAT(parse_error({"frobnicate"}), Catch::Contains("frobnicate: unknown subcommand"));
  CHECK_THAT(parse_error({"--time", "3", "--revs", "2"}), Catch::Contains("not both"));
  CHECK_FALSE(fs::exists(out));
  fs::remove_all(d);
}

TEST_CASE("output folder: unusable paths are refused, nothing is created", "[cli][unit]") {
  const fs::path d = fresh_dir("out");
  std::ofstream(d / "file") << "x";
  CHECK_NOTHROW(drum::check_output_dir((d / "a" / "b" / "c").string()));
  CHECK_NOTHROW(drum::check_output_dir(d.string()));
  CHECK_THROWS_WITH(drum::check_output_dir((d / "file").string()), Catch::Contains("not a folder"));
  CHECK_THROWS_WITH(drum::check_output_dir((d / "file" / "sub").string()), Catch::Contains("is not a folder"));
  CHECK_THROWS_WITH(drum::check_output_dir("/proc/drum_out"), Catch::Contains("/proc/drum_out"));
  CHECK_THROWS_AS(drum::check_output_dir(""), InputError);
  // Only the file made above is there: no folder, no probe file left behind.
  CHECK(std::distance(fs::directory_iterator(d), fs::directory_iterator()) == 1);
  drum::create_output_dir((d / "a" / "b").string());
  CHECK(fs::is_directory(d / "a" / "b"));
  CHECK_THROWS_AS(drum::create_output_dir((d / "file" / "x").string()), InputError);
  fs::remove_all(d);
}
