// RGBA8 images on the CPU, written as PNG files (libpng). Reading and comparing them is the tests'
// business (tests/image_comparison.hpp).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace kinelab {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  ///< rows top to bottom, 4 bytes per pixel
  std::uint8_t* pixel(int x, int y) { return &rgba[(static_cast<std::size_t>(y) * width + x) * 4]; }
  const std::uint8_t* pixel(int x, int y) const { return &rgba[(static_cast<std::size_t>(y) * width + x) * 4]; }
};

/// The part of `image` at (x, y) (top-left, px) of width x height, clipped to the image.
Image cropped(const Image& image, int x, int y, int width, int height);

/// The image as a PNG file's bytes (RGB: our pictures are opaque). Throws std::runtime_error for
/// an empty or inconsistent image, or when libpng refuses it.
std::string encodePng(const Image& image);

/// Written all or nothing (a failed write leaves the file that was there). Throws
/// std::runtime_error naming the file and the reason when it cannot be written (missing folder,
/// no rights, a full disk).
void writePng(const Image& image, const std::string& path);
}  // namespace kinelab
