// PNG reading and image comparison for the tests.
#include "image_comparison.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <png.h>
#include <stdexcept>

namespace kinelab {

Image readPng(const std::string& path) {
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str()))
    throw std::runtime_error("cannot read image " + path + ": " + png.message);
  png.format = PNG_FORMAT_RGBA;
  // The header's size is the file's word: refuse what no picture of ours needs before allocating.
  if (png.width > kMaxImageSide || png.height > kMaxImageSide) {
    png_image_free(&png);
    throw std::runtime_error("cannot read image " + path + ": " + std::to_string(png.width) + "x" +
                             std::to_string(png.height) + " is larger than " + std::to_string(kMaxImageSide) +
                             " pixels a side");
  }
  Image image;
  image.width = static_cast<int>(png.width);
  image.height = static_cast<int>(png.height);
  image.rgba.resize(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, image.rgba.data(), 0, nullptr)) {
    const std::string reason = png.message;
    png_image_free(&png);
    throw std::runtime_error("cannot read image " + path + ": " + reason);
  }
  return image;
}

namespace {

int largestChannelDifference(const std::uint8_t* a, const std::uint8_t* b) {
  int largest = 0;
  for (int k = 0; k < 4; ++k) largest = std::max(largest, std::abs(int(a[k]) - int(b[k])));
  return largest;
}

}  // namespace

ImageDifference compareImages(const Image& actual, const Image& expected, int pixel_bound) {
  ImageDifference d;
  d.same_size = actual.width == expected.width && actual.height == expected.height;
  if (!d.same_size) return d;
  d.pixels = static_cast<long>(actual.width) * actual.height;
  double sum = 0.0;
  for (int y = 0; y < actual.height; ++y) {
    for (int x = 0; x < actual.width; ++x) {
      const int largest = largestChannelDifference(actual.pixel(x, y), expected.pixel(x, y));
      sum += largest;
      if (largest > pixel_bound) ++d.failing_pixels;
      if (largest > d.worst) {
        d.worst = largest;
        d.worst_x = x;
        d.worst_y = y;
      }
    }
  }
  d.mean = sum / static_cast<double>(d.pixels);
  return d;
}

Image differenceImage(const Image& actual, const Image& expected, int gain) {
  Image diff;
  diff.width = std::min(actual.width, expected.width);
  diff.height = std::min(actual.height, expected.height);
  diff.rgba.assign(static_cast<std::size_t>(diff.width) * diff.height * 4, 255);
  for (int y = 0; y < diff.height; ++y) {
    for (int x = 0; x < diff.width; ++x) {
      const std::uint8_t* e = expected.pixel(x, y);
      const int largest = largestChannelDifference(actual.pixel(x, y), e);
      const int grey = 200 + (int(e[0]) + int(e[1]) + int(e[2])) / 3 * 55 / 255;  // faded expected image
      const int red = std::min(255, largest * gain);
      std::uint8_t* out = diff.pixel(x, y);
      out[0] = static_cast<std::uint8_t>(std::max(grey, red));
      out[1] = out[2] = static_cast<std::uint8_t>(largest ? std::max(0, grey - red) : grey);
      out[3] = 255;
    }
  }
  return diff;
}

}  // namespace kinelab
