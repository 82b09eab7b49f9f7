// A small RGB raster canvas for the PNG pictures: filled rectangles,
// anti-aliased lines and circles (coverage from the exact distance to the
// shape, blended), markers, and text in the 5x7 font at integer scale.
// Pixel (x, y) has its centre at (x + 1/2, y + 1/2); y grows downwards.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace drum::io {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb& o) const { return r == o.r && g == o.g && b == o.b; }
  bool operator!=(const Rgb& o) const { return !(*this == o); }
};

namespace colours {
constexpr Rgb white{255, 255, 255}, black{0, 0, 0}, grey{200, 200, 200}, dark_grey{90, 90, 90};
constexpr Rgb blue{31, 119, 180}, orange{255, 127, 14}, green{44, 160, 44}, red{214, 39, 40};
constexpr Rgb purple{148, 103, 189}, brown{140, 86, 75};
}  // namespace colours

enum class Align { Left, Centre, Right };
enum class Marker { None, Circle, Square, Triangle, Cross };

class Canvas {
 public:
  Canvas(int width, int height, Rgb background = colours::white);
  int width() const { return w_; }
  int height() const { return h_; }
  Rgb get(int x, int y) const;
  void set(int x, int y, Rgb c);                // ignored outside the canvas
  void blend(int x, int y, Rgb c, double cover);  // cover in [0, 1]

  void fill_rect(int x0, int y0, int x1, int y1, Rgb c);  // [x0, x1) x [y0, y1)
  void rect_outline(int x0, int y0, int x1, int y1, Rgb c);
  void line(double x0, double y0, double x1, double y1, Rgb c, double width = 1.0);
  void circle(double cx, double cy, double r, Rgb c, double width = 1.0);
  void disc(double cx, double cy, double r, Rgb c);
  void marker(double x, double y, Marker m, Rgb c, double size = 7.0);

  // Text with its top at y; x is its left edge, centre or right edge.
  void text(int x, int y, const std::string& s, Rgb c, int scale = 1, Align align = Align::Left);
  // Text turned 90 degrees counter-clockwise (reads bottom to top), centred
  // on (x, y) along its length, its top (left after turning) at x.
  void text_up(int x, int y, const std::string& s, Rgb c, int scale = 1);
  static int text_width(const std::string& s, int scale = 1);
  static int text_height(int scale = 1);

  const std::vector<std::uint8_t>& rgb() const { return px_; }  // row-major, 3 bytes per pixel
  std::vector<std::uint8_t>& rgb() { return px_; }

 private:
  int w_, h_;
  std::vector<std::uint8_t> px_;
};

}  // namespace drum::io
