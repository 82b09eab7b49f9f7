// Atomic files, the JSON builder and the CSV writers.
#include <catch2/catch.hpp>

#include <cfloat>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>

#include "core/io/atomic_file.hpp"
#include "core/io/csv_writer.hpp"
#include "core/io/json_writer.hpp"
#include "tests/io/io_test_util.hpp"

using namespace drum::io;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

TEST_CASE("JSON strings are escaped per RFC 8259", "[io][unit]") {
  REQUIRE(json_string("a\"b\\c") == "\"a\\\"b\\\\c\"");
  REQUIRE(json_string("l1\nl2\tx\r") == "\"l1\\nl2\\tx\\r\"");
  REQUIRE(json_string(std::string("\x01\x1f", 2)) == "\"\\u0001\\u001f\"");
  REQUIRE(json_string("\xc3\xa9t\xc3\xa9") == "\"\xc3\xa9t\xc3\xa9\"");  // UTF-8 passes through
  REQUIRE(json_string("") == "\"\"");
}

TEST_CASE("JSON numbers round-trip bit for bit; NaN and inf are null", "[io][unit]") {
  const double values[] = {0.1, 1.0 / 3.0, 2.0 / 3.0, M_PI, 1e-310, DBL_MIN, DBL_MAX, -0.0, 123456789012345678.0,
                           5e-324, 1.4500000000000002, -2.5e17, 0.30000000000000004};
  for (const double v : values) {
    const std::string s = json_number(v);
    INFO(s);
    REQUIRE(same_bits(std::strtod(s.c_str(), nullptr), v));
  }
  REQUIRE(json_number(0.1) == "0.1");  // shortest spelling, not 0.10000000000000001
  REQUIRE(json_number(std::nan("")) == "null");
  REQUIRE(json_number(std::numeric_limits<double>::infinity()) == "null");
  REQUIRE(json_number(-std::numeric_limits<double>::infinity()) == "null");
  REQUIRE(Json(9007199254740993LL).dump() == "9007199254740993");  // integers stay exact past 2^53
}

TEST_CASE("JSON objects keep insertion order and nest", "[io][unit]") {
  Json j = Json::object();
  j.set("scene", "santos").set("dim", 2).set("omega", 1.45).set("ok", true);
  j["cells"] = std::vector<int>{64, 48, 1};
  j["poisson"].set("iterations_max", 12).set("residual_max", 1e-9);
  j["empty"] = Json::array();
  j["none"] = Json();
  j.set("dim", 3);  // replaced in place
  REQUIRE(j.dump(0) ==
          "{\"scene\":\"santos\",\"dim\":3,\"omega\":1.45,\"ok\":true,\"cells\":[64,48,1],"
          "\"poisson\":{\"iterations_max\":12,\"residual_max\":1e-09},\"empty\":[],\"none\":null}");
  REQUIRE(j.find("poisson")->find("iterations_max")->kind() == Json::Kind::Integer);
  REQUIRE(j.find("missing") == nullptr);
  REQUIRE_THROWS_AS(j["cells"]["x"], std::logic_error);
}

TEST_CASE("write_json is atomic and Python's json module reads it back", "[io][unit]") {
  test::TempDir dir(MPI_COMM_SELF);
  Json j = Json::object();
  j.set("name", "a \"quoted\"\nname").set("x", 0.1).set("bad", std::nan("")).set("list", std::vector<double>{1.5, -2});
  const std::string path = dir / "summary.json";
  write_json(path, j);
  REQUIRE(read_file(path) == j.dump(2) + "\n");
  REQUIRE(test::temp_files_in(dir.path()) == 0);
  const std::string cmd = "/usr/bin/python3 -c \"import json,sys; d=json.load(open(sys.argv[1])); "
                          "sys.exit(0 if d['x']==0.1 and d['bad'] is None and d['list']==[1.5,-2] and "
                          "d['name']=='a \\\"quoted\\\"\\nname' else 1)\" " + path;
  REQUIRE(std::system(cmd.c_str()) == 0);
}

TEST_CASE("atomic writes fail with one clear line and keep the previous file", "[io][unit]") {
  test::TempDir dir(MPI_COMM_SELF);
  const std::string path = dir / "out.txt";
  write_file_atomic(path, "version 1\n");
  {
    test::FileSizeLimit limit(4096);  // the new version does not fit: like a full disk
    try {
      write_file_atomic(path, std::string(100000, 'x'));
      FAIL("no IoError");
    } catch (const IoError& e) {
      const std::string msg = e.what();
      REQUIRE(msg.find(path) != std::string::npos);
      REQUIRE(msg.find("too large") != std::string::npos);  // strerror(EFBIG)
      REQUIRE(msg.find('\n') == std::string::npos);
    }
  }
  REQUIRE(read_file(path) == "version 1\n");
  REQUIRE(test::temp_files_in(dir.path()) == 0);
  // A folder that does not exist, and a "folder" that is a regular file.
  REQUIRE_THROWS_WITH(write_file_atomic(dir / "no/such/dir/f.txt", "x"), Catch::Contains("No such file or directory"));
  REQUIRE_THROWS_WITH(write_file_atomic(path + "/f.txt", "x"), Catch::Contains("Not a directory"));
  REQUIRE_THROWS_AS(ensure_directory(path + "/sub"), IoError);
  ensure_directory(dir / "a/b/c");
  write_file_atomic(dir / "a/b/c/f.txt", "ok");
  REQUIRE(read_file(dir / "a/b/c/f.txt") == "ok");
}

TEST_CASE("timeseries.csv: rows appear only as whole rewritten files", "[io][unit]") {
  test::TempDir dir(MPI_COMM_SELF);
  const std::string path = dir / "timeseries.csv";
  const std::vector<std::string> cols{"t", "dt", "angle_deg"};
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  {
    TimeSeriesWriter ts(path, cols, 1e9);  // no automatic flush in this test
    ts.add_row({0.0, 0.01, std::nan("")});
    ts.add_row({0.01, 1.0 / 3.0, 31.5});
    REQUIRE_FALSE(std::filesystem::exists(path));  // not yet flushed: nothing torn on disk
    ts.flush();
    read_csv_table(path, header, rows);
    REQUIRE(header == cols);
    REQUIRE(rows.size() == 2);
    REQUIRE(std::isnan(rows[0][2]));
    REQUIRE(same_bits(rows[1][1], 1.0 / 3.0));
    REQUIRE_THROWS_AS(ts.add_row({1.0}), std::invalid_argument);
    ts.add_row({0.02, 0.01, 32.0});
    {
      test::FileSizeLimit limit(40);  // the rewrite cannot fit: the last good file stays
      REQUIRE_THROWS_AS(ts.flush(), IoError);
    }
    read_csv_table(path, header, rows);
    REQUIRE(rows.size() == 2);
    REQUIRE(test::temp_files_in(dir.path()) == 0);
    ts.add_row({0.03, 0.01, 33.0});
  }  // the destructor flushes
  read_csv_table(path, header, rows);
  REQUIRE(rows.size() == 4);
  REQUIRE(rows[3][2] == 33.0);
  // Restart at t = 0.015: rows after the checkpoint time are dropped.
  TimeSeriesWriter again(path, cols, 1e9);
  again.resume(0.015);
  REQUIRE(again.rows() == 2);
  TimeSeriesWriter other(path, {"t", "x"}, 1e9);
  REQUIRE_THROWS_AS(other.resume(1.0), IoError);
}

TEST_CASE("one-shot CSV tables check their rows and quote text", "[io][unit]") {
  test::TempDir dir(MPI_COMM_SELF);
  const std::string path = dir / "converge.csv";
  write_csv_table(path, {"n", "cells", "error_l1"}, std::vector<std::vector<double>>{{16, 256, 1e-3}, {32, 1024, 2.5e-4}});
  REQUIRE(read_file(path) == "n,cells,error_l1\n16,256,0.001\n32,1024,0.00025\n");
  REQUIRE_THROWS_AS(write_csv_table(path, {"a", "b"}, std::vector<std::vector<double>>{{1.0}}), std::invalid_argument);
  write_csv_table(dir / "t.csv", {"name", "v"}, std::vector<std::vector<std::string>>{{csv_text("a,b"), "1"}});
  REQUIRE(read_file(dir / "t.csv") == "name,v\n\"a,b\",1\n");
  std::ofstream(dir / "bad.csv") << "a,b\n1,2\n3\n";
  std::vector<std::string> h;
  std::vector<std::vector<double>> r;
  REQUIRE_THROWS_WITH(read_csv_table(dir / "bad.csv", h, r), Catch::Contains("line 3"));
}
