// Raster canvas (see canvas.hpp).
#include "core/io/canvas.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/io/font5x7.hpp"

namespace drum::io {

Canvas::Canvas(int width, int height, Rgb background) : w_(width), h_(height) {
  if (width < 1 || height < 1 || width > 20000 || height > 20000)
    throw std::invalid_argument("Canvas: size " + std::to_string(width) + "x" + std::to_string(height) +
                                " outside 1..20000");
  px_.resize(size_t(w_) * size_t(h_) * 3);
  for (size_t n = 0; n < px_.size(); n += 3) {
    px_[n] = background.r;
    px_[n + 1] = background.g;
    px_[n + 2] = background.b;
  }
}

Rgb Canvas::get(int x, int y) const {
  if (x < 0 || y < 0 || x >= w_ || y >= h_) return {};
  const size_t n = (size_t(y) * size_t(w_) + size_t(x)) * 3;
  return {px_[n], px_[n + 1], px_[n + 2]};
}

void Canvas::set(int x, int y, Rgb c) {
  if (x < 0 || y < 0 || x >= w_ || y >= h_) return;
  const size_t n = (size_t(y) * size_t(w_) + size_t(x)) * 3;
  px_[n] = c.r;
  px_[n + 1] = c.g;
  px_[n + 2] = c.b;
}

void Canvas::blend(int x, int y, Rgb c, double cover) {
  if (cover <= 0) return;
  if (cover >= 1) return set(x, y, c);
  const Rgb o = get(x, y);
  const auto mix = [cover](std::uint8_t a, std::uint8_t b) {
    return std::uint8_t(std::lround(a * (1 - cover) + b * cover));
  };
  set(x, y, {mix(o.r, c.r), mix(o.g, c.g), mix(o.b, c.b)});
}

void Canvas::fill_rect(int x0, int y0, int x1, int y1, Rgb c) {
  for (int y = std::max(y0, 0); y < std::min(y1, h_); ++y)
    for (int x = std::max(x0, 0); x < std::min(x1, w_); ++x) set(x, y, c);
}

void Canvas::rect_outline(int x0, int y0, int x1, int y1, Rgb c) {
  fill_rect(x0, y0, x1, y0 + 1, c);
  fill_rect(x0, y1 - 1, x1, y1, c);
  fill_rect(x0, y0, x0 + 1, y1, c);
  fill_rect(x1 - 1, y0, x1, y1, c);
}

// Coverage of a pixel whose centre lies at distance d from the centre line
// of a stroke of width w: a one-pixel linear ramp at each edge.
static double stroke_cover(double d, double w) { return std::clamp(w / 2 + 0.5 - d, 0.0, 1.0); }

void Canvas::line(double x0, double y0, double x1, double y1, Rgb c, double width) {
  const double dx = x1 - x0, dy = y1 - y0, len2 = dx * dx + dy * dy;
  const double pad = width / 2 + 1;
  const int xa = int(std::floor(std::min(x0, x1) - pad)), xb = int(std::ceil(std::max(x0, x1) + pad));
  const int ya = int(std::floor(std::min(y0, y1) - pad)), yb = int(std::ceil(std::max(y0, y1) + pad));
  for (int y = std::max(ya, 0); y <= std::min(yb, h_ - 1); ++y)
    for (int x = std::max(xa, 0); x <= std::min(xb, w_ - 1); ++x) {
      const double px = x + 0.5 - x0, py = y + 0.5 - y0;
      const double s = len2 > 0 ? std::clamp((px * dx + py * dy) / len2, 0.0, 1.0) : 0.0;
      blend(x, y, c, stroke_cover(std::hypot(px - s * dx, py - s * dy), width));
    }
}

void Canvas::circle(double cx, double cy, double r, Rgb c, double width) {
  const double pad = r + width / 2 + 1;
  for (int y = std::max(int(cy - pad), 0); y <= std::min(int(cy + pad) + 1, h_ - 1); ++y)
    for (int x = std::max(int(cx - pad), 0); x <= std::min(int(cx + pad) + 1, w_ - 1); ++x) {
      const double d = std::fabs(std::hypot(x + 0.5 - cx, y + 0.5 - cy) - r);
      blend(x, y, c, stroke_cover(d, width));
    }
}

void Canvas::disc(double cx, double cy, double r, Rgb c) {
  for (int y = std::max(int(cy - r - 1), 0); y <= std::min(int(cy + r) + 1, h_ - 1); ++y)
    for (int x = std::max(int(cx - r - 1), 0); x <= std::min(int(cx + r) + 1, w_ - 1); ++x)
      blend(x, y, c, std::clamp(r + 0.5 - std::hypot(x + 0.5 - cx, y + 0.5 - cy), 0.0, 1.0));
}

void Canvas::marker(double x, double y, Marker m, Rgb c, double size) {
  const double h = size / 2;
  switch (m) {
    case Marker::None: return;
    case Marker::Circle: return disc(x, y, h, c);
    case Marker::Square: return fill_rect(int(std::lround(x - h)), int(std::lround(y - h)), int(std::lround(x + h)), int(std::lround(y + h)), c);
    case Marker::Triangle:
      line(x - h, y + h, x + h, y + h, c, 1.5);
      line(x + h, y + h, x, y - h, c, 1.5);
      line(x, y - h, x - h, y + h, c, 1.5);
      return;
    case Marker::Cross:
      line(x - h, y - h, x + h, y + h, c, 1.5);
      line(x - h, y + h, x + h, y - h, c, 1.5);
      return;
  }
}

int Canvas::text_width(const std::string& s, int scale) {
  return s.empty() ? 0 : (int(s.size()) * kGlyphAdvance - 1) * scale;
}

int Canvas::text_height(int scale) { return kGlyphH * scale; }

void Canvas::text(int x, int y, const std::string& s, Rgb c, int scale, Align align) {
  const int w = text_width(s, scale);
  if (align == Align::Centre) x -= w / 2;
  if (align == Align::Right) x -= w;
  for (size_t n = 0; n < s.size(); ++n) {
    const unsigned char* rows = glyph5x7(s[n]);
    const int gx = x + int(n) * kGlyphAdvance * scale;
    for (int r = 0; r < kGlyphH; ++r)
      for (int col = 0; col < kGlyphW; ++col)
        if (rows[r] & (1u << (kGlyphW - 1 - col)))
          fill_rect(gx + col * scale, y + r * scale, gx + (col + 1) * scale, y + (r + 1) * scale, c);
  }
}

void Canvas::text_up(int x, int y, const std::string& s, Rgb c, int scale) {
  const int w = text_width(s, scale);
  const int y_start = y + w / 2;  // the first character sits at the bottom
  for (size_t n = 0; n < s.size(); ++n) {
    const unsigned char* rows = glyph5x7(s[n]);
    const int gy = y_start - int(n) * kGlyphAdvance * scale;
    for (int r = 0; r < kGlyphH; ++r)
      for (int col = 0; col < kGlyphW; ++col)
        if (rows[r] & (1u << (kGlyphW - 1 - col)))  // glyph (col, r) -> canvas (x + r, gy - col)
          fill_rect(x + r * scale, gy - (col + 1) * scale, x + (r + 1) * scale, gy - col * scale, c);
  }
}

}  // namespace drum::io
