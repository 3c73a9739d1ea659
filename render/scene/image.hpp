// RGBA8 images on the CPU: PNG files in and out (libpng), and the comparison the golden-image tests
// use (per-pixel largest channel difference, failing-pixel count, mean), with an amplified diff.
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

/// Images read back are at most this many pixels a side (what `kinelab render --size` allows, with room).
inline constexpr unsigned kMaxImageSide = 8192;

/// The part of `image` at (x, y) (top-left, px) of width x height, clipped to the image.
Image cropped(const Image& image, int x, int y, int width, int height);

/// Written all or nothing (a failed write leaves the file that was there). Throws
/// std::runtime_error naming the file and the reason when it cannot be written (missing folder,
/// no rights, a full disk).
void writePng(const Image& image, const std::string& path);
/// Throws std::runtime_error naming the file and the reason when it cannot be read as an image.
Image readPng(const std::string& path);

struct ImageDifference {
  bool same_size = false;
  long failing_pixels = 0;        ///< pixels whose largest channel difference exceeds the bound
  long pixels = 0;
  int worst = 0;                  ///< largest channel difference anywhere, 0..255
  int worst_x = 0, worst_y = 0;
  double mean = 0.0;              ///< mean over pixels of the largest channel difference
  double failingFraction() const { return pixels ? static_cast<double>(failing_pixels) / static_cast<double>(pixels) : 1.0; }
};
/// Compares two images; a pixel fails when any channel differs by more than `pixel_bound`.
ImageDifference compareImages(const Image& actual, const Image& expected, int pixel_bound);
/// Largest channel difference per pixel, amplified `gain` times, in red over a faded copy of `expected`.
Image differenceImage(const Image& actual, const Image& expected, int gain);

}  // namespace kinelab
