// Cross-section pictures (see section_png.hpp).
#include "core/io/section_png.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/io/colormap.hpp"
#include "core/io/png_writer.hpp"

namespace drum::io {
namespace {

constexpr int kTarget = 640;  // pixels along the longer side of the field
constexpr int kMarginL = 20, kMarginT = 60, kMarginB = 24, kBarGap = 28, kBarW = 24, kMarginR = 96;

void validate(const SectionPicture& p) {
  if (p.nx < 1 || p.ny < 1) throw std::invalid_argument("section picture: grid " + std::to_string(p.nx) + "x" + std::to_string(p.ny) + " is empty");
  const size_t n = size_t(p.nx) * size_t(p.ny);
  if (p.field.size() != n) throw std::invalid_argument("section picture: field has " + std::to_string(p.field.size()) + " values for " + std::to_string(n) + " cells");
  if (!p.open.empty() && p.open.size() != n) throw std::invalid_argument("section picture: mask size differs from the field's");
  if (!(p.vmax > p.vmin)) throw std::invalid_argument("section picture: value range needs vmax > vmin");
  if (!known_colormap(p.colormap)) throw std::invalid_argument("section picture: unknown colour map '" + p.colormap + "'");
}

void draw_field(Canvas& c, const SectionPicture& p, const SectionLayout& L, int w, int h) {
  for (int y = 0; y < h; ++y) {
    const int j = p.ny - 1 - std::min(int((y + 0.5) / L.scale), p.ny - 1);
    for (int x = 0; x < w; ++x) {
      const int i = std::min(int((x + 0.5) / L.scale), p.nx - 1);
      const size_t n = size_t(i) + size_t(p.nx) * size_t(j);
      Rgb col = colours::dark_grey;
      if (!p.open.empty() && !p.open[n]) col = Rgb{232, 232, 232};
      else if (std::isfinite(p.field[n])) col = colormap(p.colormap, (p.field[n] - p.vmin) / (p.vmax - p.vmin));
      c.set(L.x0 + x, L.y0 + y, col);
    }
  }
}

void draw_colour_bar(Canvas& c, const SectionPicture& p, const SectionLayout& L, int h) {
  for (int y = 0; y < h; ++y) {
    const Rgb col = colormap(p.colormap, 1.0 - (y + 0.5) / h);
    c.fill_rect(L.bar_x0, L.y0 + y, L.bar_x0 + kBarW, L.y0 + y + 1, col);
  }
  c.rect_outline(L.bar_x0 - 1, L.y0 - 1, L.bar_x0 + kBarW + 1, L.y0 + h + 1, colours::black);
  for (int k = 0; k <= 4; ++k) {
    const int y = L.y0 + h - int(std::lround(k * h / 4.0));
    c.fill_rect(L.bar_x0 + kBarW, y - 1, L.bar_x0 + kBarW + 6, y + 1, colours::black);
    c.text(L.bar_x0 + kBarW + 10, y - 7, tick_label(p.vmin + k * (p.vmax - p.vmin) / 4), colours::black, 2);
  }
  // The label sits above the top tick label (which reaches y0 - 7).
  if (!p.label.empty()) c.text(L.bar_x0 + kBarW / 2, L.y0 - 30, p.label, colours::black, 2, Align::Centre);
}

}  // namespace

std::string tick_label(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  std::string s = buf;
  return s == "-0" ? "0" : s;
}

int SectionLayout::px(double x) const { return x0 + int(std::floor(x * scale)); }
int SectionLayout::py(double y) const { return y0 + int(std::floor((ny - y) * scale)); }

Canvas draw_section(const SectionPicture& p, SectionLayout* out) {
  validate(p);
  SectionLayout L;
  L.nx = p.nx;
  L.ny = p.ny;
  L.scale = double(kTarget) / std::max(p.nx, p.ny);
  const int w = int(std::lround(p.nx * L.scale)), h = int(std::lround(p.ny * L.scale));
  L.x0 = kMarginL;
  L.y0 = kMarginT;
  L.bar_x0 = L.x0 + w + kBarGap;
  Canvas c(L.bar_x0 + kBarW + kMarginR, std::max(L.y0 + h + kMarginB, 200));
  draw_field(c, p, L, w, h);
  if (p.radius > 0) c.circle(L.x0 + p.cx * L.scale, L.y0 + (p.ny - p.cy) * L.scale, p.radius * L.scale, colours::black, 2.5);
  draw_colour_bar(c, p, L, h);
  c.text(L.x0, 12, p.title, colours::black, 2);
  if (out) *out = L;
  return c;
}

SectionLayout write_section_png(const std::string& path, const SectionPicture& pic) {
  SectionLayout L;
  const Canvas c = draw_section(pic, &L);
  write_png(path, c);
  return L;
}

}  // namespace drum::io
