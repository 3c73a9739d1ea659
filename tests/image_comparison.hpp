// Reading PNG files back and comparing images, for the tests: the golden-image harness (per-pixel
// largest channel difference, failing-pixel count, mean, an amplified diff), the video and page
// tests. Kinelab itself only writes images (render/scene/image.hpp).
#pragma once

#include <string>

#include "image.hpp"

namespace kinelab {

/// Images read back are at most this many pixels a side (what `kinelab render --size` allows, with room).
inline constexpr unsigned kMaxImageSide = 8192;

/// Throws std::runtime_error naming the file and the reason when it cannot be read as an image.
Image readPng(const std::string& path);

struct ImageDifference {
  bool same_size = false;
  long failing_pixels = 0;  ///< pixels whose largest channel difference exceeds the bound
  long pixels = 0;
  int worst = 0;  ///< largest channel difference anywhere, 0..255
  int worst_x = 0, worst_y = 0;
  double mean = 0.0;  ///< mean over pixels of the largest channel difference
  double failingFraction() const {
    return pixels ? static_cast<double>(failing_pixels) / static_cast<double>(pixels) : 1.0;
  }
};
/// Compares two images; a pixel fails when any channel differs by more than `pixel_bound`.
ImageDifference compareImages(const Image& actual, const Image& expected, int pixel_bound);
/// Largest channel difference per pixel, amplified `gain` times, in red over a faded copy of `expected`.
Image differenceImage(const Image& actual, const Image& expected, int gain);

}  // namespace kinelab
