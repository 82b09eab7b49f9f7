// Colour maps for field pictures: "viridis" (perceptually uniform, our own
// table of 11 control points sampled from the published map, linear
// interpolation in sRGB) and "diverging" (blue - white - red, for signed
// fields such as velocity components). s is clamped to [0, 1].
#pragma once

#include <string>

#include "core/io/canvas.hpp"

namespace drum::io {

// std::invalid_argument for an unknown name.
Rgb colormap(const std::string& name, double s);
bool known_colormap(const std::string& name);

}  // namespace drum::io
