// PNG files through libpng's simplified API (no setjmp in our code), written
// atomically (encode into memory, then temporary file + rename).
#pragma once

#include <string>

#include "core/io/canvas.hpp"

namespace drum::io {

void write_png(const std::string& path, const Canvas& canvas);
// Decodes an 8-bit RGB(A) PNG; IoError if it cannot.
Canvas read_png(const std::string& path);

}  // namespace drum::io
