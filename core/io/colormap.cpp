// Colour maps (see colormap.hpp).
#include "core/io/colormap.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace drum::io {
namespace {

struct Stop {
  double r, g, b;
};

// Viridis at s = 0, 0.1, ..., 1.
const Stop kViridis[] = {{68, 1, 84},    {72, 36, 117},  {65, 68, 135},  {53, 95, 141},
                         {42, 120, 142}, {33, 145, 140}, {34, 168, 132}, {68, 191, 112},
                         {122, 209, 81}, {189, 223, 38}, {253, 231, 37}};
// Blue - white - red at s = 0, 0.25, 0.5, 0.75, 1.
const Stop kDiverging[] = {{59, 76, 192}, {141, 176, 254}, {245, 245, 245}, {244, 154, 123}, {180, 4, 38}};

template <size_t N>
Rgb interpolate(const Stop (&stops)[N], double s) {
  if (!(s >= 0)) s = 0;  // NaN maps to the low end
  s = std::min(s, 1.0) * double(N - 1);
  const size_t i = std::min(size_t(s), N - 2);
  const double f = s - double(i);
  const auto c = [f](double a, double b) { return std::uint8_t(std::lround(a + (b - a) * f)); };
  return {c(stops[i].r, stops[i + 1].r), c(stops[i].g, stops[i + 1].g), c(stops[i].b, stops[i + 1].b)};
}

}  // namespace

bool known_colormap(const std::string& name) { return name == "viridis" || name == "diverging"; }

Rgb colormap(const std::string& name, double s) {
  if (name == "viridis") return interpolate(kViridis, s);
  if (name == "diverging") return interpolate(kDiverging, s);
  throw std::invalid_argument("unknown colour map '" + name + "' (known: viridis, diverging)");
}

}  // namespace drum::io
