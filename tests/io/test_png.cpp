// PNG pictures: canvas, font, colour maps, the cross-section and the line
// plot, decoded back with libpng. Set DRUM_IO_SAMPLES=DIR to keep samples.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include "core/io/atomic_file.hpp"
#include "core/io/colormap.hpp"
#include "core/io/font5x7.hpp"
#include "core/io/line_plot.hpp"
#include "core/io/png_writer.hpp"
#include "core/io/section_png.hpp"
#include "tests/io/io_test_util.hpp"

using namespace drum::io;

namespace {

std::string out_dir(const test::TempDir& tmp) {
  const char* keep = std::getenv("DRUM_IO_SAMPLES");
  return keep ? std::string(keep) : tmp.path();
}

// A half-filled drum of radius 30 cells on a 64 x 64 grid, its surface
// tilted by 30 degrees, alpha smeared over ~2 cells across the surface.
SectionPicture drum_picture() {
  SectionPicture p;
  p.nx = p.ny = 64;
  p.cx = p.cy = 32;
  p.radius = 30;
  p.field.resize(64 * 64);
  p.open.resize(64 * 64);
  const double t = std::tan(30.0 * M_PI / 180);
  for (int j = 0; j < 64; ++j)
    for (int i = 0; i < 64; ++i) {
      const double x = i + 0.5 - 32, y = j + 0.5 - 32;
      const double d = (y - t * x) * std::cos(30.0 * M_PI / 180);  // signed distance above the surface
      p.field[i + 64 * j] = std::clamp(0.5 - d / 2, 0.0, 1.0);
      p.open[i + 64 * j] = std::hypot(x, y) < 30 ? 1 : 0;
    }
  p.field[32 + 64 * 10] = 0.73;  // one marked cell deep in the bed
  p.title = "alpha  t = 1.25 s  omega = 1.45 rad/s";
  p.label = "alpha";
  return p;
}

int count_colour(const Canvas& c, Rgb col) {
  int n = 0;
  for (int y = 0; y < c.height(); ++y)
    for (int x = 0; x < c.width(); ++x) n += c.get(x, y) == col;
  return n;
}

}  // namespace

TEST_CASE("the font has a glyph for every character labels use", "[io][unit]") {
  const unsigned char* unknown = glyph5x7('\x02');
  const std::string needed = "0123456789.-+=eE()[]/%:,_ abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ<>|'";
  for (const char ch : needed) {
    INFO("'" << ch << "'");
    REQUIRE(glyph5x7(ch) != unknown);
  }
  REQUIRE(std::memcmp(glyph5x7('0'), glyph5x7('O'), 7) != 0);
  REQUIRE(Canvas::text_width("1e-3", 2) == (4 * 6 - 1) * 2);
}

TEST_CASE("colour maps interpolate their control points and clamp", "[io][unit]") {
  REQUIRE(colormap("viridis", 0.0) == Rgb{68, 1, 84});
  REQUIRE(colormap("viridis", 1.0) == Rgb{253, 231, 37});
  REQUIRE(colormap("viridis", 2.0) == colormap("viridis", 1.0));
  REQUIRE(colormap("viridis", 0.05) == Rgb{70, 19, 101});  // halfway between the first two stops (rounded)
  REQUIRE(colormap("diverging", 0.5) == Rgb{245, 245, 245});
  REQUIRE_THROWS_AS(colormap("jet", 0.5), std::invalid_argument);
}

TEST_CASE("section PNG: size, wall circle, bed colour, closed cells", "[io][unit]") {
  test::TempDir tmp(MPI_COMM_SELF);
  const std::string path = out_dir(tmp) + "/section_alpha.png";
  const SectionPicture p = drum_picture();
  const SectionLayout L = write_section_png(path, p);
  const Canvas c = read_png(path);
  REQUIRE(c.width() >= 600);
  REQUIRE(c.width() <= 900);
  REQUIRE(c.height() >= 600);
  REQUIRE(c.height() <= 900);
  REQUIRE(L.scale == 10.0);
  // The wall: top, bottom, left and right of the circle are black.
  for (const auto& pt : {std::pair<double, double>{32, 62}, {32, 2}, {2, 32}, {62, 32}})
    REQUIRE(c.get(L.px(pt.first), L.py(pt.second)) == colours::black);
  // A cell inside the bed has the colour map's colour of its value.
  REQUIRE(c.get(L.px(32.5), L.py(10.5)) == colormap("viridis", 0.73));
  REQUIRE(c.get(L.px(20.5), L.py(12.5)) == colormap("viridis", 1.0));
  REQUIRE(c.get(L.px(32.5), L.py(55.5)) == colormap("viridis", 0.0));  // air
  REQUIRE(c.get(L.px(0.5), L.py(0.5)) == Rgb{232, 232, 232});          // outside the drum
  // The colour bar runs from vmax at the top to vmin at the bottom.
  REQUIRE(c.get(L.bar_x0 + 12, L.y0 + 1) == colormap("viridis", 1.0 - 1.5 / 640));
  REQUIRE(count_colour(c, colours::black) > 1000);  // wall, ticks, labels
  // Large grids are scaled down to the same picture size.
  SectionPicture big;
  big.nx = 2000;
  big.ny = 1000;
  big.field.assign(size_t(2000) * 1000, 0.5);
  SectionLayout LB;
  const Canvas cb = draw_section(big, &LB);
  REQUIRE(cb.width() <= 900);
  REQUIRE(LB.scale == Approx(0.32));
  SectionPicture bad = p;
  bad.field.pop_back();
  REQUIRE_THROWS_AS(write_section_png(path, bad), std::invalid_argument);
  REQUIRE_THROWS_AS(write_section_png(tmp.path() + "/no/dir/x.png", p), IoError);
}

TEST_CASE("ticks: nice linear steps and decades on log axes", "[io][unit]") {
  const Ticks lin = make_ticks(0.3, 9.7, false);
  REQUIRE(lin.lo == 0.0);
  REQUIRE(lin.hi == 10.0);
  REQUIRE(lin.labels == std::vector<std::string>{"0", "2", "4", "6", "8", "10"});
  const Ticks neg = make_ticks(-0.27, 0.31, false);
  REQUIRE(neg.labels.front() == "-0.3");
  REQUIRE(std::find(neg.labels.begin(), neg.labels.end(), "0") != neg.labels.end());
  const Ticks lg = make_ticks(3e-4, 0.2, true);
  REQUIRE(lg.lo == Approx(1e-4));
  REQUIRE(lg.hi == Approx(1.0));
  REQUIRE(lg.labels == std::vector<std::string>{"1e-4", "1e-3", "0.01", "0.1", "1"});
  REQUIRE(make_ticks(1e-12, 1e6, true).labels.size() <= 10);
}

TEST_CASE("line plot PNG: log-log converge plot decodes with its series drawn", "[io][unit]") {
  test::TempDir tmp(MPI_COMM_SELF);
  const std::string path = out_dir(tmp) + "/converge.png";
  LinePlot p;
  p.title = "zalesak: error_l1 against run time";
  p.x_label = "wall time [s]";
  p.y_label = "error_l1";
  p.log_x = p.log_y = true;
  Series a{"PLIC (order 1.9)", {0.01, 0.08, 0.6, 4.9}, {3e-3, 8e-4, 2.1e-4, 5.6e-5}, colours::blue, Marker::Circle, true};
  Series b{"reference h^2", {0.01, 4.9}, {3e-3, 3e-3 / 64}, colours::orange, Marker::None, true};
  Series bad{"", {-1, 0, 1}, {1, std::nan(""), 0}, colours::red, Marker::Square, true};  // nothing drawable
  p.series = {a, b, bad};
  write_line_plot_png(path, p);
  const Canvas c = read_png(path);
  REQUIRE(c.width() == 800);
  REQUIRE(c.height() == 600);
  REQUIRE(count_colour(c, colours::blue) > 200);    // markers and the line
  REQUIRE(count_colour(c, colours::orange) > 100);
  REQUIRE(count_colour(c, colours::red) == 0);
  LinePlot angle;
  angle.title = "dynamic angle";
  angle.x_label = "t [s]";
  angle.y_label = "angle [deg]";
  Series s{"angle_deg", {}, {}, colours::green, Marker::None, true};
  for (int n = 0; n <= 200; ++n) {
    s.x.push_back(n * 0.05);
    s.y.push_back(32 + 3 * std::exp(-n * 0.05) * std::sin(n * 0.3));
  }
  angle.series = {s};
  write_line_plot_png(out_dir(tmp) + "/angle.png", angle);
  REQUIRE(count_colour(read_png(out_dir(tmp) + "/angle.png"), colours::green) > 300);
  std::ofstream(tmp.path() + "/not.png") << "not a png";
  REQUIRE_THROWS_WITH(read_png(tmp.path() + "/not.png"), Catch::Contains("cannot decode PNG"));
}
