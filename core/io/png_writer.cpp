// PNG encode/decode (see png_writer.hpp).
#include "core/io/png_writer.hpp"

#include <png.h>

#include <cstring>

#include "core/io/atomic_file.hpp"

namespace drum::io {

void write_png(const std::string& path, const Canvas& canvas) {
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  image.width = png_uint_32(canvas.width());
  image.height = png_uint_32(canvas.height());
  image.format = PNG_FORMAT_RGB;
  png_alloc_size_t size = 0;
  const void* pixels = canvas.rgb().data();
  if (!png_image_write_to_memory(&image, nullptr, &size, 0, pixels, 0, nullptr))
    throw IoError("cannot encode PNG " + path + ": " + image.message);
  std::string bytes(size_t(size), '\0');
  if (!png_image_write_to_memory(&image, &bytes[0], &size, 0, pixels, 0, nullptr))
    throw IoError("cannot encode PNG " + path + ": " + image.message);
  bytes.resize(size_t(size));
  write_file_atomic(path, bytes);
}

Canvas read_png(const std::string& path) {
  const std::string bytes = read_file(path);
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&image, bytes.data(), bytes.size()))
    throw IoError("cannot decode PNG " + path + ": " + image.message);
  image.format = PNG_FORMAT_RGB;
  Canvas c(int(image.width), int(image.height));
  if (!png_image_finish_read(&image, nullptr, c.rgb().data(), 0, nullptr)) {
    const std::string msg = image.message;
    png_image_free(&image);
    throw IoError("cannot decode PNG " + path + ": " + msg);
  }
  return c;
}

}  // namespace drum::io
