// RGBA images: cropping, PNG encoding, and PNG writing (all or nothing).
#include "image.hpp"

#include <algorithm>
#include <cstring>
#include <png.h>
#include <stdexcept>

#include "atomic_file.hpp"

namespace kinelab {

Image cropped(const Image& image, int x, int y, int width, int height) {
  const int x0 = std::clamp(x, 0, image.width), y0 = std::clamp(y, 0, image.height);
  const int x1 = std::clamp(x + width, x0, image.width), y1 = std::clamp(y + height, y0, image.height);
  Image part;
  part.width = x1 - x0;
  part.height = y1 - y0;
  part.rgba.reserve(static_cast<std::size_t>(part.width) * part.height * 4);
  for (int row = y0; row < y1; ++row)
    part.rgba.insert(part.rgba.end(), image.pixel(x0, row), image.pixel(x0, row) + 4 * part.width);
  return part;
}

std::string encodePng(const Image& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4)
    throw std::runtime_error("the image is empty or inconsistent");
  // Our pictures are opaque: RGB files, a quarter smaller. libpng's fast mode takes ~15 ms for
  // 1280 x 720 where its default takes ~45 ms, for files 1 % larger.
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(image.width) * image.height * 3);
  for (std::size_t p = 0, n = rgb.size() / 3; p < n; ++p) std::memcpy(&rgb[3 * p], &image.rgba[4 * p], 3);
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGB;
  png.flags = PNG_IMAGE_FLAG_FAST;
  png_alloc_size_t size = 0;  // asked first, then written
  if (!png_image_write_to_memory(&png, nullptr, &size, 0, rgb.data(), 0, nullptr))
    throw std::runtime_error(png.message);
  std::string bytes(size, '\0');
  if (!png_image_write_to_memory(&png, bytes.data(), &size, 0, rgb.data(), 0, nullptr))
    throw std::runtime_error(png.message);
  bytes.resize(size);
  return bytes;
}

void writePng(const Image& image, const std::string& path) {
  std::string bytes;
  try {
    bytes = encodePng(image);  // in memory first, so that the file is written all or nothing
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("cannot write " + path + ": " + e.what());
  }
  writeFileAtomically(path, bytes);
}

}  // namespace kinelab
